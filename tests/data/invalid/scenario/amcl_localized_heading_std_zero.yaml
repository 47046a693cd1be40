# expect: key 'robots.solo.amcl.localized_max_heading_std': out of range
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_max_heading_std: 0}
    path: {type: line}
    controller: {type: leader}
