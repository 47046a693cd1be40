# expect: more than the 4e+07 a grid may have
# line: 4
world:
  boxes: [{center: [-5000, -5000], size: [1, 1]}, {center: [5000, 5000], size: [1, 1]}]
robots:
  solo:
    start: [0, 0, 0]
    laser: {}
    path: {type: line}
    controller: {type: leader}
