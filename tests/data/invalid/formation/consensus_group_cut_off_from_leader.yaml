# expect: key 'robots.d.controller.neighbours': no robot with a leader reaches 'd' through the communication graph (it hears e)
# line: 20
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
      neighbours: "d"
  d:
    start: [-1, -1, 0]
    controller:
      type: consensus
      place: [-1, -1]
      neighbours: "e"
  e:
    start: [-2, 0, 0]
    controller:
      type: consensus
      place: [-2, 0]
      neighbours: "d"
