# One Volksbot crossing the generated 50 m x 50 m office (maps/office50.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 32.2 m route (maps/office50_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 107 s at 0.3 m/s; the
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
    start: [33.325, 31.325, 0.0766]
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
      [33.325, 31.325], [34.237, 31.395], [34.385, 31.396], [34.532, 31.374], [34.674, 31.331],
      [34.808, 31.267], [34.931, 31.184], [35.629, 30.636], [35.739, 30.561], [35.858, 30.501],
      [35.984, 30.457], [36.114, 30.431], [36.247, 30.422], [36.38, 30.431], [36.51, 30.457],
      [36.63, 30.49], [36.764, 30.543], [36.883, 30.625], [36.982, 30.731], [37.054, 30.856],
      [37.097, 30.994], [37.108, 31.138], [37.057, 32.736], [37.042, 32.877], [37.008, 33.015],
      [36.954, 33.146], [36.883, 33.268], [36.795, 33.379], [36.692, 33.477], [36.577, 33.559],
      [36.451, 33.624], [36.317, 33.67], [36.178, 33.697], [36.036, 33.704], [23.93, 33.444],
      [23.784, 33.43], [23.641, 33.395], [23.505, 33.339], [23.379, 33.264], [23.265, 33.171],
      [23.165, 33.063], [23.083, 32.941], [23.02, 32.808], [22.977, 32.668], [22.954, 32.523],
      [22.552, 27.367], [22.529, 27.246], [22.48, 27.133], [22.409, 27.033], [22.317, 26.95],
      [22.21, 26.89], [22.125, 26.854], [22.006, 26.811], [21.883, 26.784], [21.757, 26.773],
      [21.631, 26.778], [21.507, 26.798], [20.877, 26.944], [20.744, 26.984], [20.619, 27.043],
      [20.502, 27.118], [20.398, 27.208], [20.306, 27.312], [19.184, 28.785], [19.08, 28.891],
      [18.954, 28.968], [18.813, 29.012], [18.665, 29.019], [18.52, 28.99], [18.025, 28.825]]
    controller:
      type: giovanni
      speed: 0.3
