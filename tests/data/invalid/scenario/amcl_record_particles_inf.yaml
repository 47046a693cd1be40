# expect: key 'robots.solo.amcl.record_particles': must be finite
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      record_particles: .inf
    path: {type: line}
    controller: {type: leader}
