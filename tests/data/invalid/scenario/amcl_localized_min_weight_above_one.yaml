# expect: key 'robots.solo.amcl.localized_min_weight': out of range
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_min_weight: 1.5}
    path: {type: line}
    controller: {type: leader}
