# expect: key 'robots.b.controller.neighbours': no robot named 'ghost' in the scenario
# line: 12
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    controller:
      type: consensus
      neighbours: "a, ghost"
