# expect: key 'robots.solo.amcl.record_particles': expected a number
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      record_particles: fast
    path: {type: line}
    controller: {type: leader}
