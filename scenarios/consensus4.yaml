# Issue 24: displacement-based consensus (Ren & Beard; Oh, Park & Ahn 2015) of four robots in a
# ring r0 - r1 - r2 - r3 - r0 behind a leader on a straight line. Each robot's look-ahead point
# (0.2 m ahead of its axle) has a place in a 2 x 1.5 m block behind the leader's look-ahead
# point, in world axes; r0 and r2 also hear the leader (pinned), r1 and r3 only their ring
# neighbours. All messages go through the network, which here is slow and jittery: latency
# 5 ticks, jitter 3. The robots start scrambled.
name: consensus4
seed: 1
duration: 60
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 5
  jitter: 3
world:
  walls:
    - points: [[-8, -5], [20, -5], [20, 5], [-8, 5]]
      closed: true
robots:
  lead:
    start: [0.0, 0.0, 0.0]
    localization: truth
    path: {type: line, from: [0, 0], to: [12, 0], spacing: 0.5}
    controller: {type: leader, speed: 0.2}
  r0:
    start: [-2.5, 1.5, 0.0]
    localization: truth
    leader: lead
    controller: {type: consensus, place: [-1.0, 0.75], neighbours: "r1, r3"}
  r1:
    start: [-3.2, 1.8, 1.0]
    localization: truth
    controller: {type: consensus, place: [-2.0, 0.75], neighbours: "r0, r2"}
  r2:
    start: [-1.5, -2.0, -0.5]
    localization: truth
    leader: lead
    controller: {type: consensus, place: [-1.0, -0.75], neighbours: "r1, r3"}
  r3:
    start: [-3.5, -1.5, 0.3]
    localization: truth
    controller: {type: consensus, place: [-2.0, -0.75], neighbours: "r2, r0"}
