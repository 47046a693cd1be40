#!/usr/bin/env bash
# Counts broken offset-follower runs under link jitter (issue 10, message order).
# Usage: tests/integration/jitter_break_count.sh FORMSIM [SCENARIO] [JITTER] [SEEDS] [extra --set ...]
# A run is broken when the follower crossed the leader (min_separation < 0.25 m; the wrong-side
# first point gives 0.19 m) or never held the formation (formation_error_mean > 1 m: broken runs
# give 3.5 m, working ones 0.53-0.57 m on eight_offset). Prints one line per seed and the count.
set -euo pipefail
bin=$1
scenario=${2:-scenarios/eight_offset.yaml}
jitter=${3:-2}
seeds=${4:-30}
shift $(( $# < 4 ? $# : 4 ))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
broken=0
for seed in $(seq 1 "$seeds"); do
  "$bin" run "$scenario" --seed "$seed" --set network.jitter="$jitter" "$@" --json --force \
    -o "$out/run.h5" >"$out/m.json"
  line=$(/usr/bin/python3 - "$out/m.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))["follower"]
bad = m["min_separation"] < 0.25 or m["formation_error_mean"] > 1.0
print(f'{int(bad)} min_separation={m["min_separation"]:.4f} formation_error_mean={m["formation_error_mean"]:.4f}')
PY
)
  echo "seed $seed: ${line#* }"
  broken=$((broken + ${line%% *}))
done
echo "jitter $jitter: broken $broken/$seeds"
