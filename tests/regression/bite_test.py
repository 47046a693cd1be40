#!/usr/bin/python3
"""Proves the regression bites: deliberately worse controllers must fail compare.py.

usage: bite_test.py FORMSIM

Each probe runs compare.py on one case with an extra --set that makes the controller worse but
still sane, and asserts that compare.py exits 1 (not 0, not 2) and that its report names the
metric that the change must move, with the baseline and actual values beside it.
"""

import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# (case, worse overrides, a metric the report must name)
PROBES = [
    # h just above 1 (beta kept inside 2 < beta < h + 1 of (2.6)): a sluggish Giovanni law.
    ("eight_single", ["robots.solo.controller.h=1.05", "robots.solo.controller.beta=2.04"],
     "tracking_error_rms"),
    # beta at the lower bound of (2.6): weak heading correction.
    ("eight_single", ["robots.solo.controller.beta=2.02"], "tracking_error_rms"),
    # A leader margin three times as wide: the offset follower's speed switches later.
    ("eight_offset", ["robots.follower.controller.leader_margin=0.3"], "distance_error_rms"),
]


def main():
    formsim = sys.argv[1]
    failures = []
    for case, overrides, metric in PROBES:
        override = " ".join(overrides)
        cmd = [sys.executable, os.path.join(HERE, "compare.py"), "--formsim", formsim,
               "--case", case] + [a for o in overrides for a in ("--set", o)]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        report = proc.stdout + proc.stderr
        named = [line for line in report.splitlines() if f" {metric} " in line]
        ok = proc.returncode == 1 and named and "outside tolerance" in report
        print(f"{'ok  ' if ok else 'FAIL'} {case} --set {override}: exit {proc.returncode}, "
              f"{metric} {'named' if named else 'not named'}")
        for line in named:
            print(f"      {line.strip()}")
        if not ok:
            failures.append(f"{case} --set {override}")
            print(report)
    if failures:
        print(f"bite_test: the regression did not catch: {'; '.join(failures)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
