# expect: key 'robots.solo.amcl.localized_updates': out of range
# line: 9
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl:
      localized_updates: 0
    path: {type: line}
    controller: {type: leader}
