# Thesis 3.3.2 on a tighter Eight: R = 1.0 m, smaller than the offset |O| = 1.41 m, so the
# formation points of the inner curves fall on the leader's side of its path (the "anomalies" of
# the thesis's Figure 3.8): the safety rule makes the follower wait in the 300 deg curve, and
# without it the robots come within 0.1 m, the thesis's two observations. The thesis gives no
# radius; R = 1.5 m (eight_offset.yaml) fits its formation-error figure (3.5) best, and
# experiments/radius.yaml shows where between the two the effects appear. Otherwise as
# eight_offset.yaml. Variant:
#   --set robots.follower.controller.safety=false        (no safety check: within 0.1 m)
name: eight_offset_r1
seed: 1
duration: 180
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
    path: {type: eight, radius: 1.0, big_curve_angle: 300, spacing_straight: 0.5, spacing_curve: 0.15}
    controller:
      type: leader
      speed: 0.3
  follower:
    start: [-0.4, 1.2, 0.7853981633974483]   # behind-left of the leader, off its path
    localization: truth
    leader: leader
    controller:
      type: offset_follower
      speed: 0.3
      offset: [1.0, 1.0]
      safety_margin: 0.5
      head_margin: 0.4
      leader_margin: 0.1
      bonus: 0.1
      huge_bonus: 0.2
      point_filter: off
