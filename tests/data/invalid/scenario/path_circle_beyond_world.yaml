# expect: key 'robots.solo.path.type': the path reaches
# line: 6
robots:
  solo:
    start: [0, 0, 0]
    path: {type: circle, center: [9990, 0], radius: 50}
    controller: {type: giovanni}
