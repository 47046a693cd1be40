# formsim generate platoon --robots 10 --spacing 2 --duration 120 --seed 1
# Written by the command above (with -o FILE); regenerate rather than edit.
# A platoon: r0 leads around a rectangle, each r(k+1) follows r(k) along its track (distance_follower, hysteresis speed control).
name: platoon_10
seed: 1
duration: 120
world:
  walls:
    - points: [[-19.5, -1.5], [21.5, -1.5], [21.5, 11.5], [-19.5, 11.5]]
      closed: true
robots:
  r0:
    start: [0, 0, 0]
    localization: truth
    path: {type: rectangle, corner: [0, 0], width: 20, height: 10, spacing: 0.5, laps: 2}
    controller: {type: leader, speed: 0.3}
  r1:
    start: [-2, 0, 0]
    localization: truth
    leader: r0
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r2:
    start: [-4, 0, 0]
    localization: truth
    leader: r1
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r3:
    start: [-6, 0, 0]
    localization: truth
    leader: r2
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r4:
    start: [-8, 0, 0]
    localization: truth
    leader: r3
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r5:
    start: [-10, 0, 0]
    localization: truth
    leader: r4
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r6:
    start: [-12, 0, 0]
    localization: truth
    leader: r5
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r7:
    start: [-14, 0, 0]
    localization: truth
    leader: r6
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r8:
    start: [-16, 0, 0]
    localization: truth
    leader: r7
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r9:
    start: [-18, 0, 0]
    localization: truth
    leader: r8
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
