"""plot_run draws the world of a run's /scene (formsim.RunFile.scene) under the trajectories:
the map of an AMCL run, the walls and boxes of another; a file without /scene gets none."""

import numpy as np
import pytest
from matplotlib.patches import Rectangle

import formsim
import plot_run


def trajectory(path):
    return plot_run.make_figures(formsim.open(path))["trajectory"].axes[0]


def test_the_map_is_drawn_where_the_scene_puts_it(amcl_run):
    scene = formsim.open(amcl_run).scene
    grid = scene["world"]["map"]
    assert grid["cells"].shape == (160, 280) and grid["resolution"] == 0.05
    ax = trajectory(amcl_run)
    assert len(ax.images) == 1
    image = ax.images[0]
    x0, y0 = grid["origin"][:2]
    assert image.get_extent() == pytest.approx([x0, x0 + 280 * 0.05, y0, y0 + 160 * 0.05])
    # Occupied cells black, free white, unknown grey, row y from the bottom.
    shade = np.asarray(image.get_array())
    cells = grid["cells"]
    assert shade.shape == cells.shape
    assert (shade[cells == 100] == 0.0).all() and (shade[cells == 0] == 1.0).all()
    assert (shade[cells < 0] == 0.8).all()
    # The scene's bodies are the file's: the follower was made longer for this run.
    assert scene["robots"]["follower"]["body"]["length"] == 0.7


def test_walls_and_boxes_are_drawn(trio_run):
    world = formsim.open(trio_run).scene["world"]
    ax = trajectory(trio_run)
    assert not ax.images   # no map
    (cx, cy, sx, sy, angle), = world["boxes"]
    boxes = [p for p in ax.patches if isinstance(p, Rectangle)]
    assert len(boxes) == 1
    corners = boxes[0].get_transform().transform(boxes[0].get_path().vertices[:4])
    corners = ax.transData.inverted().transform(corners)
    assert corners.mean(axis=0) == pytest.approx([cx, cy])
    side = corners[1] - corners[0]
    assert np.hypot(*side) == pytest.approx(sx) and np.arctan2(side[1], side[0]) == \
        pytest.approx(angle)
    wall = world["walls"][0]["points"]
    drawn = [line for line in ax.get_lines() if line.get_label().startswith("_")
             and len(line.get_xdata()) == len(wall) + 1]
    assert len(drawn) == 1   # the closed wall, back to its first corner
    np.testing.assert_array_equal(drawn[0].get_xydata(), np.vstack([wall, wall[:1]]))
