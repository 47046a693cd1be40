# expect: key 'robots.solo.amcl.localized_updates'
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_updates: 2.5}
    path: {type: line}
    controller: {type: leader}
