# expect: key 'robots.solo.laser
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    laser: {range_max: .inf}
    path: {type: line}
    controller: {type: leader}
