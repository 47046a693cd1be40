# expect: key 'record.event': unknown key (did you mean 'events'?)
# line: 4
record:
  event: true
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
