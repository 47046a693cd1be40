"""Summaries of the thesis-variant sweeps for report.md (issue 10): where the offset follower's
wait at the 300 deg curve and its near-approach without the safety check appear over the Eight's
radius (experiments/radius.yaml), and what the end-of-path model makes of the headMargin sweep
(experiments/headmargin_goal.yaml). Every number is a /runs column; nothing is recomputed from
time series. Each function takes the runs of a sweep as formsim.SweepFile.runs (a pandas
DataFrame with flat `robot.metric` columns), in expansion order (plot_sweep.runs_in_order).
"""

import math
from collections import Counter

import numpy as np

FOLLOWER = "follower"
RADIUS = "robots.leader.path.radius"
SAFETY = "robots.follower.controller.safety"
START = "robots.follower.start"
HEAD_MARGIN = "robots.follower.controller.head_margin"
GOAL_MODE = "robots.follower.controller.goal_mode"
GOAL_TOLERANCE = "robots.follower.controller.goal_tolerance"
# A follower "waits on the move" in a run when its steady wait exceeds a few ticks.
WAIT_S = 0.05
# The thesis: "without the safety check the robots come within 0.1 m".
NEAR_M = 0.1


def in_order(values):
    """The distinct values of a column in the order they first appear (the sweep's order)."""
    seen = []
    for v in values:
        if not any(v == s for s in seen):
            seen.append(v)
    return seen


def groups(runs, keys):
    """[(values, mask)] for every combination of the parameters KEYS, in sweep order."""
    columns = [runs[k].to_numpy() for k in keys]
    out = []
    for combo in in_order(list(zip(*columns))):
        mask = np.ones(len(runs), dtype=bool)
        for column, value in zip(columns, combo):
            mask &= column == value
        out.append((combo, mask))
    return out


def causes(runs, mask):
    """'cause n, ...' of the broken runs in MASK ('' when none broke)."""
    c = Counter(str(x) for x in runs["cause"].to_numpy()[mask] if str(x))
    return ", ".join(f"{k} {v}" for k, v in sorted(c.items()))


def metric(runs, name):
    """The follower's metric NAME per run (NaN where the sweep has no such column)."""
    column = f"{FOLLOWER}.{name}"
    if column not in runs:
        return np.full(len(runs), math.nan)
    return runs[column].to_numpy(dtype=float)


def start_label(text):
    """P(0,0), or the start's position, e.g. (-0.4, 1.2)."""
    try:
        x, y = (float(v) for v in str(text).strip("[]").split(",")[:2])
    except ValueError:
        return str(text)
    return "P(0,0)" if x == 0.0 and y == 0.0 else f"({x:g}, {y:g})"


def truthy(value):
    return str(value).lower() in ("true", "1")


def radius_rows(runs):
    """Per start and radius: the waits with the safety check on, the nearest approach without."""
    wait, near = metric(runs, "wait_time_steady"), metric(runs, "min_separation_steady")
    safety = np.array([truthy(v) for v in runs[SAFETY]], dtype=bool)
    rows = []
    for (start, radius), at in groups(runs, [START, RADIUS]):
        on = at & safety
        off = at & ~on
        n_on = int(on.sum())
        waited = int((wait[on] > WAIT_S).sum())
        near_off = near[off][np.isfinite(near[off])]
        rows.append(dict(
            start=start_label(start), radius=float(radius), seeds=n_on, waited=waited,
            wait_mean=float(wait[on].mean()) if n_on else math.nan,
            near_median=float(np.median(near_off)) if len(near_off) else math.nan,
            near_min=float(near_off.min()) if len(near_off) else math.nan,
            causes_on=causes(runs, on), causes_off=causes(runs, off)))
    return rows


def wait_radius(rows, start):
    """The largest radius at which at least half the seeds wait on the move, from START."""
    waits = [r["radius"] for r in rows if r["start"] == start and r["seeds"]
             and r["waited"] * 2 >= r["seeds"]]
    return max(waits) if waits else None


def near_radii(rows, start):
    """The radii at which, without the safety check, the median nearest approach is < 0.1 m."""
    return [r["radius"] for r in rows if r["start"] == start and r["near_median"] < NEAR_M]


def num(value, digits=3):
    return "n/a" if value is None or (isinstance(value, float) and math.isnan(value)) else \
        f"{value:.{digits}f}"


def radius_table(rows):
    lines = ["| start | R [m] | waited on the move (safety on) | mean wait [s] "
             "| nearest approach without safety, median / min [m] | broken (safety on) "
             "| broken (safety off) |",
             "|---|---:|---:|---:|---:|---|---|"]
    for r in rows:
        lines.append(f"| {r['start']} | {r['radius']:.1f} | {r['waited']}/{r['seeds']} "
                     f"| {num(r['wait_mean'], 2)} | {num(r['near_median'])} / "
                     f"{num(r['near_min'])} | {r['causes_on'] or '-'} "
                     f"| {r['causes_off'] or '-'} |")
    return "\n".join(lines)


def goal_rows(runs):
    """Per goal mode, tolerance and headMargin: broken runs by cause and the ok runs' error."""
    error, ttf = metric(runs, "formation_error_mean"), metric(runs, "time_to_formation")
    ok_status = (runs["status"] == "ok").to_numpy()
    rows = []
    for (mode, tol, h), at in groups(runs, [GOAL_MODE, GOAL_TOLERANCE, HEAD_MARGIN]):
        ok = at & ok_status
        formed = ttf[ok & np.isfinite(ttf)]  # NaN: the follower never formed
        rows.append(dict(
            mode=str(mode), tolerance=float(tol), head_margin=float(h), runs=int(at.sum()),
            broken=int((at & ~ok_status).sum()), causes=causes(runs, at),
            error=float(error[ok].mean()) if ok.any() else math.nan,
            ttf=float(formed.mean()) if len(formed) else math.nan))
    return rows


def goal_table(rows):
    lines = ["| goal_mode | goal_tolerance [m] | head_margin [m] | broken/runs | causes "
             "| formation error mean of ok runs [m] | time to formation [s] |",
             "|---|---:|---:|---:|---|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['mode']} | {r['tolerance']:.2f} | {r['head_margin']:.2f} "
                     f"| {r['broken']}/{r['runs']} | {r['causes'] or '-'} "
                     f"| {num(r['error'])} | {num(r['ttf'], 2)} |")
    return "\n".join(lines)


def goal_summary(rows):
    """One line per mode and tolerance: which headMargins broke, and how the error moved."""
    out = []
    for mode, tol in in_order([(r["mode"], r["tolerance"]) for r in rows]):
        part = [r for r in rows if r["mode"] == mode and r["tolerance"] == tol]
        broke = sum(r["broken"] for r in part)
        runs = sum(r["runs"] for r in part)
        errors = ", ".join(f"{r['head_margin']:.2f} {num(r['error'])}" for r in part
                           if not math.isnan(r["error"]))
        out.append(f"{mode} {tol:.2f} m: {broke}/{runs} broken" +
                   (f"; ok-run error by headMargin: {errors}" if errors else ""))
    return out
