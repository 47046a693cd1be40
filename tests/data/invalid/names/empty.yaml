# expect: key 'robots.': the robot name is empty
# line: 4
robots:
  "":
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
