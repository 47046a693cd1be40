# formsim generate platoon --robots 50 --spacing 2 --duration 600 --seed 1
# Written by the command above (with -o FILE); regenerate rather than edit.
# A platoon: r0 leads around a rectangle, each r(k+1) follows r(k) along its track (distance_follower, hysteresis speed control).
name: platoon_50
seed: 1
duration: 600
world:
  walls:
    - points: [[-99.5, -1.5], [50.5, -1.5], [50.5, 26], [-99.5, 26]]
      closed: true
robots:
  r0:
    start: [0, 0, 0]
    localization: truth
    path: {type: rectangle, corner: [0, 0], width: 49, height: 24.5, spacing: 0.5, laps: 3}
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
  r10:
    start: [-20, 0, 0]
    localization: truth
    leader: r9
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r11:
    start: [-22, 0, 0]
    localization: truth
    leader: r10
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r12:
    start: [-24, 0, 0]
    localization: truth
    leader: r11
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r13:
    start: [-26, 0, 0]
    localization: truth
    leader: r12
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r14:
    start: [-28, 0, 0]
    localization: truth
    leader: r13
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r15:
    start: [-30, 0, 0]
    localization: truth
    leader: r14
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r16:
    start: [-32, 0, 0]
    localization: truth
    leader: r15
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r17:
    start: [-34, 0, 0]
    localization: truth
    leader: r16
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r18:
    start: [-36, 0, 0]
    localization: truth
    leader: r17
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r19:
    start: [-38, 0, 0]
    localization: truth
    leader: r18
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r20:
    start: [-40, 0, 0]
    localization: truth
    leader: r19
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r21:
    start: [-42, 0, 0]
    localization: truth
    leader: r20
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r22:
    start: [-44, 0, 0]
    localization: truth
    leader: r21
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r23:
    start: [-46, 0, 0]
    localization: truth
    leader: r22
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r24:
    start: [-48, 0, 0]
    localization: truth
    leader: r23
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r25:
    start: [-50, 0, 0]
    localization: truth
    leader: r24
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r26:
    start: [-52, 0, 0]
    localization: truth
    leader: r25
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r27:
    start: [-54, 0, 0]
    localization: truth
    leader: r26
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r28:
    start: [-56, 0, 0]
    localization: truth
    leader: r27
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r29:
    start: [-58, 0, 0]
    localization: truth
    leader: r28
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r30:
    start: [-60, 0, 0]
    localization: truth
    leader: r29
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r31:
    start: [-62, 0, 0]
    localization: truth
    leader: r30
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r32:
    start: [-64, 0, 0]
    localization: truth
    leader: r31
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r33:
    start: [-66, 0, 0]
    localization: truth
    leader: r32
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r34:
    start: [-68, 0, 0]
    localization: truth
    leader: r33
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r35:
    start: [-70, 0, 0]
    localization: truth
    leader: r34
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r36:
    start: [-72, 0, 0]
    localization: truth
    leader: r35
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r37:
    start: [-74, 0, 0]
    localization: truth
    leader: r36
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r38:
    start: [-76, 0, 0]
    localization: truth
    leader: r37
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r39:
    start: [-78, 0, 0]
    localization: truth
    leader: r38
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r40:
    start: [-80, 0, 0]
    localization: truth
    leader: r39
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r41:
    start: [-82, 0, 0]
    localization: truth
    leader: r40
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r42:
    start: [-84, 0, 0]
    localization: truth
    leader: r41
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r43:
    start: [-86, 0, 0]
    localization: truth
    leader: r42
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r44:
    start: [-88, 0, 0]
    localization: truth
    leader: r43
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r45:
    start: [-90, 0, 0]
    localization: truth
    leader: r44
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r46:
    start: [-92, 0, 0]
    localization: truth
    leader: r45
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r47:
    start: [-94, 0, 0]
    localization: truth
    leader: r46
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r48:
    start: [-96, 0, 0]
    localization: truth
    leader: r47
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
  r49:
    start: [-98, 0, 0]
    localization: truth
    leader: r48
    controller: {type: distance_follower, speed: 0.3, d_target: 2, speed_control: hysteresis}
