# expect: key 'seed': expected a number
# line: 3
seed: abc
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
