# expect: key 'robots.twin.start': the robot's body overlaps robot 'one' at the start
# line: 10
robots:
  one:
    start: [2, 3, 0]
    path: {type: line}
    controller: {type: leader}
  twin:
    # A copied robot whose start was not changed.
    start: [2, 3, 0]
    path: {type: line}
    controller: {type: leader}
