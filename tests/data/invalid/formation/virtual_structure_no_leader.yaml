# expect: key 'robots.b.leader': controller 'virtual_structure' needs a leader
# line: 9
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    controller:
      type: virtual_structure
      place: [-1, 0]
