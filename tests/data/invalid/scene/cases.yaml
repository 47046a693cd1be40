# Hand-edited /scene groups (docs/hdf5_layout.md, "The scene"): `edit` changes HDF5 objects as a
# user with h5py would, so every checksum stays valid and only formsim's own checks can refuse
# the file. Each must give exit 2 naming the file and the key. The run is eight_offset_amcl (two
# robots, AMCL, a ROS map, so /scene holds a grid), 1 simulated second.
- name: robot_not_in_scene
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", copy: /robots/leader, to: /robots/ghost}
  args: [info, run.h5]
  expect: ["run.h5", "key 'robots/ghost'", "does not describe"]
- name: scene_robot_not_in_robots
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", remove: /robots/follower}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/name'", "'follower' is described but has no robots"]
- name: metrics_robot_not_in_scene
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", copy: /metrics/leader, to: /metrics/ghost}
  args: [info, run.h5]
  expect: ["run.h5", "key 'metrics/ghost'"]
- name: grid_wrong_size
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene/world/grid, attr: width, u64: 279}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/world/grid/cells'", "is not 160 x 279"]
- name: grid_wrong_size_view
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene/world/grid, attr: height, u64: 10}
  args: [view, run.h5, -o, page.html]
  expect: ["run.h5", "key 'scene/world/grid/cells'", "is not 10 x 280"]
  absent: ["{tmp}/page.html"]
- name: body_key_missing
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", remove: /scene/robots/body/mass}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/body/mass'", "missing"]
- name: body_value_out_of_range
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", dataset: /scene/robots/body/mass, doubles: [20, 5000]}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/body/mass'", "follower: 5000 is outside"]
- name: body_column_short
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", dataset: /scene/robots/body/width, doubles: [0.5]}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/body/width'", "holds 1 values, expected 2"]
- name: unknown_localization
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", dataset: /scene/robots/localization, strings: [amcl, teleport]}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/localization'", "'teleport' is no kind"]
- name: leader_no_robot
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", dataset: /scene/robots/leader, strings: ["", nobody]}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/leader'", "leader 'nobody' is no robot"]
- name: controller_table_missing
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", remove: /scene/controllers/offset_follower}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/controllers/offset_follower'", "no parameters of robot follower"]
- name: laser_cross_check
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", dataset: /scene/robots/laser/params/range_min, doubles: [25, 0.05]}
  args: [info, run.h5]
  expect: ["run.h5", "scene/robots/laser/params", "range_min"]
- name: amcl_table_missing
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", remove: /scene/robots/amcl/params/z_hit}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/robots/amcl/params/z_hit'", "missing"]
- name: seed_disagrees
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene, attr: seed, u64: 77}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/seed'", "disagrees with the root attribute seed"]
- name: scene_version_missing
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene, attr: scene_version, drop: true}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/scene_version'", "missing"]
- name: newer_scene_version
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene, attr: scene_version, u64: 2}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/scene_version'", "layout 2 is newer", "read it with a newer formsim"]
- name: newer_scene_version_view
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene, attr: scene_version, u64: 2}
  args: [view, run.h5, -o, page.html]
  expect: ["run.h5", "key 'scene/scene_version'", "layout 2 is newer"]
  absent: ["{tmp}/page.html"]
- name: newer_formsim_in_scene
  setup:
    - [run, "{src}/scenarios/eight_offset_amcl.yaml", --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /scene, attr: formsim_version, text: 9.0.0}
  args: [info, run.h5]
  expect: ["run.h5", "key 'scene/formsim_version'", "written by formsim 9.0.0, newer than this build"]
- name: newer_formsim_run_file
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", object: /, attr: formsim_version, text: 0.10.0}
  args: [info, run.h5]
  expect: ["run.h5", "key 'formsim_version'", "written by formsim 0.10.0, newer than this build"]
- name: newer_formsim_old_layout
  # A file without /scene that says it comes from a newer formsim is refused too.
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  edit:
    - {file: "{tmp}/run.h5", remove: /scene}
    - {file: "{tmp}/run.h5", object: /, attr: formsim_version, text: 1.0.0}
  args: [view, run.h5, -o, page.html]
  expect: ["run.h5", "key 'formsim_version'", "newer than this build"]
  absent: ["{tmp}/page.html"]
- name: sweep_series_scene_edited
  # The viewer draws each series with its own /scene: a damaged one names the series.
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  files:
    x.yaml: "name: x\nbase: s.yaml\nset: {duration: 1}\nsweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.3]\n"
  setup:
    - [sweep, x.yaml, -o, sweep.h5, --series]
  edit:
    - {file: "{tmp}/sweep.h5", remove: /series/1/scene/robots/encoders/ticks_per_rev}
  args: [view, sweep.h5, -o, page.html]
  expect: ["sweep.h5 at /series/1", "key 'scene/robots/encoders/ticks_per_rev'", "missing"]
  absent: ["{tmp}/page.html"]
- name: sweep_series_robot_not_in_scene
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  files:
    x.yaml: "name: x\nbase: s.yaml\nset: {duration: 1}\nsweep:\n  grid:\n    robots.solo.controller.speed: [0.2, 0.3]\n"
  setup:
    - [sweep, x.yaml, -o, sweep.h5, --series]
  edit:
    - {file: "{tmp}/sweep.h5", copy: /series/0/robots/solo, to: /series/0/robots/extra}
  args: [view, sweep.h5, -o, page.html]
  expect: ["sweep.h5 at /series/0", "key 'robots/extra'", "does not describe"]
  absent: ["{tmp}/page.html"]
