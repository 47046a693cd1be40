# Command-line cases: formsim runs in a fresh folder {tmp}; see tests/invalid/invalid_inputs_test.cpp.
- name: set_without_equals
  args: [run, "{src}/scenarios/eight_single.yaml", --set, nokey, -o, "{tmp}/out.h5"]
  expect: ["--set", "nokey"]
  absent: ["{tmp}/out.h5"]
- name: no_scenario
  args: [run]
- name: existing_output_kept_without_force
  files: {out.h5: "precious"}
  args: [run, "{src}/scenarios/eight_single.yaml", -o, "{tmp}/out.h5"]
  expect: ["--force"]
  intact: ["{tmp}/out.h5"]
