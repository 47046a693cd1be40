# Robot names that only the command line gives: formsim runs in a fresh folder {tmp}.
- name: set_makes_a_robot_with_a_bad_name
  args: [run, "{src}/scenarios/eight_single.yaml", --set, 'robots.a/b={start: [5, 0, 0], path: {type: line}, controller: {type: leader}}', -o, "{tmp}/out.h5"]
  expect: ["--set", "robots.a/b", "contains '/'"]
  absent: ["{tmp}/out.h5"]
- name: set_key_under_a_robot_with_a_bad_name
  args: [run, "{src}/scenarios/eight_single.yaml", --set, 'robots.q"x.start=[5, 0, 0]', -o, "{tmp}/out.h5"]
  expect: ["--set", "robots.q\"x", "contains '\"'"]
  absent: ["{tmp}/out.h5"]
- name: swept_leader_with_a_bad_name
  files:
    x.yaml: |
      base: {src}/scenarios/eight_offset.yaml
      sweep:
        grid:
          robots.follower.leader: [leader, "lead er"]
  args: [sweep, "{tmp}/x.yaml", -o, "{tmp}/out.h5"]
  expect: ["x.yaml:4", "robots.follower.leader", "contains ' '"]
  absent: ["{tmp}/out.h5"]
