# expect: key 'robots.f.formation': a formation is measured from the robot's leader
# line: 10
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-1, 0, 0]
    formation: {offset: [-1, 0]}
    controller: {type: distance_follower}
