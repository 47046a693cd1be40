"""The regression comparator (tests/regression/compare.py): tolerances, reports, baseline files."""

import math
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "regression"))
import compare  # noqa: E402

RULES = compare.load_rules()


def test_within_abs_rel_exact_and_nan():
    assert compare.within(1.0, 1.00009, "rel", 1e-4)
    assert not compare.within(1.0, 1.00011, "rel", 1e-4)
    assert compare.within(-0.5, -0.50004, "rel", 1e-4)   # relative to |baseline|
    assert compare.within(0.0, 0.0, "abs", 0)
    assert not compare.within(1.0, 2.0, "abs", 0)
    assert compare.within(0.3, 0.3009, "abs", 0.001)
    assert compare.within(math.nan, math.nan, "rel", 1e-4)
    assert not compare.within(math.nan, 1.0, "abs", 10)
    assert not compare.within(1.0, math.nan, "abs", 10)
    assert compare.within("ok", "ok", "exact", 0)
    assert not compare.within("ok", "broken", "exact", 0)


def test_rules_first_match_amcl_and_families():
    assert compare.rule_for(RULES, "eight_single", "collisions")["name"] == "count"
    assert compare.rule_for(RULES, "eight_offset_amcl", "collisions")["name"] == "amcl_count"
    assert compare.rule_for(RULES, "eight_single", "path_error_max")["name"] == "max"
    assert compare.rule_for(RULES, "eight_single_amcl", "localization_error_max")["name"] == \
        "amcl_loc_max"
    assert compare.rule_for(RULES, "headmargin.seeds2", "status")["kind"] == "exact"
    assert compare.rule_for(RULES, "eight_distance.constant", "distance_error_mean")["name"] == \
        "mean"


def test_every_rule_says_why():
    assert all(r["why"].strip() for r in RULES)


def test_compare_reports_every_violation_and_missing_metric():
    rows = compare.baseline_rows("eight_single", {("solo", "tracking_error_rms"): 0.0018,
                                                  ("solo", "collisions"): 0.0,
                                                  ("solo", "path_error_rms"): 0.177}, RULES)
    actual = {("solo", "tracking_error_rms"): 0.0029, ("solo", "collisions"): 0.0,
              ("solo", "new_metric"): 1.0}
    violations, notes = compare.compare(rows, actual)
    assert [(v["metric"], v["actual"]) for v in violations] == [
        ("path_error_rms", None), ("tracking_error_rms", 0.0029)]
    assert len(notes) == 1 and "new_metric" in notes[0]
    text = compare.format_violations("eight_single", violations)
    assert "tracking_error_rms" in text and "0.0018" in text and "0.0029" in text
    assert "rel 0.0001" in text and "missing" in text


def test_baseline_roundtrip_is_stable_and_sorted(tmp_path):
    metrics = {("run10:follower", "x"): 1.5, ("run2:follower", "x"): 2.0 / 3.0,
               ("run2", "status"): "broken", ("run10", "status"): "ok"}
    rows = compare.baseline_rows("headmargin.seeds2", metrics, RULES)
    assert [r["key"] for r in rows] == ["run2", "run2:follower", "run10", "run10:follower"]
    path = tmp_path / "b.csv"
    compare.write_baseline(path, "headmargin.seeds2", "formsim sweep ...", rows, ["run2: a"])
    first = path.read_text()
    back = compare.read_baseline(path)
    assert [(r["key"], r["metric"], r["baseline"]) for r in back] == [
        ("run2", "status", "broken"), ("run2:follower", "x", pytest.approx(2.0 / 3.0)),
        ("run10", "status", "ok"), ("run10:follower", "x", 1.5)]
    assert compare.compare(back, metrics) == ([], [])
    compare.write_baseline(path, "headmargin.seeds2", "formsim sweep ...",
                           compare.baseline_rows("headmargin.seeds2", metrics, RULES), ["run2: a"])
    assert path.read_text() == first  # byte-identical rewrite: a clean diff
    assert "0.666666666667" in first   # fixed 12-digit formatting


def test_sweep_csv_parsing():
    text = ("index,seed,params/robots.follower.controller.head_margin,"
            "metrics/follower/min_separation,status,message\n"
            "1,2,0.25,0.61,broken,collision\n0,1,0.4,nan,ok,\n")
    metrics, comments = compare.sweep_metrics(text)
    assert metrics[("run1", "status")] == "broken"
    assert metrics[("run1:follower", "min_separation")] == 0.61
    assert math.isnan(metrics[("run0:follower", "min_separation")])
    assert comments[0] == "run1: head_margin=0.25 seed=2"


def test_checked_in_baselines_cover_every_case():
    for case in compare.load_cases():
        rows = compare.read_baseline(os.path.join(compare.HERE, "baselines", f"{case}.csv"))
        assert rows, case


def test_every_baseline_file_belongs_to_a_case():
    # A case renamed or dropped in experiments/thesis.yaml must not leave a stale baseline.
    files = {name[:-len(".csv")] for name in os.listdir(os.path.join(compare.HERE, "baselines"))
             if name.endswith(".csv")}
    assert files == set(compare.load_cases())
