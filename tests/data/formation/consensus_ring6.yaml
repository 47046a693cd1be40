# Test fixture (tests/integration/baseline_formation_test.cpp): six robots, no leader, agree on
# a hexagon by displacement-based consensus over a ring graph, through a slow, jittery, lossy
# network (latency 8 ticks, jitter 4, loss 5 %). They start scattered.
name: consensus_ring6
seed: 1
duration: 40
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 8
  jitter: 4
  loss: 0.05
world:
  walls:
    - points: [[-10, -10], [10, -10], [10, 10], [-10, 10]]
      closed: true
robots:
  a:
    start: [2.5, 0.5, 0.0]
    localization: truth
    controller: {type: consensus, place: [1.5, 0.0], neighbours: "f, b"}
  b:
    start: [0.0, 3.0, 1.0]
    localization: truth
    controller: {type: consensus, place: [0.75, 1.3], neighbours: "a, c"}
  c:
    start: [-1.0, 0.5, 2.0]
    localization: truth
    controller: {type: consensus, place: [-0.75, 1.3], neighbours: "b, d"}
  d:
    start: [-3.0, -1.0, -2.5]
    localization: truth
    controller: {type: consensus, place: [-1.5, 0.0], neighbours: "c, e"}
  e:
    start: [0.5, -2.0, -1.0]
    localization: truth
    controller: {type: consensus, place: [-0.75, -1.3], neighbours: "d, f"}
  f:
    start: [3.0, -2.5, 0.5]
    localization: truth
    controller: {type: consensus, place: [0.75, -1.3], neighbours: "e, a"}
