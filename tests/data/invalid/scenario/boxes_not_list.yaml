# expect: key 'world.boxes': expected a list
# line: 3
world: {boxes: 5}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
