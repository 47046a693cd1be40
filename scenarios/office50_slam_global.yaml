# office50_global on a map as SLAM draws such a floor (maps/office50_slam.yaml: the same layout,
# with half the rooms never entered: their doors closed and their inside unknown, so the uniform
# start cloud covers only what was mapped), the case of issue 26's real office map. The
# 32.7 m route (maps/office50_slam_route.yaml, copied here; tests/analysis/test_office_maps.py
# checks the copy) takes 109 s at 0.3 m/s; the duration leaves a minute more. Success
# over seeds: analysis/localization_success.py; out of the loop: analysis/open_loop_amcl.py.
name: office50_slam_global
seed: 1
duration: 400
physics:
  rate: 100
world:
  map: maps/office50_slam.yaml
robots:
  solo:
    start: [39.525, 11.125, 3.0172]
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
      [39.525, 11.125], [38.645, 11.235], [38.51, 11.262], [38.381, 11.308], [38.26, 11.373],
      [38.15, 11.454], [38.053, 11.551], [37.97, 11.661], [37.905, 11.781], [37.858, 11.91],
      [37.83, 12.044], [37.041, 18.043], [37.012, 18.185], [36.962, 18.321], [36.893, 18.449],
      [36.806, 18.566], [36.704, 18.669], [36.587, 18.756], [36.459, 18.824], [36.322, 18.874],
      [36.18, 18.904], [36.035, 18.912], [24.21, 18.739], [24.07, 18.727], [23.932, 18.696],
      [23.8, 18.645], [23.677, 18.576], [23.564, 18.49], [23.465, 18.389], [23.381, 18.276],
      [23.314, 18.151], [23.265, 18.019], [23.235, 17.88], [23.225, 17.739], [23.225, 10.336],
      [23.239, 10.201], [23.282, 10.073], [23.351, 9.956], [23.443, 9.857], [23.555, 9.779],
      [23.68, 9.727], [23.813, 9.703], [23.949, 9.707], [24.08, 9.74], [25.125, 10.125]]
    controller:
      type: giovanni
      speed: 0.3
