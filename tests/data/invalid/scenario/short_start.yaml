# expect: key 'robots.solo.start': expected a list of 3 numbers, got a list
# line: 5
robots:
  solo:
    start: [0, 0]
    path: {type: line}
    controller:
      type: giovanni
