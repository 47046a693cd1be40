# expect: unknown key (did you mean 'gamma'?)
# line: 8
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: giovanni}
    safety_filter: {type: barrier, gama: 3}
  b:
    start: [0, 3, 0]
    path: {type: line, from: [0, 3], to: [5, 3]}
    controller: {type: giovanni}
    safety_filter: {type: barrier}
