# expect: key 'robots.solo.start': the robot starts at (1, 1) m inside or against world.boxes[1]
# line: 9
world:
  boxes:
    - {center: [5, 5], size: [1, 1]}
    - {center: [1, 1], size: [2, 2], angle: 0.3}
robots:
  solo:
    start: [1, 1, 0]
    path: {type: line}
    controller: {type: leader}
