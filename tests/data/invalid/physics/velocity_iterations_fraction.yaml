# expect: key 'physics.velocity_iterations': expected an integer, got '2.5'
# line: 5
physics:
  rate: 100
  velocity_iterations: 2.5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
