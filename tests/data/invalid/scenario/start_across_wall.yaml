# expect: key 'robots.solo.start': the robot starts at (6.4, 0) m across world.walls[0]
# line: 9
world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true
robots:
  solo:
    start: [6.4, 0, 0]
    path: {type: line}
    controller: {type: leader}
