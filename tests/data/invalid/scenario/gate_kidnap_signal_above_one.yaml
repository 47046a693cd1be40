# expect: key 'robots.solo.localization.kidnap_signal': out of range
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: rotate
      kidnap_signal: 1.5
    amcl: {recovery_alpha_slow: 0.001, recovery_alpha_fast: 0.1}
    path: {type: line}
    controller: {type: leader}
