"""Write small synthetic formsim HDF5 files that follow docs/hdf5_layout.md.

The C++ writer is not finished, so these stand in for `formsim run` / `formsim sweep` output.
`strings="fixed"` writes fixed-length byte strings instead of h5py's variable-length ones,
because a C++ writer may choose either and the loader must read both.
"""

import h5py
import numpy as np

HEAD_MARGINS = [0.40, 0.35, 0.30, 0.25, 0.20, 0.15, 0.10]
SEEDS = [1, 2, 3]
DT = 0.05


def _str_attr(obj, name, value, strings):
    if strings == "fixed":
        obj.attrs.create(name, np.bytes_(value.encode()))
    else:
        obj.attrs[name] = value


def _str_column(values, strings):
    if strings == "fixed":
        width = max(1, max(len(v) for v in values))
        return np.array([v.encode() for v in values], dtype=f"S{width}")
    return np.array(values, dtype=h5py.string_dtype())


def eight(s):
    """A figure eight through (0, 0), leaving it towards the top right, s in [0, 2π)."""
    return np.stack([4.0 * np.sin(s), 2.0 * np.sin(2.0 * s)], axis=-1)


def heading(xy):
    d = np.gradient(xy, axis=0)
    return np.arctan2(d[:, 1], d[:, 0])


def pose(xy):
    return np.column_stack([xy, heading(xy)])


# What the formsim writer records beside the poses (sim/recorder.cpp): here deliberately not
# what recomputing them from truth, estimate and formation_target would give, so a reader that
# recomputes instead of reading them fails its test.
DERIVED = ("localization_error", "heading_error")
FOLLOWER_DERIVED = ("target_distance", "distance_error")


def _describe(dataset, key):
    # The attributes formsim's io/run_file.cpp gives each dataset (the text is the test's own).
    dataset.attrs["unit"] = "m"
    dataset.attrs["description"] = f"synthetic {key}"
    if key != "path":
        dataset.attrs["rows"] = "time"


def write_run(path, strings="vlen", minimal=False, n=400, old=False):
    """A leader on the eight and two followers, `dist` (distance) and `off` (offset).

    With minimal=True only /time and the leader's truth are written (no optional data).
    With old=True the file is as formsim wrote it before it recorded derived series: no
    localization_error, heading_error, target_distance, distance_error, and no dataset
    attributes. Returns the arrays written, so tests can compute expectations from them.
    """
    rng = np.random.default_rng(7)
    time = np.arange(n) * DT
    s = 2 * np.pi * np.arange(n) / n
    leader = pose(eight(s))
    # The distance follower trails along the track; its distance settles from 2.5 m to 2 m.
    lag = 0.5 + 0.1 * np.exp(-time / 3.0)
    dist = pose(eight(s - lag))
    distance = 2.0 + 0.5 * np.exp(-time / 3.0) + 0.05 * np.sin(time)
    # The offset follower: optimal point = leader + offset rotated by the leader's heading.
    offset = np.array([-1.0, 1.0])
    c, si = np.cos(leader[:, 2]), np.sin(leader[:, 2])
    target = leader[:, :2] + np.column_stack([c * offset[0] - si * offset[1],
                                              si * offset[0] + c * offset[1]])
    target[:3] = np.nan  # no optimal point before the second leader path point arrives
    off_xy = np.where(np.isnan(target), 0.0, target) + 0.3 * np.exp(-time / 4.0)[:, None]
    off = pose(off_xy)
    # Odometry drifts away from the truth; AMCL stays within a few centimetres.
    drift = np.column_stack([0.02 * time, -0.01 * time, 0.001 * time])
    data = {}
    with h5py.File(path, "w") as f:
        for name, value in [("formsim_version", "0.1.0"), ("git_revision", "abc1234def56"),
                            ("kind", "run"), ("scenario_name", "eight_offset"),
                            ("scenario_file", "scenarios/eight_offset.yaml"),
                            ("scenario", "name: eight_offset\nseed: 42\n"),
                            ("end_reason", "duration")]:
            _str_attr(f, name, value, strings)
        f.attrs["seed"] = np.uint64(42)
        f.attrs["dt"] = DT
        f.attrs["ticks"] = np.uint64(n)
        f["time"] = time
        data["time"] = time
        robots = {"leader": dict(truth=leader)}
        metrics = {}
        if not minimal:
            robots["leader"].update(
                odom=leader + drift, estimate=leader + rng.normal(0, 0.02, leader.shape),
                cmd=np.column_stack([np.full(n, 0.5), np.gradient(leader[:, 2], DT)]),
                path=eight(np.linspace(0, 2 * np.pi, 60)), particles=np.full(n, 500.0))
            robots["dist"] = dict(truth=dist, odom=dist - drift, estimate=dist - drift,
                                  formation_distance=distance)
            robots["off"] = dict(truth=off, odom=off + 2 * drift, estimate=off + 2 * drift,
                                 formation_distance=np.hypot(*(off[:, :2] - leader[:, :2]).T),
                                 formation_target=target, path=target[3:])
            if not old:
                wobble = 0.5 + 0.25 * np.sin(0.7 * time)
                for name, series in robots.items():
                    series["localization_error"] = wobble * (1 + len(name))
                    series["heading_error"] = 0.01 * np.cos(time) * len(name)
                robots["dist"]["target_distance"] = 3.0 + np.cos(time)
                robots["dist"]["distance_error"] = -0.2 + 0.1 * np.sin(2 * time)
                robots["off"]["target_distance"] = 1.0 + 0.1 * time
                robots["off"]["distance_error"] = 0.3 * np.exp(-time)
        attrs = {"leader": dict(controller="giovanni", localization="amcl"),
                 "dist": dict(controller="distance_follower", localization="odometry",
                              leader="leader", d_target=2.0, band=0.1),
                 "off": dict(controller="offset_follower", localization="odometry",
                             leader="leader", d_target=float(np.hypot(*offset)), band=0.2)}
        for name, series in robots.items():
            g = f.create_group(f"robots/{name}")
            for key, value in attrs[name].items():
                if isinstance(value, str):
                    _str_attr(g, key, value, strings)
                else:
                    g.attrs[key] = value
            for key, value in series.items():
                g[key] = value
                if not old:
                    _describe(g[key], key)
            f[f"metrics/{name}/distance_travelled"] = 12.5
            f[f"metrics/{name}/collisions"] = 0.0
        if not minimal:
            # Per-tick metrics: by construction unlike any statistic of the 400 records.
            metrics["dist"] = dict(distance_error_mean=-0.0123, distance_error_abs_mean=0.0456,
                                   distance_error_rms=0.0789, formation_error_mean=0.321,
                                   formation_error_sum=1234.5, time_in_formation=0.875)
            metrics["off"] = dict(distance_error_mean=0.111, formation_error_mean=0.222)
            metrics["leader"] = dict(localization_error_rms=0.0333, heading_error_rms=0.0044)
            for name, values in metrics.items():
                for key, value in values.items():
                    f[f"metrics/{name}/{key}"] = value
        data["metrics"] = {name: dict(distance_travelled=12.5, collisions=0.0, **values)
                           for name, values in metrics.items()}
        data["robots"] = robots
        data["attrs"] = attrs
    return data


def write_sweep(path, strings="vlen"):
    """The headMargin study: 7 values x 3 seeds, rows stored out of index order.

    0.20 has one broken run, 0.15 one failed run (NaN metrics), 0.10 breaks for every seed,
    0.30 has an ok run whose metric is NaN (absent), which must count as neither.
    Returns the columns (in index order) for the tests.
    """
    rng = np.random.default_rng(3)
    hm = np.repeat(HEAD_MARGINS, len(SEEDS))
    seed = np.tile(np.array(SEEDS, dtype=np.uint64), len(HEAD_MARGINS))
    n = len(hm)
    err = 0.1 + 0.5 * hm + rng.normal(0, 0.01, n)
    status = np.full(n, "ok", dtype=object)
    message = np.full(n, "", dtype=object)
    status[hm == 0.20] = ["ok", "broken", "ok"]
    status[hm == 0.15] = ["ok", "ok", "failed"]
    status[hm == 0.10] = "broken"
    message[status == "broken"] = "follower lost the leader"
    message[status == "failed"] = "NaN pose"
    err[status == "failed"] = np.nan
    err[np.flatnonzero(hm == 0.30)[1]] = np.nan
    columns = dict(index=np.arange(n, dtype=np.uint64), seed=seed, head_margin=hm,
                   error=err, status=status.astype(str), message=message.astype(str),
                   collisions=np.where(status == "failed", np.nan, 0.0))
    order = rng.permutation(n)  # a merge in progress: rows not yet sorted by index
    with h5py.File(path, "w") as f:
        for name, value in [("formsim_version", "0.1.0"), ("git_revision", "abc1234def56"),
                            ("kind", "sweep"), ("experiment", "name: head_margin\n"),
                            ("experiment_hash", "0123abcd"),
                            ("experiment_file", "experiments/head_margin.yaml"),
                            ("base_scenario", "name: eight_offset\n")]:
            _str_attr(f, name, value, strings)
        f.attrs["run_count"] = np.uint64(n)
        runs = f.create_group("runs")
        runs["index"] = columns["index"][order]
        runs["seed"] = seed[order]
        runs["params/robots.follower.controller.head_margin"] = hm[order]
        runs["params/robots.follower.controller.speed_mode"] = _str_column(
            ["multistep"] * n, strings)
        runs["metrics/follower/formation_error_mean"] = err[order]
        runs["metrics/follower/collisions"] = columns["collisions"][order]
        runs["status"] = _str_column(list(columns["status"][order]), strings)
        runs["message"] = _str_column(list(columns["message"][order]), strings)
        runs["wall_time"] = rng.uniform(1, 2, n)
    return columns
