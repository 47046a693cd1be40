# Output paths: a bad one is exit 2 naming the path, found before any simulation runs, and no
# file is written; an existing output is kept unless --force (docs/batch.md, "Output files").
- name: run_output_empty
  args: [run, "{src}/scenarios/eight_single.yaml", -o, ""]
  expect: ["-o", "the output path is empty"]
- name: run_output_directory
  files: {plain: "a file, not a folder"}
  args: [run, "{src}/scenarios/eight_single.yaml", -o, "{tmp}"]
  expect: ["{tmp}", "is a directory"]
- name: run_output_missing_folder
  args: [run, "{src}/scenarios/eight_single.yaml", -o, "{tmp}/no/such/out.h5"]
  expect: ["{tmp}/no/such/out.h5", "does not exist"]
  absent: ["{tmp}/no"]
- name: run_output_read_only_folder
  args: [run, "{src}/scenarios/eight_single.yaml", -o, /proc/formsim_out.h5]
  expect: ["/proc/formsim_out.h5", "cannot create a file in the folder /proc"]
- name: run_output_folder_is_a_file
  files: {plain: "a file, not a folder"}
  args: [run, "{src}/scenarios/eight_single.yaml", -o, "{tmp}/plain/out.h5"]
  expect: ["{tmp}/plain/out.h5", "is not a folder"]
- name: sweep_output_empty
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, ""]
  expect: ["-o", "the output path is empty"]
- name: sweep_output_directory
  files: {plain: "a file, not a folder"}
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, "{tmp}"]
  expect: ["{tmp}", "is a directory"]
- name: sweep_output_missing_folder
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, "{tmp}/no/such/out.h5"]
  expect: ["{tmp}/no/such/out.h5", "does not exist"]
  absent: ["{tmp}/no"]
- name: sweep_output_read_only_folder
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, /proc/formsim_out.h5]
  expect: ["/proc/formsim_out.h5", "cannot create a file in the folder /proc"]
- name: sweep_output_folder_is_a_file
  files: {plain: "a file, not a folder"}
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, "{tmp}/plain/out.h5"]
  expect: ["{tmp}/plain/out.h5", "is not a folder"]
- name: merge_output_empty
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, ""]
  expect: ["-o", "the output path is empty"]
- name: merge_output_directory
  files: {plain: "a file, not a folder"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, "{tmp}"]
  expect: ["{tmp}", "is a directory"]
- name: merge_output_missing_folder
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, "{tmp}/no/such/out.h5"]
  expect: ["{tmp}/no/such/out.h5", "does not exist"]
  absent: ["{tmp}/no"]
- name: merge_output_read_only_folder
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, /proc/formsim_out.h5]
  expect: ["/proc/formsim_out.h5", "cannot create a file in the folder /proc"]
- name: merge_output_folder_is_a_file
  files: {plain: "a file, not a folder"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, "{tmp}/plain/out.h5"]
  expect: ["{tmp}/plain/out.h5", "is not a folder"]
- name: export_output_empty
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, ""]
  expect: ["-o", "the output path is empty"]
- name: export_output_directory
  files: {plain: "a file, not a folder"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, "{tmp}"]
  expect: ["{tmp}", "is a directory"]
- name: export_output_missing_folder
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, "{tmp}/no/such/out.h5"]
  expect: ["{tmp}/no/such/out.h5", "does not exist"]
  absent: ["{tmp}/no"]
- name: export_output_read_only_folder
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, /proc/formsim_out.h5]
  expect: ["/proc/formsim_out.h5", "cannot create a file in the folder /proc"]
- name: export_output_folder_is_a_file
  files: {plain: "a file, not a folder"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, "{tmp}/plain/out.h5"]
  expect: ["{tmp}/plain/out.h5", "is not a folder"]
- name: merge_existing_output_kept
  files: {merged.h5: "precious"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["merged.h5", "--force"]
  intact: ["{tmp}/merged.h5"]
- name: export_existing_output_kept
  files: {out.csv: "precious"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["out.csv", "--force"]
  intact: ["{tmp}/out.csv"]
- name: sweep_existing_output_kept
  files: {sweep.h5: "precious"}
  args: [sweep, "{src}/experiments/smoke.yaml", -q, -o, sweep.h5]
  expect: ["sweep.h5", "--resume", "--force"]
  intact: ["{tmp}/sweep.h5"]
- name: run_existing_not_a_regular_file
  args: [run, "{src}/scenarios/eight_single.yaml", --force, -o, /dev/null]
  expect: ["/dev/null", "not a regular file"]
- name: export_bad_omit_leaves_no_file
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, out.csv, --omit, nosuchcolumn]
  expect: ["--omit", "nosuchcolumn"]
  absent: ["{tmp}/out.csv"]
- name: export_bad_omit_keeps_existing
  files: {out.csv: "precious"}
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, -o, out.csv, --force, --omit, nosuchcolumn]
  expect: ["--omit", "nosuchcolumn"]
  intact: ["{tmp}/out.csv"]
- name: export_bad_omit_to_stdout
  setup:
    - [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -q, -o, sweep.h5]
  args: [export, sweep.h5, --csv, --omit, nosuchcolumn]
  expect: ["--omit", "nosuchcolumn"]
- name: merge_bad_output_before_reading
  args: [merge, nosuch.h5, -o, ""]
  expect: ["the output path is empty"]
