# expect: key 'robots.solo.path.to': must be finite
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line, to: [.nan, 0]}
    controller: {type: giovanni}
