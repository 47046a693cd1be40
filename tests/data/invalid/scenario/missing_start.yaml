# expect: key 'robots.solo.start': missing required list of numbers
# line: 5
robots:
  solo:
    path: {type: line}
    controller:
      type: giovanni
