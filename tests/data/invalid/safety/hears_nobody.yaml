# expect: robots.solo.safety_filter': the filter can hear nobody
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    safety_filter: {type: barrier}
    path: {type: line}
    controller: {type: giovanni}
  other:
    start: [0, 3, 0]
    path: {type: line, from: [0, 3], to: [5, 3]}
    controller: {type: giovanni}
