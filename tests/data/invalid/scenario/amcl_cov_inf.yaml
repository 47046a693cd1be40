# expect: key 'robots.solo.amcl.initial_cov': must be finite
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {initial_cov: [0.1, .inf, 0.1]}
    path: {type: line}
    controller: {type: leader}
