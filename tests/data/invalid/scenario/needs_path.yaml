# expect: key 'robots.solo.path': controller 'giovanni' needs a path
# line: 5
robots:
  solo:
    start: [0, 0, 0]
    controller:
      type: giovanni
