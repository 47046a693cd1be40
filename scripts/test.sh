#!/usr/bin/env bash
# Sets up, builds and runs every test: the GoogleTest suite in Release and again under
# AddressSanitizer + UndefinedBehaviorSanitizer (Debug), each libFuzzer harness for a bounded
# time (FORMSIM_CI_FUZZ_SECONDS, default 45 s each), the batch tests under ThreadSanitizer, then
# the analysis tests and the Python package's tests (docs/testing.md).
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
# Not the regression cases' numbers (Release checks them) nor the slow tests.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$top/build/asan" --output-on-failure -j "$jobs" -LE 'slow|regression'

# The fuzzers, each for a bounded time from its seeds and its kept corpus; a crash fails.
"$top/scripts/fuzz.sh" --ci "${FORMSIM_CI_FUZZ_SECONDS:-45}"

# The sweep's worker pool and everything it runs, under ThreadSanitizer (only the batch tests:
# the libraries they need and one test binary keep this build small).
"$top/scripts/build.sh" tsan
TSAN_OPTIONS="suppressions=$top/tests/tsan.supp halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir "$top/build/tsan" --output-on-failure -j "$jobs" --no-tests=error \
  -R '^(Sweep|ResumePlan|WorkerPool|SweepOutput|Journal|Regress)\.'

cd "$top"
# Its temporary folders in the build tree, not /tmp/pytest-of-$USER (pytest empties it first).
# The analysis scripts and their tests use the release build tree's package and binary.
FORMSIM_BUILD_DIR="$top/build/release" \
  /usr/bin/python3 -m pytest -q --basetemp "$top/build/pytest" tests/analysis
# The formsim Python package of the release build tree (not the installed copy).
FORMSIM_BUILD_DIR="$top/build/release" \
  /usr/bin/python3 -m pytest -q --basetemp "$top/build/pytest_python" tests/python
echo "all tests passed"
