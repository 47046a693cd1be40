# expect: key 'physics.position_iterations': out of range: must be in [1, 1000], got 1e+09
# line: 4
physics:
  position_iterations: 1e9
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
