# expect: key 'physics.position_iterations': expected a number, got 'many'
# line: 3
physics: {position_iterations: many}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
