# A wedge of three through a gap narrower than the wedge, on AMCL in a real ROS map (nav2's
# warehouse, tests/data/maps/): the leader drives north along x = -6.35 m through the 1.9 m gap
# between a pillar (x = -7.5 m) and a shelf's corner (x = -5.4 m) at y = 8 m; its followers hold
# places 1.2 m back and 1.2 m out to each side, 2.4 m apart, so the formation must give way in
# the gap and form again behind it. The benchmark's warehouse task (experiments/benchmark.yaml).
name: warehouse_gap
seed: 1
duration: 70
physics:
  rate: 100
network:
  latency: 1
world:
  map: ../tests/data/maps/warehouse.yaml
robots:
  leader:
    start: [-6.35, 2.5, 1.5707963267948966]
    localization: amcl
    encoders: {noise_density: 0.00055}
    laser: &laser {every: 4, beams: 271, noise_sigma: 0.012, dropout_prob: 0.01, short_prob: 0.005}
    amcl: &amcl
      laser_model_type: likelihood_field
      min_particles: 300
      max_particles: 1000
      max_beams: 50
      update_min_d: 0.1
      update_min_a: 0.08
      z_hit: 0.98
      z_rand: 0.02
      sigma_hit: 0.2
      initial_cov: [0.01, 0.01, 0.005]
    path: {type: line, from: [-6.35, 2.5], to: [-6.35, 13.5], spacing: 0.25}
    controller: {type: leader, speed: 0.3}
  left:
    start: [-7.55, 1.3, 1.5707963267948966]
    localization: amcl
    leader: leader
    encoders: {noise_density: 0.00055}
    laser: *laser
    amcl: *amcl
    controller: {type: offset_follower, speed: 0.3, offset: [-1.2, 1.2], speed_rule: along_track}
  right:
    start: [-5.15, 1.3, 1.5707963267948966]
    localization: amcl
    leader: leader
    encoders: {noise_density: 0.00055}
    laser: *laser
    amcl: *amcl
    controller: {type: offset_follower, speed: 0.3, offset: [-1.2, -1.2], speed_rule: along_track}
