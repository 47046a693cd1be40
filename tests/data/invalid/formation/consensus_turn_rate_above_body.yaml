# expect: key 'robots.b.controller.max_turn_rate': must stay within the robot's 3.63636 rad/s
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    controller:
      type: consensus
      neighbours: a
      max_turn_rate: 10
