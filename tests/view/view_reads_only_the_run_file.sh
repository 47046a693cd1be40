#!/usr/bin/env bash
# `formsim view` of a shipped run opens no file but the run file, its own output and the
# system's (issue 22): no map, no scenario, no temporary copy of it. Checked with strace on a
# run with a ROS map and AMCL (eight_offset_amcl) and on a sweep with series whose world differs
# per run. Usage: view_reads_only_the_run_file.sh FORMSIM SOURCE_DIR WORK_DIR
set -euo pipefail
formsim=$(realpath "$1")
src=$(cd "$2" && pwd)
work=$3
command -v strace >/dev/null || { echo "strace is not installed (scripts/setup.sh)"; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
work=$(pwd)

"$formsim" run "$src/scenarios/eight_offset_amcl.yaml" --set duration=1 -o run.h5 >/dev/null
cat > exp.yaml <<YAML
name: walls
base: $src/scenarios/eight_distance_amcl.yaml
set: {duration: 1}
sweep:
  grid:
    world.boxes: [[{center: [5, 5], size: [1, 1]}], [{center: [-5, 4], size: [2, 1]}]]
YAML
"$formsim" sweep exp.yaml --series -q -o sweep.h5 >/dev/null

status=0
check() {  # INPUT: view it under strace, then judge every path it tried to open
  local input=$1 page=${1%.h5}.html
  rm -f "$page"
  # The checker's own temporaries go to a folder of their own, so they cannot hide a read.
  # LeakSanitizer cannot run under ptrace: the sanitizer build traces without it.
  mkdir -p "$work/tmp"
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" TMPDIR="$work/tmp" strace -f -qq -e trace=open,openat,creat -o "trace.$input.txt" \
    "$formsim" view "$input" -o "$page" >/dev/null
  [ -s "$page" ] || { echo "FAIL: no page for $input"; status=1; }
  local bad
  bad=$(grep -o '"[^"]*"' "trace.$input.txt" | tr -d '"' | sort -u | while read -r p; do
    case "$p" in
      /*) full=$p ;;
      *) full=$work/$p ;;
    esac
    full=$(realpath -m "$full")
    case "$full" in
      "$work/$input" | "$work/$page" | "$work/$page".tmp.* | "$work" | "$work"/.formsim-probe.*) ;;
      "$work"/* | "$src"/* | *.yaml | *.pgm) echo "$p" ;;
    esac
  done)
  if [ -n "$bad" ]; then
    echo "FAIL: formsim view $input opened files beside the run file:"
    echo "$bad"
    status=1
  fi
  # The trace must have seen the run file itself, or it traced nothing.
  grep -q "\"$input\"" "trace.$input.txt" || { echo "FAIL: trace misses $input"; status=1; }
}
check run.h5
check sweep.h5
[ "$status" = 0 ] && echo "ok: formsim view opened only the run file, its page and system files"
exit "$status"
