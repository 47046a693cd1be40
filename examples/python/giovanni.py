"""The built-in `giovanni` controller (src/control/giovanni_controller.cpp, path_tracker.cpp,
giovanni_law.cpp) written in Python: Indiveri's law on the robot's known path at a constant
speed. Every operation is the C++'s, in the same order, so that the doubles agree bit for bit
and a run with `giovanni_py` is the run with `giovanni` (tests/python/test_controllers.py).

Without the goal tolerance (goal_tolerance 0, the built-in's default and the thesis's rule).
Use it from a scenario with `plugins: [giovanni.py]` and `controller: {type: giovanni_py}`.
"""

import math

import formsim

_PI = math.pi
_TWO_PI = 2.0 * math.pi


def wrap_angle(a):
    """core/pose.hpp's wrapAngle: to [-pi, pi), two compares for the usual case."""
    if -_PI <= a < _PI:
        return a
    if _PI <= a < 3.0 * _PI:
        w = a - _TWO_PI
        return w if w < _PI else -_PI
    if -3.0 * _PI <= a < -_PI:
        w = a + _TWO_PI
        return w if w < _PI else -_PI
    a = math.fmod(a + _PI, _TWO_PI)
    if a < 0.0:
        a += _TWO_PI
    return a - _PI


class Giovanni(formsim.Controller):
    description = "Indiveri path follower on the robot's known path (a Python port of giovanni)"
    needs_path = True
    params = formsim.params(
        speed=(0.3, "m/s", (0.0, 10.0), "constant forward speed u"),
        h=(2.0, "", (1.0, 1e6), "Indiveri gain h, > 1 (2.6)"),
        beta=(2.5, "", (2.0, 1e6), "Indiveri gain beta, 2 < beta < h + 1 (2.6)"),
        e_min=(0.05, "m", (1e-4, 10.0), "floor on e in (2.5)"),
        lookahead=(0.3, "m", (0.0, 10.0), "also advance targets nearer than this"),
    )

    def configure(self, ctx):
        if not self.h > 1.0:
            self.param_error("h", f"must be > 1 (thesis (2.6)), got {self.h}")
        if not (self.beta > 2.0 and self.beta < self.h + 1.0):
            self.param_error("beta", f"must satisfy 2 < beta < h + 1 = {self.h + 1.0}, got "
                                     f"{self.beta}")
        if not self.speed > 0.0:
            self.param_error("speed", "must be > 0")
        if self.speed > ctx.max_speed:
            self.param_error("speed", f"must be at most the robot's max forward speed "
                                      f"{ctx.max_speed}, got {self.speed}")
        if ctx.path is None or len(ctx.path) < 2:
            self.param_error("type", "controller needs a path of at least two points")
        self.path = ctx.path

    def reset(self, start):
        self.passed = 0
        self.target = 1

    @property
    def finished(self):
        return len(self.path) >= 2 and self.passed + 1 >= len(self.path)

    def command(self, obs):
        path, n = self.path, len(self.path)
        px, py = obs.x, obs.y
        # PathTracker::advance: crossing the perpendicular through the next point passes it.
        while self.passed + 1 < n:
            ax, ay = path[self.passed]
            bx, by = path[self.passed + 1]
            if (px - bx) * (bx - ax) + (py - by) * (by - ay) < 0.0:
                break
            self.passed += 1
        target = max(self.target, self.passed + 1)
        while target + 1 < n:
            tx, ty = path[target]
            dx, dy = tx - px, ty - py
            if not math.sqrt(dx * dx + dy * dy) < self.lookahead:
                break
            target += 1
        self.target = target
        if not self.passed + 1 < n or target >= n:
            return 0.0, 0.0
        # polarError: the robot in the frame of the target and the segment's heading.
        tx, ty = path[target]
        sx, sy = path[target - 1]
        heading = math.atan2(ty - sy, tx - sx)
        c, s = math.cos(-heading), math.sin(-heading)
        vx, vy = px - tx, py - ty
        lx, ly = c * vx - s * vy, s * vx + c * vy
        e = math.sqrt(lx * lx + ly * ly)
        theta = math.atan2(-ly, -lx)
        phi = wrap_angle(obs.theta - heading)
        a = wrap_angle(theta - phi)
        # giovanniCurvature (2.5)
        if e < self.e_min:
            e = self.e_min
        sinc = 1.0 - a * a / 6.0 if abs(a) < 1e-6 else math.sin(a) / a
        curvature = math.sin(a) / e + self.h * (theta / e) * sinc + self.beta * a / e
        return self.speed, self.speed * curvature


formsim.register_controller("giovanni_py", Giovanni)
