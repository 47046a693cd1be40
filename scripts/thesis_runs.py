#!/usr/bin/python3
"""Read experiments/thesis.yaml, the one list of the thesis's runs.

usage: thesis_runs.py [--file THESIS.yaml] reproduce | ids [--regression] | show

`reproduce` prints what scripts/reproduce.sh runs, one tab-separated line each:
    run <id> <formsim run arguments...>
    sweep <id> <formsim sweep arguments...>
    plot <id> <x parameter> <y metric>
(formsim arguments without -o; paths are relative to the top of the checkout). `ids` prints the
ids (only the regression cases with --regression); `show` prints id, thesis reference and what.

analysis/report.py and tests/regression/compare.py import this module (load()).
"""

import argparse
import fnmatch
import os
import sys

import yaml

TOP = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
THESIS = os.path.join(TOP, "experiments", "thesis.yaml")
FAMILIES = ("closed_loop", "amcl")
# tests/regression/tolerances.yaml selects the AMCL rules by this glob on the case id.
AMCL_GLOB = "*amcl*"
FIELDS = {
    "run": {"id", "scenario", "set", "seed", "what", "thesis", "reproduce", "regression"},
    "sweep": {"id", "experiment", "set", "seeds", "what", "thesis", "reproduce", "regression",
              "plots"},
}


class ThesisError(Exception):
    """experiments/thesis.yaml is malformed."""


def _check(entry, kind, path):
    where = f"{path}: {kind} '{entry.get('id', '?')}'"
    unknown = set(entry) - FIELDS[kind]
    if unknown:
        raise ThesisError(f"{where}: unknown field(s) {', '.join(sorted(unknown))}; "
                          f"valid: {', '.join(sorted(FIELDS[kind]))}")
    source = "scenario" if kind == "run" else "experiment"
    for field in ("id", source, "what", "thesis"):
        if not isinstance(entry.get(field), str) or not entry[field].strip():
            raise ThesisError(f"{where}: '{field}' must be a non-empty string")
    if not os.path.exists(os.path.join(TOP, entry[source])):
        raise ThesisError(f"{where}: {source} {entry[source]} does not exist")
    if not all(isinstance(s, str) and "=" in s for s in entry.get("set") or []):
        raise ThesisError(f"{where}: 'set' must be a list of KEY=VALUE strings")
    family = entry.get("regression")
    if family is not None:
        if family not in FAMILIES:
            raise ThesisError(f"{where}: regression must be one of {', '.join(FAMILIES)}")
        if (family == "amcl") != fnmatch.fnmatchcase(entry["id"], AMCL_GLOB):
            raise ThesisError(f"{where}: tolerances.yaml picks the AMCL rules by the id glob "
                              f"{AMCL_GLOB}, so the id of a case of family '{family}' must "
                              f"{'' if family == 'amcl' else 'not '}contain 'amcl'")
    if not isinstance(entry.get("reproduce", True), bool):
        raise ThesisError(f"{where}: 'reproduce' must be true or false")


def load(path=THESIS):
    """Entry id -> dict(kind='run'|'sweep', id, scenario|experiment, set, ..., reproduce), in
    file order; every field checked."""
    with open(path) as f:
        doc = yaml.safe_load(f)
    entries = {}
    for kind in ("run", "sweep"):
        for entry in doc.get(f"{kind}s") or []:
            _check(entry, kind, path)
            if entry["id"] in entries:
                raise ThesisError(f"{path}: duplicate id '{entry['id']}'")
            entries[entry["id"]] = dict(entry, kind=kind, set=list(entry.get("set") or []),
                                        reproduce=entry.get("reproduce", True))
    return entries


def formsim_args(entry):
    """The formsim arguments of an entry, without the output file."""
    sets = [a for s in entry["set"] for a in ("--set", s)]
    if entry["kind"] == "run":
        seed = ["--seed", str(entry["seed"])] if "seed" in entry else []
        return ["run", entry["scenario"]] + sets + seed
    seeds = ["--seeds", str(entry["seeds"])] if "seeds" in entry else []
    return ["sweep", entry["experiment"]] + seeds + sets


def regression_cases(entries):
    return {k: e for k, e in entries.items() if e.get("regression")}


def reproduce_lines(entries):
    lines = []
    for entry in entries.values():
        if not entry["reproduce"]:
            continue
        lines.append([entry["kind"], entry["id"]] + formsim_args(entry))
        plots = entry.get("plots") or {}
        lines += [["plot", entry["id"], plots["x"], y] for y in plots.get("y") or []]
    for line in lines:
        if any("\t" in field or "\n" in field or not field for field in line):
            raise ThesisError(f"{line[1]}: a field is empty or holds a tab or newline")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(prog="thesis_runs.py", description=__doc__.split("\n")[1])
    parser.add_argument("--file", default=THESIS)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("reproduce")
    ids = sub.add_parser("ids")
    ids.add_argument("--regression", action="store_true")
    sub.add_parser("show")
    args = parser.parse_args(argv)
    entries = load(args.file)
    if args.command == "reproduce":
        print("\n".join("\t".join(line) for line in reproduce_lines(entries)))
    elif args.command == "ids":
        print("\n".join(regression_cases(entries) if args.regression else entries))
    else:
        for entry in entries.values():
            print(f"{entry['id']}\t{entry['thesis']}\t{entry['what']}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (ThesisError, OSError, yaml.YAMLError) as exc:
        print(f"thesis_runs.py: error: {exc}", file=sys.stderr)
        sys.exit(2)
