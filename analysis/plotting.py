"""Matplotlib plumbing shared by plot_run.py and plot_sweep.py (headless, PNG/SVG output).

matplotlib is imported on the first figure, not with this module: a script that refuses its
input (most bad-input exits) then answers in a fraction of the time.
"""

import argparse
import os

FORMATS = ("png", "svg")


def pyplot():
    """matplotlib.pyplot on the Agg backend (analysis runs on cluster nodes and in CI without a
    display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def format_list(text):
    """argparse type for --format: comma-separated subset of FORMATS."""
    formats = [f.strip().lower() for f in text.split(",") if f.strip()]
    bad = [f for f in formats if f not in FORMATS]
    if bad or not formats:
        raise argparse.ArgumentTypeError(
            f"unknown format {', '.join(bad) or repr(text)}; choose from {', '.join(FORMATS)}")
    return formats


def add_output_args(parser):
    parser.add_argument("-o", "--outdir", help="output directory (default: next to the input)")
    parser.add_argument("--format", type=format_list, default=list(FORMATS),
                        help="comma-separated image formats (default: png,svg)")


def new_axes(title, xlabel, ylabel, figsize=(8, 5)):
    fig, ax = pyplot().subplots(figsize=figsize, constrained_layout=True)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return fig, ax


def save(fig, outdir, stem, formats):
    """Write fig as OUTDIR/STEM.<fmt> for each format, close it, return the paths."""
    os.makedirs(outdir, exist_ok=True)
    paths = []
    for fmt in formats:
        path = os.path.join(outdir, f"{stem}.{fmt}")
        fig.savefig(path, dpi=120)
        paths.append(path)
    pyplot().close(fig)
    return paths


def output_location(input_path, outdir):
    """(directory, file stem) for the figures of INPUT_PATH."""
    stem = os.path.splitext(os.path.basename(input_path))[0]
    return outdir or os.path.dirname(os.path.abspath(input_path)), stem


def robot_colours(names):
    """A stable colour per robot, so one robot looks the same in every figure of a run."""
    cycle = pyplot().rcParams["axes.prop_cycle"].by_key()["color"]
    return {name: cycle[i % len(cycle)] for i, name in enumerate(names)}


def line_by_label(ax, label):
    """The Line2D with this legend label (used by tests and --print to read plotted data)."""
    for line in ax.get_lines():
        if line.get_label() == label:
            return line
    raise KeyError(label)


def draw_world(ax, scene):
    """The static world of a run's scene (formsim.RunFile.scene) under the trajectories: the map
    grid (occupied black, unknown grey), walls and boxes; nothing for a file without /scene
    (None)."""
    import numpy as np
    from matplotlib.patches import Rectangle
    from matplotlib.transforms import Affine2D

    if scene is None:
        return
    world = scene["world"]
    grid = world["map"]
    if grid is not None:
        cells = grid["cells"].astype(float)
        shade = np.where(cells < 0, 0.8, 1.0 - np.clip(cells, 0, 100) / 100.0)
        h, w = cells.shape
        x0, y0 = grid["origin"][:2]  # ROS maps in practice have yaw 0; the viewer draws the same
        r = grid["resolution"]
        ax.imshow(shade, cmap="gray", vmin=0.0, vmax=1.0, origin="lower", zorder=0,
                  extent=(x0, x0 + w * r, y0, y0 + h * r))
    for wall in world["walls"]:
        points = wall["points"]
        xy = np.vstack([points, points[:1]]) if wall["closed"] else points
        ax.plot(xy[:, 0], xy[:, 1], color="0.2", linewidth=1.5, zorder=1)
    for cx, cy, sx, sy, angle in world["boxes"]:
        box = Rectangle((cx - sx / 2, cy - sy / 2), sx, sy, facecolor="0.6", edgecolor="0.2",
                        zorder=1)
        box.set_transform(Affine2D().rotate_around(cx, cy, angle) + ax.transData)
        ax.add_patch(box)
