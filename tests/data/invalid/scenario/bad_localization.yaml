# expect: key 'robots.solo.localization': 'odometri' is not one of: truth, odometry, amcl (did you mean 'odometry'?)
# line: 5
robots:
  solo:
    localization: odometri
    start: [0, 0, 0]
    path: {type: line}
    controller:
      type: giovanni
