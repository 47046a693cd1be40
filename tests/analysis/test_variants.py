"""variants.py on the real radius (2 seeds) and end-of-path (1 seed) sweeps: the summaries count
what the /runs columns say, counted here again with pandas."""

import math

import numpy as np
import pytest

import formsim
import plot_sweep
import variants


def runs(thesis_dir, name):
    return plot_sweep.runs_in_order(formsim.open(thesis_dir / f"{name}.h5"))


def test_radius_rows_count_waits_and_the_nearest_approach(thesis_dir):
    r = runs(thesis_dir, "radius")
    rows = variants.radius_rows(r)
    starts = list(dict.fromkeys(r[variants.START]))
    radii = list(dict.fromkeys(r[variants.RADIUS]))
    assert [(row["start"], row["radius"]) for row in rows] == [
        (variants.start_label(s), x) for s in starts for x in radii]
    assert {row["start"] for row in rows} == {"P(0,0)", "(-0.4, 1.2)"}
    for row, (start, radius) in zip(rows, [(s, x) for s in starts for x in radii]):
        at = r[(r[variants.START] == start) & (r[variants.RADIUS] == radius)]
        on, off = at[at[variants.SAFETY] == "true"], at[at[variants.SAFETY] == "false"]
        assert row["seeds"] == len(on) == 2
        assert row["waited"] == (on["follower.wait_time_steady"] > variants.WAIT_S).sum()
        assert row["wait_mean"] == pytest.approx(on["follower.wait_time_steady"].mean())
        near = off["follower.min_separation_steady"].dropna()
        assert row["near_median"] == pytest.approx(near.median() if len(near) else math.nan,
                                                   nan_ok=True)
        causes = on[on.cause != ""].cause.value_counts()
        assert row["causes_on"] == ", ".join(f"{c} {n}" for c, n in sorted(causes.items()))
    # The largest radius where at least half the seeds wait, and the radii of near-approaches.
    for start in ("P(0,0)", "(-0.4, 1.2)"):
        mine = [row for row in rows if row["start"] == start]
        waits = [row["radius"] for row in mine if row["waited"] * 2 >= row["seeds"]]
        assert variants.wait_radius(rows, start) == (max(waits) if waits else None)
        assert variants.near_radii(rows, start) == [row["radius"] for row in mine
                                                    if row["near_median"] < variants.NEAR_M]
    table = variants.radius_table(rows)
    assert table.count("\n") == len(rows) + 1
    first = rows[0]
    assert f"| {first['start']} | {first['radius']:.1f} | {first['waited']}/2 |" in table


def test_start_labels():
    assert variants.start_label("[0.0, 0.0, 0.785]") == "P(0,0)"
    assert variants.start_label("[-0.4, 1.2, 0.7853981633974483]") == "(-0.4, 1.2)"


def test_goal_rows_group_by_mode_tolerance_and_head_margin(thesis_dir):
    r = runs(thesis_dir, "headmargin_goal")
    rows = variants.goal_rows(r)
    keys = [variants.GOAL_MODE, variants.GOAL_TOLERANCE, variants.HEAD_MARGIN]
    groups = list(r.groupby(keys, sort=False))
    assert len(rows) == len(groups) == 2 * 2 * 7
    for row, ((mode, tol, h), at) in zip(rows, groups):
        assert (row["mode"], row["tolerance"], row["head_margin"]) == (mode, tol, h)
        ok = at[at.status == "ok"]
        assert row["runs"] == len(at) and row["broken"] == len(at) - len(ok)
        assert row["error"] == pytest.approx(ok["follower.formation_error_mean"].mean()
                                             if len(ok) else math.nan, nan_ok=True)
    summary = variants.goal_summary(rows)
    assert len(summary) == 4
    for line, (mode, tol) in zip(summary, [("end", 0.05), ("end", 0.25), ("wait", 0.05),
                                            ("wait", 0.25)]):
        at = r[(r[variants.GOAL_MODE] == mode) & (r[variants.GOAL_TOLERANCE] == tol)]
        assert line.startswith(f"{mode} {tol:.2f} m: {(at.status != 'ok').sum()}/{len(at)} "
                               "broken")
    assert np.isfinite([row["error"] for row in rows if row["broken"] < row["runs"]]).all()
