# expect: key 'seed': out of range
# line: 3
seed: -5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
