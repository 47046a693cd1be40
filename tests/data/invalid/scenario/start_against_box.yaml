# expect: key 'robots.solo.start': the robot starts at (0, 0.3) m inside or against world.boxes[0]
# line: 7
world:
  boxes: [{center: [0, 0.5], size: [1, 0.2]}]
robots:
  solo:
    start: [0, 0.3, 0]
    path: {type: line}
    controller: {type: leader}
