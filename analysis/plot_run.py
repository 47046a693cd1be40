#!/usr/bin/python3
"""Plot one formsim run file like the thesis's Figures 3.2-3.6 and 3.9-3.14.

usage: plot_run.py RUN.h5 [-o OUTDIR] [--format png,svg] [--print] [--skip SECONDS]

Writes <stem>_trajectory, <stem>_formation_distance, <stem>_target_distance and
<stem>_localization_error; a figure whose datasets the file lacks is skipped with a note.
Every curve is a series formsim recorded and every number a metric it computed: nothing the
simulation derives is derived again here (a file without a derived series loses that curve,
with a warning).
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import formsim_h5  # noqa: E402
import plotting  # noqa: E402

# How each pose source is drawn in the trajectory figure; the robot gives the colour.
POSE_STYLES = {
    "truth": dict(linestyle="-", linewidth=1.6),
    "odom": dict(linestyle=":", linewidth=1.2),
    "estimate": dict(linestyle="-.", linewidth=1.0),
}


def recorded(robots, key, notes, needs=()):
    """The robots of ROBOTS that recorded series KEY.

    A robot that has the series KEY is derived from (NEEDS) but not KEY itself comes from a file
    written before formsim recorded KEY: it is left out, with a note, never recomputed.
    """
    have = [r for r in robots if key in r.series]
    for r in robots:
        if key not in r.series and needs and set(needs) <= r.series.keys():
            notes.append(f"{r.name}: the file records no {key} (written by an older formsim); "
                         f"its {key} curve is left out")
    return have


def trajectory_figure(run, colours, notes):
    fig, ax = plotting.new_axes(f"Trajectories - {formsim_h5.provenance(run.attrs)}",
                                "x [m]", "y [m]", figsize=(7, 7))
    plotting.draw_world(ax, formsim_h5.read_scene(run.path))
    for name, robot in run.robots.items():
        c = colours[name]
        if "path" in robot.series:
            p = robot.series["path"]
            ax.plot(p[:, 0], p[:, 1], color=c, alpha=0.35, linewidth=4, label=f"{name} path")
        if "formation_target" in robot.series:
            # The optimal follower track (thesis Figure 3.13, green).
            t = robot.series["formation_target"]
            ax.plot(t[:, 0], t[:, 1], color=c, linestyle="--", linewidth=0.8,
                    label=f"{name} formation target")
        for source, style in POSE_STYLES.items():
            if source in robot.series:
                xy = robot.series[source]
                ax.plot(xy[:, 0], xy[:, 1], color=c, label=f"{name} {source}", **style)
        if "truth" in robot.series:
            start, end = robot.series["truth"][0], robot.series["truth"][-1]
            ax.plot(*start[:2], marker="o", color=c, linestyle="none")
            ax.plot(*end[:2], marker="s", color=c, linestyle="none")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=7, loc="best")
    return fig


def formation_distance_figure(run, colours, notes):
    followers = [r for r in run.followers if "formation_distance" in r.series]
    if not followers:
        return None
    fig, ax = plotting.new_axes(
        f"Formation distance - {formsim_h5.provenance(run.attrs)}", "time [s]", "distance [m]")
    for robot in followers:
        c = colours[robot.name]
        ax.plot(run.time, robot.series["formation_distance"], color=c,
                label=f"{robot.name} d (to {robot.leader})")
        if robot.d_target is not None:
            ax.plot(run.time[[0, -1]], [robot.d_target] * 2, color=c, linestyle="--",
                    linewidth=0.8, label=f"{robot.name} d_target = {robot.d_target:g} m")
            if robot.band is not None:
                ax.fill_between(run.time[[0, -1]], robot.d_target - robot.band,
                                robot.d_target + robot.band, color=c, alpha=0.15,
                                label=f"{robot.name} d_target ± {robot.band:g} m")
    ax.legend(fontsize=8)
    return fig


def target_distance_figure(run, colours, notes):
    followers = recorded(run.followers, "target_distance", notes, ("truth", "formation_target"))
    if not followers:
        return None
    fig, ax = plotting.new_axes(
        f"Distance to optimal formation point - {formsim_h5.provenance(run.attrs)}",
        "time [s]", "distance to formation_target [m]")
    for robot in followers:
        ax.plot(run.time, robot.series["target_distance"], color=colours[robot.name],
                label=robot.name)
    ax.legend(fontsize=8)
    return fig


def localization_error_figure(run, colours, notes):
    # A ground-truth robot's estimate is its truth: it records no error, and lacks none.
    localized = [r for r in run.robots.values() if r.attrs.get("localization") != "truth"]
    robots = recorded(localized, "localization_error", notes, ("truth", "estimate"))
    if not robots:
        return None
    fig, ax = plotting.new_axes(
        f"Localization error - {formsim_h5.provenance(run.attrs)}",
        "time [s]", "|estimate - truth| [m]")
    for robot in robots:
        ax.plot(run.time, robot.series["localization_error"], color=colours[robot.name],
                label=f"{robot.name} ({robot.attrs.get('localization', '?')})")
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "trajectory": trajectory_figure,
    "formation_distance": formation_distance_figure,
    "target_distance": target_distance_figure,
    "localization_error": localization_error_figure,
}


def make_figures(run, notes=None):
    """{figure name: Figure or None (data missing)} for every figure of FIGURES.

    NOTES, a list, receives a line for every curve left out because the file lacks its series.
    """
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
    out = {}
    for robot in run.robots.values():
        for metric, value in robot.metrics.items():
            out[f"{robot.name}.{metric}"] = value
    keep = run.time >= skip
    for robot in run.followers:
        if "formation_distance" in robot.series:
            d = robot.series["formation_distance"][keep]
            if np.isfinite(d).any():
                out[f"{robot.name}.formation_distance.mean"] = np.nanmean(d)
                out[f"{robot.name}.formation_distance.min"] = np.nanmin(d)
                out[f"{robot.name}.formation_distance.max"] = np.nanmax(d)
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
    run = formsim_h5.read_run(args.run)
    if len(run.time) == 0:
        raise formsim_h5.FormsimFileError(f"{args.run}: /time is empty, nothing to plot")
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
    sys.exit(formsim_h5.run_cli(main, "plot_run.py"))
