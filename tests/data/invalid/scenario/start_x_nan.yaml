# expect: key 'robots.solo.start': must be finite
# line: 5
robots:
  solo:
    start: [.nan, 0, 0]
    path: {type: line}
    controller: {type: leader}
