# expect: key 'robots.a/b': the robot name 'a/b' contains '/'
# line: 4
robots:
  a/b:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
