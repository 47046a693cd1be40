# One Volksbot crossing the generated 50 m x 50 m office (maps/office50.yaml, written by
# maps/make_office_map.py) from a room along the corridors into another room, steering on AMCL
# that starts from a uniform cloud over the whole floor (global localization, issue 26). Sensors
# and odometry as eight_single_amcl. The 32.9 m route (maps/office50_route.yaml, copied
# here; tests/analysis/test_office_maps.py checks the copy) takes 110 s at 0.3 m/s; the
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
    start: [12.325, 20.925, -1.5708]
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
      [12.325, 20.925], [12.325, 19.913], [12.34, 19.78], [12.384, 19.653], [12.455, 19.54],
      [12.55, 19.445], [12.6, 19.405], [12.715, 19.328], [12.841, 19.271], [12.975, 19.237],
      [13.113, 19.225], [21.579, 19.225], [21.716, 19.234], [21.851, 19.263], [21.98, 19.309],
      [22.102, 19.373], [22.214, 19.453], [22.314, 19.548], [22.4, 19.655], [22.471, 19.773],
      [22.524, 19.9], [22.56, 20.033], [22.577, 20.17], [23.278, 32.881], [23.296, 33.021],
      [23.333, 33.156], [23.388, 33.285], [23.461, 33.404], [23.55, 33.513], [23.653, 33.608],
      [23.768, 33.687], [23.894, 33.75], [24.027, 33.795], [24.164, 33.82], [27.809, 34.233],
      [27.944, 34.257], [28.075, 34.301], [28.198, 34.361], [28.312, 34.438], [28.414, 34.53],
      [28.503, 34.635], [28.576, 34.751], [28.633, 34.876], [28.672, 35.007], [28.693, 35.143],
      [28.825, 36.725]]
    controller:
      type: giovanni
      speed: 0.3
