# expect: key 'world.boxes.size': must be finite
# line: 4
world:
  boxes: [{center: [5, 0], size: [.nan, 1]}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
