# expect: key 'robots.solo.start': out of range: must be in [-1000, 1000], got 1e+300
# line: 5
robots:
  solo:
    start: [0, 0, 1e300]
    path: {type: line}
    controller: {type: leader}
