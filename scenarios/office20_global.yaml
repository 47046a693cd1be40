# One Volksbot crossing the generated 20 m x 20 m office (maps/office20.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 12.4 m route (maps/office20_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 41 s at 0.3 m/s; the
# duration leaves a minute more. Success (path completed and the final estimate within 0.2 m and
# 0.1 rad of the truth) over seeds: analysis/localization_success.py.
name: office20_global
seed: 1
duration: 110
physics:
  rate: 100
world:
  map: maps/office20.yaml
robots:
  solo:
    start: [7.825, 14.325, -1.3908]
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
      [7.825, 14.325], [8.059, 13.039], [8.097, 12.894], [8.155, 12.757], [8.234, 12.629],
      [8.331, 12.515], [8.444, 12.417], [8.57, 12.337], [8.706, 12.276], [8.851, 12.236],
      [8.999, 12.219], [9.149, 12.223], [12.584, 12.589], [12.705, 12.615], [12.818, 12.666],
      [12.918, 12.739], [12.999, 12.832], [13.06, 12.94], [13.164, 13.183], [13.199, 13.279],
      [13.225, 13.378], [13.24, 13.479], [13.725, 18.425]]
    controller:
      type: giovanni
      speed: 0.3
