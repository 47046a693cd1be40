# expect: key 'physics.velocity_iterations': out of range: must be in [1, 1000], got 0
# line: 3
physics: {velocity_iterations: 0}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
