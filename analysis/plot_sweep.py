#!/usr/bin/python3
"""Plot a sweep metric against a swept parameter, over seeds, with failures marked.

usage: plot_sweep.py SWEEP.h5 --x KEY --y ROBOT/METRIC [-o OUTDIR] [--format png,svg]
                     [--spread std,minmax|iqr] [--table]

Statistics per x value use the runs with status 'ok' and a finite metric; 'broken' and
'failed' runs are left out of them (a broken run's metrics describe a run that stopped being
the experiment) and counted instead. x values keep the sweep's expansion order. The file is
read by the formsim package (formsim.open): /runs as SweepFile.runs, a pandas DataFrame.
"""

import argparse
import os
import sys

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli  # noqa: E402  (imports formsim, or exits 2 saying how to get it)
import plotting  # noqa: E402

SPREADS = ("std", "minmax", "iqr")


def runs_in_order(sweep):
    """A SweepFile's runs sorted by run index: the expansion order (a shard or a merge in
    progress stores them in the order they finished)."""
    return sweep.runs.sort_index(kind="stable")


def metric_column(name):
    """The SweepFile.runs column of a metric given as ROBOT/METRIC (or as the column itself)."""
    return name.replace("/", ".", 1) if "/" in name else name


def metric_names(sweep):
    """The sweep's metrics as ROBOT/METRIC, the spelling of --y and of /runs/metrics."""
    return ["/".join(c.rsplit(".", 1)) for c in sweep.metric_columns]


def x_values(column):
    """Distinct values of a parameter column in order of first appearance (expansion order)."""
    return pd.unique(np.asarray(column))


def x_stats(runs, key, metric):
    """Per x value of parameter KEY: counts and statistics of METRIC (ROBOT/METRIC or its
    column), over RUNS (runs_in_order of a SweepFile), as a list of dicts."""
    xs = runs[key].to_numpy()
    ys = runs[metric_column(metric)].to_numpy(dtype=float)
    status = runs["status"].to_numpy()
    rows = []
    for x in x_values(xs):
        at = xs == x
        ok = at & (status == cli.STATUS_OK)
        values = ys[ok & np.isfinite(ys)]
        n = len(values)
        rows.append(dict(
            x=x, runs=int(at.sum()), n=n, values=values,
            broken=int((at & (status == "broken")).sum()),
            failed=int((at & (status == "failed")).sum()),
            mean=values.mean() if n else np.nan,
            std=values.std(ddof=1) if n > 1 else np.nan,  # spread over seeds: sample std
            min=values.min() if n else np.nan,
            max=values.max() if n else np.nan,
            q25=np.percentile(values, 25) if n else np.nan,
            q75=np.percentile(values, 75) if n else np.nan,
        ))
    return rows


def x_positions(rows):
    """Plot positions of the x values and whether the axis is numeric.

    A numeric parameter swept monotonically is drawn on a numeric axis, inverted when the sweep
    runs downwards (headMargin 0.40 -> 0.10 m), so the axis reads in the sweep's own order;
    anything else (strings, unordered values) gets evenly spaced categories in that order.
    """
    xs = [r["x"] for r in rows]
    if all(isinstance(x, (float, int, np.number)) for x in xs):
        steps = np.diff(np.asarray(xs, dtype=float))
        if np.all(steps > 0) or np.all(steps < 0):
            return np.asarray(xs, dtype=float), True
    return np.arange(len(xs), dtype=float), False


def sweep_figure(sweep, key, metric, rows, spreads=("std", "minmax")):
    pos, numeric = x_positions(rows)
    title = f"{metric} vs {key}\n{cli.provenance(sweep)}"
    fig, ax = plotting.new_axes(title, key + (" [m]" if _is_length(key) else ""), metric)
    mean = np.array([r["mean"] for r in rows])
    bands = {
        "std": (mean - [r["std"] for r in rows], mean + [r["std"] for r in rows], "± std", 0.35),
        "minmax": ([r["min"] for r in rows], [r["max"] for r in rows], "min - max", 0.15),
        "iqr": ([r["q25"] for r in rows], [r["q75"] for r in rows], "25 - 75 %", 0.3),
    }
    for spread in spreads:
        low, high, label, alpha = bands[spread]
        ax.fill_between(pos, low, high, alpha=alpha, color="C0", label=label, linewidth=0)
    run_x = np.concatenate([np.full(len(r["values"]), p) for r, p in zip(rows, pos)])
    run_y = np.concatenate([r["values"] for r in rows])
    ax.plot(run_x, run_y, linestyle="none", marker=".", color="0.3", label="ok runs")
    ax.plot(pos, mean, marker="o", color="C0", label="mean")

    # Not-ok runs have no usable metric, so they sit on the x axis with their counts.
    bad = [(p, r) for p, r in zip(pos, rows) if r["broken"] or r["failed"]]
    if bad:
        from matplotlib.transforms import blended_transform_factory

        # Free a strip at the bottom so the marks never sit on top of data.
        low, high = ax.get_ylim()
        ax.set_ylim(low - 0.15 * (high - low), high)
        on_axis = blended_transform_factory(ax.transData, ax.transAxes)
        ax.plot([p for p, _ in bad], [0.03] * len(bad), transform=on_axis, linestyle="none",
                marker="x", color="C3", markersize=9, label="broken / failed runs")
        for p, r in bad:
            ax.text(p, 0.065, _bad_text(r), transform=on_axis, ha="center", fontsize=7,
                    color="C3")
    if not numeric:
        ax.set_xticks(pos, [str(r["x"]) for r in rows])
    elif len(pos) > 1 and pos[1] < pos[0]:
        ax.invert_xaxis()
    ax.legend(fontsize=8)
    return fig


def _bad_text(row):
    parts = [f"{row[k]} {k}" for k in ("broken", "failed") if row[k]]
    return "\n".join(parts)


def _is_length(key):
    # Lengths in formsim are metres; the thesis's sweep keys are margins and distances.
    return key.rsplit(".", 1)[-1].endswith(("margin", "distance", "d_target", "band"))


def markdown_table(key, metric, rows):
    def fmt(v):
        return "nan" if np.isnan(v) else f"{v:.6g}"

    lines = [f"{metric} by {key}", "",
             f"| {key} | runs | n | mean | std | min | max | broken | failed |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    def fmt_x(x):
        # Sweeps store the decimals written (0.35); values from older files may be start + i*step.
        return f"{x:.12g}" if isinstance(x, (float, np.floating)) else str(x)

    for r in rows:
        stats = " | ".join(fmt(r[k]) for k in ("mean", "std", "min", "max"))
        lines.append(f"| {fmt_x(r['x'])} | {r['runs']} | {r['n']} | {stats} | {r['broken']} | "
                     f"{r['failed']} |")
    return "\n".join(lines)


def spread_list(text):
    spreads = [s.strip() for s in text.split(",") if s.strip()]
    if not spreads or any(s not in SPREADS for s in spreads):
        raise argparse.ArgumentTypeError(f"--spread takes a comma list of {', '.join(SPREADS)}")
    return spreads


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="plot_sweep.py", description=__doc__.split("\n")[1])
    parser.add_argument("sweep", metavar="SWEEP.h5")
    parser.add_argument("--x", required=True, metavar="KEY",
                        help="dotted parameter name under /runs/params")
    parser.add_argument("--y", required=True, metavar="ROBOT/METRIC",
                        help="metric under /runs/metrics, e.g. follower/formation_error_mean "
                             "(or its column follower.formation_error_mean)")
    plotting.add_output_args(parser)
    parser.add_argument("--spread", type=spread_list, default=["std", "minmax"],
                        help="bands around the mean: std, minmax, iqr (default: std,minmax)")
    parser.add_argument("--table", action="store_true",
                        help="print a markdown table per x value on stdout")
    return parser.parse_args(argv)


def check_choice(what, name, valid):
    if name not in valid:
        listing = ", ".join(sorted(valid)) or "(none)"
        raise cli.InputError(f"unknown {what} '{name}'; valid: {listing}")


def main(argv=None):
    args = parse_args(argv)
    sweep = cli.open_sweep(args.sweep)
    if sweep.runs.empty:
        raise cli.InputError(f"{args.sweep}: the file holds no runs (of {sweep.run_count}), "
                             "nothing to plot")
    metric = "/".join(metric_column(args.y).rsplit(".", 1))
    check_choice("--x key", args.x, sweep.param_keys)
    check_choice("--y metric", metric, metric_names(sweep))
    runs = runs_in_order(sweep)
    others = [k for k in sweep.param_keys if k != args.x and len(x_values(runs[k])) > 1]
    if others:
        print(f"plot_sweep.py: note: statistics pool over the other swept keys: "
              f"{', '.join(others)}", file=sys.stderr)
    rows = x_stats(runs, args.x, metric)
    fig = sweep_figure(sweep, args.x, metric, rows, args.spread)
    outdir, stem = plotting.output_location(args.sweep, args.outdir)
    name = f"{stem}_{metric.replace('/', '_')}_vs_{args.x.rsplit('.', 1)[-1]}"
    for path in plotting.save(fig, outdir, name, args.format):
        print(f"wrote {path}", file=sys.stderr)
    if args.table:
        print(markdown_table(args.x, metric, rows))
    return 0


if __name__ == "__main__":
    sys.exit(cli.run_cli(main, "plot_sweep.py"))
