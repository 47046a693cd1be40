"""scripts/thesis_runs.py: experiments/thesis.yaml, the one list of the thesis's runs."""

import os
import subprocess
import sys

import pytest
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import thesis_runs  # noqa: E402

ENTRIES = thesis_runs.load()


def test_the_checked_in_file_is_valid_and_complete():
    runs = [e for e in ENTRIES.values() if e["kind"] == "run"]
    assert len(runs) == 17
    # Every canonical scenario is a regression case at least once. The ones `formsim generate`
    # wrote (their first line is the command) are no thesis runs; a test checks them against it.
    scenarios = {e["scenario"] for e in runs if e.get("regression")}
    # formsim's own scenarios beyond the thesis are regression cases of their own file.
    own = os.path.join(thesis_runs.TOP, "tests", "regression", "formsim_cases.yaml")
    with open(own) as f:
        beyond = {os.path.relpath(os.path.normpath(os.path.join(os.path.dirname(own),
                                                                c["scenario"])), thesis_runs.TOP)
                  for c in yaml.safe_load(f)["cases"]}
    assert not beyond & scenarios, "a thesis scenario in formsim_cases.yaml"
    scenarios |= beyond
    folder = os.path.join(thesis_runs.TOP, "scenarios")
    shipped = {f"scenarios/{n}" for n in os.listdir(folder) if n.endswith(".yaml")
               and not open(os.path.join(folder, n)).readline().startswith("# formsim generate ")}
    assert scenarios == shipped
    # Chaotic cases (the offset follower, every AMCL run) are ensembles (docs/regression.md).
    for entry in ENTRIES.values():
        if entry.get("regression"):
            chaotic = "amcl" in entry["scenario"] or "offset" in entry["scenario"]
            assert (entry["regression"] == "ensemble") == chaotic, entry["id"]


def test_formsim_arguments():
    far = ENTRIES["eight_distance_far.hysteresis"]
    assert thesis_runs.formsim_args(far) == [
        "run", "scenarios/eight_distance_far.yaml",
        "--set", "robots.follower.controller.speed_control=hysteresis",
        "--set", "metrics.steady_after=20"]
    assert thesis_runs.formsim_args(ENTRIES["headmargin"]) == [
        "sweep", "experiments/headmargin.yaml"]
    assert thesis_runs.formsim_args(dict(ENTRIES["eight_single"], seed=7))[-2:] == ["--seed", "7"]


def test_reproduce_lines_skip_regression_only_entries():
    lines = thesis_runs.reproduce_lines(ENTRIES)
    ids = [line[1] for line in lines if line[0] in ("run", "sweep")]
    assert "eight_offset.no_safety" not in ids and "eight_offset.head_margin_0.25" not in ids
    assert ids[0] == "eight_distance.constant" and ids[-1] == "headmargin_goal"
    blocked = next(line for line in lines if line[1] == "eight_offset.blocked")
    assert blocked[2:] == ["run", "scenarios/eight_offset.yaml",
                           "--set", "robots.follower.start=[0.0, -0.4, 0.785]"]
    plots = [line[3] for line in lines if line[0] == "plot" and line[1] == "headmargin"]
    assert plots[0] == "follower/formation_error_mean" and len(plots) == 5


def write(tmp_path, text):
    path = tmp_path / "thesis.yaml"
    path.write_text(text)
    return str(path)


@pytest.mark.parametrize("text, message", [
    ("runs:\n  - {id: a, scenario: scenarios/eight_single.yaml, what: w, thesis: t, colour: 1}\n",
     "unknown field(s) colour"),
    ("runs:\n  - {id: a, scenario: scenarios/nope.yaml, what: w, thesis: t}\n", "does not exist"),
    ("runs:\n  - {id: a, scenario: scenarios/eight_single.yaml, what: w}\n", "'thesis'"),
    ("runs:\n  - {id: a, scenario: scenarios/eight_single.yaml, what: w, thesis: t}\n"
     "  - {id: a, scenario: scenarios/eight_single.yaml, what: w, thesis: t}\n", "duplicate id"),
    ("sweeps:\n  - {id: a, experiment: experiments/headmargin.yaml, what: w, thesis: t,"
     " regression: ensemble}\n", "a sweep cannot be a regression case"),
    ("runs:\n  - {id: a, scenario: scenarios/eight_single.yaml, what: w, thesis: t,"
     " regression: loose}\n", "regression must be one of"),
    ("runs:\n  - {id: a, scenario: scenarios/eight_single.yaml, what: w, thesis: t,"
     " set: [nokey]}\n", "KEY=VALUE"),
])
def test_bad_files_name_the_entry_and_field(tmp_path, text, message):
    with pytest.raises(thesis_runs.ThesisError, match="'a(_amcl)?'"):
        thesis_runs.load(write(tmp_path, text))
    with pytest.raises(thesis_runs.ThesisError) as info:
        thesis_runs.load(write(tmp_path, text))
    assert message in str(info.value)


def test_cli_prints_tab_separated_plan_and_clean_errors(tmp_path):
    script = os.path.join(SCRIPTS, "thesis_runs.py")
    proc = subprocess.run(["/usr/bin/python3", script, "ids", "--regression"],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and "eight_offset.no_safety" in proc.stdout.split()
    assert "eight_offset.blocked" not in proc.stdout.split()
    bad = write(tmp_path, "runs:\n  - {id: a}\n")
    proc = subprocess.run(["/usr/bin/python3", script, "--file", bad, "reproduce"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "thesis_runs.py: error:" in proc.stderr
    assert "Traceback" not in proc.stderr
