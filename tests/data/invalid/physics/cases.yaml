# The solver options of issue 25 as `--set` overrides and as a run file's /scene/world
# attributes edited by hand: exit 2 naming the file and the key.
- name: set_velocity_iterations_zero
  args: [validate, "{src}/scenarios/eight_single.yaml", --set, physics.velocity_iterations=0]
  expect: ["physics.velocity_iterations", "out of range"]
- name: scene_position_iterations_zero
  setup:
    - [run, "{src}/scenarios/eight_single.yaml", --set, duration=0.1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene/world, attr: position_iterations, u64: 0}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/world/position_iterations'", "not in [1, 1000]"]
