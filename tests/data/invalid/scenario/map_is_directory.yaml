# expect: is a directory, not a file
# line: 4
world:
  map: .
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
