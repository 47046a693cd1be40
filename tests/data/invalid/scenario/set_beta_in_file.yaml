# expect: --set: key 'robots.solo.controller.beta': must satisfy 2 < beta < h + 1
# args: validate {file} --set robots.solo.controller.beta=5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      beta: 2.5
