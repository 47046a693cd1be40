# expect: key 'robots.b.start': the robot's body overlaps robot 'a' at the start
# line: 11
# Box2D would push the two bodies apart on the first step: a collision nobody asked for.
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    # 0.5 m apart along a 0.58 m body, turned by 30°: the corners overlap, the centres do not
    start: [0.5, 0.1, 0.5236]
    path: {type: line}
    controller: {type: leader}
