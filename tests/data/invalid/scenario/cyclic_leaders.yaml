# expect: the formation graph has a cycle
# line: 5
robots:
  a:
    leader: b
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
  b:
    leader: a
    start: [2, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
