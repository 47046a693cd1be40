# expect: key 'robots.solo.controller.speed': duplicate key: also given at line 9
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      speed: 0.3
      speed: 0.5
