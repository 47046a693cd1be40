# expect: key 'robots.solo.start': must be finite
# line: 5
robots:
  solo:
    start: [0, 0, -.inf]
    path: {type: line}
    controller: {type: leader}
