# expect: key 'robots.solo.localization.kind'
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: gps
    path: {type: line}
    controller: {type: leader}
