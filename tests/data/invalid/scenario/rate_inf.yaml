# expect: key 'physics.rate': must be finite
# line: 3
physics: {rate: .inf}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
