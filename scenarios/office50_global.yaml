# One Volksbot crossing the generated 50 m x 50 m office (maps/office50.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 30.5 m route (maps/office50_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 102 s at 0.3 m/s; the
# duration leaves a minute more. Success (path completed and the final estimate within 0.2 m and
# 0.1 rad of the truth) over seeds: analysis/localization_success.py.
name: office50_global
seed: 1
duration: 180
physics:
  rate: 100
world:
  map: maps/office50.yaml
robots:
  solo:
    start: [8.325, 22.725, -1.3488]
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
      [8.325, 22.725], [8.961, 19.907], [9.002, 19.773], [9.061, 19.645], [9.137, 19.527],
      [9.23, 19.42], [9.355, 19.295], [9.465, 19.201], [9.588, 19.127], [9.722, 19.072],
      [9.863, 19.04], [10.007, 19.031], [21.577, 19.21], [21.715, 19.222], [21.849, 19.252],
      [21.978, 19.301], [22.099, 19.367], [22.21, 19.449], [22.308, 19.545], [22.393, 19.654],
      [22.461, 19.774], [22.513, 19.901], [22.546, 20.035], [22.561, 20.172], [22.902, 29.125],
      [22.898, 29.26], [22.876, 29.394], [22.836, 29.523], [22.779, 29.645], [22.707, 29.759],
      [22.619, 29.861], [22.519, 29.952], [22.407, 30.027], [21.858, 30.348], [21.767, 30.394],
      [21.673, 30.432], [21.575, 30.459], [19.525, 30.925]]
    controller:
      type: giovanni
      speed: 0.3
