#!/usr/bin/python3
"""Make every write, sync and rename of a formsim command fail in turn and count the outcomes.

Each command is first run once under tests/support/fault_shim.c (LD_PRELOAD) to count its calls
N; then for every k in 1..N (every STEP-th with --step) it runs again with the k-th call failing
with each errno. Outcomes:
  nothing      exit 1, formsim's error line, no file at the output path and no temporary left
  whole        exit 1, and at the output path the complete file (the fault hit the folder's
               sync after the rename: the file is there, only its durability is in doubt)
  resumed      (sweeps) the same, and `--resume` without the fault gives the /runs of an
               undisturbed sweep (export --csv --omit wall_time compared)
  unnoticed    exit 0 with the complete output: the call that failed was not the output's
               (none is left since formsim view stopped writing a temporary scenario file)
  bad          anything else: a signal, exit 0 or another code, a torn or differing file, a
               temporary left behind, a resume that differs or fails
--check makes the exit status 1 when any attempt was bad. Prints the table of docs/testing.md
("Faults"). Not a ctest: CI's Release run includes the slow tests, and this takes about 25
minutes on the 2-core VM; tests/batch/faults_test.cpp runs a sample of the same points.

  scripts/inject_faults.py --formsim build/release/src/cli/formsim \
      --shim build/release/tests/batch/libformsim_fault_shim.so --work /tmp/faults
"""

import argparse
import concurrent.futures
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SMOKE = os.path.join(ROOT, "experiments", "smoke.yaml")
SINGLE = os.path.join(ROOT, "scenarios", "eight_single.yaml")


def run(cmd, env=None, cwd=None):
    full = dict(os.environ)
    full.update(env or {})
    p = subprocess.run(cmd, capture_output=True, env=full, cwd=cwd, timeout=300)
    return p.returncode, (p.stdout + p.stderr).decode(errors="replace")


class Case:
    """One command line with OUT standing for its output folder."""

    def __init__(self, name, args, output, sweep=False):
        self.name, self.args, self.output, self.sweep = name, args, output, sweep

    def cmd(self, formsim, out):
        return [formsim] + [a.replace("OUT", out) for a in self.args]


def cases(inputs):
    return [
        Case("run", ["run", SINGLE, "-o", "OUT/r.h5"], "r.h5"),
        Case("sweep", ["sweep", SMOKE, "-o", "OUT/s.h5", "-q", "-j", "1"], "s.h5", sweep=True),
        Case("sweep --series", ["sweep", SMOKE, "-o", "OUT/s.h5", "-q", "-j", "1", "--series"],
             "s.h5", sweep=True),
        Case("merge", ["merge", inputs["sweep"], "-o", "OUT/m.h5"], "m.h5"),
        Case("export", ["export", inputs["sweep"], "--csv", "-o", "OUT/e.csv"], "e.csv"),
        Case("view (run)", ["view", inputs["run"], "-o", "OUT/v.html"], "v.html"),
        Case("view (sweep)", ["view", inputs["sweep"], "-o", "OUT/v.html"], "v.html"),
    ]


def csv_of(formsim, sweep_file):
    code, text = run([formsim, "export", sweep_file, "--csv", "--omit", "wall_time"])
    return text if code == 0 else None


def same_file(formsim, case, got, want):
    """True when `got` is the complete output `want` is (HDF5: same content, others: bytes)."""
    if case.output.endswith(".h5"):
        code, _ = run([formsim, "info", got])
        if code != 0:
            return False
        if case.sweep or case.name == "merge":
            return csv_of(formsim, got) == csv_of(formsim, want)
        return True
    with open(got, "rb") as a, open(want, "rb") as b:
        return a.read() == b.read()


def attempt(args, case, k, error, reference):
    out = os.path.join(args.work, "%s.%s.%d" % (case.name.replace(" ", "_"), error, k))
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    env = {"LD_PRELOAD": args.shim, "FORMSIM_FAULT_AT": str(k), "FORMSIM_FAULT_ERRNO": error,
           "ASAN_OPTIONS": "verify_asan_link_order=0"}
    code, text = run(case.cmd(args.formsim, out), env)
    path = os.path.join(out, case.output)
    outcome = "nothing"
    if code == 0 and not case.sweep and os.path.exists(path):
        outcome = "unnoticed" if same_file(args.formsim, case, path, reference) else "bad"
    elif code != 1 or "formsim: error: " not in text:
        outcome = "bad"
    elif os.path.exists(path) and case.sweep:
        # A checkpoint: valid, with the runs done so far (the resume below must complete it).
        outcome = "nothing" if run([args.formsim, "info", path])[0] == 0 else "bad"
    elif os.path.exists(path):
        outcome = "whole" if same_file(args.formsim, case, path, reference) else "bad"
    left = [n for n in os.listdir(out) if n != case.output]
    if case.sweep:
        # Only the sweep's own files may remain: its journal and series parts, for --resume.
        left = [n for n in left if not n.startswith(case.output + ".journal")
                and not n.startswith(case.output + ".series.d")]
    if left:
        outcome = "bad"
    if case.sweep and outcome != "bad":
        rcode, rtext = run(case.cmd(args.formsim, out) + ["--resume"])
        same = rcode == 0 and csv_of(args.formsim, path) == csv_of(args.formsim, reference)
        outcome = "resumed" if same else "bad"
        text += rtext
    if outcome != "bad":
        shutil.rmtree(out, ignore_errors=True)
    return outcome, "%s %s k=%d: exit %d: %s" % (case.name, error, k, code, text.strip()[-300:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--formsim", required=True)
    ap.add_argument("--shim", required=True)
    ap.add_argument("--work", required=True, help="a scratch folder (emptied)")
    ap.add_argument("--step", type=int, default=1, help="try every STEP-th call")
    ap.add_argument("--errors", nargs="+", default=["EIO", "EACCES"])
    ap.add_argument("--only", nargs="*", help="case names to run (default: all)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    args.formsim, args.shim = os.path.abspath(args.formsim), os.path.abspath(args.shim)
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)

    inputs = {"sweep": os.path.join(args.work, "in_s.h5"), "run": os.path.join(args.work, "in_r.h5")}
    assert run([args.formsim, "sweep", SMOKE, "-o", inputs["sweep"], "-q", "--series"])[0] == 0
    assert run([args.formsim, "run", SINGLE, "-o", inputs["run"]])[0] == 0

    rows, bad = [], []
    for case in cases(inputs):
        if args.only and case.name not in args.only:
            continue
        # The reference output, written at the same path the attempts use, and the call count.
        ref_dir = os.path.join(args.work, "ref")
        shutil.rmtree(ref_dir, ignore_errors=True)
        os.makedirs(ref_dir)
        count_file = os.path.join(args.work, "calls")
        code, text = run(case.cmd(args.formsim, ref_dir),
                         {"LD_PRELOAD": args.shim, "FORMSIM_FAULT_COUNT": count_file,
                          "ASAN_OPTIONS": "verify_asan_link_order=0"})
        assert code == 0, text
        calls = int(open(count_file).read())
        reference = os.path.join(args.work, "ref_" + case.output)
        shutil.move(os.path.join(ref_dir, case.output), reference)
        for error in args.errors:
            ks = list(range(1, calls + 1, args.step))
            if ks[-1] != calls:
                ks.append(calls)
            tally = {"nothing": 0, "whole": 0, "resumed": 0, "unnoticed": 0, "bad": 0}
            with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
                for outcome, line in pool.map(lambda k: attempt(args, case, k, error, reference),
                                              ks):
                    tally[outcome] += 1
                    if outcome == "bad":
                        bad.append(line)
            rows.append((case.name, error, calls, len(ks), tally))
            print("%-14s %-6s %5d calls, %5d tried: %s" % (case.name, error, calls, len(ks),
                                                           tally), file=sys.stderr, flush=True)

    print("| command | error | calls | tried | exit 1, nothing | exit 1, whole file | resumed "
          "identical | exit 0, unnoticed | bad |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for name, error, calls, tried, t in rows:
        print("| `%s` | %s | %d | %d | %d | %d | %d | %d | %d |" % (
            name, error, calls, tried, t["nothing"], t["whole"], t["resumed"], t["unnoticed"],
            t["bad"]))
    for line in bad[:20]:
        print("bad: " + line, file=sys.stderr)
    return 1 if args.check and bad else 0


if __name__ == "__main__":
    sys.exit(main())
