# expect: key 'physics.rate': out of range
# line: 3
physics: {rate: 0}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
