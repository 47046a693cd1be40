# expect: (--set robots.solo.controller.beta replaced
# args: validate {file} --set robots.solo.controller.beta=5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      beta: 2.5
