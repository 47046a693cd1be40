# The formation-control benchmark (docs/benchmark.md): every controller below on every task it
# applies to, with and without the safety filter, under every localisation and network its task
# lists, over the seeds. Run it with scripts/benchmark.sh (resumable: run it again after a stop).
# A controller of your own joins with one line under `controllers:` (its plugin, its type and
# how its parameters follow from a follower's place: see docs/benchmark.md).
name: formation
seeds: 10
rank_by: formation_error_mean

# Networks: the thesis's clean link, and a degraded one (latency in ticks, jitter in ticks).
networks:
  clean: {}
  degraded: {latency: 10, jitter: 3, loss: 0.05}

# Localisations, set on every robot: truth, wheel odometry with the Volksbot's encoder noise
# (as experiments/headmargin.yaml), and AMCL (tasks whose scenario has a map and a laser).
localizations:
  truth: {localization: truth, encoders.noise_density: 0}
  odometry: {localization: odometry, encoders.noise_density: 0.00055}
  amcl: {localization: amcl}

# Without a filter, and with the barrier-certificate safety filter on every robot
# (docs/scenario.md, robots.<name>.safety_filter), keeping look-ahead points 1 m apart.
filters:
  off: null
  barrier: {type: barrier, safe_distance: 1.0, gamma: 10, look_ahead: 0.05}
  # The same with the laser's returns as obstacles: shelves and pillars, and the other robots
  # where they truly are, whatever the robot believes (on odometry the announced poses drift
  # apart from the true ones, and only a sensor sees the truth). `laser` is given to every robot
  # whose scenario has none (a SICK LMS-like 270 deg scan that only the filter reads). The laser
  # looks forward, so the filter lets no robot back up blind (max_reverse: 0).
  barrier_laser: {type: barrier, safe_distance: 1.0, gamma: 10, look_ahead: 0.05, use_laser: true,
                  max_reverse: 0, laser: {beams: 91, range_max: 4.0, every: 1}}

# Every follower is judged against its place in the task (robots.<name>.formation), whatever
# goal its controller declares, so that every row is measured by the same yardstick.
# Each follower's parameters from its place in the task (docs/benchmark.md): {leader},
# {place} = [along, left] from its leader (m, leader's frame), {along}, {left}, {distance},
# {bearing} (rad), {root}, {root_place} (from the formation's leader), {second} and
# {second_distance} (the robot nearest its place other than its leader and those behind it),
# {followers} and {siblings} (names). A controller whose variables a task lacks skips it.
controllers:
  distance_follower: {type: distance_follower, params: {d_target: "{distance}"}, column_only: true}
  offset_follower: {type: offset_follower, params: {offset: "{place}", speed_rule: along_track}}
  separation_bearing: {type: separation_bearing, params: {l_target: "{distance}", psi_target: "{bearing}"}}
  separation_separation:
    type: separation_separation
    params: {second: "{second}", l1_target: "{distance}", l2_target: "{second_distance}"}
  consensus: {type: consensus, params: {place: "{root_place}", neighbours: "{followers}"}}
  virtual_structure: {type: virtual_structure, params: {place: "{place}"}}

tasks:
  eight_r15:
    what: "The thesis's Eight (R = 1.5 m), a leader and one follower at O = (1, 1)."
    scenario: ../scenarios/eight_offset.yaml
    places: {follower: [1, 1]}
    localization: [truth, odometry]
    filters: [off, barrier, barrier_laser]
  eight_r15_amcl:
    what: "The same on AMCL in the lab map (laser, 300 particles a robot)."
    scenario: ../scenarios/eight_offset_amcl.yaml
    places: {follower: [1, 1]}
    localization: [amcl]
  eight_r10:
    what: "The Eight with R = 1.0 m, where the thesis's follower comes within 0.1 m of its leader."
    scenario: ../scenarios/eight_offset_r1.yaml
    places: {follower: [1, 1]}
    localization: [truth, odometry]
    filters: [off, barrier, barrier_laser]
  wedge5:
    what: "A wedge of five behind a leader on a lemniscate (a = 8 m), two wings of two, 1 m back and 1 m out."
    scenario: ../scenarios/wedge5.yaml
    places: {r1: [-1, 1], r2: [-1, -1], r3: [-1, 1], r4: [-1, -1]}
    localization: [truth, odometry]
    filters: [off, barrier, barrier_laser]
  platoon10:
    what: "A platoon of ten 2 m apart on a 20 m x 10 m rectangle (string stability down the chain)."
    scenario: ../scenarios/platoon_10.yaml
    places: {r1: [-2, 0], r2: [-2, 0], r3: [-2, 0], r4: [-2, 0], r5: [-2, 0], r6: [-2, 0],
             r7: [-2, 0], r8: [-2, 0], r9: [-2, 0]}
    localization: [truth, odometry]
    measure: along_track   # a column: each judged by its distance behind its leader on the track
    set: {duration: 90}
    filters: [off, barrier, barrier_laser]
  warehouse_gap:
    what: "A wedge of three on AMCL in nav2's warehouse map, through a 1.9 m gap narrower than the 2.4 m wedge: the formation must give way and form again."
    scenario: ../scenarios/warehouse_gap.yaml
    places: {left: [-1.2, 1.2], right: [-1.2, -1.2]}
    localization: [amcl]
    filters: [off, barrier, barrier_laser]
  swap8:
    what: "The antipodal swap: 8 robots on a 4 m circle each drive through the centre to the opposite point (the collision test; no formation, the scenario's path followers)."
    scenario: ../scenarios/swap8.yaml
    localization: [odometry]
    filters: [off, barrier, barrier_laser]
