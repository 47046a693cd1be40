#!/usr/bin/python3
"""Run formsim's regression cases and compare their metrics with the checked-in baselines.

usage: compare.py --formsim BIN [--case ID]... [--set KEY=VALUE]... [--update] [--list]
                  [--baselines DIR] [--jobs N]

Every regression case of experiments/thesis.yaml (a scenario with overrides, or a sweep: the
entries with a `regression:` tolerance family) is run fresh; its metrics are
compared with baselines/<id>.csv under the tolerances written there (which --update takes from
tolerances.yaml). Exit status: 0 all within tolerance, 1 a violation (each one is printed with
metric, baseline, actual and tolerance), 2 bad usage or formsim failed to run.

--set adds overrides to run cases (e.g. a deliberately worse controller, as the bite test does);
--update rewrites the baselines of the selected cases (all by default) instead of comparing.
The policy and the choice of tolerances: docs/regression.md.
"""

import argparse
import csv
import fnmatch
import io
import json
import math
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import thesis_runs  # noqa: E402
HEADER = ["key", "metric", "baseline", "tol_kind", "tol", "why"]


class RegressionError(Exception):
    """Bad input or a formsim run that failed: exit status 2."""


# ---------------------------------------------------------------------------------------------
# Cases and tolerance rules


def load_cases(path=thesis_runs.THESIS):
    """Case id -> thesis entry (kind='run'|'sweep', ...) of every regression case, in file order."""
    try:
        return thesis_runs.regression_cases(thesis_runs.load(path))
    except thesis_runs.ThesisError as exc:
        raise RegressionError(str(exc)) from exc


def load_rules(path=os.path.join(HERE, "tolerances.yaml")):
    with open(path) as f:
        rules = yaml.safe_load(f)["rules"]
    for rule in rules:
        if rule["kind"] not in ("abs", "rel", "exact"):
            raise RegressionError(f"{path}: rule '{rule['name']}': kind must be abs|rel|exact")
    return rules


def rule_for(rules, case_id, metric):
    """The first rule whose case and metric globs match."""
    for rule in rules:
        if fnmatch.fnmatchcase(case_id, rule["case"]) and fnmatch.fnmatchcase(metric, rule["metric"]):
            return rule
    raise RegressionError(f"no tolerance rule matches case '{case_id}' metric '{metric}'")


# ---------------------------------------------------------------------------------------------
# Values, formatting and the comparison itself (pure functions, tested in tests/analysis)


def fmt_value(value):
    """Fixed, diff-friendly text of a value: 12 significant digits, 'nan', or the string."""
    if isinstance(value, str):
        return value
    if value is None or math.isnan(value):
        return "nan"
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.12g}"


def parse_value(text):
    try:
        return float(text)
    except ValueError:
        return text


def within(baseline, actual, kind, tol):
    """Whether ACTUAL is within tolerance of BASELINE (NaN only matches NaN)."""
    if kind == "exact" or isinstance(baseline, str) or isinstance(actual, str):
        return fmt_value(baseline) == fmt_value(actual)
    if math.isnan(baseline) or math.isnan(actual):
        return math.isnan(baseline) and math.isnan(actual)
    # Baselines are stored to 12 digits; allow that rounding on top of the tolerance.
    slack = 1e-11 * abs(baseline)
    limit = tol * abs(baseline) if kind == "rel" else tol
    return abs(actual - baseline) <= limit + slack


def baseline_rows(case_id, metrics, rules):
    """Baseline rows for metrics {(key, metric): value}, sorted by key then metric."""
    rows = []
    for (key, metric) in sorted(metrics, key=_row_order):
        rule = rule_for(rules, case_id, metric)
        rows.append(dict(key=key, metric=metric, baseline=metrics[(key, metric)],
                         tol_kind=rule["kind"], tol=float(rule["tol"]), why=rule["why"]))
    return rows


def _row_order(item):
    """Sort key of a (key, metric) pair: sweep rows runN[:robot] by N as a number, then names."""
    key, metric = item
    run, _, robot = key.partition(":")
    if run.startswith("run") and run[3:].isdigit():
        return (0, int(run[3:]), robot, metric)
    return (1, 0, key, metric)


def compare(rows, actual):
    """Violations of ACTUAL {(key, metric): value} against baseline ROWS, and notes.

    A violation is a dict with key, metric, baseline, actual, tol_kind, tol, why; a metric
    missing from the run is a violation (actual None), a metric not in the baseline a note.
    """
    violations, seen = [], set()
    for row in rows:
        item = (row["key"], row["metric"])
        seen.add(item)
        value = actual.get(item)
        if value is None or not within(row["baseline"], value, row["tol_kind"], row["tol"]):
            violations.append(dict(row, actual=value))
    notes = [f"new metric {k}/{m} = {fmt_value(v)} (not in the baseline; --update adds it)"
             for (k, m), v in sorted(actual.items(), key=lambda kv: _row_order(kv[0]))
             if (k, m) not in seen]
    return violations, notes


def format_violations(case_id, violations):
    lines = [f"{case_id}: {len(violations)} metric(s) outside tolerance:",
             f"  {'key':<16} {'metric':<32} {'baseline':>16} {'actual':>16} {'diff':>12}  tolerance"]
    for v in violations:
        if v["actual"] is None:
            actual, diff = "missing", ""
        elif isinstance(v["baseline"], str) or isinstance(v["actual"], str):
            actual, diff = fmt_value(v["actual"]), ""
        else:
            actual = fmt_value(v["actual"])
            d = v["actual"] - v["baseline"]
            diff = f"{d:+.3g}"
            if v["tol_kind"] == "rel" and v["baseline"]:
                diff += f" ({d / abs(v['baseline']):+.1e} rel)"
        tol = "exact" if v["tol_kind"] == "exact" else f"{v['tol_kind']} {fmt_value(v['tol'])}"
        lines.append(f"  {v['key']:<16} {v['metric']:<32} {fmt_value(v['baseline']):>16} "
                     f"{actual:>16} {diff:>12}  {tol}  ({v['why']})")
    return "\n".join(lines)


def write_baseline(path, case_id, command, rows, comments=()):
    out = io.StringIO()
    out.write(f"# formsim regression baseline of case {case_id} (experiments/thesis.yaml).\n")
    out.write("# Generated by tests/regression/update_baselines.sh; review the diff, do not edit.\n")
    out.write("# Tolerances from tests/regression/tolerances.yaml; policy: docs/regression.md.\n")
    out.write(f"# command: {command}\n")
    for line in comments:
        out.write(f"# {line}\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(HEADER)
    for r in rows:
        writer.writerow([r["key"], r["metric"], fmt_value(r["baseline"]), r["tol_kind"],
                         fmt_value(r["tol"]), r["why"]])
    with open(path, "w") as f:
        f.write(out.getvalue())


def read_baseline(path):
    if not os.path.exists(path):
        raise RegressionError(f"{path}: no baseline; create it with update_baselines.sh")
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    reader = csv.DictReader(lines)
    if reader.fieldnames != HEADER:
        raise RegressionError(f"{path}: header {reader.fieldnames}, expected {HEADER}")
    rows = []
    for r in reader:
        rows.append(dict(key=r["key"], metric=r["metric"], baseline=parse_value(r["baseline"]),
                         tol_kind=r["tol_kind"], tol=float(r["tol"]), why=r["why"]))
    return rows


# ---------------------------------------------------------------------------------------------
# Running formsim


def _run(cmd):
    proc = subprocess.run(cmd, cwd=TOP, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RegressionError(f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stderr}")
    return proc.stdout


def run_case(formsim, case, extra_sets, jobs, tmp):
    """Run a case; return ({(key, metric): value}, command text, comment lines)."""
    sets = list(case["set"]) + list(extra_sets)
    set_args = [a for s in sets for a in ("--set", s)]
    if case["kind"] == "run":
        out = os.path.join(tmp, "run.h5")
        set_args += ["--seed", str(case["seed"])] if "seed" in case else []
        cmd = [formsim, "run", case["scenario"], "-o", out, "--force", "--json"] + set_args
        stdout = _run(cmd)
        metrics = {}
        for robot, values in json.loads(stdout).items():
            for name, value in values.items():
                metrics[(robot, name)] = float("nan") if value is None else float(value)
        shown = ["formsim", "run", case["scenario"], "-o", "RUN.h5", "--json"] + set_args
        return metrics, " ".join(shown), []
    out = os.path.join(tmp, "sweep.h5")
    seeds = ["--seeds", str(case["seeds"])] if "seeds" in case else []
    cmd = ([formsim, "sweep", case["experiment"], "-o", out, "--force", "-q", "-j", str(jobs)]
           + seeds + set_args)
    _run(cmd)
    text = _run([formsim, "export", out, "--csv", "--omit", "wall_time"])
    metrics, comments = sweep_metrics(text)
    shown = ["formsim", "sweep", case["experiment"], "-o", "SWEEP.h5"] + seeds + set_args
    return metrics, " ".join(shown), comments


def sweep_metrics(csv_text):
    """{(runN[:robot], metric): value} and one comment line per run from `formsim export`."""
    metrics, comments = {}, []
    for row in csv.DictReader(io.StringIO(csv_text)):
        run = f"run{int(row['index'])}"
        params = " ".join(f"{k.rsplit('.', 1)[-1]}={v}" for k, v in row.items()
                          if k.startswith("params/"))
        comments.append(f"{run}: {params} seed={row['seed']}")
        metrics[(run, "status")] = row["status"]
        for column, value in row.items():
            if column.startswith("metrics/"):
                robot, name = column[len("metrics/"):].split("/", 1)
                metrics[(f"{run}:{robot}", name)] = float(value)
    return metrics, comments


# ---------------------------------------------------------------------------------------------


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="compare.py", description=__doc__.split("\n")[1])
    parser.add_argument("--formsim", help="the formsim binary")
    parser.add_argument("--case", action="append", default=[], metavar="ID",
                        help="only this case (repeatable; default: all)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="extra override for the cases (repeatable)")
    parser.add_argument("--update", action="store_true", help="rewrite the baselines")
    parser.add_argument("--list", action="store_true", help="print the case ids and exit")
    parser.add_argument("--baselines", default=os.path.join(HERE, "baselines"), metavar="DIR")
    parser.add_argument("-j", "--jobs", type=int, default=2, help="sweep worker threads")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    cases = load_cases()
    if args.list:
        print("\n".join(cases))
        return 0
    if not args.formsim:
        raise RegressionError("--formsim BIN is required")
    unknown = [c for c in args.case if c not in cases]
    if unknown:
        raise RegressionError(f"unknown case(s) {', '.join(unknown)}; valid: {', '.join(cases)}")
    if args.update and args.set:
        raise RegressionError("--update with --set would bake the overrides into the baseline")
    rules = load_rules()
    formsim = os.path.abspath(args.formsim)
    failed = 0
    for case_id in args.case or list(cases):
        path = os.path.join(args.baselines, f"{case_id}.csv")
        with tempfile.TemporaryDirectory(prefix="formsim-regression-") as tmp:
            actual, command, comments = run_case(formsim, cases[case_id], args.set, args.jobs, tmp)
        if args.update:
            os.makedirs(args.baselines, exist_ok=True)
            write_baseline(path, case_id, command, baseline_rows(case_id, actual, rules), comments)
            print(f"{case_id}: wrote {os.path.relpath(path, TOP)} ({len(actual)} values)")
            continue
        violations, notes = compare(read_baseline(path), actual)
        for note in notes:
            print(f"{case_id}: note: {note}")
        if violations:
            failed += 1
            print(format_violations(case_id, violations))
        else:
            print(f"{case_id}: {len(actual)} values within tolerance")
    if failed:
        print(f"regression: {failed} case(s) failed; after a deliberate change rewrite the "
              f"baselines with tests/regression/update_baselines.sh and review the diff")
    return 1 if failed else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RegressionError as exc:
        print(f"compare.py: error: {exc}", file=sys.stderr)
        sys.exit(2)
