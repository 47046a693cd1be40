# Thesis 3.3.2: the offset-vector follower keeps O = (1 m, 1 m) to the leader on the Eight
# (path adjustment of 3.3.1 and the speed controller of Algorithm 2), safetyMargin 0.5 m,
# headMargin 0.4 m. Both steer on the true pose. As in the thesis's simulation (robots lifted off
# the floor) the bodies do not push each other: robot-robot collisions are off, overlaps are
# still counted as collisions, and min_separation shows how near they came. The safety rule
# (0.5 m between centres) is what keeps them apart. Variants:
#   --set robots.follower.controller.safety=false        (no safety check: the robots meet)
#   --set robots.follower.controller.head_margin=0.25    (the thesis's smallest working value)
name: eight_offset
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
    start: [-0.4, 1.2, 0.7853981633974483]   # behind-left of the leader, off its path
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
