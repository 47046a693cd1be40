#!/usr/bin/python3
"""Write report.md: formsim's results beside the thesis's numbers (seeds/NOTES.md).

usage: report.py OUTDIR [-o REPORT.md] [--figures DIR] [--elapsed SECONDS]

Reads the run and sweep files that scripts/reproduce.sh writes into OUTDIR, one <id>.h5 per
entry of experiments/thesis.yaml; a missing file gives a row saying so. Every number in the table is a metric that
formsim wrote into /metrics (run files) or /runs/metrics (the sweep), named in the table, or a
plain function of them (d_target + mean error); nothing is recomputed from the time series.
The files are read by the formsim package (formsim.open).
"""

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli  # noqa: E402  (imports formsim, or exits 2 saying how to get it)
import plot_sweep  # noqa: E402
import variants  # noqa: E402

# The thesis's runs (experiments/thesis.yaml, read by scripts/thesis_runs.py): reproduce.sh
# writes each entry with `reproduce: true` to OUTDIR/<id>.h5. The table below names the ids.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import thesis_runs  # noqa: E402

SWEEP = "headmargin"
# The thesis-variant sweeps (analysis/variants.py summarises them).
RADIUS_SWEEP, GOAL_SWEEP = "radius", "headmargin_goal"
HEAD_MARGIN = "robots.follower.controller.head_margin"
FOLLOWER = "follower"


def thesis_entries():
    """id -> entry of every experiments/thesis.yaml run and sweep that reproduce.sh writes."""
    return {k: e for k, e in thesis_runs.load().items() if e["reproduce"]}


def load(outdir):
    """{id: formsim.RunFile or None} for the thesis's runs, and the headMargin sweep
    (formsim.SweepFile or None)."""
    runs = {}
    for run_id, entry in thesis_entries().items():
        if entry["kind"] != "run":
            continue
        path = os.path.join(outdir, f"{run_id}.h5")
        runs[run_id] = cli.open_run(path) if os.path.exists(path) else None
    path = os.path.join(outdir, f"{SWEEP}.h5")
    sweep = cli.open_sweep(path) if os.path.exists(path) else None
    return runs, sweep


def load_variants(outdir):
    """{id: formsim.SweepFile or None} for the radius and end-of-path sweeps."""
    out = {}
    for sweep_id in (RADIUS_SWEEP, GOAL_SWEEP):
        path = os.path.join(outdir, f"{sweep_id}.h5")
        out[sweep_id] = cli.open_sweep(path) if os.path.exists(path) else None
    return out


# The parameters variants.py groups the radius and end-of-path sweeps by.
RADIUS_KEYS = (variants.START, variants.RADIUS, variants.SAFETY)
GOAL_KEYS = (variants.GOAL_MODE, variants.GOAL_TOLERANCE, variants.HEAD_MARGIN)


def swept_runs(sweep, keys):
    """The runs of SWEEP in expansion order; InputError naming the file when it did not sweep
    one of KEYS (another experiment under the expected name)."""
    for key in keys:
        if key not in sweep.param_keys:
            raise cli.InputError(f"{sweep.path}: sweep has no parameter '{key}'")
    return plot_sweep.runs_in_order(sweep)


def m(run, robot, metric):
    """A metric of a run, NaN when the run or the metric is absent."""
    if run is None:
        return math.nan
    return run.metrics.get(robot, {}).get(metric, math.nan)


def num(value, digits=3, unit=""):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return f"{value:.{digits}f}{unit}"


def d_target(run, robot=FOLLOWER):
    """The follower's d_target as formsim recorded it (the attribute of /robots/<robot>)."""
    if run is None:
        return math.nan
    return run.robot_attrs().get(robot, {}).get("d_target", math.nan)


def headmargin_rows(sweep, metric=f"{FOLLOWER}/formation_error_mean"):
    """Per headMargin value: plot_sweep's statistics of METRIC (ok runs only) and counts."""
    for name, key, valid in (("parameter", HEAD_MARGIN, sweep.param_keys),
                             ("metric", metric, plot_sweep.metric_names(sweep))):
        if key not in valid:
            raise cli.InputError(f"{sweep.path}: sweep has no {name} '{key}'")
    return plot_sweep.x_stats(plot_sweep.runs_in_order(sweep), HEAD_MARGIN, metric)


def smallest_working(rows):
    """Smallest headMargin down to which every value so far had no broken or failed run.

    The thesis lowered headMargin in 5 cm steps "until the experiment breaks"; this follows that
    procedure: walk the values in sweep order and stop before the first one with a bad run.
    Also returns every value that had no bad run at all (formsim's sweep is not monotone).
    """
    last = None
    for r in rows:
        if r["broken"] or r["failed"]:
            break
        last = r["x"]
    clean = [r["x"] for r in rows if not (r["broken"] or r["failed"])]
    return last, clean


def variant_rows(runs, swept):
    """The 300 deg wait and the 0.1 m approach, from the P(0,0) and R = 1.0 m variants."""
    origin, r1, r1ns = (runs.get(k) for k in
                        ("eight_offset_origin", "eight_offset_r1", "eight_offset_r1.no_safety"))
    off = runs.get("eight_offset")
    radius = swept.get(RADIUS_SWEEP)
    wait_text = (f"waited on the move (after forming, before the leader finished) "
                 f"{num(m(off, FOLLOWER, 'wait_time_steady'), 2)} s at R = 1.5 m (shipped "
                 f"start), {num(m(origin, FOLLOWER, 'wait_time_steady'), 2)} s from P(0,0), "
                 f"{num(m(r1, FOLLOWER, 'wait_time_steady'), 2)} s at R = 1.0 m")
    near_text = (f"nearest approach on the move {num(m(r1ns, FOLLOWER, 'min_separation_steady'))}"
                 f" m at R = 1.0 m without safety, "
                 f"{num(m(r1, FOLLOWER, 'min_separation_steady'))} m with it")
    if radius is not None:
        rr = variants.radius_rows(swept_runs(radius, RADIUS_KEYS))
        for start in variants.in_order([r["start"] for r in rr]):
            top = variants.wait_radius(rr, start)
            wait_text += (f"; radius sweep from {start}: most seeds wait at R ≤ "
                          f"{top:.1f} m" if top is not None else
                          f"; radius sweep from {start}: no radius with waits")
            near = variants.near_radii(rr, start)
            near_text += (f"; radius sweep from {start}: median below 0.1 m at R = "
                          f"{', '.join(f'{x:.1f}' for x in near)} m" if near else
                          f"; radius sweep from {start}: never below 0.1 m (median)")
    return [
        ("offset follower: wait for the leader at the 300° curve", "waits at the 300° curve",
         wait_text, "follower/wait_time_steady; radius sweep: seeds with waits > 0.05 s"),
        ("offset follower without the safety check: nearest approach on the move",
         "within 0.1 m", near_text, "follower/min_separation_steady (centre distance)")]


def goal_row(swept):
    goal = swept.get(GOAL_SWEEP)
    text = "n/a (not run)" if goal is None else "; ".join(
        variants.goal_summary(variants.goal_rows(swept_runs(goal, GOAL_KEYS))))
    return ("headMargin sweep with formsim's end-of-path model (goal_mode, goal_tolerance)",
            "limit blamed on the path library", text,
            "/runs/status, /runs/cause; follower/formation_error_mean of ok runs")


def table_rows(runs, sweep, swept=None):
    """The comparison table: (claim, thesis, formsim, formsim metric shown)."""
    swept = swept or {}
    rows = []
    dc, dh = runs["eight_distance.constant"], runs["eight_distance.hysteresis"]
    for label, run, thesis in [("constant", dc, "0.137 m"), ("hysteresis", dh, "0.133 m")]:
        rows.append((
            f"distance follower, P(0,0) start, {label}: (3.5) error",
            thesis,
            f"{num(m(run, FOLLOWER, 'distance_error_abs_mean'))} m abs mean; "
            f"{num(m(run, FOLLOWER, 'distance_error_mean'), unit=' m')} signed; "
            f"{num(m(run, FOLLOWER, 'distance_error_abs_mean_steady'), unit=' m')} abs steady",
            "follower/distance_error_abs_mean, distance_error_mean, "
            "distance_error_abs_mean_steady"))
    rows.append((
        "distance follower, P(0,0) start: distance held to ~0.1 m",
        "both variants",
        f"time in band {num(m(dc, FOLLOWER, 'time_in_formation'), 2)} (constant), "
        f"{num(m(dh, FOLLOWER, 'time_in_formation'), 2)} (hysteresis)",
        "follower/time_in_formation"))
    fc, fh = runs["eight_distance_far.constant"], runs["eight_distance_far.hysteresis"]
    for label, run, thesis in [("constant", fc, "stays at ~2.5 m"),
                               ("hysteresis", fh, "catches up, holds 2 m")]:
        steady = d_target(run) + m(run, FOLLOWER, "distance_error_mean_steady")
        rows.append((
            f"distance follower, far start, {label}: distance after t = 20 s",
            thesis,
            f"{num(steady, unit=' m')} mean; |e| {num(m(run, FOLLOWER, 'distance_error_abs_mean_steady'), unit=' m')}",
            "d_target + follower/distance_error_mean_steady; distance_error_abs_mean_steady"))
    ac, ah = runs["eight_distance_amcl.constant"], runs["eight_distance_amcl.hysteresis"]
    for label, run, thesis in [("constant", ac, "0.074 m"), ("hysteresis", ah, "0.098 m")]:
        rows.append((
            f"distance follower with AMCL, {label}: (3.5) error",
            thesis,
            f"{num(m(run, FOLLOWER, 'distance_error_abs_mean'))} m abs mean; "
            f"{num(m(run, FOLLOWER, 'distance_error_mean'), unit=' m')} signed",
            "follower/distance_error_abs_mean, distance_error_mean"))
    amcl_runs = [("distance constant", ac), ("distance hysteresis", ah),
                 ("offset", runs["eight_offset_amcl"]), ("single", runs["eight_single_amcl"])]
    parts = []
    for label, run in amcl_runs:
        if run is None:
            parts.append(f"{label}: n/a")
            continue
        per = ", ".join(f"{name} {num(metrics['localization_error_max'])}"
                        for name, metrics in run.metrics.items()
                        if "localization_error_max" in metrics)
        parts.append(f"{label}: {per}")
    rows.append(("AMCL position error", "assumed ≤ 0.10 m",
                 "; ".join(parts) + " (m)", "<robot>/localization_error_max"))
    so, sa = runs["eight_single"], runs["eight_single_amcl"]
    rows.append((
        "single robot, odometry vs AMCL: true cross-track error",
        "AMCL better than odometry",
        f"RMS {num(m(so, 'solo', 'path_error_rms'))} m (odometry), "
        f"{num(m(sa, 'solo', 'path_error_rms'))} m (AMCL); localisation RMS "
        f"{num(m(so, 'solo', 'localization_error_rms'))} / "
        f"{num(m(sa, 'solo', 'localization_error_rms'))} m",
        "solo/path_error_rms, solo/localization_error_rms"))
    off = runs["eight_offset"]
    osf, ons = runs["eight_offset.blocked"], runs["eight_offset.blocked.no_safety"]
    rows.append((
        "offset follower, O = (1 m, 1 m): distance to the leader",
        "oscillates around √2 = 1.414 m",
        f"{num(d_target(off) + m(off, FOLLOWER, 'distance_error_mean'), unit=' m')} mean, "
        f"RMS deviation {num(m(off, FOLLOWER, 'distance_error_rms'), unit=' m')}, "
        f"time in band {num(m(off, FOLLOWER, 'time_in_formation'), 2)}",
        "|O| + follower/distance_error_mean; distance_error_rms; time_in_formation"))
    rows.append((
        "offset follower starting in the leader's way: nearest approach with / without the "
        "safety check",
        "without: within 0.1 m",
        f"{num(m(osf, FOLLOWER, 'min_separation'), unit=' m')} with, "
        f"{num(m(ons, FOLLOWER, 'min_separation'), unit=' m')} without; waited "
        f"{num(m(osf, FOLLOWER, 'wait_time'), 1)} s / {num(m(ons, FOLLOWER, 'wait_time'), 1)} s",
        "follower/min_separation (centre distance), wait_time"))
    oa = runs["eight_offset_amcl"]
    rows.append((
        "offset follower with AMCL: distance to the leader",
        "(not given)",
        f"{num(d_target(oa) + m(oa, FOLLOWER, 'distance_error_mean'), unit=' m')} mean, "
        f"time in band {num(m(oa, FOLLOWER, 'time_in_formation'), 2)}",
        "|O| + follower/distance_error_mean; time_in_formation"))
    if sweep is None:
        rows.append(("headMargin sweep: smallest working value", "0.25 m", "n/a (not run)", ""))
    else:
        hm = headmargin_rows(sweep)
        last, clean = smallest_working(hm)
        breaks = ", ".join(f"{r['x']:.2f} {r['broken'] + r['failed']}/{r['runs']}" for r in hm)
        errors = ", ".join(f"{r['x']:.2f} {num(r['mean'])}" for r in hm if r["n"])
        stop = f"{last:.2f} m" if last is not None else "none (the first value breaks)"
        rows.append((
            "headMargin sweep (0.40 → 0.10 m): smallest working value",
            "0.25 m; smaller converges faster",
            f"lowering stops at {stop}; no broken run at "
            f"{', '.join(f'{x:.2f}' for x in clean) or 'none'}; broken/runs: {breaks}; "
            f"mean formation error of ok runs (m): {errors}",
            "/runs/status; follower/formation_error_mean of ok runs"))
    rows += variant_rows(runs, swept)
    rows.append(goal_row(swept))
    return rows


def markdown(rows):
    def cell(text):
        return str(text).replace("|", "\\|")

    lines = ["| claim | thesis | formsim | formsim metric shown |", "|---|---|---|---|"]
    lines += [f"| {' | '.join(cell(c) for c in row)} |" for row in rows]
    return "\n".join(lines)


def headmargin_table(sweep):
    hm = headmargin_rows(sweep)

    def column(metric):
        key = f"{FOLLOWER}/{metric}"
        return (headmargin_rows(sweep, key) if key in plot_sweep.metric_names(sweep)
                else [dict(mean=math.nan)] * len(hm))

    sep, conv = column("min_separation"), column("time_to_formation")
    runs = plot_sweep.runs_in_order(sweep)
    lines = ["| head_margin [m] | runs | ok | broken | failed | formation error mean [m] "
             "| std [m] | min separation mean [m] | time to formation mean [s] | causes |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r, s, c in zip(hm, sep, conv):
        why = variants.causes(runs, (runs[HEAD_MARGIN] == r["x"]).to_numpy()) or "-"
        lines.append(f"| {r['x']:.2f} | {r['runs']} | {r['n']} | {r['broken']} | {r['failed']} "
                     f"| {num(r['mean'], 4)} | {num(r['std'], 4)} | {num(s['mean'], 3)} "
                     f"| {num(c['mean'], 2)} | {why} |")
    return "\n".join(lines)


def broken_messages(sweep, limit=5):
    runs = plot_sweep.runs_in_order(sweep)
    bad = [(int(i), s, msg) for i, s, msg in zip(runs.index, runs["status"], runs["message"])
           if s != cli.STATUS_OK]
    return [f"- run {i} ({s}): {msg}" for i, s, msg in bad[:limit]], len(bad)


def provenance(runs, sweep):
    files = [r for r in runs.values() if r is not None] + ([sweep] if sweep else [])
    revs = sorted({f.git_revision or "unknown" for f in files})
    versions = sorted({f.formsim_version or "?" for f in files})
    return f"formsim {', '.join(versions)}, git {', '.join(revs)}"


def runs_section(runs, sweeps):
    """One row per experiments/thesis.yaml entry: what it is, what of the thesis it reproduces."""
    files = dict(runs, **sweeps)
    lines = ["## Runs (experiments/thesis.yaml)", "", "| id | run | thesis | file |",
             "|---|---|---|---|"]
    for entry_id, entry in thesis_entries().items():
        present = "yes" if files.get(entry_id) is not None else "missing"
        lines.append(f"| `{entry_id}` | {entry['what']} | {entry['thesis']} | {present} |")
    return lines + [""]


def figures_section(figdir):
    if not figdir or not os.path.isdir(figdir):
        return []
    names = sorted(n for n in os.listdir(figdir) if n.endswith(".png"))
    return ["## Figures", "", f"In `{figdir}` ({len(names)} PNG, each also as SVG):", ""] + [
        f"- `{n}`" for n in names]


def variant_sections(swept):
    parts = []
    radius = swept.get(RADIUS_SWEEP)
    if radius is not None:
        parts += ["## Radius sweep: where the 300° wait and the near-approach appear", "",
                  f"`{radius.experiment_file or RADIUS_SWEEP}`, {len(radius.runs)} "
                  "runs. A seed \"waited\" when follower/wait_time_steady > 0.05 s (the waits "
                  "after forming and before the leader finished, with the safety check); the "
                  "nearest approach is follower/min_separation_steady without it.", "",
                  variants.radius_table(variants.radius_rows(swept_runs(radius, RADIUS_KEYS))),
                  ""]
    goal = swept.get(GOAL_SWEEP)
    if goal is not None:
        parts += ["## headMargin with the end-of-path model", "",
                  f"`{goal.experiment_file or GOAL_SWEEP}`, {len(goal.runs)} runs: "
                  "`goal_mode: end` ends the follower's path for good within the tolerance of "
                  "its last point (it stops short: stalled_at_track_end); `wait` stops it there "
                  "until the path grows (docs/controllers.md, \"End of path\").", "",
                  variants.goal_table(variants.goal_rows(swept_runs(goal, GOAL_KEYS))), ""]
    return parts


def report(outdir, figdir=None, elapsed=None):
    runs, sweep = load(outdir)
    swept = load_variants(outdir)
    parts = ["# formsim vs the thesis", "",
             f"Generated by `analysis/report.py` from the files in `{outdir}` "
             f"({provenance(runs, sweep)}).", ""]
    if elapsed is not None:
        parts += [f"scripts/reproduce.sh took {elapsed:.0f} s up to this report.", ""]
    parts += [
        "Notes on the comparison:", "",
        "- The thesis's (3.5) errors 0.137 m / 0.133 m are means over the whole run, start "
        "transient included; they compare best with formsim's `distance_error_abs_mean` (mean of "
        "|d − d_target| over the whole run). The signed mean `distance_error_mean` is (3.5) as "
        "written; `_steady` leaves out the transient (from the first entry into the band, or "
        "after `metrics.steady_after` s).",
        "- Distances are from true poses: (3.4) along the track for the distance follower, "
        "Euclidean for the offset follower. `min_separation` is the centre-to-centre distance.",
        "- The thesis's runs are single real-robot runs; formsim's are seed 1 of its scenarios, "
        "so agreement is expected in shape, not to the digit.", "",
        "## Thesis claims", "", markdown(table_rows(runs, sweep, swept)), ""]
    if sweep is not None:
        messages, n_bad = broken_messages(sweep)
        parts += ["## headMargin sweep", "",
                  f"`{sweep.experiment_file or SWEEP}`, {len(sweep.runs)} runs. "
                  "Statistics over the ok runs (sample std, ddof = 1); broken runs are counted, "
                  "not averaged.", "", headmargin_table(sweep), ""]
        if n_bad:
            parts += [f"Not-ok runs ({n_bad}; first {len(messages)}):", ""] + messages + [""]
    parts += variant_sections(swept)
    parts += runs_section(runs, dict(swept, **{SWEEP: sweep}))
    missing = [f"`{run_id}.h5` ({thesis_entries()[run_id]['what']})"
               for run_id, run in runs.items() if run is None]
    if missing:
        parts += ["Missing run files: " + ", ".join(missing), ""]
    parts += figures_section(figdir)
    return "\n".join(parts).rstrip() + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(prog="report.py", description=__doc__.split("\n")[1])
    parser.add_argument("outdir", metavar="OUTDIR", help="folder with the reproduce.sh files")
    parser.add_argument("-o", "--output", help="report file (default: OUTDIR/report.md)")
    parser.add_argument("--figures", help="folder of the figures to list")
    parser.add_argument("--elapsed", type=float, help="seconds the reproduction took so far")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.outdir):
        raise cli.InputError(f"{args.outdir}: no such folder")
    text = report(args.outdir, args.figures, args.elapsed)
    output = args.output or os.path.join(args.outdir, "report.md")
    with open(output, "w") as f:
        f.write(text)
    print(f"wrote {output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(cli.run_cli(main, "report.py"))
