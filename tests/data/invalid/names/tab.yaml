# expect: contains the byte 0x09
# line: 4
robots:
  "a\tb":
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
