#!/usr/bin/env bash
# Rewrites the regression baselines after a deliberate change of the simulator's results: one
# command, `formsim regress tests/regression/cases.yaml --update` (docs/regression.md).
# Usage: tests/regression/update_baselines.sh [FORMSIM] [CASE...]
#   FORMSIM defaults to build/release/src/cli/formsim (scripts/build.sh release builds it).
# Then review `git diff tests/regression/baselines` and commit it with the change that caused it.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
formsim=${1:-$top/build/release/src/cli/formsim}
shift || true
# cases.yaml is generated from experiments/thesis.yaml: regenerate it first.
/usr/bin/python3 "$top/scripts/thesis_runs.py" cases >"$top/tests/regression/cases.yaml.tmp"
mv "$top/tests/regression/cases.yaml.tmp" "$top/tests/regression/cases.yaml"
cases=()
for c in "$@"; do cases+=(--case "$c"); done
exec "$formsim" regress "$top/tests/regression/cases.yaml" --update "${cases[@]}"
