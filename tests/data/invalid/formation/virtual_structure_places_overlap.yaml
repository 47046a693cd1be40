# expect: key 'robots.c.controller.place': its place [-1, 0.9] from 'a' overlaps the place [-1, 1] of robot 'b'
# line: 19
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 1.5, 0]
    leader: a
    controller:
      type: virtual_structure
      place: [-1, 1]
  c:
    start: [-1, -1.5, 0]
    leader: a
    controller:
      type: virtual_structure
      place: [-1, 0.9]
