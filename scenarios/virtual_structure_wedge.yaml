# Issue 24: a virtual structure (Lewis & Tan 1997): four robots hold the places (-1, +-1) and
# (-2, +-2) of a rigid wedge whose pose is the leader's, on an Eight of R = 4 m. Each tracks its
# place (the point of the moving body and its direction of motion) with Kanayama's tracking
# law, steering on the leader's 10 Hz position broadcasts. Every robot starts about 0.5 m off
# its place.
name: virtual_structure_wedge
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
  v1:
    start: [-1.2, 0.3, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: virtual_structure, place: [-1, 1]}
  v2:
    start: [0.2, -1.0, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: virtual_structure, place: [-1, -1]}
  v3:
    start: [-2.6, 0.4, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: virtual_structure, place: [-2, 2]}
  v4:
    start: [0.2, -2.4, 0.7853981633974483]
    localization: truth
    leader: lead
    controller: {type: virtual_structure, place: [-2, -2]}
