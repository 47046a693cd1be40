# expect: key 'robots.solo.start': expected a number
# line: 5
robots:
  solo:
    start: [zero, 0, 0]
    path: {type: line}
    controller: {type: leader}
