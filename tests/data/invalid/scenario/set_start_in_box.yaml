# expect: --set: key 'robots.solo.start': the robot starts at (5, 5) m inside or against world.boxes[0]
# args: validate {file} --set robots.solo.start=[5,5,0]
world:
  boxes: [{center: [5, 5], size: [1, 1]}]
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
