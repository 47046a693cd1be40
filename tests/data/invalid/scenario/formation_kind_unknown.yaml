# expect: key 'robots.f.formation.kind': 
# line: 11
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-1, 0, 0]
    leader: l
    formation: {kind: behind}
    controller: {type: distance_follower}
