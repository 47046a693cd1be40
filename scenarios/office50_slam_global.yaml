# office50_global on a map as SLAM draws such a floor (maps/office50_slam.yaml: the same layout,
# with half the rooms never entered: their doors closed and their inside unknown, so the uniform
# start cloud covers only what was mapped), the case of issue 26's real office map. The
# 30.1 m route (maps/office50_slam_route.yaml, copied here; tests/analysis/test_office_maps.py
# checks the copy) takes 100 s at 0.3 m/s; the duration leaves a minute more. Success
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
    start: [25.925, 15.325, -2.4886]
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
      [25.925, 15.325], [24.598, 14.31], [24.477, 14.232], [24.344, 14.173], [24.205, 14.136],
      [24.061, 14.121], [23.916, 14.129], [23.775, 14.16], [23.675, 14.19], [23.54, 14.242],
      [23.415, 14.315], [23.302, 14.406], [23.205, 14.514], [23.126, 14.635], [23.067, 14.767],
      [22.787, 15.551], [22.753, 15.668], [22.734, 15.788], [22.729, 15.91], [23.103, 32.528],
      [23.116, 32.67], [23.149, 32.808], [23.202, 32.941], [23.273, 33.064], [23.361, 33.176],
      [23.463, 33.275], [23.579, 33.358], [23.706, 33.424], [23.84, 33.471], [23.98, 33.498],
      [24.122, 33.505], [27.483, 33.44], [27.624, 33.427], [27.762, 33.394], [27.894, 33.342],
      [28.017, 33.272], [28.129, 33.186], [28.228, 33.084], [28.312, 32.969], [28.378, 32.844],
      [28.426, 32.71], [29.125, 30.225]]
    controller:
      type: giovanni
      speed: 0.3
