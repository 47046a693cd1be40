# expect: key 'metrics.steady_after': must be finite
# line: 3
metrics: {steady_after: .nan}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
