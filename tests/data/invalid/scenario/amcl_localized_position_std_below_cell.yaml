# expect: key 'robots.solo.amcl.localized_max_position_std': a position std of 0.03 m (variance 0.0009 m^2) is below the sensing grid's cell of 0.05 m
# line: 12
world:
  walls:
    - points: [[-3, -3], [3, -3], [3, 3], [-3, 3]]
      closed: true
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_max_position_std: 0.03}
    path: {type: line, length: 1}
    controller: {type: leader}
