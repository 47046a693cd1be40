# expect: key 'links.from': the robot name 'l 1' contains ' '
# line: 13
robots:
  l:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  f:
    start: [-2, 0, 0]
    controller: {type: distance_follower}
    leader: l
links:
  - from: "l 1"
    to: f
