"""A Python controller in the loop against the C++ built-in it ports (issue 23's target: at most
5 us more per robot-tick; not a test).

    /usr/bin/python3 bench/python/controller_bench.py [--build build/release] [--repeat 5]

eight_single run to its end by sim.run() with `giovanni` and with examples/python/giovanni.py
(`giovanni_py`, the same trajectory bit for bit); the figure is the difference of the medians
of --repeat, per robot-tick (the scenario has one robot, control at every tick). Loading is
outside the timing.
"""

import argparse
import os
import platform
import shutil
import statistics
import sys
import tempfile
import time

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def per_tick(formsim, path, repeat):
    times, ticks = [], 0
    for _ in range(repeat):
        sim = formsim.Simulation(path)
        start = time.perf_counter()
        ticks = sim.run()
        times.append(time.perf_counter() - start)
    return statistics.median(times) / ticks, ticks


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build", "release"))
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import formsim

    single = os.path.join(TOP, "scenarios", "eight_single.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        shutil.copy(os.path.join(TOP, "examples", "python", "giovanni.py"), tmp)
        port = os.path.join(tmp, "eight_single_py.yaml")
        with open(single) as f, open(port, "w") as out:
            out.write("plugins: [giovanni.py]\n" +
                      f.read().replace("type: giovanni\n", "type: giovanni_py\n"))
        builtin, ticks = per_tick(formsim, single, args.repeat)
        python, _ = per_tick(formsim, port, args.repeat)
    print(f"{platform.node()} {platform.processor() or platform.machine()}, "
          f"Python {platform.python_version()}, {ticks} ticks, median of {args.repeat}")
    print(f"giovanni (C++):      {builtin * 1e6:7.2f} us per robot-tick")
    print(f"giovanni_py (Python): {python * 1e6:7.2f} us per robot-tick")
    print(f"difference:          {(python - builtin) * 1e6:7.2f} us per robot-tick (target <= 5)")


if __name__ == "__main__":
    main()
