# Issue 24: the l-psi follower (separation_bearing, Desai, Ostrowski & Kumar 2001) behind-left
# of the leader on the thesis's Eight (R = 1.5 m): its point 0.2 m ahead of the axle keeps
# l = 1.2 m and psi = 135 deg from the leader's heading, steering on the leader's 10 Hz position
# broadcasts (its velocity estimated from successive ones). The follower starts 0.8 m off its
# place. Bodies do not push each other (as in eight_offset); min_separation shows how near
# they came.
name: eight_separation_bearing
seed: 1
duration: 90
physics:
  rate: 100
  robot_collisions: false
network:
  latency: 1           # ticks
world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true
robots:
  leader:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: truth
    path: {type: eight, radius: 1.5, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.15}
    controller:
      type: leader
      speed: 0.3
  follower:
    start: [-0.6, -0.8, 0.7853981633974483]
    localization: truth
    leader: leader
    controller:
      type: separation_bearing
      l_target: 1.2
      psi_target: 2.356194490192345   # 3 pi / 4: behind-left
      k_l: 1.0
      k_psi: 1.0
      d: 0.2
