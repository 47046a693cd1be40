#!/usr/bin/env bash
# Reproduces the thesis's experiments in one command: sets up, builds (Release), runs every
# thesis scenario and the headMargin sweep, draws every figure and writes report.md, which puts
# formsim's numbers beside the thesis's. Usage: scripts/reproduce.sh [OUTDIR] (default
# out/reproduce). Env: FORMSIM (use this binary, skip setup and build), JOBS (sweep threads).
# Layout of OUTDIR: *.h5 (runs, headmargin.h5 sweep), figures/ (PNG + SVG), report.md.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$top/out/reproduce}
start=$(date +%s.%N)
elapsed() { awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }'; }

if [ -z "${FORMSIM:-}" ]; then
  "$top/scripts/setup.sh"
  "$top/scripts/build.sh" release
  FORMSIM=$top/build/release/src/cli/formsim
fi
py=/usr/bin/python3   # Debian's python with h5py/numpy/matplotlib (docs/analysis.md)
mkdir -p "$out/figures"
scen=$top/scenarios
echo "reproduce: build ready after $(elapsed) s; writing $out" >&2

# run STEM SCENARIO [--set k=v ...]: one thesis run into OUTDIR/STEM.h5 and its figures.
run() {
  local stem=$1 scenario=$2
  shift 2
  "$FORMSIM" run "$scen/$scenario" -o "$out/$stem.h5" --force "$@" >"$out/$stem.txt"
  "$py" "$top/analysis/plot_run.py" "$out/$stem.h5" -o "$out/figures" --print \
    >"$out/$stem.summary.txt" 2>/dev/null
  echo "reproduce: $stem ($scenario $*)" >&2
}
sc=robots.follower.controller.speed_control
# 3.2.2: distance follower from P(0,0), both speed variants.
run distance_constant eight_distance.yaml --set $sc=constant
run distance_hysteresis eight_distance.yaml --set $sc=hysteresis
# 3.2.2: start farther than d_target; the steady part from t = 20 s.
run distance_far_constant eight_distance_far.yaml --set $sc=constant --set metrics.steady_after=20
run distance_far_hysteresis eight_distance_far.yaml --set $sc=hysteresis --set metrics.steady_after=20
# 3.3.2: offset follower; the safety check, from a start in the leader's way (from the
# shipped start the two never come within the 0.5 m margin, so the rule never acts).
run offset eight_offset.yaml
enc="robots.follower.start=[0.0, -0.4, 0.785]"
run offset_safety eight_offset.yaml --set "$enc"
run offset_nosafety eight_offset.yaml --set "$enc" --set robots.follower.controller.safety=false
# 3.2.2 / 3.3.2 with AMCL.
run distance_amcl_constant eight_distance_amcl.yaml --set $sc=constant
run distance_amcl_hysteresis eight_distance_amcl.yaml --set $sc=hysteresis
run offset_amcl eight_offset_amcl.yaml
# Odometry vs AMCL on one robot.
run single_odometry eight_single.yaml
run single_amcl eight_single_amcl.yaml
echo "reproduce: single runs done after $(elapsed) s" >&2

# 3.3.2: the headMargin sweep, 0.40 -> 0.10 m, 10 seeds (70 runs).
"$FORMSIM" sweep "$top/experiments/headmargin.yaml" -o "$out/headmargin.h5" --force -q \
  ${JOBS:+-j "$JOBS"}
"$FORMSIM" info "$out/headmargin.h5" >"$out/headmargin.info.txt"
hm=robots.follower.controller.head_margin
for metric in formation_error_mean distance_error_rms time_in_formation min_separation wait_time; do
  "$py" "$top/analysis/plot_sweep.py" "$out/headmargin.h5" --x $hm --y follower/$metric \
    -o "$out/figures" --table >"$out/headmargin_$metric.md" 2>/dev/null
done
echo "reproduce: sweep done after $(elapsed) s" >&2

"$py" "$top/analysis/report.py" "$out" --figures "$out/figures" --elapsed "$(elapsed)"
echo "reproduce: $(ls "$out/figures" | wc -l) figure files in $out/figures, report $out/report.md" >&2
echo "reproduce: took $(elapsed) s" >&2
