# expect: key 'physics.rate': out of range
# line: 4
physics:
  rate: -5
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
