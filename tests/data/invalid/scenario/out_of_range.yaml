# expect: key 'robots.solo.controller.speed': out of range: must be in [0, 0.8], got 3
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      speed: 3
