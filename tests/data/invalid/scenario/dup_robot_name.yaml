# expect: key 'robots.solo': duplicate key: also given at line 4
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  solo:
    start: [2, 0, 0]
    path: {type: line}
    controller: {type: leader}
