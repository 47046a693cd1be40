# expect: key 'robots.solo.path.points': out of range: must be in [-10000, 10000], got 1e+07
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    path: {type: points, points: [[0, 0], [1e7, 0]]}
    controller: {type: giovanni}
