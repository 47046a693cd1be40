#!/usr/bin/python3
"""Flip single bytes of a formsim run file and sweep file and count what formsim makes of them.

For every STEP-th byte offset (xor MASK), the damaged copy goes through `formsim info` (run and
sweep file), `formsim export --csv` and `formsim merge` (sweep file). Each outcome is one of
  crash       killed by a signal (SIGSEGV, SIGABRT, ...)
  hang        no answer within --timeout seconds
  exit1       exit code 1 (a failure formsim blames on itself)
  exit2       exit code 2 (bad input, the promised answer to a damaged file)
  same        exit 0 with the same output as the intact file (the flip hit unused bytes)
  differs     exit 0 with other output (the flip hit data that HDF5 does not checksum)
  other       any other exit code
--check makes the exit status 1 when any crash, hang, exit1 or other happened (the ctest).
The files are written by the formsim under test, so "before" and "after" each measure the
files their own version writes; --files-from BIN writes them with another binary instead.

  scripts/corrupt_files.py --formsim build/release/src/cli/formsim --step 7
"""

import argparse
import collections
import concurrent.futures
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUTCOMES = ["crash", "hang", "exit1", "exit2", "same", "differs", "other"]


def run(cmd, timeout, cwd):
    env = dict(os.environ)
    # The child reader's own limit, well inside ours: a hang it catches is exit 2, not a hang.
    env.setdefault("FORMSIM_READ_TIMEOUT", str(max(1.0, timeout / 3)))
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None, b""
    return p.returncode, p.stdout


def make_files(formsim, work):
    run_file = os.path.join(work, "run.h5")
    sweep_file = os.path.join(work, "sweep.h5")
    subprocess.run([formsim, "run", os.path.join(ROOT, "scenarios/eight_single.yaml"),
                    "--set", "duration=1", "-o", run_file], check=True, capture_output=True)
    subprocess.run([formsim, "sweep", os.path.join(ROOT, "experiments/smoke.yaml"),
                    "--set", "duration=1", "-o", sweep_file, "-q"], check=True,
                   capture_output=True)
    return run_file, sweep_file


def commands(formsim, kind, path, out_dir):
    """(name, argv, output file to compare or None) for one damaged file."""
    if kind == "run":
        return [("info", [formsim, "info", path], None)]
    merged = os.path.join(out_dir, "merged.h5")
    return [("info", [formsim, "info", path], None),
            ("export", [formsim, "export", path, "--csv"], None),
            ("merge", [formsim, "merge", path, "-o", merged, "--force"], merged)]


def normalise(text, path):
    return text.replace(path.encode(), b"FILE")


def reference(formsim, kind, path, work):
    out = {}
    for name, argv, merged in commands(formsim, kind, path, work):
        rc, stdout = run(argv, 60, work)
        if rc != 0:
            sys.exit(f"corrupt_files: {' '.join(argv)} fails on the intact file ({rc})")
        if merged:
            rc, stdout = run([formsim, "export", merged, "--csv"], 60, work)
        out[name] = normalise(stdout, path)
    return out


def classify(rc, stdout, expected):
    if rc is None:
        return "hang"
    if rc < 0:
        return "crash"
    if rc == 0:
        return "same" if stdout == expected else "differs"
    return {1: "exit1", 2: "exit2"}.get(rc, "other")


def trial(formsim, kind, data, offset, mask, refs, timeout, work):
    case = tempfile.mkdtemp(dir=work)
    try:
        path = os.path.join(case, f"{kind}.h5")
        damaged = bytearray(data)
        damaged[offset] ^= mask
        with open(path, "wb") as f:
            f.write(damaged)
        results = []
        for name, argv, merged in commands(formsim, kind, path, case):
            rc, stdout = run(argv, timeout, case)
            if rc == 0 and merged:
                rc2, stdout = run([formsim, "export", merged, "--csv"], timeout, case)
                if rc2 != 0:  # formsim wrote a merged file it cannot read back
                    rc, stdout = (rc2 if rc2 is not None else None), b""
            results.append((name, classify(rc, normalise(stdout, path), refs[name])))
        return offset, results
    finally:
        shutil.rmtree(case, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--formsim", required=True, help="the formsim binary under test")
    ap.add_argument("--files-from", help="formsim binary that writes the intact files")
    ap.add_argument("--files", nargs=2, metavar=("RUN", "SWEEP"),
                    help="damage these intact files instead of writing new ones")
    ap.add_argument("--step", type=int, default=7, help="every STEP-th offset (default 7)")
    ap.add_argument("--start", type=int, default=0, help="first offset")
    ap.add_argument("--xor", type=lambda s: int(s, 0), default=0xFF, help="byte mask (0xff)")
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds before a hang")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--check", action="store_true",
                    help="exit 1 on any crash, hang, exit1 or other outcome")
    ap.add_argument("--show", type=int, default=5, help="offsets to list per bad outcome")
    args = ap.parse_args()
    formsim = os.path.abspath(args.formsim)
    writer = os.path.abspath(args.files_from or args.formsim)

    work = tempfile.mkdtemp(prefix="formsim_corrupt_")
    try:
        if args.files:
            files = {}
            for kind, given in zip(["run", "sweep"], args.files):
                files[kind] = os.path.join(work, kind + ".h5")
                shutil.copyfile(given, files[kind])
        else:
            files = dict(zip(["run", "sweep"], make_files(writer, work)))
        bad = False
        for kind, path in files.items():
            with open(path, "rb") as f:
                data = f.read()
            refs = reference(formsim, kind, path, work)
            offsets = range(args.start, len(data), args.step)
            counts = collections.defaultdict(collections.Counter)
            where = collections.defaultdict(list)
            with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
                futures = [pool.submit(trial, formsim, kind, data, o, args.xor, refs,
                                       args.timeout, work) for o in offsets]
                for fut in concurrent.futures.as_completed(futures):
                    offset, results = fut.result()
                    for name, outcome in results:
                        counts[name][outcome] += 1
                        where[(name, outcome)].append(offset)
            print(f"{kind} file: {len(data)} bytes, {len(offsets)} offsets "
                  f"(every {args.step}th from {args.start}, xor {args.xor:#x})")
            print(f"  {'command':8}" + "".join(f"{o:>9}" for o in OUTCOMES))
            for name in [c[0] for c in commands(formsim, kind, path, work)]:
                print(f"  {name:8}" + "".join(f"{counts[name][o]:>9}" for o in OUTCOMES))
            for (name, outcome), offs in sorted(where.items()):
                if outcome in ("crash", "hang", "exit1", "other"):
                    bad = True
                    shown = ", ".join(str(o) for o in sorted(offs)[:args.show])
                    print(f"  {name} {outcome} at offsets {shown}"
                          f"{' ...' if len(offs) > args.show else ''}")
        return 1 if args.check and bad else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
