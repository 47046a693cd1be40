# expect: key 'world.boxes.center': out of range: must be in [-10000, 10000], got 1e+300
# line: 4
world:
  boxes: [{center: [1e300, 0], size: [1, 1]}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
