# formsim generate v --robots 5 --dx 1 --dy 1 --duration 90 --seed 1
# Written by the command above (with -o FILE); regenerate rather than edit.
# A V formation: r0 leads around a circle; each wing robot keeps the offset (-dx, +-dy) to the robot before it on its wing (offset_follower, along_track speed rule).
name: v_5
seed: 1
duration: 90
world:
  walls:
    - points: [[-16, -6], [16, -6], [16, 26], [-16, 26]]
      closed: true
robots:
  r0:
    start: [0, 0, 0]
    localization: truth
    path: {type: circle, center: [0, 10], radius: 10, spacing: 0.2, start_angle: -90, laps: 2}
    controller: {type: leader, speed: 0.3}
  r1:
    start: [-1, 1, 0]
    localization: truth
    leader: r0
    controller: {type: offset_follower, speed: 0.3, offset: [-1, 1], speed_rule: along_track}
  r2:
    start: [-1, -1, 0]
    localization: truth
    leader: r0
    controller: {type: offset_follower, speed: 0.3, offset: [-1, -1], speed_rule: along_track}
  r3:
    start: [-2, 2, 0]
    localization: truth
    leader: r1
    controller: {type: offset_follower, speed: 0.3, offset: [-1, 1], speed_rule: along_track}
  r4:
    start: [-2, -2, 0]
    localization: truth
    leader: r2
    controller: {type: offset_follower, speed: 0.3, offset: [-1, -1], speed_rule: along_track}
