"""The loader reads the documented layout, both string flavours, and rejects other files."""

import h5py
import numpy as np
import pytest

import formsim_h5
import synthetic


def test_run_attrs_series_and_roles(run_file):
    path, data = run_file
    run = formsim_h5.read_run(path)
    assert run.attrs["kind"] == "run"
    assert run.attrs["scenario_name"] == "eight_offset"
    assert run.attrs["seed"] == 42 and isinstance(run.attrs["seed"], int)
    assert run.scenario_yaml.startswith("name: eight_offset")
    np.testing.assert_array_equal(run.time, data["time"])
    assert set(run.robots) == {"leader", "dist", "off"}
    assert [r.name for r in run.followers] == ["dist", "off"]
    leader, dist = run.robots["leader"], run.robots["dist"]
    assert not leader.is_follower and leader.d_target is None
    assert dist.leader == "leader" and dist.d_target == 2.0 and dist.band == 0.1
    assert dist.attrs["controller"] == "distance_follower"
    assert "path" in leader.series and "formation_target" not in dist.series
    for name, series in data["robots"].items():
        for key, value in series.items():
            np.testing.assert_array_equal(run.robots[name].series[key], value)
    assert leader.metrics == data["metrics"]["leader"]
    # Found by walking the file, each with the attributes the writer gave it.
    assert set(dist.series) == set(data["robots"]["dist"])
    assert dist.unit("target_distance") == "m"
    assert dist.series_attrs["target_distance"]["rows"] == "time"


def test_every_dataset_is_found_with_its_attributes(tmp_path):
    # The opt-in series a hand-copied list of names once missed: scans, particle clouds,
    # contact begins, waiting flags, and a series no reader knows yet.
    path = tmp_path / "run.h5"
    data = synthetic.write_run(path)
    n = len(data["time"])
    extra = {"scan": (np.full((7, 5), 2.5), "scan_time"), "scan_time": (np.arange(7.0), None),
             "particle_time": (np.array([1.0, 2.0]), None),
             "particle_offset": (np.array([0, 3, 5], dtype=np.uint64), None),
             "particle_pose": (np.zeros((5, 3), dtype=np.float32), None),
             "particle_weight": (np.full(5, 0.2, dtype=np.float32), None),
             "contact_time": (np.array([0.5]), None),
             "waiting": (np.zeros(n, dtype=np.uint8), "time"),
             "future_series": (np.ones(n), "time")}
    with h5py.File(path, "a") as f:
        for key, (value, rows) in extra.items():
            f[f"robots/leader/{key}"] = value
            f[f"robots/leader/{key}"].attrs["unit"] = "s"
            f[f"robots/leader/{key}"].attrs["description"] = key
            if rows:
                f[f"robots/leader/{key}"].attrs["rows"] = rows
    leader = formsim_h5.read_run(str(path)).robots["leader"]
    for key, (value, _) in extra.items():
        np.testing.assert_array_equal(leader.series[key], value)
        assert leader.series_attrs[key]["description"] == key
    with h5py.File(path, "a") as f:
        del f["robots/leader/scan_time"]
        f["robots/leader/scan_time"] = np.arange(6.0)
    with pytest.raises(formsim_h5.FormsimFileError, match=r"scan has shape \(7, 5\)"):
        formsim_h5.read_run(str(path))


def test_minimal_run_has_only_what_was_written(tmp_path):
    path = tmp_path / "min.h5"
    synthetic.write_run(path, minimal=True)
    run = formsim_h5.read_run(str(path))
    assert list(run.robots) == ["leader"]
    assert list(run.robots["leader"].series) == ["truth"]
    assert run.followers == []


def test_sweep_columns_sorted_and_decoded(sweep_file):
    path, cols = sweep_file
    sweep = formsim_h5.read_sweep(path)
    np.testing.assert_array_equal(sweep.index, cols["index"])
    np.testing.assert_array_equal(sweep.seed, cols["seed"])
    np.testing.assert_array_equal(sweep.status, cols["status"])
    np.testing.assert_array_equal(sweep.message, cols["message"])
    assert sweep.status.dtype.kind == "U"
    hm = sweep.params["robots.follower.controller.head_margin"]
    np.testing.assert_array_equal(hm, cols["head_margin"])
    assert list(sweep.params["robots.follower.controller.speed_mode"][:2]) == ["multistep"] * 2
    np.testing.assert_array_equal(sweep.metrics["follower/formation_error_mean"], cols["error"])
    assert sweep.attrs["kind"] == "sweep" and sweep.attrs["run_count"] == len(cols["index"])


def _write_plain(path, **attrs):
    with h5py.File(path, "w") as f:
        f["data"] = np.zeros(3)
        for key, value in attrs.items():
            f.attrs[key] = value


@pytest.mark.parametrize("reader", [formsim_h5.read_run, formsim_h5.read_sweep])
def test_bad_files_raise_clear_errors(tmp_path, reader):
    with pytest.raises(formsim_h5.FormsimFileError, match="no such file"):
        reader(str(tmp_path / "missing.h5"))
    text = tmp_path / "notes.h5"
    text.write_text("not hdf5\n")
    with pytest.raises(formsim_h5.FormsimFileError, match="not an HDF5 file"):
        reader(str(text))
    plain = tmp_path / "plain.h5"
    _write_plain(plain)
    with pytest.raises(formsim_h5.FormsimFileError, match="not a formsim file"):
        reader(str(plain))
    other = tmp_path / "other.h5"
    _write_plain(other, kind="table")
    with pytest.raises(formsim_h5.FormsimFileError, match="kind 'table'"):
        reader(str(other))


def test_wrong_kind_and_malformed_shapes(tmp_path):
    sweep = tmp_path / "sweep.h5"
    synthetic.write_sweep(sweep)
    with pytest.raises(formsim_h5.FormsimFileError, match="kind 'sweep', expected 'run'"):
        formsim_h5.read_run(str(sweep))
    run = tmp_path / "run.h5"
    synthetic.write_run(run)
    with h5py.File(run, "a") as f:
        attrs = dict(f["robots/dist/formation_distance"].attrs)
        del f["robots/dist/formation_distance"]
        f["robots/dist/formation_distance"] = np.zeros(5)
        f["robots/dist/formation_distance"].attrs.update(attrs)
    with pytest.raises(formsim_h5.FormsimFileError, match="formation_distance has shape"):
        formsim_h5.read_run(str(run))


def test_numeric_robot_attrs_written_as_strings(tmp_path):
    # The layout does not give the type of d_target/band; a writer keeping all robot attributes
    # in one string map would store "2.0", which must read the same as the double 2.0.
    path = tmp_path / "run.h5"
    synthetic.write_run(path)
    with h5py.File(path, "a") as f:
        f["robots/dist"].attrs["d_target"] = "2.0"
        f["robots/dist"].attrs["band"] = "0.1"
    dist = formsim_h5.read_run(str(path)).robots["dist"]
    assert dist.d_target == 2.0 and dist.band == 0.1
