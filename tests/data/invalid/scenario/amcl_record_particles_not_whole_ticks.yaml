# expect: key 'robots.solo.amcl.record_particles': must divide the physics rate (100 Hz) into a whole number of ticks, got 30 Hz
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      record_particles: 30
    path: {type: line}
    controller: {type: leader}
