# expect: key 'robots.solo.amcl.localized_max_position_std': a position std of 0.049 m (variance 0.002401 m^2) is below the sensing grid's cell of 0.05 m
# line: 12
world:
  map: ../../../../scenarios/maps/lab.yaml
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      max_particles: 500
      localized_max_position_std: 0.049
    path: {type: line, length: 1}
    controller: {type: leader}
