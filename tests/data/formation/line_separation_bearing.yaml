# Test fixture (tests/integration/baseline_formation_test.cpp): the l-psi follower behind a
# leader on a straight line, where Desai et al. prove l and psi converge exponentially at rates
# k_l and k_psi. The follower starts 0.3 m and 0.25 rad off (l = 1.3 m, psi = 2.89 rad).
name: line_separation_bearing
seed: 1
duration: 30
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 1
world:
  walls:
    - points: [[-5, -5], [25, -5], [25, 5], [-5, 5]]
      closed: true
robots:
  leader:
    start: [0.0, 0.0, 0.0]
    localization: truth
    path: {type: line, from: [0, 0], to: [20, 0], spacing: 0.5}
    controller: {type: leader, speed: 0.3}
  follower:
    # its point (0.2 m ahead) at l = 1.3, psi = pi - 0.25 from the leader at the origin
    start: [-1.459586, 0.321625, 0.0]
    localization: truth
    leader: leader
    controller:
      type: separation_bearing
      l_target: 1.0
      psi_target: 3.141592653589793
      k_l: 0.5
      k_psi: 0.5
      d: 0.2
      max_speed: 0.8
      max_turn_rate: 3.0
