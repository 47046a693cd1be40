# expect: key 'robots.d.controller.neighbours': the communication graph is not connected
# line: 19
robots:
  b:
    start: [0, 0, 0]
    controller:
      type: consensus
      neighbours: "c"
  c:
    start: [-2, 0, 0]
    controller:
      type: consensus
      neighbours: "b"
  d:
    start: [0, 3, 0]
    controller:
      type: consensus
      place: [0, 1]
      neighbours: "e"
  e:
    start: [-2, 3, 0]
    controller:
      type: consensus
      place: [0, 2]
      neighbours: "d"
