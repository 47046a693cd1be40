# expect: key 'world.walls': a laser needs these walls and boxes as a grid of 5 cm cells
# line: 5
world:
  walls:
    - points: [[-1000, -1000], [1000, -1000], [1000, 1000], [-1000, 1000]]
      closed: true
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    path: {type: line}
    controller: {type: leader}
