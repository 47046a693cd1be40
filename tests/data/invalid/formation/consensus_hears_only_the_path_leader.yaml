# expect: key 'robots.c.controller.neighbours': no robot with a leader reaches 'c' through the communication graph (it hears a)
# line: 21
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 1, 0]
    leader: a
    controller:
      type: consensus
      place: [-1, 1]
      neighbours: "c"
  c:
    start: [-1, -1, 0]
    controller:
      type: consensus
      place: [-1, -1]
      # a leader's broadcasts are not consensus messages: c learns nothing from a
      neighbours: "a"
