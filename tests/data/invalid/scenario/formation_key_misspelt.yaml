# expect: key 'robots.f.formation.ofset': unknown key
# line: 11
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-1, 0, 0]
    leader: l
    formation: {ofset: [-1, 0]}
    controller: {type: distance_follower}
