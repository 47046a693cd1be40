# Damaged HDF5 files: formsim must answer exit 2 naming the file, never crash or hang
# (docs/hdf5_layout.md, "Untrusted files"). Files written by this formsim are made in {tmp} from
# a copy of the scenario, so that their layout does not depend on the checkout's path; offsets
# below 200 lie in the superblock and the root group's header. old_*.h5 are files of formsim
# 0.1.0 (git 236fd4a), which wrote variable-length strings; their offsets are where that version
# crashed or hung.
- name: info_run_flip_0
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 0, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not an HDF5 file"]
- name: info_run_flip_7
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 7, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not an HDF5 file"]
- name: info_run_flip_14
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 14, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_flip_42
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 42, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_flip_70
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 70, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_flip_112
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 112, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_flip_140
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 140, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_flip_168
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 168, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: info_run_truncated_0
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", truncate: 0}
  args: [info, run.h5]
  expect: ["run.h5"]
- name: info_run_truncated_96
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", truncate: 96}
  args: [info, run.h5]
  expect: ["run.h5"]
- name: info_run_truncated_2048
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", truncate: 2048}
  args: [info, run.h5]
  expect: ["run.h5"]
- name: info_run_truncated_13000
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", truncate: 13000}
  args: [info, run.h5]
  expect: ["run.h5"]
- name: info_run_zeroed_header
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  corrupt:
    - {file: "{tmp}/run.h5", offset: 0, xor: 0x89}
    - {file: "{tmp}/run.h5", offset: 1, xor: 0x48}
    - {file: "{tmp}/run.h5", offset: 2, xor: 0x44}
    - {file: "{tmp}/run.h5", offset: 3, xor: 0x46}
    - {file: "{tmp}/run.h5", offset: 4, xor: 0x0d}
    - {file: "{tmp}/run.h5", offset: 5, xor: 0x0a}
    - {file: "{tmp}/run.h5", offset: 6, xor: 0x1a}
    - {file: "{tmp}/run.h5", offset: 7, xor: 0x0a}
  args: [info, run.h5]
  expect: ["run.h5", "not an HDF5 file"]
- name: info_directory
  files: {}
  args: [info, "{tmp}"]
  expect: ["is a directory"]
- name: info_missing
  files: {}
  args: [info, nothing.h5]
  expect: ["nothing.h5", "no such file"]
- name: info_text_file
  files: {notes.h5: "not hdf5"}
  args: [info, notes.h5]
  expect: ["notes.h5", "not an HDF5 file"]
- name: export_run_file
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml}
  setup:
    - [run, s.yaml, --set, duration=1, -o, run.h5]
  args: [export, run.h5, --csv]
  expect: ["run.h5", "expected 'sweep'"]
- name: info_sweep_flip_14
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 14, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
- name: info_sweep_flip_42
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 42, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
- name: info_sweep_truncated
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", truncate: 4096}
  args: [info, sweep.h5]
  expect: ["sweep.h5"]
- name: info_sweep_zeroed_header
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 0, xor: 0x89}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not an HDF5 file"]
- name: export_sweep_flip_14
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 14, xor: 0xff}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/out.csv"]
- name: export_sweep_flip_42
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 42, xor: 0xff}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/out.csv"]
- name: export_sweep_truncated
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", truncate: 4096}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5"]
  absent: ["{tmp}/out.csv"]
- name: export_sweep_zeroed_header
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 0, xor: 0x89}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5", "not an HDF5 file"]
  absent: ["{tmp}/out.csv"]
- name: merge_sweep_flip_14
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 14, xor: 0xff}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/merged.h5"]
- name: merge_sweep_flip_42
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 42, xor: 0xff}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/merged.h5"]
- name: merge_sweep_truncated
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", truncate: 4096}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5"]
  absent: ["{tmp}/merged.h5"]
- name: merge_sweep_zeroed_header
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 0, xor: 0x89}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not an HDF5 file"]
  absent: ["{tmp}/merged.h5"]
- name: merge_names_the_damaged_part
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
    - [merge, sweep.h5, -o, good.h5]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 42, xor: 0xff}
  args: [merge, good.h5, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/merged.h5"]
- name: resume_damaged_output
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 42, xor: 0xff}
  args: [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q, --resume]
  expect: ["sweep.h5", "not a readable formsim sweep file"]
  intact: ["{tmp}/sweep.h5"]
- name: resume_truncated_output
  copy: {"{src}/scenarios/eight_single.yaml": s.yaml, "{here}/smoke_local.yaml": x.yaml}
  setup:
    - [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q]
  corrupt:
    - {file: "{tmp}/sweep.h5", truncate: 4096}
  args: [sweep, x.yaml, --set, duration=1, -o, sweep.h5, -q, --resume]
  expect: ["sweep.h5"]
  intact: ["{tmp}/sweep.h5"]
# Files of formsim 0.1.0 (variable-length strings): at these offsets that version crashed
# (SIGSEGV or abort in libhdf5's global heap) or never answered; now the child reader holds.
- name: old_run_still_reads
  copy: {"{here}/old_run.h5": run.h5}
  args: [info, run.h5]
  exit: 0
  expect: ["formsim run file", "eight_single"]
- name: old_sweep_still_exports
  copy: {"{here}/old_sweep.h5": sweep.h5}
  args: [export, sweep.h5, --csv]
  exit: 0
  expect: ["index,seed", "broken"]
- name: old_run_info_crash_2233
  copy: {"{here}/old_run.h5": run.h5}
  corrupt:
    - {file: "{tmp}/run.h5", offset: 2233, xor: 0xff}
  args: [info, run.h5]
  expect: ["run.h5", "not a readable formsim run or sweep file"]
- name: old_sweep_info_crash_3625
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 3625, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
- name: old_sweep_info_crash_4060
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 4060, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
- name: old_sweep_info_crash_9918
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 9918, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
- name: old_sweep_export_crash_3625
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 3625, xor: 0xff}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/out.csv"]
- name: old_sweep_export_crash_9918
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 9918, xor: 0xff}
  args: [export, sweep.h5, --csv, -o, out.csv]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/out.csv"]
- name: old_sweep_merge_crash_3625
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 3625, xor: 0xff}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/merged.h5"]
- name: old_sweep_merge_crash_9918
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 9918, xor: 0xff}
  args: [merge, sweep.h5, -o, merged.h5]
  expect: ["sweep.h5", "not a readable formsim"]
  absent: ["{tmp}/merged.h5"]
- name: old_sweep_resume_crash_4060
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 4060, xor: 0xff}
  args: [sweep, "{src}/experiments/smoke.yaml", --set, duration=1, -o, sweep.h5, -q, --resume]
  expect: ["sweep.h5", "not a readable formsim sweep file"]
  intact: ["{tmp}/sweep.h5"]
- name: old_sweep_info_hang_1102
  copy: {"{here}/old_sweep.h5": sweep.h5}
  corrupt:
    - {file: "{tmp}/sweep.h5", offset: 1102, xor: 0xff}
  args: [info, sweep.h5]
  expect: ["sweep.h5", "not a readable formsim"]
  timeout: 60
# /runs/index replaced (with h5py) by a chunked dataset that declares 2^40 rows and stores none:
# the readers refuse the 8 TiB claim before allocating it.
- name: export_claims_2e40_rows
  copy: {"{here}/claims_2e40_rows.h5": f.h5}
  args: [export, f.h5, --csv]
  expect: ["f.h5", "claims 1099511627776 x 8 bytes, more than the file holds"]
- name: info_claims_2e40_rows
  copy: {"{here}/claims_2e40_rows.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "more than the file holds"]
