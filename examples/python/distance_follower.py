"""A distance follower written from scratch in Python: it steers at the leader's last
announced position and drives faster the farther it is behind d_target. Not the thesis's
follower (that one drives the leader's own track, `distance_follower`): the shortest
controller that holds a formation, the tutorial's in docs/python.md.

Use it with `plugins: [distance_follower.py]` and `controller: {type: follow_py}` on a robot
that has a `leader:`.
"""

import math

import formsim


class Follow(formsim.Controller):
    description = "steers at the leader's announced position, speed from the distance error"
    needs_leader = True
    params = formsim.params(
        d_target=(1.0, "m", (0.1, 20.0), "distance to keep to the leader"),
        gain=(0.8, "1/s", (0.0, 10.0), "forward speed per metre of distance error"),
        turn_gain=(2.0, "1/s", (0.0, 20.0), "turn rate per radian of bearing to the leader"),
        max_speed=(0.5, "m/s", (0.0, 2.0), "forward speed limit"),
    )

    def configure(self, ctx):
        self.max_speed = min(self.max_speed, ctx.max_speed)
        self.leader = None  # (x, y, theta) last announced

    def formation_goal(self):  # for the formation metrics
        return {"along_track": self.d_target}

    def command(self, obs):
        for m in obs.inbox:
            if m.topic == "position":
                self.leader = m.data
        if self.leader is None:
            return 0.0, 0.0
        dx, dy = self.leader[0] - obs.x, self.leader[1] - obs.y
        bearing = math.atan2(dy, dx) - obs.theta
        bearing = math.atan2(math.sin(bearing), math.cos(bearing))
        error = math.hypot(dx, dy) - self.d_target
        v = min(max(self.gain * error, 0.0), self.max_speed)
        return v, self.turn_gain * bearing


formsim.register_controller("follow_py", Follow)
