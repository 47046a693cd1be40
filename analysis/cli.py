"""What every analysis script shares on the command line: the formsim package (the only reader
of formsim's files here), the one-line error exit, and the provenance line of figure titles.

The scripts are run as `/usr/bin/python3 analysis/<script>.py`. They find `import formsim` where
`scripts/build.sh` installed it (FORMSIM_PREFIX, default /usr/local) or, in the tests and CI,
in a build tree named by PYTHONPATH (`PYTHONPATH=build/release/python`). Without it a script
says so in one line and exits 2 instead of printing a traceback.
"""

import os
import sys

PROG = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "analysis"

try:
    import formsim
except ImportError as exc:
    print(f"{PROG}: error: cannot import the formsim Python package ({exc}); build and install "
          "it with scripts/build.sh release (into FORMSIM_PREFIX, default /usr/local), or run "
          "with PYTHONPATH=<build tree>/python, e.g. PYTHONPATH=build/release/python",
          file=sys.stderr)
    sys.exit(2)

STATUS_OK = "ok"


class InputError(Exception):
    """A script's input is unusable (a file of the other kind, an unknown column, a layout the
    figures cannot take); the message names the file or the option."""


def open_run(path):
    """formsim.open(PATH) for a run file; InputError for a sweep file."""
    f = formsim.open(path)
    if not isinstance(f, formsim.RunFile):
        raise InputError(f"{path}: a sweep file, expected a run file (formsim run -o)")
    return f


def open_sweep(path):
    """formsim.open(PATH) for a sweep file; InputError for a run file."""
    f = formsim.open(path)
    if not isinstance(f, formsim.SweepFile):
        raise InputError(f"{path}: a run file, expected a sweep file (formsim sweep -o)")
    return f


def provenance(f):
    """One-line origin of a run or sweep file for figure titles: scenario or experiment, seed,
    revision."""
    if isinstance(f, formsim.SweepFile):
        parts = [os.path.basename(f.experiment_file) or "?"]
    else:
        parts = [f.scenario_name or "?"]
        if f.seed is not None:
            parts.append(f"seed {f.seed}")
    parts.append(f"rev {f.git_revision or 'unknown'}")
    return ", ".join(parts)


def run_cli(main, prog):
    """Run main(); a file formsim cannot read (formsim.FileError, naming it) or an InputError
    becomes a one-line message and exit status 2, an output that cannot be written (a figure,
    report.md) one and exit status 1."""
    try:
        return main()
    except (formsim.FileError, InputError) as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"{prog}: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
