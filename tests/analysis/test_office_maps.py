"""scenarios/maps/make_office_map.py and the office scenarios: the checked-in maps and routes
are what the command in their headers writes, byte for byte; the scenarios drive the routes
the generator wrote; every route point and segment, and the start, is 0.6 m clear of every
occupied cell's square (checked here on the PGM, independently of the generator's own check);
and a robot that knows where it is drives each route to its end without touching anything."""

import json
import math
import os
import re
import subprocess
import sys

import h5py
import numpy as np
import pytest
import yaml

from conftest import TOP, formsim_cli

MAPS = os.path.join(TOP, "scenarios", "maps")
OFFICES = {"office20": (12.0, 15.0), "office50": (25.0, 35.0),   # route length bounds, m
           "office50_slam": (25.0, 35.0)}


def read_map(name):
    """(occupied cells as a bool array, row 0 at the bottom; resolution; origin x, y)."""
    with open(os.path.join(MAPS, name + ".yaml")) as f:
        meta = yaml.safe_load(f)
    raw = open(os.path.join(MAPS, meta["image"]), "rb").read()
    m = re.match(rb"P5\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s+255\s", raw)
    w, h = int(m.group(1)), int(m.group(2))
    img = np.frombuffer(raw[m.end():], np.uint8).reshape(h, w)[::-1]
    occ = (1.0 - img / 255.0) > meta["occupied_thresh"]   # trinary, negate 0
    return occ, meta["resolution"], meta["origin"][:2]


def clearance_of(points, occ, res, origin):
    """The smallest exact distance from the points to the occupied cells' squares."""
    jj, ii = np.nonzero(occ)
    cx, cy = origin[0] + (ii + 0.5) * res, origin[1] + (jj + 0.5) * res
    best = math.inf
    for p in points:
        near = (abs(cx - p[0]) < 2) & (abs(cy - p[1]) < 2)
        dx = np.maximum(abs(cx[near] - p[0]) - res / 2, 0.0)
        dy = np.maximum(abs(cy[near] - p[1]) - res / 2, 0.0)
        if near.any():
            best = min(best, float(np.min(np.hypot(dx, dy))))
    return best


def route(name):
    with open(os.path.join(MAPS, name + "_route.yaml")) as f:
        return yaml.safe_load(f)


def scenario(name):
    with open(os.path.join(TOP, "scenarios", name + "_global.yaml")) as f:
        return yaml.safe_load(f)


def test_the_command_in_the_header_writes_the_checked_in_files(tmp_path):
    for name in OFFICES:
        first = open(os.path.join(MAPS, name + ".yaml")).readline()
        command = first.split("regenerate with: ")[1].split()
        assert command[0] == "make_office_map.py"
        subprocess.run([sys.executable, os.path.join(MAPS, command[0]), *command[1:], "--out",
                        str(tmp_path)], check=True, capture_output=True, timeout=60)
        for suffix in (".yaml", ".pgm", "_route.yaml"):
            with open(tmp_path / (name + suffix), "rb") as a, \
                    open(os.path.join(MAPS, name + suffix), "rb") as b:
                assert a.read() == b.read(), name + suffix


@pytest.mark.parametrize("name", OFFICES)
def test_the_route_is_clear_and_the_scenario_drives_it(name):
    r, s = route(name), scenario(name)
    robot = s["robots"]["solo"]
    assert robot["start"] == r["start"]
    assert robot["path"]["type"] == "points" and robot["path"]["points"] == r["points"]
    assert s["world"]["map"] == f"maps/{name}.yaml"
    pts = np.array(r["points"], float)
    assert tuple(pts[0]) == tuple(r["start"][:2])
    length = float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))
    lo, hi = OFFICES[name]
    assert lo <= length <= hi and length == pytest.approx(r["length"], abs=1e-3)
    # Every segment sampled every 0.01 m: the exact distance of a segment is at most 0.005 m
    # below its samples'.
    samples = np.concatenate([np.linspace(pts[k], pts[k + 1],
                                          max(2, int(math.ceil(np.hypot(*(pts[k + 1] - pts[k]))
                                                               / 0.01)) + 1))
                              for k in range(len(pts) - 1)])
    occ, res, origin = read_map(name)
    assert clearance_of(samples, occ, res, origin) >= 0.605
    assert clearance_of([pts[0]], occ, res, origin) >= 0.6
    # The duration leaves a minute beyond the route at the controller's speed.
    assert s["duration"] >= length / robot["controller"]["speed"] + 60


@pytest.mark.parametrize("name", OFFICES)
def test_a_robot_on_the_truth_drives_the_route_without_contact(name, tmp_path):
    s = scenario(name)
    robot = s["robots"]["solo"]
    robot["localization"] = "truth"
    del robot["amcl"], robot["laser"]
    s["world"]["map"] = os.path.join(MAPS, name + ".yaml")
    path = tmp_path / "truth.yaml"
    path.write_text(yaml.safe_dump(s))
    out = tmp_path / "truth.h5"
    metrics = json.loads(formsim_cli("run", path, "-o", out, "--json").stdout)["solo"]
    assert metrics["collisions"] == 0 and metrics["contact_time"] == 0
    assert metrics["path_error_max"] < 0.05
    with h5py.File(out) as f:
        assert f.attrs["end_reason"].decode() == "finished"
        assert "finish_time" in f["/robots/solo"].attrs
