# expect: key 'duraton': unknown key (did you mean 'duration'?)
# line: 3
duraton: 10
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
