#!/usr/bin/env bash
# Seconds from `formsim sweep` starting until the first run of an experiment is recorded (the
# journal's first row: the run has started, simulated and ended), the sweep then stopped.
# Usage: bench/sweep_start/time_first_run.sh FORMSIM [EXPERIMENT]
set -euo pipefail
formsim=${1:?usage: time_first_run.sh FORMSIM [EXPERIMENT]}
here=$(cd "$(dirname "$0")" && pwd)
experiment=${2:-$here/grid_10k.yaml}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
start=$(date +%s.%N)
"$formsim" sweep "$experiment" -o "$out/sweep.h5" --jobs 1 --quiet &
pid=$!
# The journal's first line is its header; a second line is the first run.
until [[ -f $out/sweep.h5.journal && $(wc -l <"$out/sweep.h5.journal") -ge 2 ]]; do
  kill -0 "$pid" 2>/dev/null || { echo "formsim sweep ended before a run was recorded" >&2; exit 1; }
  sleep 0.002
done
end=$(date +%s.%N)
kill -INT "$pid"
wait "$pid" || true
echo "first run recorded after $(echo "$end - $start" | bc -l | xargs printf '%.3f') s"
