# expect: robots.solo.controller.spede': unknown key (did you mean 'speed'?)
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
      spede: 0.3
