# Thesis 3.2.2, "experiment" run: the distance follower on the Eight with both robots localising
# with AMCL (odometry + laser + particle filter) in the lab map (walls, a cabinet, table legs).
# Encoders are noisy with small systematic errors; the SICK LMS1xx-like laser sees the map and
# the other robot. The follower starts 1 m behind the leader on the track (closer than
# d_target = 2 m, as in the thesis, where both started near P(0,0); two bodies cannot share it).
# Speed variant: --set robots.follower.controller.speed_control=hysteresis
name: eight_distance_amcl
seed: 1
duration: 150
physics:
  rate: 100
network:
  latency: 1
world:
  map: maps/lab.yaml
robots:
  leader:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: amcl
    body: {e_d: 1.002, e_b: 1.01}
    encoders: {noise_density: 0.00055, slip_rate: 0.33}  # 1 % and 0.001 per tick at 100 Hz, 0.3 m/s
    laser: &laser
      every: 4              # 25 Hz
      beams: 271
      noise_sigma: 0.012    # LMS1xx statistical error, m
      dropout_prob: 0.01
      short_prob: 0.005
    amcl: &amcl
      # The Volksbot group's ROS 1 AMCL settings (NOTES.md), with the motion noise given as
      # variance coefficients for the corrected odometry model.
      laser_model_type: likelihood_field
      min_particles: 300
      max_particles: 1000
      max_beams: 50
      update_min_d: 0.1
      update_min_a: 0.08
      resample_interval: 1
      z_hit: 0.98
      z_rand: 0.02
      sigma_hit: 0.2
      alpha1: 0.05
      alpha2: 0.05
      alpha3: 0.05
      alpha4: 0.05
      initial_cov: [0.01, 0.01, 0.005]
    path: {type: eight, radius: 1.5, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.15}
    controller:
      type: leader
      speed: 0.3
  follower:
    start: [-0.7071067811865476, -0.7071067811865476, 0.7853981633974483]   # 1 m behind P(0,0)
    localization: amcl
    leader: leader
    body: {e_d: 0.998, e_b: 0.99}
    encoders: {noise_density: 0.00055, slip_rate: 0.33}  # 1 % and 0.001 per tick at 100 Hz, 0.3 m/s
    laser: *laser
    amcl: *amcl
    controller:
      type: distance_follower
      speed: 0.3
      d_target: 2.0
      speed_control: constant
      leader_margin: 0.1
