# expect: key 'robots.solo.localization.rotate_speed': out of range: the robot turns at most
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: rotate
      rotate_speed: 20
      watch_kidnapping: false
    path: {type: line}
    controller: {type: leader}
