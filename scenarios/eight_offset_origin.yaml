# Thesis 3.3.2 from the thesis's own start: both robots at P(0,0), heading 45 deg (the thesis's
# robots were lifted off the floor, so they could share it; robot-robot collisions are off as in
# eight_offset.yaml, and the start's overlap is counted in `collisions`). Everything else is
# eight_offset.yaml. From this start the follower forms behind-left of the leader and, on the
# R = 1.5 m Eight, passes the 300 deg curve without waiting; with R <= 1.4 m it waits there
# (experiments/radius.yaml). The start transient is left out of wait_time_steady and
# min_separation_steady (docs/scenario.md). Variant:
#   --set robots.follower.controller.safety=false        (no safety check)
name: eight_offset_origin
seed: 1
duration: 180
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 1           # ticks
world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true
robots:
  leader:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: truth
    path: {type: eight, radius: 1.5, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.15}
    controller:
      type: leader
      speed: 0.3
  follower:
    start: [0.0, 0.0, 0.7853981633974483]    # P(0,0), where the leader starts
    localization: truth
    leader: leader
    controller:
      type: offset_follower
      speed: 0.3
      offset: [1.0, 1.0]
      safety_margin: 0.5
      head_margin: 0.4
      leader_margin: 0.1
      bonus: 0.1
      huge_bonus: 0.2
      point_filter: off
