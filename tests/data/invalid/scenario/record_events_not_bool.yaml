# expect: key 'record.events': expected true or false, got '3'
# line: 4
record:
  events: 3
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
