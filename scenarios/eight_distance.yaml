# Thesis 3.2.2, "simulation" run: the distance follower (Algorithm 1) keeps d_target = 2 m behind
# the leader on the Eight, both starting at P(0,0). The thesis lifted its robots off the floor,
# so both could share P(0,0); two bodies cannot overlap in a physics world, so robot-robot
# collisions are switched off for this scenario (walls still collide). Both steer on the true
# pose, as the thesis took odometry for truth. Speed variant:
#   --set robots.follower.controller.speed_control=hysteresis
name: eight_distance
seed: 1
duration: 150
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
    start: [0.0, 0.0, 0.7853981633974483]
    localization: truth
    leader: leader
    controller:
      type: distance_follower
      speed: 0.3
      d_target: 2.0
      speed_control: constant
      leader_margin: 0.1
