#!/usr/bin/python3
"""Plot one formsim run file like the thesis's Figures 3.2-3.6 and 3.9-3.14.

usage: plot_run.py RUN.h5 [-o OUTDIR] [--format png,svg] [--print] [--skip SECONDS]

Writes <stem>_trajectory, <stem>_formation_distance, <stem>_target_distance and
<stem>_localisation_error; a figure whose datasets the file lacks is skipped with a note.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import formsim_h5  # noqa: E402
import plotting  # noqa: E402

# numpy 2 renamed trapz; Debian 12 ships 1.24.
_trapezoid = getattr(np, "trapezoid", None) or np.trapz

# How each pose source is drawn in the trajectory figure; the robot gives the colour.
POSE_STYLES = {
    "truth": dict(linestyle="-", linewidth=1.6),
    "odom": dict(linestyle=":", linewidth=1.2),
    "estimate": dict(linestyle="-.", linewidth=1.0),
}


def target_distance(robot):
    """|true position - formation_target| per record (NaN where the target is undefined)."""
    return np.hypot(*(robot.series["truth"][:, :2] - robot.series["formation_target"]).T)


def pose_error(robot, source):
    """Position error |source - truth| per record, source = 'estimate' or 'odom'."""
    return np.hypot(*(robot.series[source][:, :2] - robot.series["truth"][:, :2]).T)


def trajectory_figure(run, colours):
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


def formation_distance_figure(run, colours):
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


def target_distance_figure(run, colours):
    followers = [r for r in run.followers if {"formation_target", "truth"} <= r.series.keys()]
    if not followers:
        return None
    fig, ax = plotting.new_axes(
        f"Distance to optimal formation point - {formsim_h5.provenance(run.attrs)}",
        "time [s]", "distance to formation_target [m]")
    for robot in followers:
        ax.plot(run.time, target_distance(robot), color=colours[robot.name], label=robot.name)
    ax.legend(fontsize=8)
    return fig


def localisation_error_figure(run, colours):
    robots = [r for r in run.robots.values()
              if "truth" in r.series and ({"estimate", "odom"} & r.series.keys())]
    if not robots:
        return None
    fig, ax = plotting.new_axes(
        f"Localisation error - {formsim_h5.provenance(run.attrs)}",
        "time [s]", "position error [m]")
    for robot in robots:
        for source in ("estimate", "odom"):
            if source in robot.series:
                ax.plot(run.time, pose_error(robot, source), color=colours[robot.name],
                        label=f"{robot.name} |{source} - truth|", **POSE_STYLES[source])
    ax.legend(fontsize=8)
    return fig


FIGURES = {
    "trajectory": trajectory_figure,
    "formation_distance": formation_distance_figure,
    "target_distance": target_distance_figure,
    "localisation_error": localisation_error_figure,
}


def make_figures(run):
    """{figure name: Figure or None (data missing)} for every figure of FIGURES."""
    colours = plotting.robot_colours(run.robots)
    return {name: build(run, colours) for name, build in FIGURES.items()}


def summary(run, skip=0.0):
    """The numbers behind the figures, as {dotted key: float}, over records with t >= skip.

    The formation error statistics are (3.5) (signed mean) plus mean |e| and RMS, as the
    reading notes ask; the target distance is given as the thesis's sum (2.12), its mean and
    its time integral, because the sum alone depends on the step count.
    """
    keep = run.time >= skip
    t = run.time[keep]
    out = {}
    for robot in run.followers:
        key = robot.name
        if "formation_distance" in robot.series:
            d = robot.series["formation_distance"][keep]
            out[f"{key}.formation_distance.mean"] = np.nanmean(d)
            out[f"{key}.formation_distance.min"] = np.nanmin(d)
            out[f"{key}.formation_distance.max"] = np.nanmax(d)
            if robot.d_target is not None:
                e = d - robot.d_target
                out[f"{key}.formation_error.mean"] = np.nanmean(e)
                out[f"{key}.formation_error.abs_mean"] = np.nanmean(np.abs(e))
                out[f"{key}.formation_error.rms"] = np.sqrt(np.nanmean(e ** 2))
                if robot.band is not None:
                    out[f"{key}.formation_error.in_band_fraction"] = np.mean(
                        np.abs(e) <= robot.band)
        if {"formation_target", "truth"} <= robot.series.keys():
            dt = target_distance(robot)[keep]
            finite = np.isfinite(dt)
            out[f"{key}.target_distance.mean"] = np.nanmean(dt)
            out[f"{key}.target_distance.max"] = np.nanmax(dt)
            out[f"{key}.target_distance.sum"] = np.nansum(dt)
            out[f"{key}.target_distance.integral"] = _trapezoid(dt[finite], t[finite])
    for robot in run.robots.values():
        for source in ("estimate", "odom"):
            if {source, "truth"} <= robot.series.keys():
                err = pose_error(robot, source)[keep]
                out[f"{robot.name}.{source}_error.rms"] = np.sqrt(np.mean(err ** 2))
                out[f"{robot.name}.{source}_error.max"] = np.max(err)
                out[f"{robot.name}.{source}_error.final"] = err[-1]
    return {k: float(v) for k, v in out.items()}


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="plot_run.py", description=__doc__.split("\n")[1])
    parser.add_argument("run", metavar="RUN.h5")
    plotting.add_output_args(parser)
    parser.add_argument("--print", dest="print_numbers", action="store_true",
                        help="print the plotted numbers as 'key value' lines on stdout")
    parser.add_argument("--skip", type=float, default=0.0, metavar="SECONDS",
                        help="leave out t < SECONDS (start-up transient) from --print numbers")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    run = formsim_h5.read_run(args.run)
    if len(run.time) == 0:
        raise formsim_h5.FormsimFileError(f"{args.run}: /time is empty, nothing to plot")
    outdir, stem = plotting.output_location(args.run, args.outdir)
    for name, fig in make_figures(run).items():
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
