#!/usr/bin/python3
"""Times whole `formsim run` processes, builds interleaved: the real-time factor of a scenario.

    bench/sim/whole_run.py [--runs 30] [--rounds 3] SCENARIO.yaml BUILD [BUILD ...]

Each BUILD is a formsim binary. Every round runs each build `--runs` times, one build after the
other, so that a change of the machine's load falls on all of them alike. A run is timed from
spawn to exit (the wall clock) and by its CPU time (user + system, from wait4); the figures are
medians. The simulated time is the run file's ticks x dt, so the real-time factor is simulated
time over wall time. Output files go to a temporary folder that is removed at the end.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import h5py


def time_one(binary, scenario, out):
    start = time.perf_counter()
    child = subprocess.Popen([binary, "run", scenario, "-o", out, "--force"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"{binary} failed ({child.returncode}): {child.stderr.read().decode()}")
    return wall, usage.ru_utime + usage.ru_stime


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenario")
    parser.add_argument("builds", nargs="+")
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="whole_run.") as folder:
        out = os.path.join(folder, "run.h5")
        simulated = None
        rows = {b: [] for b in args.builds}
        for _ in range(args.rounds):
            for b in args.builds:
                times = [time_one(b, args.scenario, out) for _ in range(args.runs)]
                rows[b].append((statistics.median(t[0] for t in times),
                                statistics.median(t[1] for t in times)))
                if simulated is None:
                    with h5py.File(out, "r") as f:
                        simulated = int(f.attrs["ticks"]) * float(f.attrs["dt"])
    print(f"{args.scenario}: {simulated:.2f} s simulated; medians of {args.runs} runs a round")
    print("| build | wall, ms (rounds) | CPU, ms (rounds) | real time, by wall / by CPU |")
    print("|---|---|---|---|")
    for b, rounds in rows.items():
        wall = statistics.median(r[0] for r in rounds)
        cpu = statistics.median(r[1] for r in rounds)
        print(f"| {b} | " + " / ".join(f"{r[0] * 1e3:.1f}" for r in rounds) + " | " +
              " / ".join(f"{r[1] * 1e3:.1f}" for r in rounds) +
              f" | {simulated / wall:,.0f}x / {simulated / cpu:,.0f}x |")


if __name__ == "__main__":
    main()
