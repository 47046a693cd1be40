#!/usr/bin/env bash
# Configures and builds formsim. Usage: scripts/build.sh [release|debug|asan] (default release).
# Build trees live in build/<variant>/ at the top of the checkout.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
variant=${1:-release}
case "$variant" in
  release) args=(-DCMAKE_BUILD_TYPE=Release) ;;
  debug) args=(-DCMAKE_BUILD_TYPE=Debug) ;;
  asan) args=(-DCMAKE_BUILD_TYPE=Debug -DFORMSIM_SANITIZE=ON -DFORMSIM_BUILD_BENCH=OFF) ;;
  *) echo "usage: $0 [release|debug|asan]" >&2; exit 2 ;;
esac
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$top" -B "$top/build/$variant" "${generator[@]}" "${args[@]}" >/dev/null
cmake --build "$top/build/$variant" -j "$(nproc)"
