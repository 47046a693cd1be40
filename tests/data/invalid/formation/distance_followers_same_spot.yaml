# expect: key 'robots.c.controller.d_target': its place [-1.2, 0] from 'a' overlaps the place [-1, 0] of robot 'b'
# line: 19
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 1, 0]
    leader: a
    controller:
      type: distance_follower
      d_target: 1.0
  c:
    start: [-1, -1, 0]
    leader: a
    controller:
      type: distance_follower
      d_target: 1.2
