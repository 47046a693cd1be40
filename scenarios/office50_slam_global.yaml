# office50_global on a map as SLAM draws such a floor (maps/office50_slam.yaml: the same layout,
# with half the rooms never entered: their doors closed and their inside unknown, so the uniform
# start cloud covers only what was mapped), the case of issue 26's real office map. The
# 25.3 m route (maps/office50_slam_route.yaml, copied here; tests/analysis/test_office_maps.py
# checks the copy) takes 84 s at 0.3 m/s; the duration leaves a minute more. Success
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
    start: [20.825, 30.825, -0.4182]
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
      [20.825, 30.825], [21.32, 30.605], [21.45, 30.558], [21.585, 30.531], [21.723, 30.524],
      [21.86, 30.538], [21.994, 30.571], [22.121, 30.623], [22.349, 30.737], [22.463, 30.804],
      [22.568, 30.886], [22.661, 30.98], [22.74, 31.086], [22.805, 31.202], [22.854, 31.325],
      [23.392, 32.999], [23.446, 33.133], [23.519, 33.258], [23.609, 33.371], [23.714, 33.47],
      [23.833, 33.553], [23.963, 33.617], [24.1, 33.663], [24.242, 33.688], [24.387, 33.692],
      [36.296, 33.174], [36.436, 33.158], [36.573, 33.122], [36.703, 33.068], [36.824, 32.996],
      [36.934, 32.908], [37.03, 32.805], [37.111, 32.689], [37.174, 32.564], [37.22, 32.43],
      [37.246, 32.292], [37.253, 32.151], [37.239, 32.011], [36.977, 30.439], [36.934, 30.309],
      [36.852, 30.199], [36.741, 30.12], [36.61, 30.08], [36.295, 30.035], [36.225, 30.028],
      [36.154, 30.025], [32.525, 30.025]]
    controller:
      type: giovanni
      speed: 0.3
