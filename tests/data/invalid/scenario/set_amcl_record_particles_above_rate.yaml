# expect: --set: key 'robots.solo.amcl.record_particles': out of range: must be in [0, 50], got 60
# args: validate {file} --set robots.solo.amcl.record_particles=60
physics:
  rate: 50
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {record_particles: 10}
    path: {type: line}
    controller: {type: leader}
