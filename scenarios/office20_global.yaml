# One Volksbot crossing the generated 20 m x 20 m office (maps/office20.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 13.4 m route (maps/office20_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 45 s at 0.3 m/s; the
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
    start: [14.125, 15.725, -1.6314]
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
      [14.125, 15.725], [13.966, 13.105], [13.946, 12.957], [13.904, 12.814], [13.841, 12.678],
      [13.759, 12.554], [13.659, 12.443], [13.543, 12.348], [13.415, 12.271], [13.277, 12.215],
      [11, 11.476], [10.873, 11.425], [10.755, 11.358], [10.646, 11.274], [10.55, 11.177],
      [10.469, 11.068], [10.403, 10.948], [10.353, 10.821], [10.322, 10.688], [10.309, 10.552],
      [10.315, 10.415], [10.39, 9.741], [10.412, 9.621], [10.449, 9.504], [10.502, 9.394],
      [10.57, 9.292], [10.65, 9.2], [10.7, 9.15], [10.816, 9.056], [10.949, 8.989],
      [11.094, 8.951], [11.243, 8.945], [13.757, 9.102], [13.898, 9.101], [14.038, 9.08],
      [14.173, 9.039], [14.301, 8.98], [14.42, 8.904], [14.925, 8.525]]
    controller:
      type: giovanni
      speed: 0.3
