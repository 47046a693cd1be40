# expect: robots.solo.localization.until_localised
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localised: rotate
    path: {type: line}
    controller: {type: leader}
