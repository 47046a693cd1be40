# expect: key 'world.map': map file
# line: 4
world:
  map: no_such_map.yaml
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
