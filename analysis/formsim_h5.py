"""Read formsim HDF5 files (docs/hdf5_layout.md) into plain numpy arrays and dicts.

The loaders copy everything they need out of the file, so callers never hold an open h5py
handle. Optional datasets that are absent are simply missing from the returned dicts; a file
that is not a formsim file raises FormsimFileError with a message meant for a human.
"""

import functools
import os
import sys
from dataclasses import dataclass, field

import h5py
import numpy as np

STATUS_OK = "ok"


class FormsimFileError(Exception):
    """The input is missing, unreadable or does not follow the formsim layout."""


def decode(value):
    """Turn HDF5 strings (variable- or fixed-length, scalar or 1-element array) into str.

    h5py returns str for variable-length attributes but bytes / numpy.bytes_ for fixed-length
    ones, and a C++ writer may pick either, so every string read goes through here.
    """
    if isinstance(value, np.ndarray) and value.shape == (1,):
        value = value[0]
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8").rstrip("\0")
    if isinstance(value, np.generic):
        return value.item()
    return value


def decode_column(array):
    """Decode a 1-D string dataset to a numpy str array; leave numeric columns alone."""
    if array.dtype.kind in "SO":
        return np.array([decode(v) for v in array], dtype=str)
    return array


def _open(path, kind):
    """Open PATH and check that it is a formsim file of the given kind."""
    if not os.path.exists(path):
        raise FormsimFileError(f"{path}: no such file")
    try:
        handle = h5py.File(path, "r")
    except OSError as exc:
        raise FormsimFileError(f"{path}: not an HDF5 file ({exc})") from None
    found = decode(handle.attrs["kind"]) if "kind" in handle.attrs else None
    if found != kind:
        handle.close()
        if found is None:
            raise FormsimFileError(f"{path}: not a formsim file (no root attribute 'kind')")
        raise FormsimFileError(f"{path}: formsim file of kind '{found}', expected '{kind}'")
    return handle


def _attrs(obj):
    return {key: decode(obj.attrs[key]) for key in obj.attrs}


@dataclass
class Robot:
    name: str
    attrs: dict
    series: dict  # dataset name -> numpy array: every dataset of the robot's group
    metrics: dict = field(default_factory=dict)
    # dataset name -> its attributes (`unit`, `description`, `rows`; empty in files before 0.2)
    series_attrs: dict = field(default_factory=dict)

    def unit(self, key):
        """The recorded unit of series KEY, or None where the file does not say."""
        return self.series_attrs.get(key, {}).get("unit")

    @property
    def leader(self):
        """Name of the robot this one follows, or None for a leader."""
        return self.attrs.get("leader") or None

    @property
    def is_follower(self):
        return self.leader is not None

    @property
    def d_target(self):
        return _float_or_none(self.attrs.get("d_target"))

    @property
    def band(self):
        return _float_or_none(self.attrs.get("band"))


def _float_or_none(value):
    return None if value is None else float(value)


@dataclass
class Run:
    path: str
    attrs: dict
    time: np.ndarray
    robots: dict  # name -> Robot, in file order

    @property
    def followers(self):
        return [r for r in self.robots.values() if r.is_follower]

    @property
    def scenario_yaml(self):
        return self.attrs.get("scenario", "")


def _layout_errors(read):
    """Report a file that breaks the layout in an unforeseen way as FormsimFileError."""
    @functools.wraps(read)
    def wrapper(path, *args):
        try:
            return read(path, *args)
        except (KeyError, ValueError, TypeError, AttributeError, OSError) as exc:
            raise FormsimFileError(f"{path}: does not follow the formsim layout ({exc})") from None
    return wrapper


@_layout_errors
def read_run(path):
    """Read a run file: root attributes, /time, every robot's datasets (with their attributes)
    and metrics."""
    with _open(path, "run") as f:
        if "time" not in f or "robots" not in f:
            raise FormsimFileError(f"{path}: run file without /time or /robots")
        time = f["time"][:].astype(float)
        metrics = f["metrics"] if "metrics" in f else {}
        robots = {}
        for name, group in f["robots"].items():
            series, series_attrs = _read_series(path, f"/robots/{name}", group, time)
            robot_metrics = ({k: float(v[()]) for k, v in metrics[name].items()}
                             if name in metrics else {})
            robots[name] = Robot(name, _attrs(group), series, robot_metrics, series_attrs)
        return Run(path, _attrs(f), time, robots)


def _read_series(path, where, group, time):
    """Every dataset of a robot group, found by walking it, and each one's attributes.

    formsim writes each dataset's `unit` and `description`, and `rows` where its rows pair one
    to one with another dataset's entries ("time": one row per /time entry); the shapes are
    checked by that, so no list of series names is kept here.
    """
    series, attrs = {}, {}
    for key, obj in group.items():
        if isinstance(obj, h5py.Dataset):
            series[key] = obj[()]
            attrs[key] = _attrs(obj)
    for key, info in attrs.items():
        rows = info.get("rows")
        if rows == "time":
            expected = len(time)
        elif rows in series:
            expected = len(series[rows])
        elif rows is None:
            continue
        else:
            raise FormsimFileError(f"{path}: {where}/{key} pairs its rows with '{rows}', "
                                   f"which {where} does not hold")
        _check_shape(path, f"{where}/{key}", series[key],
                     (expected,) + (None,) * (series[key].ndim - 1))
    if "path" in series:
        _check_shape(path, f"{where}/path", series["path"], (None, 2))
    return series, attrs


def _check_shape(path, name, array, expected):
    # Plotting arrays of the wrong shape would fail deep inside matplotlib; say it here.
    ok = len(array.shape) == len(expected) and all(
        e is None or e == s for e, s in zip(expected, array.shape))
    if not ok:
        shape = tuple("M" if e is None else e for e in expected)
        raise FormsimFileError(f"{path}: {name} has shape {array.shape}, expected {shape}")


@dataclass
class Sweep:
    path: str
    attrs: dict
    index: np.ndarray
    seed: np.ndarray
    status: np.ndarray   # str
    message: np.ndarray  # str
    params: dict         # dotted key -> column (float or str), rows sorted by index
    metrics: dict        # "robot/metric" -> float column
    wall_time: np.ndarray = None
    cause: np.ndarray = None  # str: why a broken run broke ("" otherwise); None in older files


@_layout_errors
def read_sweep(path):
    """Read a sweep (or shard) file's /runs columns, rows sorted by run index."""
    with _open(path, "sweep") as f:
        if "runs" not in f:
            raise FormsimFileError(f"{path}: sweep file without /runs")
        runs = f["runs"]
        for column in ("index", "seed", "status"):
            if column not in runs:
                raise FormsimFileError(f"{path}: /runs/{column} is missing")
        index = runs["index"][:]
        # A shard or an unfinished merge need not be sorted; the expansion order is what counts.
        order = np.argsort(index, kind="stable")

        def column(dataset):
            data = dataset[:]
            if data.shape != index.shape:
                raise FormsimFileError(
                    f"{path}: {dataset.name} has shape {data.shape}, expected {index.shape}")
            return decode_column(data)[order]

        params = {}
        if "params" in runs:
            runs["params"].visititems(
                lambda name, obj: params.__setitem__(name, column(obj))
                if isinstance(obj, h5py.Dataset) else None)
        metrics = {}
        if "metrics" in runs:
            runs["metrics"].visititems(
                lambda name, obj: metrics.__setitem__(name, column(obj).astype(float))
                if isinstance(obj, h5py.Dataset) else None)
        n = len(index)
        return Sweep(
            path=path,
            attrs=_attrs(f),
            index=index[order],
            seed=column(runs["seed"]),
            status=column(runs["status"]),
            message=column(runs["message"]) if "message" in runs else np.full(n, "", dtype=str),
            params=params,
            metrics=metrics,
            wall_time=column(runs["wall_time"]) if "wall_time" in runs else None,
            cause=column(runs["cause"]) if "cause" in runs else None,
        )


@dataclass
class Scene:
    """What a run looked like, from its /scene (docs/hdf5_layout.md, "The scene")."""

    robots: dict  # name -> {"length", "width", "controller", "params", "laser" (dict or None)}
    boxes: list   # (center (2,), size (2,), angle)
    walls: list   # (points (M, 2), closed)
    grid: dict = None  # {"cells" (H, W) int8, "resolution", "origin" (x, y, theta)}, or None


def _table(group, rows):
    """A /scene parameter table as one {name: value} dict per row (vectors as arrays)."""
    out = [{} for _ in range(rows)]
    for name, obj in group.items():
        if isinstance(obj, h5py.Group):  # ragged: values[offset[i]:offset[i + 1]]
            values, offset = obj["values"][:], obj["offset"][:]
            column = [values[offset[i]:offset[i + 1]] for i in range(rows)]
        else:
            column = [decode(v) for v in obj[:]]
        for row, value in zip(out, column):
            row[name] = value
    return out


@_layout_errors
def read_scene(path, run="/"):
    """The /scene of the run at RUN of PATH ("/" for a run file or series part,
    "/series/<index>" in a sweep file); None for a file written before formsim kept one."""
    with h5py.File(path, "r") as f:
        if "scene" not in f[run]:
            return None
        s = f[run]["scene"]
        r = s["robots"]
        names = list(decode_column(r["name"][:]))
        body = _table(r["body"], len(names))
        robots = {n: {"length": float(b["length"]), "width": float(b["width"]), "laser": None}
                  for n, b in zip(names, body)}
        lasers = r["laser"]
        for i, params in zip(lasers["robot"][:], _table(lasers["params"], len(lasers["robot"]))):
            robots[names[i]]["laser"] = params
        for ctype, c in s["controllers"].items():
            for i, params in zip(c["robot"][:], _table(c["params"], len(c["robot"]))):
                robots[names[i]].update(controller=ctype, params=params)
        w = s["world"]
        boxes = list(zip(w["boxes/center"][:], w["boxes/size"][:], w["boxes/angle"][:]))
        points, offset = w["walls/points"][:], w["walls/offset"][:]
        walls = [(points[offset[i]:offset[i + 1]], bool(c))
                 for i, c in enumerate(w["walls/closed"][:])]
        grid = None
        if "grid" in w:
            g = w["grid"]
            grid = {"cells": g["cells"][:], "resolution": float(g.attrs["resolution"]),
                    "origin": tuple(float(g.attrs[k])
                                    for k in ("origin_x", "origin_y", "origin_theta"))}
        return Scene(robots, boxes, walls, grid)


def provenance(attrs):
    """One-line origin of a file for figure titles: scenario/experiment, seed, revision."""
    name = attrs.get("scenario_name") or os.path.basename(str(attrs.get("experiment_file", "")))
    parts = [name or "?"]
    if "seed" in attrs:
        parts.append(f"seed {attrs['seed']}")
    parts.append(f"rev {attrs.get('git_revision', 'unknown')}")
    return ", ".join(parts)


def run_cli(main, prog):
    """Run main(); turn FormsimFileError into a one-line message and exit status 2."""
    try:
        return main()
    except FormsimFileError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
