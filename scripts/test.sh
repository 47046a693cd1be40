#!/usr/bin/env bash
# Sets up, builds and runs every test: the GoogleTest suite in Release and again under
# AddressSanitizer + UndefinedBehaviorSanitizer (Debug), then the analysis tests.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$top/scripts/setup.sh"

# The checked-in .clang-format is followed (Debian 12's clang-format 14).
(cd "$top" && git ls-files -z 'src/*.[ch]pp' 'tests/*.[ch]pp' 'bench/*.cpp' 'examples/*.cpp' |
  xargs -0 clang-format --dry-run --Werror)

# Only the release build is installed (formsim on the PATH); the asan build never is.
"$top/scripts/build.sh" release
ctest --test-dir "$top/build/release" --output-on-failure -j "$jobs"

"$top/scripts/build.sh" asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$top/build/asan" --output-on-failure -j "$jobs" -LE slow

cd "$top"
/usr/bin/python3 -m pytest -q tests/analysis
echo "all tests passed"
