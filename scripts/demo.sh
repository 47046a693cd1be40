#!/usr/bin/env bash
# The main job: set up, build and install (formsim on the PATH), run the thesis's Eight
# formation scenario (the offset follower, override with FORMSIM_DEMO_SCENARIO=eight_single
# etc.), write out/<scenario>.h5 and print its metrics.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
scenario=${FORMSIM_DEMO_SCENARIO:-eight_offset}
"$top/scripts/setup.sh"
"$top/scripts/build.sh" release
mkdir -p "$top/out"
"$top/build/release/src/cli/formsim" run "$top/scenarios/$scenario.yaml" \
  -o "$top/out/$scenario.h5" --force
echo "demo: wrote out/$scenario.h5; next: formsim info out/$scenario.h5" >&2
