# expect: key 'robots.solo.localization.trust_signal': must be at most kidnap_signal = 0.2, got 0.3
# line: 10
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization:
      kind: amcl
      until_localized: rotate
      trust_signal: 0.3
      kidnap_signal: 0.2
    amcl: {recovery_alpha_slow: 0.001, recovery_alpha_fast: 0.1}
    path: {type: line}
    controller: {type: leader}
