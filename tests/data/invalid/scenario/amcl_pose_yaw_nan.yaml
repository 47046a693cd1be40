# expect: key 'robots.solo.amcl.initial_pose.yaw': must be finite
# line: 8
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    localization: amcl
    amcl: {initial_pose: {x: 0, y: 0, yaw: .nan}}
    path: {type: line}
    controller: {type: leader}
