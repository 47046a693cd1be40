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
# Numeric flags (src/cli/numeric_option.hpp): every one rejects negative, out-of-range, NaN,
# huge and non-numeric text with exit 2, naming the flag and its range, before anything runs.
- name: run_seed_negative
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '-5', -o, '{tmp}/out.h5']
  expect: [--seed, '''-5''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_nan
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, nan, -o, '{tmp}/out.h5']
  expect: [--seed, '''nan''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_above_2p53
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '9007199254740992', -o, '{tmp}/out.h5']
  expect: [--seed, '''9007199254740992''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_above_2p64
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '18446744073709551616', -o, '{tmp}/out.h5']
  expect: [--seed, '''18446744073709551616''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_above_2p63
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '9223372036854775809', -o, '{tmp}/out.h5']
  expect: [--seed, '''9223372036854775809''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_not_a_number
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, five, -o, '{tmp}/out.h5']
  expect: [--seed, '''five''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_exponent
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, 1e3, -o, '{tmp}/out.h5']
  expect: [--seed, '''1e3''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_hex
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '0x10', -o, '{tmp}/out.h5']
  expect: [--seed, '''0x10''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_empty
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '', -o, '{tmp}/out.h5']
  expect: [--seed, '''''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_plus_sign
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '+5', -o, '{tmp}/out.h5']
  expect: [--seed, '''+5''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: run_seed_fraction
  args: [run, '{src}/scenarios/eight_single.yaml', --seed, '1.5', -o, '{tmp}/out.h5']
  expect: [--seed, '''1.5''', 0 to 2^53 - 1]
  absent: ['{tmp}/out.h5']
- name: sweep_seeds_negative
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, '-1', -o, '{tmp}/out.h5']
  expect: [--seeds, '''-1''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_zero
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, '0', -o, '{tmp}/out.h5']
  expect: [--seeds, '''0''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_above_1e7
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, '10000001', -o, '{tmp}/out.h5']
  expect: [--seeds, '''10000001''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_nan
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, nan, -o, '{tmp}/out.h5']
  expect: [--seeds, '''nan''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_not_a_number
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, ten, -o, '{tmp}/out.h5']
  expect: [--seeds, '''ten''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_fraction
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, '2.5', -o, '{tmp}/out.h5']
  expect: [--seeds, '''2.5''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_seeds_huge
  args: [sweep, '{src}/experiments/smoke.yaml', --seeds, '99999999999999999999999', -o, '{tmp}/out.h5']
  expect: [--seeds, '''99999999999999999999999''', 1 to 10^7]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_jobs_negative
  args: [sweep, '{src}/experiments/smoke.yaml', -j, '-1', -o, '{tmp}/out.h5']
  expect: [--jobs, '''-1''', 0 (every core) to 1024]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_jobs_above_1024
  args: [sweep, '{src}/experiments/smoke.yaml', -j, '1025', -o, '{tmp}/out.h5']
  expect: [--jobs, '''1025''', 0 (every core) to 1024]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_jobs_not_a_number
  args: [sweep, '{src}/experiments/smoke.yaml', -j, all, -o, '{tmp}/out.h5']
  expect: [--jobs, '''all''', 0 (every core) to 1024]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_jobs_fraction
  args: [sweep, '{src}/experiments/smoke.yaml', -j, '2.5', -o, '{tmp}/out.h5']
  expect: [--jobs, '''2.5''', 0 (every core) to 1024]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_jobs_huge
  args: [sweep, '{src}/experiments/smoke.yaml', -j, '18446744073709551615', -o, '{tmp}/out.h5']
  expect: [--jobs, '''18446744073709551615''', 0 (every core) to 1024]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_nan
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, nan, -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''nan''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_negative
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, '-5', -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''-5''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_inf
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, inf, -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''inf''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_huge
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, 1e300, -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''1e300''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_not_a_number
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, often, -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''often''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_hex
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, '0x10', -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''0x10''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_checkpoint_empty
  args: [sweep, '{src}/experiments/smoke.yaml', --checkpoint, '', -o, '{tmp}/out.h5']
  expect: [--checkpoint, '''''', 0 (only at the end) to 1e9]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_zero_k
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 0/2, -o, '{tmp}/out.h5']
  expect: [--shard, '''0/2''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_k_above_n
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 3/2, -o, '{tmp}/out.h5']
  expect: [--shard, '''3/2''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_negative_k
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, -1/2, -o, '{tmp}/out.h5']
  expect: [--shard, '''-1/2''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_negative_n
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 1/-1, -o, '{tmp}/out.h5']
  expect: [--shard, '''1/-1''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_zero_n
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 1/0, -o, '{tmp}/out.h5']
  expect: [--shard, '''1/0''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_space
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, ' 1/2', -o, '{tmp}/out.h5']
  expect: [--shard, ''' 1/2''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_trailing
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 1/2x, -o, '{tmp}/out.h5']
  expect: [--shard, '''1/2x''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_no_slash
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, '2', -o, '{tmp}/out.h5']
  expect: [--shard, '''2''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_shard_huge_n
  args: [sweep, '{src}/experiments/smoke.yaml', --shard, 1/18446744073709551617, -o, '{tmp}/out.h5']
  expect: [--shard, '''1/18446744073709551617''', 1 <= K <= N]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: regress_jobs_negative
  args: [regress, '{src}/tests/regression/cases.yaml', -j, '-1', --junit, '{tmp}/junit.xml']
  expect: [--jobs, '''-1''', 0 (every core) to 1024]
  absent: ['{tmp}/junit.xml']
- name: regress_jobs_not_a_number
  args: [regress, '{src}/tests/regression/cases.yaml', -j, many, --junit, '{tmp}/junit.xml']
  expect: [--jobs, '''many''', 0 (every core) to 1024]
  absent: ['{tmp}/junit.xml']
- name: regress_jobs_above_1024
  args: [regress, '{src}/tests/regression/cases.yaml', -j, '100000', --junit, '{tmp}/junit.xml']
  expect: [--jobs, '''100000''', 0 (every core) to 1024]
  absent: ['{tmp}/junit.xml']
- name: regress_unknown_case
  args: [regress, '{src}/tests/regression/cases.yaml', --case, no.such.case, --junit, '{tmp}/junit.xml']
  expect: [--case, no case 'no.such.case']
  absent: ['{tmp}/junit.xml']
# A baseline is RFC 4180 CSV read by src/io/csv.hpp: malformed quoting is exit 2 naming the
# baseline and the line where its record begins (it was read as some other text before).
- name: regress_baseline_unclosed_quote
  files:
    cases.yaml: "baselines: .\ntolerances:\n  - {name: all, tol: 0}\ncases:\n  - id: c\n    scenario: '{src}/scenarios/eight_single.yaml'\n    set: [duration=1]\n    mode: deterministic\n"
    c.csv: "# signature: x\nkey,metric,stat,baseline,tol,why\nsolo,collisions,value,0,0,ok\nsolo,min_separation,value,0,0,\"open\nstill open\n"
  args: [regress, '{tmp}/cases.yaml', --junit, '{tmp}/junit.xml']
  expect: ["c.csv:4:", "a quoted field is not closed before the end of the input"]
  absent: ['{tmp}/junit.xml']
- name: regress_baseline_text_after_closing_quote
  files:
    cases.yaml: "baselines: .\ntolerances:\n  - {name: all, tol: 0}\ncases:\n  - id: c\n    scenario: '{src}/scenarios/eight_single.yaml'\n    set: [duration=1]\n    mode: deterministic\n"
    c.csv: "# signature: x\nkey,metric,stat,baseline,tol,why\nsolo,collisions,value,0,0,ok\nsolo,min_separation,value,0,0,\"why\" not\n"
  args: [regress, '{tmp}/cases.yaml', --junit, '{tmp}/junit.xml']
  expect: ["c.csv:4:", "text after the closing quote of a field"]
  absent: ['{tmp}/junit.xml']
- name: regress_baseline_quote_inside_unquoted_field
  files:
    cases.yaml: "baselines: .\ntolerances:\n  - {name: all, tol: 0}\ncases:\n  - id: c\n    scenario: '{src}/scenarios/eight_single.yaml'\n    set: [duration=1]\n    mode: deterministic\n"
    c.csv: "# signature: x\nkey,metric,stat,baseline,tol,why\nsolo,collisions,value,0,0,ok\nso\"lo,min_separation,value,0,0,why\n"
  args: [regress, '{tmp}/cases.yaml', --junit, '{tmp}/junit.xml']
  expect: ["c.csv:4:", "a quote inside an unquoted field"]
  absent: ['{tmp}/junit.xml']
- name: regress_baseline_quoted_header
  files:
    cases.yaml: "baselines: .\ntolerances:\n  - {name: all, tol: 0}\ncases:\n  - id: c\n    scenario: '{src}/scenarios/eight_single.yaml'\n    set: [duration=1]\n    mode: deterministic\n"
    c.csv: "# signature: x\nkey,metric,stat,baseline,tol,\"why\n"
  args: [regress, '{tmp}/cases.yaml', --junit, '{tmp}/junit.xml']
  expect: ["c.csv:2:", "a quoted field is not closed"]
  absent: ['{tmp}/junit.xml']
# Numbers given through --set take the scenario's own strict reading (no nan, hex or overflow).
- name: run_set_seed_negative
  args: [run, '{src}/scenarios/eight_single.yaml', --set, seed=-5, -o, '{tmp}/out.h5']
  expect: ["--set", "key 'seed'", "out of range"]
  absent: ['{tmp}/out.h5']
- name: run_set_duration_nan
  args: [run, '{src}/scenarios/eight_single.yaml', --set, duration=nan, -o, '{tmp}/out.h5']
  expect: ["--set", "key 'duration'", "'nan'"]
  absent: ['{tmp}/out.h5']
- name: run_set_duration_overflow
  args: [run, '{src}/scenarios/eight_single.yaml', --set, duration=1e400, -o, '{tmp}/out.h5']
  expect: ["--set", "key 'duration'", "'1e400'"]
  absent: ['{tmp}/out.h5']
- name: sweep_set_duration_nan
  args: [sweep, '{src}/experiments/smoke.yaml', --set, duration=nan, -o, '{tmp}/out.h5']
  expect: ["--set", "key 'duration'", "'nan'"]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
- name: sweep_set_seed_hex
  args: [sweep, '{src}/experiments/smoke.yaml', --set, seed=0x10, -o, '{tmp}/out.h5']
  expect: ["--set", "key 'seed'", "'0x10'"]
  absent: ['{tmp}/out.h5', '{tmp}/out.h5.journal']
# formsim generate (src/cli/generate_command.hpp): strict numbers, layouts that cannot be built.
- name: generate_robots_zero
  args: [generate, swarm, --robots, '0', -o, '{tmp}/s.yaml']
  expect: [--robots, '''0''', 1 to 100000]
  absent: ['{tmp}/s.yaml']
- name: generate_robots_exponent
  args: [generate, platoon, --robots, 1e3, -o, '{tmp}/s.yaml']
  expect: [--robots, '''1e3''']
  absent: ['{tmp}/s.yaml']
- name: generate_spacing_too_small_for_circles
  args: [generate, swarm, --robots, '10', --controller, giovanni, --spacing, '1.5', -o, '{tmp}/s.yaml']
  expect: [--spacing, at least 2 m]
  absent: ['{tmp}/s.yaml']
- name: generate_duration_nan
  args: [generate, v, --robots, '5', --duration, nan, -o, '{tmp}/s.yaml']
  expect: [--duration, '''nan''']
  absent: ['{tmp}/s.yaml']
- name: generate_laser_world_too_big
  args: [generate, swarm, --robots, '50000', --laser, '24', -o, '{tmp}/s.yaml']
  expect: [--robots, 316 m grid]
  absent: ['{tmp}/s.yaml']
- name: generate_existing_output_kept_without_force
  files: {s.yaml: "precious"}
  args: [generate, swarm, --robots, '2', -o, '{tmp}/s.yaml']
  expect: ["--force"]
  intact: ['{tmp}/s.yaml']
