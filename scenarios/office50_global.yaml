# One Volksbot crossing the generated 50 m x 50 m office (maps/office50.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 31.8 m route (maps/office50_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 106 s at 0.3 m/s; the
# duration leaves a minute more. Success (path completed and the final estimate within 0.2 m and
# 0.1 rad of the truth) over seeds: analysis/localization_success.py.
name: office50_global
seed: 1
duration: 400
physics:
  rate: 100
world:
  map: maps/office50.yaml
robots:
  solo:
    start: [35.325, 9.525, 0.7854]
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
      [35.325, 9.525], [37.203, 11.403], [37.296, 11.51], [37.373, 11.63], [37.432, 11.76],
      [37.472, 11.896], [37.493, 12.037], [37.493, 12.18], [37.09, 17.907], [37.068, 18.054],
      [37.025, 18.196], [36.962, 18.331], [36.879, 18.454], [36.779, 18.564], [36.663, 18.658],
      [36.535, 18.733], [36.397, 18.789], [36.253, 18.824], [36.105, 18.837], [21.201, 19.024],
      [21.125, 19.028], [21.05, 19.038], [20.593, 19.114], [20.525, 19.123], [20.456, 19.127],
      [17.113, 19.217], [16.98, 19.235], [16.853, 19.282], [16.74, 19.355], [16.645, 19.45],
      [16.605, 19.5], [16.528, 19.615], [16.471, 19.741], [16.437, 19.875], [16.425, 20.013],
      [16.425, 20.498], [16.402, 20.615], [16.335, 20.715], [16.225, 20.825]]
    controller:
      type: giovanni
      speed: 0.3
