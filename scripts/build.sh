#!/usr/bin/env bash
# Configures and builds formsim. Usage: scripts/build.sh [release|debug|asan|fuzz|tsan] (default
# release). Build trees live in build/<variant>/ at the top of the checkout. The release build is
# then installed with `cmake --install` into FORMSIM_PREFIX (default /usr/local; with sudo when
# not root and the prefix is not writable), so `formsim` is on the PATH as the README and
# docs/guide.md write it, and `import formsim` works in /usr/bin/python3 (the package goes to
# <prefix>/lib/python3.<minor>/dist-packages, which that Python searches for /usr/local);
# FORMSIM_PREFIX= (empty) skips the install. The other builds are for tests and are never
# installed: fuzz builds only the libFuzzer harnesses of tests/fuzz (clang-14,
# ASan + UBSan; run them with scripts/fuzz.sh), tsan only the batch tests under ThreadSanitizer
# (docs/testing.md). Both are optimised (-O1) with assertions on, so that they run fast enough.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
variant=${1:-release}
targets=()
case "$variant" in
  release) args=(-DCMAKE_BUILD_TYPE=Release) ;;
  debug) args=(-DCMAKE_BUILD_TYPE=Debug) ;;
  asan) args=(-DCMAKE_BUILD_TYPE=Debug -DFORMSIM_SANITIZE=ON -DFORMSIM_BUILD_BENCH=OFF) ;;
  fuzz)
    args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
          "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g" -DCMAKE_C_COMPILER=clang-14
          -DCMAKE_CXX_COMPILER=clang++-14 -DFORMSIM_FUZZ=ON -DFORMSIM_BUILD_TESTS=OFF
          -DFORMSIM_BUILD_BENCH=OFF)
    targets=(--target formsim_fuzzers) ;;
  tsan)
    args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g"
          "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g" -DFORMSIM_TSAN=ON -DFORMSIM_BUILD_BENCH=OFF)
    targets=(--target batch_test) ;;
  *) echo "usage: $0 [release|debug|asan|fuzz|tsan]" >&2; exit 2 ;;
esac
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$top" -B "$top/build/$variant" "${generator[@]}" "${args[@]}" >/dev/null
cmake --build "$top/build/$variant" -j "$(nproc)" "${targets[@]}"

prefix=${FORMSIM_PREFIX-/usr/local}
if [ "$variant" = release ] && [ -n "$prefix" ]; then
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ] && ! [ -w "$prefix" ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" cmake --install "$top/build/release" --prefix "$prefix" >/dev/null
  echo "build: installed $prefix/bin/formsim ($("$prefix/bin/formsim" --version))" >&2
  case ":$PATH:" in
    *":$prefix/bin:"*) ;;
    *) echo "build: note: $prefix/bin is not on your PATH; add it to run \`formsim\`" >&2 ;;
  esac
  # The Python package (src/python) goes where /usr/bin/python3 looks under /usr/local.
  pydir=$prefix/$(/usr/bin/python3 -c \
    'import sys; print("lib/python%d.%d/dist-packages" % sys.version_info[:2])')
  if [ -d "$pydir/formsim" ] &&
     ! /usr/bin/python3 -c 'import sys; sys.exit(sys.argv[1] not in sys.path)' "$pydir"; then
    echo "build: note: /usr/bin/python3 does not search $pydir; add it to PYTHONPATH to" \
         "\`import formsim\`" >&2
  fi
  found=$(command -v formsim || true)
  if [ -n "$found" ] && [ "$found" != "$prefix/bin/formsim" ]; then
    echo "build: note: \`formsim\` runs $found, which comes first on the PATH" >&2
  fi
fi
