# expect: key 'robots.solo.localization.until_localized': explore steers away from laser returns: add robots.solo.laser
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    localization:
      kind: truth
      until_localized: explore
    path: {type: line}
    controller: {type: leader}
