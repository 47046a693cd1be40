#!/usr/bin/env python3
"""Odometry error against the physics rate: the figures of issue 10 (items 2 and 4).

For each rate, runs a scenario with `formsim run --json` and prints `odometry_error_final` of one
robot: with one seed when --seeds is 1 (the noise-off check), else its mean and standard
deviation over seeds 1..N (the random drift). Extra --set overrides choose the encoder model, so
the script works with any encoder schema.

  scripts/odometry_rates.py build/release/src/cli/formsim scenarios/eight_single.yaml \
      --robot solo --seeds 40 --set robots.solo.localization=truth ...
"""
import argparse
import json
import statistics
import subprocess
import sys
import tempfile


def run(formsim, scenario, sets, seed, out):
    cmd = [formsim, "run", scenario, "-o", out, "--force", "--json", "--seed", str(seed)]
    for s in sets:
        cmd += ["--set", s]
    done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return json.loads(done.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("formsim")
    ap.add_argument("scenario")
    ap.add_argument("--robot", default="solo")
    ap.add_argument("--rates", default="25,50,100,200,400,800")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], dest="sets")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = f"{tmp}/run.h5"
        for rate in [int(r) for r in a.rates.split(",")]:
            errs = []
            for seed in range(1, a.seeds + 1):
                m = run(a.formsim, a.scenario, a.sets + [f"physics.rate={rate}"], seed, out)
                robots = m.get("robots", m)
                errs.append(robots[a.robot]["odometry_error_final"])
            if a.seeds == 1:
                print(f"{rate:5d} Hz  odometry_error_final {errs[0] * 1e3:9.4f} mm")
            else:
                mean, std = statistics.mean(errs), statistics.stdev(errs)
                print(f"{rate:5d} Hz  odometry_error_final {mean * 1e3:8.2f} ± {std * 1e3:6.2f} mm"
                      f"  (std of the mean {std / len(errs) ** 0.5 * 1e3:.2f} mm, {len(errs)} seeds)")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
