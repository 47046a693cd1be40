# expect: key 'robots.c.formation.offset': its place [-2, 0.2] from 'a' overlaps the place [-2, 0] of robot 'b'
# line: 19
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-2, 2, 0]
    leader: a
    formation: {kind: offset, offset: [-2, 0]}
    controller: {type: virtual_structure, place: [-2, 1]}
  c:
    start: [-2, -2, 0]
    leader: a
    # judged at a place b's body already holds (its controller's own place is elsewhere)
    formation:
      kind: offset
      offset: [-2, 0.2]
    controller: {type: virtual_structure, place: [-2, -1]}
