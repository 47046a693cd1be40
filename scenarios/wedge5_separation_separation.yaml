# Issue 24: a wedge of five on an Eight of R = 4 m. The leader drives the path; f1 and f2 hold
# the wedge's first row by l-psi (separation_bearing) to the leader, places (-1, +-1); f3 and f4
# the second row, places (-2, +-2), by l-l (separation_separation): each keeps its distances to
# both robots of the first row, so the rear corners stand on a triangle over f1-f2. Distances
# are from a robot's centre to the controlled point 0.2 m ahead of the follower's axle. Every
# robot starts about 0.5 m off its place.
name: wedge5_separation_separation
seed: 1
duration: 200
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 1
world:
  walls:
    - points: [[-20, -12], [20, -12], [20, 12], [-20, 12]]
      closed: true
robots:
  lead:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: truth
    path: {type: eight, radius: 4.0, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.2}
    controller: {type: leader, speed: 0.3}
  f1:   # place (-1, 1) in the leader's frame
    start: [-1.2, 0.3, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: separation_bearing, l_target: 1.2806248474865698, psi_target: 2.2455372690184494}
  f2:   # place (-1, -1)
    start: [0.2, -1.0, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: separation_bearing, l_target: 1.2806248474865698, psi_target: -2.2455372690184494}
  f3:   # place (-2, 2): 1.28 m from f1, 3.10 m from f2
    start: [-2.6, 0.4, 0.7853981633974483]
    localization: truth
    leader: f1
    controller: {type: separation_separation, second: f2, l1_target: 1.2806248474865698, l2_target: 3.104834939252005}
  f4:   # place (-2, -2): 1.28 m from f2, 3.10 m from f1
    start: [0.2, -2.4, 0.7853981633974483]
    localization: truth
    leader: f2
    controller: {type: separation_separation, second: f1, l1_target: 1.2806248474865698, l2_target: 3.104834939252005}
