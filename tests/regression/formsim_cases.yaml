# formsim's own scenarios beyond the thesis (issue 24's baseline controllers and benchmark
# tasks), as regression cases: hand-written, unlike cases.yaml, which experiments/thesis.yaml
# generates. Every one is an ensemble (docs/regression.md): the new followers steer on the
# network's delayed, jittered poses, and AMCL is chaotic. Run with
# `formsim regress tests/regression/formsim_cases.yaml`; baselines beside cases.yaml's.
baselines: baselines
tolerances: tolerances.yaml
ensemble: {members: 20, k: 4, quantiles: [0.1, 0.5, 0.9], start_jitter: 0.01}
cases:
  - id: "eight_separation_bearing"
    what: "l-psi follower on the Eight (Desai, Ostrowski & Kumar 2001)"
    scenario: "../../scenarios/eight_separation_bearing.yaml"
    mode: ensemble
  - id: "wedge5_separation_separation"
    what: "l-l wedge of five behind a leader"
    scenario: "../../scenarios/wedge5_separation_separation.yaml"
    mode: ensemble
  - id: "consensus4"
    what: "displacement-based consensus of four following a leader"
    scenario: "../../scenarios/consensus4.yaml"
    mode: ensemble
  - id: "virtual_structure_wedge"
    what: "virtual-structure wedge following the leader's path"
    scenario: "../../scenarios/virtual_structure_wedge.yaml"
    mode: ensemble
  - id: "warehouse_gap"
    what: "wedge of three on AMCL through a gap narrower than the wedge (benchmark task)"
    scenario: "../../scenarios/warehouse_gap.yaml"
    mode: ensemble
  - id: "swap8"
    what: "antipodal swap of eight path followers without filters: they collide at the centre"
    scenario: "../../scenarios/swap8.yaml"
    mode: ensemble
  - id: "swap8_barrier"
    what: "the same with the barrier safety filter on every robot: no contact, a ring at the centre"
    scenario: "../../scenarios/swap8_barrier.yaml"
    mode: ensemble
  - id: "wedge5"
    what: "a wedge of five offset followers behind a leader on a lemniscate"
    scenario: "../../scenarios/wedge5.yaml"
    mode: ensemble
  # The office scenarios start AMCL from a uniform cloud; members that never localize have
  # time_to_localize = +inf, which formsim regress cannot compare yet (inf - inf is NaN: the mean
  # row fails against itself). Until it can, these cases guard the same robot, map and route
  # with the filter started on the true start pose.
  - id: "office20_tracking"
    what: "AMCL from the start pose along the generated 20 m office's route (office20_global)"
    scenario: "../../scenarios/office20_global.yaml"
    set: [robots.solo.amcl.global_localization=false]
    mode: ensemble
  - id: "office50_tracking"
    what: "AMCL from the start pose along the generated 50 m office's route (office50_global)"
    scenario: "../../scenarios/office50_global.yaml"
    set: [robots.solo.amcl.global_localization=false]
    mode: ensemble
  - id: "office50_slam_tracking"
    what: "the same on the office with half its rooms unmapped (office50_slam_global)"
    scenario: "../../scenarios/office50_slam_global.yaml"
    set: [robots.solo.amcl.global_localization=false]
    mode: ensemble
