#!/usr/bin/env bash
# Runs the formation-control benchmark (docs/benchmark.md) with this checkout's build:
#   scripts/benchmark.sh [SUITE] [-o OUT] [-j N] [--no-views]
# SUITE defaults to experiments/benchmark.yaml and OUT to out/benchmark; it writes
# OUT/benchmark.md. Stopped (Ctrl-C), it resumes where it was when run again.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
suite="$top/experiments/benchmark.yaml"
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then suite=$1; shift; fi
args=("$@")
case " ${args[*]-} " in *" -o "*|*" --output "*) ;; *) args+=(-o "$top/out/benchmark") ;; esac
if ! compgen -G "$top/build/release/python/formsim/_core*.so" >/dev/null; then
  "$top/scripts/build.sh" release
fi
exec env PYTHONPATH="$top/build/release/python${PYTHONPATH:+:$PYTHONPATH}" \
  /usr/bin/python3 -m formsim.benchmark "$suite" --formsim "$top/build/release/src/cli/formsim" \
  "${args[@]}"
