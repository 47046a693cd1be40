#!/usr/bin/env bash
# Rewrites the regression baselines after a deliberate change of the simulator's results.
# Usage: tests/regression/update_baselines.sh [FORMSIM] [CASE...]
#   FORMSIM defaults to build/release/src/cli/formsim (scripts/build.sh release builds it).
# Then review `git diff tests/regression/baselines` and commit it with the change that caused it.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
formsim=${1:-$top/build/release/src/cli/formsim}
shift || true
cases=()
for c in "$@"; do cases+=(--case "$c"); done
exec /usr/bin/python3 "$top/tests/regression/compare.py" --formsim "$formsim" --update "${cases[@]}"
