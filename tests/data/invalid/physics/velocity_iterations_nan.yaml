# expect: key 'physics.velocity_iterations': must be finite, got '.nan'
# line: 3
physics: {velocity_iterations: .nan}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
