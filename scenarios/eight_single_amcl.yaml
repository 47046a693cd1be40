# One Volksbot on the Eight in the lab map, steering on AMCL (odometry + laser + particle
# filter), with the encoder noise and systematic wheel errors of eight_single. Compare its
# localisation error with eight_single's odometry drift; `--set robots.solo.path.laps=3` drives
# three laps.
name: eight_single_amcl
seed: 1
duration: 400
physics:
  rate: 100
world:
  map: maps/lab.yaml
robots:
  solo:
    start: [0.0, 0.0, 0.7853981633974483]
    body: {e_d: 1.002, e_b: 1.01}
    encoders: {noise_density: 0.00055, slip_rate: 0.33, slip_fraction: 0.2}  # 1 % and 0.001 per tick at 100 Hz, 0.3 m/s
    localization: amcl
    laser:
      every: 4              # 25 Hz
      beams: 271
      noise_sigma: 0.012
      dropout_prob: 0.01
      short_prob: 0.005
    amcl:
      laser_model_type: likelihood_field
      min_particles: 300
      max_particles: 1000
      max_beams: 50
      update_min_d: 0.1
      update_min_a: 0.08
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
      type: giovanni
      speed: 0.3
