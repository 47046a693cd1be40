# expect: key 'robots.b.controller.neighbours': robot 'b' cannot be its own neighbour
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
      neighbours: "b"
