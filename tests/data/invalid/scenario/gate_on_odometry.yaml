# expect: key 'robots.solo.localization.until_localized': needs a localizer that says when it is localized
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    localization:
      kind: odometry
      until_localized: rotate
    path: {type: line}
    controller: {type: leader}
