# expect: key 'world.walls.points': must be finite
# line: 4
world:
  walls: [{points: [[5, 0], [5, -.inf]]}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
