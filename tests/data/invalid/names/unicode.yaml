# expect: the robot name 'rö' contains the byte 0xc3
# line: 4
robots:
  rö:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
