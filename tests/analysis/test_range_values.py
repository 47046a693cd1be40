"""A swept range stores the numbers written in the experiment file (docs/batch.md, "Ranges").

Runs the real formsim binary on a tiny sweep (tests/data/experiments/decimal_range.yaml:
head_margin 0.40 down by -0.05, 1 simulated second per run) and selects head_margin == 0.35 in
formsim.open(...).runs as a user would in pandas.
"""

import formsim
from conftest import TOP, formsim_cli

EXPERIMENT = f"{TOP}/tests/data/experiments/decimal_range.yaml"
KEY = "robots.follower.controller.head_margin"


def test_selecting_the_written_value_finds_its_rows(tmp_path):
    out = tmp_path / "decimal.h5"
    formsim_cli("sweep", EXPERIMENT, "-o", out, "-q")
    runs = formsim.open(out).runs
    assert runs[KEY].dtype == "float64"
    assert sorted(runs[runs[KEY] == 0.35].seed.tolist()) == [1, 2]
    # Every stored value is the double of its decimal literal.
    assert sorted(set(runs[KEY].tolist())) == [0.3, 0.35, 0.4]
    assert 0.35000000000000003 not in runs[KEY].tolist()
