# A wedge of five behind a leader on a lemniscate (issue 24's benchmark task): r0 drives the
# lemniscate of Bernoulli (a = 8 m, 42 m a lap) twice at 0.3 m/s; r1 and r2 keep 1 m back and 1 m out on each
# side of it, r3 and r4 the same behind r1 and r2 (offset followers, along-track speed rule).
# The benchmark replaces the followers' controllers and judges each against its place.
name: wedge5
seed: 1
duration: 300
world:
  walls:
    - points: [[-13, -7], [13, -7], [13, 7], [-13, 7]]
      closed: true
robots:
  r0:
    start: [0, 0, 0.7853981633974483]
    localization: truth
    path: {type: lemniscate, a: 8, spacing: 0.2, laps: 2}
    controller: {type: leader, speed: 0.3}
  r1:
    start: [-1.4142135623730951, 0, 0.7853981633974483]
    localization: truth
    leader: r0
    controller: {type: offset_follower, speed: 0.3, offset: [-1, 1], speed_rule: along_track}
  r2:
    start: [0, -1.4142135623730951, 0.7853981633974483]
    localization: truth
    leader: r0
    controller: {type: offset_follower, speed: 0.3, offset: [-1, -1], speed_rule: along_track}
  r3:
    start: [-2.8284271247461903, 0, 0.7853981633974483]
    localization: truth
    leader: r1
    controller: {type: offset_follower, speed: 0.3, offset: [-1, 1], speed_rule: along_track}
  r4:
    start: [0, -2.8284271247461903, 0.7853981633974483]
    localization: truth
    leader: r2
    controller: {type: offset_follower, speed: 0.3, offset: [-1, -1], speed_rule: along_track}
