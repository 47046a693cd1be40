# tests/analysis: one short run file with data for every figure of analysis/plot_run.py. A leader
# on the thesis's Eight, a distance follower (d_target 1.5 m; its band is leader_margin, 0.15 m) and an offset follower
# (O = (1 m, 1 m), band 0.2 m). The leader and the distance follower steer on wheel odometry, so
# they record a localization_error (their drift); the offset follower steers on the truth and
# records none. A box in the arena is part of the world drawn under the trajectories.
name: trio
seed: 3
duration: 20
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 1
world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true
  boxes:
    - {center: [5.5, 2.6], size: [0.6, 0.4], angle: 0.3}
robots:
  leader:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: odometry
    encoders: {noise_density: 0.00055}
    path: {type: eight, radius: 1.5, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.15}
    controller: {type: leader, speed: 0.3}
  dist:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: odometry
    encoders: {noise_density: 0.00055}
    leader: leader
    controller: {type: distance_follower, speed: 0.3, d_target: 1.5, leader_margin: 0.15}
  off:
    start: [-0.4, 1.2, 0.7853981633974483]
    localization: truth
    leader: leader
    controller: {type: offset_follower, speed: 0.3, offset: [1.0, 1.0], safety_margin: 0.5,
                 head_margin: 0.4, leader_margin: 0.2, bonus: 0.1, huge_bonus: 0.2}
