# expect: key 'robots.solo.amcl.localized_max_position_std': the default: a position std of 0.2 m
# line: 10
world:
  map: ../../maps/coarse_room.yaml
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {max_particles: 500}
    path: {type: line, length: 1}
    controller: {type: leader}
