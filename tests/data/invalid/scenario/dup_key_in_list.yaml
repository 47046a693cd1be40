# expect: key 'world.boxes[0].center': duplicate key
# line: 5
world:
  boxes:
    - {center: [3, 3], center: [4, 4], size: [1, 1]}
robots:
  solo:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
