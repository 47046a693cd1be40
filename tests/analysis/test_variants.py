"""variants.py: the radius and end-of-path summaries count what the /runs columns say."""

import numpy as np
import pytest

import formsim_h5
import variants


def sweep(params, metrics, status, cause):
    n = len(status)
    return formsim_h5.Sweep(path="x.h5", attrs={}, index=np.arange(n), seed=np.ones(n),
                            status=np.array(status), message=np.array([""] * n),
                            params={k: np.array(v) for k, v in params.items()},
                            metrics={k: np.array(v, dtype=float) for k, v in metrics.items()},
                            cause=np.array(cause))


def radius_sweep():
    # Two radii x safety on/off x two seeds, from P(0,0); waits only at R = 1.0 with safety on.
    start = ["[0.0, 0.0, 0.785]"] * 8
    radius = [1.0] * 4 + [1.5] * 4
    safety = ["true", "true", "false", "false"] * 2
    wait = [1.2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]   # one of two seeds waited at R = 1.0
    near = [0.4, 0.5, 0.06, 0.08, 0.6, 0.6, 0.62, float("nan")]
    status = ["broken", "ok", "ok", "broken", "ok", "ok", "ok", "ok"]
    cause = ["stalled_at_track_end", "", "", "lost_formation", "", "", "", ""]
    return sweep({variants.START: start, variants.RADIUS: radius, variants.SAFETY: safety},
                 {"follower/wait_time_steady": wait, "follower/min_separation_steady": near},
                 status, cause)


def test_radius_rows_count_waits_and_the_nearest_approach():
    rows = variants.radius_rows(radius_sweep())
    assert [(r["start"], r["radius"]) for r in rows] == [("P(0,0)", 1.0), ("P(0,0)", 1.5)]
    assert rows[0]["waited"] == 1 and rows[0]["seeds"] == 2
    assert rows[0]["wait_mean"] == pytest.approx(0.6)
    assert rows[0]["near_median"] == pytest.approx(0.07) and rows[0]["near_min"] == 0.06
    assert rows[1]["near_median"] == pytest.approx(0.62)   # the NaN (never formed) is left out
    assert rows[0]["causes_on"] == "stalled_at_track_end 1"
    assert rows[0]["causes_off"] == "lost_formation 1"
    assert variants.wait_radius(rows, "P(0,0)") == 1.0
    assert variants.near_radii(rows, "P(0,0)") == [1.0]
    assert "| P(0,0) | 1.0 | 1/2 | 0.60 | 0.070 / 0.060 |" in variants.radius_table(rows)


def test_start_labels():
    assert variants.start_label("[0.0, 0.0, 0.785]") == "P(0,0)"
    assert variants.start_label("[-0.4, 1.2, 0.7853981633974483]") == "(-0.4, 1.2)"


def test_goal_rows_group_by_mode_tolerance_and_head_margin():
    s = sweep({variants.GOAL_MODE: ["end", "end", "wait", "wait"],
               variants.GOAL_TOLERANCE: [0.25] * 4,
               variants.HEAD_MARGIN: [0.4, 0.1, 0.4, 0.1]},
              {"follower/formation_error_mean": [2.0, 2.1, 0.55, 0.58],
               "follower/time_to_formation": [float("nan"), float("nan"), 2.8, 1.9]},
              ["broken", "broken", "ok", "ok"],
              ["stalled_at_track_end", "stalled_at_track_end", "", ""])
    rows = variants.goal_rows(s)
    assert [(r["mode"], r["head_margin"], r["broken"]) for r in rows] == [
        ("end", 0.4, 1), ("end", 0.1, 1), ("wait", 0.4, 0), ("wait", 0.1, 0)]
    assert rows[2]["error"] == pytest.approx(0.55) and np.isnan(rows[0]["error"])
    summary = variants.goal_summary(rows)
    assert summary[0] == "end 0.25 m: 2/2 broken"
    assert summary[1] == "wait 0.25 m: 0/2 broken; ok-run error by headMargin: 0.40 0.550, 0.10 0.580"
