# expect: key 'robots.solo.localization.explore_speed': out of range: the robot drives at most
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: explore
      explore_speed: 5
      watch_kidnapping: false
    path: {type: line}
    controller: {type: leader}
