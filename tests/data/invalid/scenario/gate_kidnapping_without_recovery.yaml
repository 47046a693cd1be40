# expect: key 'robots.solo.localization.watch_kidnapping': AMCL's recovery is off
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: rotate
    path: {type: line}
    controller: {type: leader}
