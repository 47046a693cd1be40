# office50_global on a map as SLAM draws such a floor (maps/office50_slam.yaml: the same layout,
# with half the rooms never entered: their doors closed and their inside unknown, so the uniform
# start cloud covers only what was mapped), the case of issue 26's real office map. The
# 26.5 m route (maps/office50_slam_route.yaml, copied here; tests/analysis/test_office_maps.py
# checks the copy) takes 88 s at 0.3 m/s; the duration leaves a minute more. Success
# over seeds: analysis/localization_success.py; out of the loop: analysis/open_loop_amcl.py.
name: office50_slam_global
seed: 1
duration: 180
physics:
  rate: 100
world:
  map: maps/office50_slam.yaml
robots:
  solo:
    start: [25.025, 38.225, 1.1076]
    body: {e_d: 1.002, e_b: 1.01}
    encoders: {noise_density: 0.00055, slip_rate: 0.33, slip_fraction: 0.2}
    localization: amcl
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
      [25.025, 38.225], [25.452, 39.08], [25.505, 39.173], [25.568, 39.26], [25.64, 39.34],
      [25.69, 39.39], [25.785, 39.463], [25.897, 39.509], [26.016, 39.525], [27.974, 39.525],
      [28.104, 39.514], [28.231, 39.479], [28.35, 39.424], [28.457, 39.348], [28.55, 39.255],
      [28.6, 39.195], [28.678, 39.086], [28.74, 38.967], [28.785, 38.84], [28.811, 38.708],
      [28.817, 38.574], [28.742, 35.209], [28.75, 35.062], [28.779, 34.917], [28.83, 34.778],
      [28.9, 34.648], [28.988, 34.53], [29.093, 34.426], [29.212, 34.339], [29.343, 34.27],
      [29.482, 34.221], [31.221, 33.753], [31.326, 33.731], [31.433, 33.72], [43.014, 33.164],
      [43.149, 33.148], [43.281, 33.114], [43.407, 33.062], [43.525, 32.994], [43.633, 32.91],
      [43.728, 32.813], [43.809, 32.703], [43.874, 32.583], [43.923, 32.456], [43.953, 32.323],
      [44.225, 30.625]]
    controller:
      type: giovanni
      speed: 0.3
