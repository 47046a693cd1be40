# expect: --set: key 'robots.solo.amcl.localized_updates': out of range
# args: validate {file} --set robots.solo.amcl.localized_updates=0
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {localized_updates: 3}
    path: {type: line}
    controller: {type: leader}
