# expect: key 'robots.b.controller.second': robot 'b' cannot be its own neighbour
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    leader: a
    controller:
      type: separation_separation
      second: b
