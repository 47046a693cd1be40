"""formsim.open(...).runs of a 10,000-run sweep file into pandas (issue 23's target: <= 0.5 s;
a benchmark, not a test).

    /usr/bin/python3 bench/python/results_bench.py [--build build/release] [--repeat 5]
                                                    [--file SWEEP.h5]

Without --file it first makes the file with `formsim sweep experiments/smoke.yaml --seeds 1667
--set duration=0.01` (10,002 runs of one tick each, 2 workers; about 20 s on 2 cores) in a
temporary directory. The figure is the median of --repeat calls of formsim.open(path).runs,
each from a new open: the child-process check of the whole file, readSweepFile and the
DataFrame.
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build", "release"))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--file", help="an existing sweep file instead of a new one")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import formsim

    with tempfile.TemporaryDirectory(prefix="formsim-results-bench-") as tmp:
        path = args.file
        if path is None:
            path = os.path.join(tmp, "sweep.h5")
            subprocess.run([os.path.join(args.build, "src", "cli", "formsim"), "sweep",
                            os.path.join(TOP, "experiments", "smoke.yaml"), "--seeds", "1667",
                            "--set", "duration=0.01", "-j", "2", "--quiet", "-o", path],
                           check=True)
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            runs = formsim.open(path).runs
            times.append(time.perf_counter() - start)
        t = statistics.median(times)
        print(f"{platform.node()}, {os.cpu_count()} cores, Python {platform.python_version()}")
        print(f"formsim.open(path).runs: {len(runs)} runs x {len(runs.columns)} columns, "
              f"{os.path.getsize(path) / 1e6:.1f} MB: median {t:.3f} s of {args.repeat} "
              f"(min {min(times):.3f} s), target <= 0.5 s")


if __name__ == "__main__":
    main()
