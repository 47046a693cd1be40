#!/usr/bin/python3
"""Plot one formsim run file like the thesis's Figures 3.2-3.6 and 3.9-3.14.

usage: plot_run.py RUN.h5 [-o OUTDIR] [--format png,svg] [--print] [--skip SECONDS]

Writes <stem>_trajectory, <stem>_formation_distance, <stem>_target_distance and
<stem>_localization_error; a figure whose datasets the file lacks is skipped with a note.
The file is read by the formsim package (formsim.open). Every curve is a series formsim
recorded and every number a metric it computed: nothing the simulation derives is derived again
here (a file without a derived series loses that curve, with a warning).
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli  # noqa: E402  (imports formsim, or exits 2 saying how to get it)
import plotting  # noqa: E402

# How each pose source is drawn in the trajectory figure; the robot gives the colour.
POSE_STYLES = {
    "truth": dict(linestyle="-", linewidth=1.6),
    "odom": dict(linestyle=":", linewidth=1.2),
    "estimate": dict(linestyle="-.", linewidth=1.0),
}
# Columns of each series a figure reads (docs/hdf5_layout.md); all but `path` have one row per
# /time entry. The package hands over what the file holds, so a damaged copy is caught here
# instead of deep inside matplotlib.
COLUMNS = {"truth": 3, "odom": 3, "estimate": 3, "formation_target": 2, "path": 2,
           "formation_distance": 1, "target_distance": 1, "localization_error": 1}


class Run:
    """A run file as the figures see it: formsim.RunFile with its robots' roles (the attributes
    of /robots/<name>) and each series checked against /time once."""

    def __init__(self, f):
        self.file = f
        self.path = f.path
        self.time = f.time
        self.names = f.series_names()
        self.attrs = f.robot_attrs()
        self.metrics = f.metrics
        self.robots = list(f.robots)
        self._series = {}

    def has(self, robot, name):
        return name in self.names.get(robot, ())

    def series(self, robot, name):
        key = (robot, name)
        if key not in self._series:
            self._series[key] = self._checked(robot, name, self.file.series(robot, name))
        return self._series[key]

    def _checked(self, robot, name, a):
        cols = COLUMNS[name]
        rows = None if name == "path" else len(self.time)
        ok = (a.ndim == 1 and cols == 1 or a.ndim == 2 and a.shape[1] == cols) and \
            (rows is None or a.shape[0] == rows)
        if not ok:
            want = ("M" if rows is None else str(rows),) + (() if cols == 1 else (str(cols),))
            shape = f"({', '.join(want)}{',' if len(want) == 1 else ''})"
            raise cli.InputError(f"{self.path}: /robots/{robot}/{name} has shape {a.shape}, "
                                 f"expected {shape}")
        return a

    def leader(self, robot):
        """The robot ROBOT follows, or None for a leader."""
        return self.attrs.get(robot, {}).get("leader") or None

    def attr(self, robot, key):
        return self.attrs.get(robot, {}).get(key)

    @property
    def followers(self):
        return [r for r in self.robots if self.leader(r)]

    @property
    def provenance(self):
        return cli.provenance(self.file)


def recorded(run, robots, key, notes, needs=()):
    """The robots of ROBOTS that recorded series KEY.

    A robot that has the series KEY is derived from (NEEDS) but not KEY itself comes from a file
    written before formsim recorded KEY: it is left out, with a note, never recomputed.
    """
    have = [r for r in robots if run.has(r, key)]
    for r in robots:
        if not run.has(r, key) and needs and all(run.has(r, n) for n in needs):
            notes.append(f"{r}: the file records no {key} (written by an older formsim); "
                         f"its {key} curve is left out")
    return have


def trajectory_figure(run, colours, notes):
    fig, ax = plotting.new_axes(f"Trajectories - {run.provenance}", "x [m]", "y [m]",
                                figsize=(7, 7))
    plotting.draw_world(ax, run.file.scene)
    for name in run.robots:
        c = colours[name]
        if run.has(name, "path"):
            p = run.series(name, "path")
            ax.plot(p[:, 0], p[:, 1], color=c, alpha=0.35, linewidth=4, label=f"{name} path")
        if run.has(name, "formation_target"):
            # The optimal follower track (thesis Figure 3.13, green).
            t = run.series(name, "formation_target")
            ax.plot(t[:, 0], t[:, 1], color=c, linestyle="--", linewidth=0.8,
                    label=f"{name} formation target")
        for source, style in POSE_STYLES.items():
            if run.has(name, source):
                xy = run.series(name, source)
                ax.plot(xy[:, 0], xy[:, 1], color=c, label=f"{name} {source}", **style)
        if run.has(name, "truth"):
            truth = run.series(name, "truth")
            ax.plot(*truth[0, :2], marker="o", color=c, linestyle="none")
            ax.plot(*truth[-1, :2], marker="s", color=c, linestyle="none")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="best")
    return fig


def formation_distance_figure(run, colours, notes):
    followers = [r for r in run.followers if run.has(r, "formation_distance")]
    if not followers:
        return None
    fig, ax = plotting.new_axes(f"Formation distance - {run.provenance}", "time [s]",
                                "distance [m]")
    ends = run.time[[0, -1]]
    for name in followers:
        c = colours[name]
        ax.plot(run.time, run.series(name, "formation_distance"), color=c,
                label=f"{name} d (to {run.leader(name)})")
        d_target, band = run.attr(name, "d_target"), run.attr(name, "band")
        if d_target is not None:
            ax.plot(ends, [d_target] * 2, color=c, linestyle="--", linewidth=0.8,
                    label=f"{name} d_target = {d_target:g} m")
            if band is not None:
                ax.fill_between(ends, d_target - band, d_target + band, color=c, alpha=0.15,
                                label=f"{name} d_target ± {band:g} m")
    ax.legend(fontsize=8)
    return fig


def target_distance_figure(run, colours, notes):
    followers = recorded(run, run.followers, "target_distance", notes,
                         ("truth", "formation_target"))
    if not followers:
        return None
    fig, ax = plotting.new_axes(f"Distance to optimal formation point - {run.provenance}",
                                "time [s]", "distance to formation_target [m]")
    for name in followers:
        ax.plot(run.time, run.series(name, "target_distance"), color=colours[name], label=name)
    ax.legend(fontsize=8)
    return fig


def localization_error_figure(run, colours, notes):
    # A ground-truth robot's estimate is its truth: it records no error, and lacks none.
    localized = [r for r in run.robots if run.attr(r, "localization") != "truth"]
    robots = recorded(run, localized, "localization_error", notes, ("truth", "estimate"))
    if not robots:
        return None
    fig, ax = plotting.new_axes(f"Localization error - {run.provenance}", "time [s]",
                                "|estimate - truth| [m]")
    for name in robots:
        ax.plot(run.time, run.series(name, "localization_error"), color=colours[name],
                label=f"{name} ({run.attr(name, 'localization') or '?'})")
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "trajectory": trajectory_figure,
    "formation_distance": formation_distance_figure,
    "target_distance": target_distance_figure,
    "localization_error": localization_error_figure,
}


def as_run(f):
    return f if isinstance(f, Run) else Run(f)


def make_figures(run, notes=None):
    """{figure name: Figure or None (data missing)} for every figure of FIGURES, from a
    formsim.RunFile (or a Run of one).

    NOTES, a list, receives a line for every curve left out because the file lacks its series.
    """
    run = as_run(run)
    notes = [] if notes is None else notes
    colours = plotting.robot_colours(run.robots)
    return {name: build(run, colours, notes) for name, build in FIGURES.items()}


def summary(run, skip=0.0):
    """The numbers behind the figures, as {dotted key: float}.

    Every metric formsim computed, as `<robot>.<metric>` (per tick over the whole run, or its
    steady part for the `_steady` ones; `docs/scenario.md`): the formation errors (3.5) and
    (2.12)/(2.13) and the localisation errors are these, never recomputed from the records.
    Besides them the statistics of the plotted formation distance d(t),
    `<follower>.formation_distance.{mean,min,max}`, over the records with t >= SKIP.
    """
    run = as_run(run)
    out = {}
    for robot, metrics in run.metrics.items():
        for metric, value in metrics.items():
            out[f"{robot}.{metric}"] = value
    keep = run.time >= skip
    for robot in run.followers:
        if run.has(robot, "formation_distance"):
            d = run.series(robot, "formation_distance")[keep]
            if np.isfinite(d).any():
                out[f"{robot}.formation_distance.mean"] = np.nanmean(d)
                out[f"{robot}.formation_distance.min"] = np.nanmin(d)
                out[f"{robot}.formation_distance.max"] = np.nanmax(d)
    return {k: float(v) for k, v in out.items()}


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="plot_run.py", description=__doc__.split("\n")[1])
    parser.add_argument("run", metavar="RUN.h5")
    plotting.add_output_args(parser)
    parser.add_argument("--print", dest="print_numbers", action="store_true",
                        help="print the plotted numbers as 'key value' lines on stdout")
    parser.add_argument("--skip", type=float, default=0.0, metavar="SECONDS",
                        help="leave out t < SECONDS (start-up transient) from the formation "
                             "distance statistics of --print (the metrics are formsim's own)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    run = Run(cli.open_run(args.run))
    if len(run.time) == 0:
        raise cli.InputError(f"{args.run}: /time is empty, nothing to plot")
    outdir, stem = plotting.output_location(args.run, args.outdir)
    notes = []
    figures = make_figures(run, notes)
    for note in notes:
        print(f"plot_run.py: warning: {note}", file=sys.stderr)
    for name, fig in figures.items():
        if fig is None:
            print(f"plot_run.py: note: {name} skipped, the file has no data for it",
                  file=sys.stderr)
            continue
        for path in plotting.save(fig, outdir, f"{stem}_{name}", args.format):
            print(f"wrote {path}", file=sys.stderr)
    if args.print_numbers:
        for key, value in summary(run, args.skip).items():
            print(f"{key} {value:.10g}")
    return 0


if __name__ == "__main__":
    sys.exit(cli.run_cli(main, "plot_run.py"))
