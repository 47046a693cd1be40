# expect: robots.solo.localization.until_localized
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      rotate_speed: 0.3
    path: {type: line}
    controller: {type: leader}
