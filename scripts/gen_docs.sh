#!/usr/bin/env bash
# Regenerates the parameter tables in docs/ from the schemas: every block
#   <!-- formsim list SECTION --markdown -->
#   ...
#   <!-- end -->
# is replaced by what `formsim list SECTION --markdown` prints.
# Usage: scripts/gen_docs.sh [--check] [path/to/formsim]
#   --check: change nothing; exit 1 and show the difference when a table is out of date.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
check=0
if [[ ${1:-} == --check ]]; then check=1; shift; fi
formsim=${1:-$top/build/release/src/cli/formsim}
[[ -x $formsim ]] || { echo "gen_docs.sh: no formsim at $formsim (build first)" >&2; exit 2; }
status=0
for doc in docs/scenario.md docs/controllers.md docs/localization.md; do
  out=$(mktemp)
  /usr/bin/python3 - "$formsim" "$top/$doc" "$out" <<'PY'
import re, subprocess, sys
formsim, doc, out = sys.argv[1:4]
text = open(doc, encoding="utf-8").read()
pattern = re.compile(r"(<!-- formsim list (\S+) --markdown -->\n)(.*?)(<!-- end -->)", re.S)
def table(m):
    gen = subprocess.run([formsim, "list", m.group(2), "--markdown"], check=True,
                         capture_output=True, text=True).stdout
    return m.group(1) + gen + m.group(4)
open(out, "w", encoding="utf-8").write(pattern.sub(table, text))
PY
  if ! cmp -s "$top/$doc" "$out"; then
    if (( check )); then
      echo "$doc: parameter tables differ from the schema (run scripts/gen_docs.sh):" >&2
      diff "$top/$doc" "$out" >&2 || true
      status=1
    else
      cp "$out" "$top/$doc"
      echo "updated $doc"
    fi
  fi
  rm -f "$out"
done
exit $status
