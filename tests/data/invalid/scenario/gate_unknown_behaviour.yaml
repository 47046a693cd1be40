# expect: key 'robots.solo.localization.until_localized'
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: spin
      watch_kidnapping: false
    path: {type: line}
    controller: {type: leader}
