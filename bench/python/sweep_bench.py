"""Parallel efficiency of a sweep whose runs use a Python controller (issue 23's target: at least
0.9 with 2 workers; not a test).

    /usr/bin/python3 bench/python/sweep_bench.py [--build build/release] [--repeat 3] [--seeds 64]

`formsim sweep` of eight_single with examples/python/giovanni.py (`giovanni_py`) over --seeds
seeds, with -j 1 and -j 2, interleaved, --repeat times; and the same with the built-in
`giovanni` for reference. Efficiency = T(1) / (2 T(2)) of the medians of whole-process wall
times. Python controllers run in child processes (every run its own interpreter copy), so the
GIL does not serialise them; with threads they would give about 0.5.
"""

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import tempfile
import time

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def write_experiment(work, controller, seeds):
    text = open(os.path.join(TOP, "scenarios", "eight_single.yaml")).read()
    if controller == "giovanni_py":
        shutil.copy(os.path.join(TOP, "examples", "python", "giovanni.py"), work)
        text = "plugins: [giovanni.py]\n" + text.replace("type: giovanni\n", "type: giovanni_py\n")
    with open(os.path.join(work, f"{controller}.yaml"), "w") as f:
        f.write(text)
    path = os.path.join(work, f"{controller}_sweep.yaml")
    with open(path, "w") as f:
        f.write(f"base: {controller}.yaml\nseeds: {seeds}\n")
    return path


def wall(cli, experiment, jobs, out):
    start = time.perf_counter()
    r = subprocess.run([cli, "sweep", experiment, "-o", out, "-j", str(jobs), "--force"],
                       capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if r.returncode != 0 or " 0 failed" not in r.stdout:
        raise SystemExit(f"sweep failed: {r.stdout}{r.stderr}")
    return seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build", "release"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--seeds", type=int, default=64)
    args = parser.parse_args()
    cli = os.path.join(args.build, "src", "cli", "formsim")
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores; "
          f"{args.seeds} runs of eight_single per sweep, medians of {args.repeat}")
    with tempfile.TemporaryDirectory() as work:
        for controller in ("giovanni_py", "giovanni"):
            experiment = write_experiment(work, controller, args.seeds)
            times = {1: [], 2: []}
            for _ in range(args.repeat):
                for jobs in (1, 2):
                    times[jobs].append(wall(cli, experiment, jobs, os.path.join(work, "s.h5")))
            t1, t2 = statistics.median(times[1]), statistics.median(times[2])
            print(f"{controller:12s} -j 1 {t1:6.2f} s   -j 2 {t2:6.2f} s   "
                  f"efficiency {t1 / (2 * t2):.2f}")


if __name__ == "__main__":
    main()
