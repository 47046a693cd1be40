# expect: key 'robots.solo.start': out of range: must be in [-10000, 10000], got 20000
# line: 5
robots:
  solo:
    start: [20000, 0, 0]
    path: {type: line}
    controller: {type: leader}
