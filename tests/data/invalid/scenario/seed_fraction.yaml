# expect: key 'seed': expected an integer
# line: 3
seed: 1.5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
