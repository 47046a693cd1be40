#!/usr/bin/env bash
# Reproduces the thesis's experiments in one command: sets up, builds (Release), runs every
# thesis run and sweep of experiments/thesis.yaml, draws every figure and writes report.md,
# which puts formsim's numbers beside the thesis's. Usage: scripts/reproduce.sh [OUTDIR]
# (default out/reproduce). Env: FORMSIM (use this binary, skip setup and build), JOBS (sweep
# threads). Layout of OUTDIR: <id>.h5 per thesis.yaml entry, figures/ (PNG + SVG, and <id>.html,
# the `formsim view` replay of each run), report.md.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
out=$(realpath -m "${1:-$top/out/reproduce}")
start=$(date +%s.%N)
elapsed() { awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }'; }

if [ -z "${FORMSIM:-}" ]; then
  "$top/scripts/setup.sh"
  "$top/scripts/build.sh" release
  FORMSIM=$top/build/release/src/cli/formsim
fi
case "$FORMSIM" in */*) FORMSIM=$(realpath "$FORMSIM") ;; esac   # the loop below runs in $top
py=/usr/bin/python3   # Debian's python with numpy/pandas/matplotlib (docs/analysis.md)
# The analysis scripts read the files through the formsim Python package: that of FORMSIM's
# build tree when FORMSIM is a build tree's binary (as it is after the build above), else the
# installed one or PYTHONPATH's. Their messages go to /dev/null below, so check it here.
tree=$(dirname "$FORMSIM")/../../python
if [ -f "$tree/formsim/__init__.py" ]; then
  export PYTHONPATH=$(realpath "$tree")${PYTHONPATH:+:$PYTHONPATH}
fi
if ! "$py" -c 'import formsim' 2>/dev/null; then
  echo "reproduce: error: $py cannot import the formsim Python package; build and install it" \
    "with scripts/build.sh release, or set PYTHONPATH=<build tree>/python" >&2
  exit 2
fi
mkdir -p "$out/figures"
echo "reproduce: build ready after $(elapsed) s; writing $out" >&2

# Every run and sweep of experiments/thesis.yaml with `reproduce: true`, in file order, as
# scripts/thesis_runs.py lists them: "run|sweep ID ARGS..." and "plot ID X Y" (tab-separated).
plan=$("$py" "$top/scripts/thesis_runs.py" reproduce)
cd "$top"   # the paths in thesis.yaml are relative to the top of the checkout
while IFS=$'\t' read -r -u 3 -a line; do
  kind=${line[0]} id=${line[1]}
  args=("${line[@]:2}")
  case "$kind" in
    run)
      "$FORMSIM" "${args[@]}" -o "$out/$id.h5" --force >"$out/$id.txt"
      "$py" "$top/analysis/plot_run.py" "$out/$id.h5" -o "$out/figures" --print \
        >"$out/$id.summary.txt" 2>/dev/null
      # The interactive replay beside the PNGs (docs/viewer.md); report.md links it.
      "$FORMSIM" view "$out/$id.h5" -o "$out/figures/$id.html" --force >/dev/null
      echo "reproduce: $id (${args[*]:1}) after $(elapsed) s" >&2 ;;
    sweep)
      "$FORMSIM" "${args[@]}" -o "$out/$id.h5" --force -q ${JOBS:+-j "$JOBS"}
      "$FORMSIM" info "$out/$id.h5" >"$out/$id.info.txt"
      echo "reproduce: sweep $id (${args[*]:1}) after $(elapsed) s" >&2 ;;
    plot)
      x=${line[2]} y=${line[3]}
      "$py" "$top/analysis/plot_sweep.py" "$out/$id.h5" --x "$x" --y "$y" -o "$out/figures" \
        --table >"$out/${id}_${y#*/}.md" 2>/dev/null ;;
  esac
done 3<<<"$plan"

"$py" "$top/analysis/report.py" "$out" --figures "$out/figures" --elapsed "$(elapsed)"
# report.py knows the figures; the replays are listed here, one link per run, relative to OUTDIR.
pages=("$out"/figures/*.html)
if [ -e "${pages[0]}" ]; then
  {
    echo
    echo "## Replays"
    echo
    echo "One self-contained page per run (\`formsim view\`, docs/viewer.md); open it in a browser, offline."
    echo
    for p in "${pages[@]}"; do
      name=$(basename "$p" .html)
      echo "- [$name](figures/$name.html) ($(du -k "$p" | cut -f1) KB)"
    done
  } >>"$out/report.md"
fi
echo "reproduce: $(ls "$out/figures" | wc -l) figure files in $out/figures, report $out/report.md" >&2
echo "reproduce: took $(elapsed) s" >&2
