# expect: key 'duration': duplicate key: also given at line 3
# line: 4
duration: 10
duration: 20
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
