# One Volksbot crossing the generated 20 m x 20 m office (maps/office20.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 14.9 m route (maps/office20_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 50 s at 0.3 m/s; the
# duration leaves a minute more. Success (path completed and the final estimate within 0.2 m and
# 0.1 rad of the truth) over seeds: analysis/localization_success.py.
name: office20_global
seed: 1
duration: 400
physics:
  rate: 100
world:
  map: maps/office20.yaml
robots:
  solo:
    start: [14.125, 4.525, 2.5959]
    body: {e_d: 1.002, e_b: 1.01}
    encoders: {noise_density: 0.00055, slip_rate: 0.33, slip_fraction: 0.2}
    # Acts only on an estimate it trusts: turns in place until AMCL is localized (issue 26).
    localization: {kind: amcl, until_localized: rotate, rotate_speed: 0.8}
    laser:
      every: 4              # 25 Hz
      beams: 271
      noise_sigma: 0.012
      dropout_prob: 0.01
      short_prob: 0.005
    amcl:
      laser_model_type: likelihood_field
      global_localization: true
      min_particles: 500
      max_particles: 5000
      recovery_alpha_slow: 0.001
      recovery_alpha_fast: 0.1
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
      localized_min_fit: 0.8
    path:
      type: points
      max_segment: 0.5    # a near steering target: on a long segment giovanni swings 0.5 m off it
      points: [
      [14.125, 4.525], [11.421, 6.167], [11.322, 6.219], [11.218, 6.261], [10.995, 6.335],
      [10.869, 6.389], [10.752, 6.462], [10.649, 6.552], [10.562, 6.658], [10.206, 7.167],
      [10.142, 7.271], [10.091, 7.382], [10.055, 7.498], [10.032, 7.618], [10.025, 7.74],
      [10.025, 9.388], [10.034, 9.524], [10.062, 9.657], [10.561, 11.438], [10.606, 11.567],
      [10.669, 11.688], [10.748, 11.8], [10.842, 11.9], [10.948, 11.986], [11.065, 12.057],
      [11.19, 12.111], [11.322, 12.148], [13.638, 12.625], [13.766, 12.668], [13.88, 12.74],
      [13.973, 12.838], [14.039, 12.955], [14.076, 13.085], [14.08, 13.22], [14.057, 13.475],
      [14.034, 13.606], [13.992, 13.732], [13.93, 13.85], [13.85, 13.957], [13.755, 14.05],
      [13.46, 14.296], [13.422, 14.318], [13.38, 14.325], [13.325, 14.325]]
    controller:
      type: giovanni
      speed: 0.3
