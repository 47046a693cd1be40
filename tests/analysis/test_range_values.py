"""A swept range stores the numbers written in the experiment file (docs/batch.md, "Ranges").

Runs the real formsim binary on a tiny sweep (tests/data/experiments/decimal_range.yaml:
head_margin 0.40 down by -0.05, 1 simulated second per run) and selects head_margin == 0.35 as
a user would in numpy or pandas. Skipped when no built binary is found (set FORMSIM to one).
"""

import os
import subprocess

import h5py
import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
FORMSIM = os.environ.get("FORMSIM", os.path.join(TOP, "build", "release", "src", "cli", "formsim"))
EXPERIMENT = os.path.join(TOP, "tests", "data", "experiments", "decimal_range.yaml")
KEY = "params/robots.follower.controller.head_margin"


@pytest.mark.skipif(not os.access(FORMSIM, os.X_OK), reason=f"no formsim binary at {FORMSIM}")
def test_selecting_the_written_value_finds_its_rows(tmp_path):
    out = tmp_path / "decimal.h5"
    subprocess.run([FORMSIM, "sweep", EXPERIMENT, "-o", str(out), "-q"], check=True)
    with h5py.File(out, "r") as f:
        runs = f["runs"]
        head_margin = runs[KEY][:]
        seeds = runs["seed"][:]
    assert head_margin.dtype == np.float64
    assert sorted(seeds[head_margin == 0.35].tolist()) == [1, 2]
    # Every stored value is the double of its decimal literal.
    assert sorted(set(head_margin.tolist())) == [0.3, 0.35, 0.4]
    assert 0.35000000000000003 not in head_margin.tolist()
