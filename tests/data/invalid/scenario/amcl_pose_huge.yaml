# expect: key 'robots.solo.amcl.initial_pose': out of range: must be in [-10000, 10000], got 1e+300
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {initial_pose: [1e300, 0, 0]}
    path: {type: line}
    controller: {type: leader}
