#!/usr/bin/env bash
# Installs formsim into a temporary prefix, builds examples/pure_pursuit against
# find_package(formsim), and runs the plugin in a scenario with the installed formsim.
# Usage: plugin_install_test.sh SOURCE_DIR BINARY_DIR
set -euo pipefail
src=$1
bin=$2
work=$(mktemp -d)
log="$work/log"
trap 'status=$?; [ $status -ne 0 ] && cat "$log" >&2; rm -rf "$work"' EXIT

cmake --install "$bin" --prefix "$work/prefix" >>"$log" 2>&1
test -f "$work/prefix/lib/cmake/formsim/formsimConfig.cmake"
test -f "$work/prefix/include/formsim/control/plugin.hpp"
cmake -S "$src/examples/pure_pursuit" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >>"$log" 2>&1
cmake --build "$work/build" >>"$log" 2>&1
plugin="$work/build/pure_pursuit.so"
test -f "$plugin"

formsim="$work/prefix/bin/formsim"
# Captured first: `| grep -q` would close the pipe early and, with pipefail, fail on SIGPIPE.
listing=$("$formsim" list controllers --plugin "$plugin")
grep -q "^pure_pursuit - " <<<"$listing"
json=$("$formsim" run "$src/examples/pure_pursuit/eight_pure_pursuit.yaml" -o "$work/run.h5" \
         --set "plugins=[$plugin]" --json)
# The plugin drives the Eight: it finishes the path and stays within 5 cm of it.
/usr/bin/python3 - "$json" <<'PY'
import json, sys
m = json.loads(sys.argv[1])["solo"]
assert m["path_error_rms"] < 0.05, m
assert abs(m["distance_travelled"] - 19.4) < 0.5, m
print("pure_pursuit path_error_rms", m["path_error_rms"])
PY
# The installed Python package runs the same scenario with the same plugin: the same run file.
pydir=$(/usr/bin/python3 -c 'import sys; print("lib/python%d.%d/dist-packages" % sys.version_info[:2])')
if [ -d "$work/prefix/$pydir/formsim" ]; then
  PYTHONPATH="$work/prefix/$pydir" /usr/bin/python3 - "$src/examples/pure_pursuit/eight_pure_pursuit.yaml" \
      "$plugin" "$work" <<'PY'
import sys, h5py, formsim
scenario, plugin, work = sys.argv[1:]
assert formsim.__file__.startswith(work), formsim.__file__
sim = formsim.Simulation(scenario, set={"plugins": [plugin]})
sim.run()
sim.save(work + "/py.h5")
with h5py.File(work + "/run.h5") as a, h5py.File(work + "/py.h5") as b:
    names = []
    a.visit(names.append)
    assert names and names == (lambda l: (b.visit(l.append), l)[1])([])
    for n in names:
        if isinstance(a[n], h5py.Dataset):
            assert a[n][()].tobytes() == b[n][()].tobytes(), n
print("pure_pursuit from Python: the same run file")
PY
fi
# The installed command runs a Python plugin through the installed package's host (not the
# build tree's, which it would fall back to): the Giovanni port, the built-in's metrics.
if [ -f "$work/prefix/$pydir/formsim/libformsim_python_host.so" ]; then
  cp "$src/examples/python/giovanni.py" "$work/giovanni.py"
  { echo "plugins: [giovanni.py]"
    sed 's/type: giovanni$/type: giovanni_py/' "$src/scenarios/eight_single.yaml"; } >"$work/port.yaml"
  trace=$(strace -f -e trace=openat -o "$work/trace" "$formsim" run "$work/port.yaml" \
            -o "$work/port.h5" --json)
  builtin=$("$formsim" run "$src/scenarios/eight_single.yaml" -o "$work/builtin.h5" --json)
  test "$trace" = "$builtin"
  grep -q "\"$work/prefix/$pydir/formsim/libformsim_python_host.so\"" "$work/trace"
  echo "giovanni_py with the installed formsim: the built-in's metrics"
fi
# The example's regression cases (examples/pure_pursuit/CASES.yaml) pass with the installed
# formsim, and its JUnit report is written.
"$formsim" regress "$src/examples/pure_pursuit/CASES.yaml" --set "plugins=[$plugin]" -j 2 \
  --junit "$work/regress.xml" >>"$log" 2>&1
grep -q '<testsuites name="formsim regress" tests="2" failures="0"' "$work/regress.xml"
echo "plugin install test passed"
