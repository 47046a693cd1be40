# expect: robots.a.safety_filter.type
# line: 8
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
    safety_filter: {safe_distance: 1.0}
  b:
    start: [0, 3, 0]
    path: {type: line, from: [0, 3], to: [5, 3]}
    controller: {type: giovanni}
    safety_filter: {type: barrier}
