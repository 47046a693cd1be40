# expect: key 'robots.f.formation.along_track': 
# line: 11
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-1, 0, 0]
    leader: l
    formation: {kind: along_track, along_track: -1}
    controller: {type: distance_follower}
