# expect: key 'robots.f.formation.band': 
# line: 11
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-1, 0, 0]
    leader: l
    formation: {offset: [-1, 0], band: 0}
    controller: {type: distance_follower}
