# expect: key 'robots.solo.amcl.record_particles': out of range: must be in [0, 100], got -1
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      record_particles: -1
    path: {type: line}
    controller: {type: leader}
