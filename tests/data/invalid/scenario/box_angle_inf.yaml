# expect: key 'world.boxes.angle': must be finite
# line: 4
world:
  boxes: [{center: [5, 0], size: [1, 1], angle: .inf}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
