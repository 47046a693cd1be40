# expect: key 'world.walls.points': out of range: must be in [-10000, 10000], got 1e+300
# line: 4
world:
  walls: [{points: [[5, 0], [1e300, 0]]}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
