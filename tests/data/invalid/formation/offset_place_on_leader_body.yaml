# expect: key 'robots.b.controller.offset': its place [-0.3, 0.1] from 'a' puts its body on its leader's
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1.5, 0, 0]
    leader: a
    controller:
      type: offset_follower
      offset: [-0.3, 0.1]
