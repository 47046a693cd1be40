# expect: key 'robots.solo.controller.beta': must satisfy 2 < beta < h + 1 = 2.200000 (thesis (2.6)), got 2.500000 (with --set robots.solo.controller.h)
# args: validate {file} --set robots.solo.controller.h=1.2
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
