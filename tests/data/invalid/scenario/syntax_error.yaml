# expect: YAML syntax error
# line: 6
robots:
  solo:
    start: [0, 0, 0
    path: {type: line}
