# expect: key 'robots.solo.controller.speed': expected a number, got 'fast'
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      speed: fast
