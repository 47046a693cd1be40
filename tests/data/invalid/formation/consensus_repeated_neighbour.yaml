# expect: key 'robots.b.controller.neighbours': robot 'a' is named twice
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
      neighbours: "a a"
