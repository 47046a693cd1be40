# expect: key 'robots.solo.amcl.localized_max_position_std': a position std of 0.01 m
# args: validate {file} --set robots.solo.amcl.localized_max_position_std=0.01
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_max_position_std: 0.2}
    path: {type: line}
    controller: {type: leader}
