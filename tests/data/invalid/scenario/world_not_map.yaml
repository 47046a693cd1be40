# expect: key 'world': expected a map
# line: 3
world: [1, 2]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
