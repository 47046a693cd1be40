# Thesis 3.2.2, "starting distance bigger than target distance": the follower starts 2.7 m behind
# the leader (along the track), above d_target = 2 m. With constant speed it never closes the gap;
# the hysteresis speed controller catches up and holds 2 m. The follower starts on the extension
# of the first straight, so the robots do not overlap and collide as usual. Both steer on the
# true pose. Speed variant:
#   --set robots.follower.controller.speed_control=hysteresis
name: eight_distance_far
seed: 1
duration: 150
physics:
  rate: 100
  robot_collisions: true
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
    start: [-1.9091883092036783, -1.9091883092036783, 0.7853981633974483]   # 2.7 m behind P(0,0)
    localization: truth
    leader: leader
    controller:
      type: distance_follower
      speed: 0.3
      d_target: 2.0
      speed_control: constant
      leader_margin: 0.1
