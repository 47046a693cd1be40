# expect: key 'robots.b.controller.max_speed': must stay within the robot's 0.8 m/s
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    leader: a
    controller:
      type: separation_bearing
      max_speed: 2
