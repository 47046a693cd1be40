# expect: key 'robots.solo.start': expected a list of 3 numbers
# line: 5
robots:
  solo:
    start: {x: 0, y: 0}
    path: {type: line}
    controller: {type: leader}
