# The antipodal swap (issue 24's benchmark task) without safety filters: 8 Volksbots on a
# circle of radius 4 m each follow a straight line through the centre to the opposite point, so
# every path crosses every other at the same place, and they collide there. The benchmark adds
# the filter (experiments/benchmark.yaml, `filters:`); scenarios/swap8_barrier.yaml is this
# scenario with one on every robot (a test checks that the two differ only there).
name: swap8
seed: 1
duration: 30           # s; the run ends earlier once every robot is at its goal
physics:
  rate: 100
record:
  every: 5
network:               # degraded as in issue 24
  latency: 10          # ticks
  jitter: 3            # ticks
  loss: 0.05
world:
  walls:
    - points: [[-6.5, -6.5], [6.5, -6.5], [6.5, 6.5], [-6.5, 6.5]]
      closed: true
robots:
  r0:
    start: [4.000000, 0.000000, -3.141592653590]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [4.000000, 0.000000], to: [-4.000000, -0.000000], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r1:
    start: [2.676522, 2.972579, -2.303834612633]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [2.676522, 2.972579], to: [-2.676522, -2.972579], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r2:
    start: [0.139598, 3.997563, -1.605702911835]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [0.139598, 3.997563], to: [-0.139598, -3.997563], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r3:
    start: [-3.064178, 2.571150, -0.698131700798]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [-3.064178, 2.571150], to: [3.064178, -2.571150], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r4:
    start: [-3.990256, 0.279026, -0.069813170080]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [-3.990256, 0.279026], to: [3.990256, -0.279026], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r5:
    start: [-2.778633, -2.877359, 0.802851455917]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [-2.778633, -2.877359], to: [2.778633, 2.877359], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r6:
    start: [-0.209344, -3.994518, 1.518436449235]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [-0.209344, -3.994518], to: [0.209344, 3.994518], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
  r7:
    start: [2.925415, -2.727993, 2.391101075232]
    encoders: {noise_density: 0.00055}
    localization: odometry
    path: {type: line, from: [2.925415, -2.727993], to: [-2.925415, 2.727993], spacing: 0.25}
    controller: {type: giovanni, speed: 0.4, goal_tolerance: 0.1}
