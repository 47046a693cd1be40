# expect: key 'physics.continuous': expected true or false, got '2'
# line: 5
physics:
  robot_collisions: true
  continuous: 2
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
