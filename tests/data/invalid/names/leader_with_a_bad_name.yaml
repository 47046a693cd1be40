# expect: key 'robots.f.leader': the robot name 'l/1' contains '/'
# line: 11
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-2, 0, 0]
    controller: {type: distance_follower}
    leader: l/1
