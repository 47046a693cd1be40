# expect: key 'robots.solo.controller.beta': must satisfy 2 < beta < h + 1
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      h: 2
      beta: 3.5
