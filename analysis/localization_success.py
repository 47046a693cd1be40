#!/usr/bin/python3
"""Did each AMCL robot end where it believes it is? Success rate over run files (issue 26).

usage: localization_success.py RUN.h5|DIR|SWEEP.h5 ... [--position-tol M] [--heading-tol RAD]
                               [--json]

For every robot with `localization: amcl` of every run (run files; a directory stands for the
*.h5 files in it; a sweep file for its runs that kept their series, `formsim sweep --series`),
a run is a success when both hold:
- the path was completed: the robot's `finish_time` attribute exists (its controller reported
  its task done, docs/hdf5_layout.md);
- at the end the estimate is within --position-tol (0.2 m) and --heading-tol (0.1 rad) of the
  truth: the last sample of the recorded `localization_error` and `heading_error` series (the
  recorder's |estimate - truth| and wrapped heading difference of the last record; with
  `record.every` > 1 that is the last recorded instant).
It prints one row per robot and run (file, seed, finish time, final errors, the
`time_to_localize` and `collisions` metrics, the verdict) and the success rate with its 95 %
Wilson score interval; --json prints the same as one JSON object instead. A file formsim cannot
read, or input without a single AMCL robot, is exit 2 naming it. The files are read by the formsim
package (formsim.open); nothing the simulation records is computed again here.
"""

import argparse
import glob
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli  # noqa: E402  (imports formsim, or exits 2 saying how to get it)

Z95 = 1.959963984540054   # the standard normal's 97.5 % quantile


def wilson(successes, n, z=Z95):
    """The Wilson score interval (lo, hi) of a binomial proportion; (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def natural_key(path):
    """Sorts 2.h5 before 10.h5."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", path)]


def expand(paths):
    """The run files and sweep files named, a directory standing for its *.h5 files."""
    out = []
    for p in paths:
        if os.path.isdir(p):
            found = sorted(glob.glob(os.path.join(p, "*.h5")), key=natural_key)
            if not found:
                raise cli.InputError(f"{p}: a directory without a single .h5 file")
            out += found
        else:
            out.append(p)
    return out


def runs_of(path):
    """(label, seed, run) for each run PATH holds: a run file itself, or each run of a sweep
    file that kept its series."""
    f = cli.formsim.open(path)
    if isinstance(f, cli.formsim.RunFile):
        return [(path, f.seed, f)]
    if not f.with_series:
        raise cli.InputError(f"{path}: a sweep file that kept no run's series (the truth and "
                             "estimate are needed: formsim sweep --series)")
    return [(f"{path} run {i}", f.series(i).seed, f.series(i)) for i in f.with_series]


def judge(label, seed, run, position_tol, heading_tol):
    """One row per AMCL robot of RUN."""
    rows = []
    attrs = run.robot_attrs()
    names = run.series_names()
    for robot in run.robots:
        a = attrs.get(robot, {})
        if a.get("localization") != "amcl":
            continue
        for series in ("localization_error", "heading_error"):
            if series not in names.get(robot, ()):
                raise cli.InputError(f"{label}: robot '{robot}' recorded no '{series}' (a file "
                                     "older than the derived series)")
        pos = run.series(robot, "localization_error")
        head = run.series(robot, "heading_error")
        if len(pos) == 0:
            raise cli.InputError(f"{label}: robot '{robot}' has no recorded sample")
        finish = a.get("finish_time")
        e_pos, e_head = float(pos[-1]), float(head[-1])
        localized = abs(e_pos) <= position_tol and abs(e_head) <= heading_tol
        rows.append({
            "file": label, "seed": seed, "robot": robot,
            "finish_time": finish, "completed": finish is not None,
            "final_position_error": e_pos, "final_heading_error": e_head,
            "time_to_localize": run.metrics.get(robot, {}).get("time_to_localize", math.nan),
            "collisions": run.metrics.get(robot, {}).get("collisions", math.nan),
            "localized_at_end": localized,
            "success": finish is not None and localized,
        })
    return rows


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="localization_success.py",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("inputs", nargs="+", help="run files, directories of them, sweep files")
    ap.add_argument("--position-tol", type=float, default=0.2, help="m (default 0.2)")
    ap.add_argument("--heading-tol", type=float, default=0.1, help="rad (default 0.1)")
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    a = ap.parse_args(argv)
    for key in ("position_tol", "heading_tol"):
        v = getattr(a, key)
        if not (math.isfinite(v) and v > 0):
            ap.error(f"--{key.replace('_', '-')} must be a positive number, not {v}")
    return a


def number(v):
    return None if v is None or (isinstance(v, float) and not math.isfinite(v)) else v


def main(argv=None):
    a = parse_args(argv)
    rows = []
    for path in expand(a.inputs):
        for label, seed, run in runs_of(path):
            rows += judge(label, seed, run, a.position_tol, a.heading_tol)
    if not rows:
        raise cli.InputError(f"{', '.join(a.inputs)}: no robot with localization: amcl")
    n, k = len(rows), sum(r["success"] for r in rows)
    lo, hi = wilson(k, n)
    summary = {"runs": n, "successes": k, "success_rate": k / n, "wilson95": [lo, hi],
               "completed": sum(r["completed"] for r in rows),
               "localized_at_end": sum(r["localized_at_end"] for r in rows),
               "with_contacts": sum(r["collisions"] > 0 for r in rows),
               "position_tol": a.position_tol, "heading_tol": a.heading_tol}
    if a.json:
        out = {"rows": [{key: number(v) for key, v in r.items()} for r in rows],
               "summary": summary}
        print(json.dumps(out, indent=1, allow_nan=False))
        return 0
    width = max(len(r["file"]) for r in rows)
    print(f"{'file':<{width}}  {'seed':>5}  {'robot':<10} {'finish s':>9} {'pos err m':>10} "
          f"{'head err':>9} {'t_loc s':>8} {'contacts':>8}  verdict")
    for r in rows:
        finish = f"{r['finish_time']:.2f}" if r["completed"] else "-"
        verdict = "success" if r["success"] else ", ".join(
            w for w, bad in (("not completed", not r["completed"]),
                             ("lost at the end", not r["localized_at_end"])) if bad)
        print(f"{r['file']:<{width}}  {r['seed']:>5}  {r['robot']:<10} {finish:>9} "
              f"{r['final_position_error']:>10.3f} {r['final_heading_error']:>9.3f} "
              f"{r['time_to_localize']:>8.2f} {r['collisions']:>8.0f}  {verdict}")
    print(f"success: {k} of {n} = {100 * k / n:.0f} % (95 % Wilson interval "
          f"{100 * lo:.0f}-{100 * hi:.0f} %); completed {summary['completed']}, within "
          f"{a.position_tol:g} m and {a.heading_tol:g} rad at the end "
          f"{summary['localized_at_end']}; runs with a contact {summary['with_contacts']}")
    return 0


if __name__ == "__main__":
    sys.exit(cli.run_cli(main, "localization_success.py"))
