# expect: key 'record.every': out of range
# line: 3
record: {every: 1e12}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
