# expect: key 'duration': out of range
# line: 3
duration: -5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
