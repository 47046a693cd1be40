# expect: unknown controller type 'giovani' (did you mean 'giovanni'?); valid types: giovanni
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovani
