# expect: key 'duration': must be finite
# line: 3
duration: .nan
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
