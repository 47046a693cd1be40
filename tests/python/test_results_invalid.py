"""Bad input passed from Python to the results API: dict scenarios with wrong types, unknown
keys, out-of-range values and NaN raise formsim.ConfigError naming "<dict>" (or the name given)
and the key; damaged and foreign files given to formsim.open raise formsim.FileError naming
the file (read in a child process first, as the CLI reads them)."""

import copy
import math
import os
import shutil
import subprocess

import h5py
import pytest
import yaml

import formsim

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SINGLE = os.path.join(TOP, "scenarios", "eight_single.yaml")

with open(SINGLE) as _f:
    BASE = yaml.safe_load(_f)
BASE["duration"] = 0.5


def edited(path, value):
    """BASE with the dotted `path` set to `value` (None: deleted)."""
    d = copy.deepcopy(BASE)
    *parents, last = path.split(".")
    node = d
    for p in parents:
        node = node.setdefault(p, {})
    if value is None:
        del node[last]
    else:
        node[last] = value
    return d


# (id, dict scenario, key the error names, text in its message)
DICT_CASES = [
    ("duration_string", edited("duration", "long"), "duration", ""),
    ("duration_nan", edited("duration", math.nan), "duration", ""),
    ("duration_negative", edited("duration", -3.0), "duration", ""),
    ("unknown_top_key", edited("durashun", 4), "durashun", "unknown"),
    ("speed_out_of_range", edited("robots.solo.controller.speed", 99.0),
     "robots.solo.controller.speed", ""),
    ("speed_nan", edited("robots.solo.controller.speed", math.nan),
     "robots.solo.controller.speed", ""),
    ("e_d_inf", edited("robots.solo.body.e_d", math.inf), "robots.solo.body.e_d", ""),
    ("unknown_controller_key", edited("robots.solo.controller.sped", 0.3),
     "robots.solo.controller.sped", "unknown"),
    ("unknown_controller_type", edited("robots.solo.controller.type", "nope"),
     "robots.solo.controller.type", "nope"),
    ("start_too_short", edited("robots.solo.start", [0.0, 0.0]), "robots.solo.start", ""),
    ("start_strings", edited("robots.solo.start", ["a", "b", "c"]), "robots.solo.start", ""),
    ("rate_zero", edited("physics.rate", 0), "physics.rate", ""),
    ("robots_a_list", edited("robots", [1, 2]), "robots", ""),
    ("record_every_float", edited("record.every", 1.5), "record.every", ""),
    ("localization_unknown", edited("robots.solo.localization", "gps"),
     "robots.solo.localization", "gps"),
    ("non_string_key", edited("world", {1: 2}), "world", "not a string"),
    ("python_object", edited("robots.solo.controller.speed", object()),
     "robots.solo.controller.speed", "not a YAML value"),
]


@pytest.mark.parametrize("scenario,key,text", [c[1:] for c in DICT_CASES],
                         ids=[c[0] for c in DICT_CASES])
def test_dict_scenario_error_names_dict_and_key(scenario, key, text):
    with pytest.raises(formsim.ConfigError) as e:
        formsim.Simulation(scenario)
    err = e.value
    assert not isinstance(err, formsim.FileError)
    assert err.file == "<dict>", str(err)
    assert err.line == 0
    assert err.key == key, str(err)
    assert str(err).startswith("<dict>: key '" + key + "'"), str(err)
    assert text in str(err)


def test_dict_scenario_error_names_the_name_given():
    with pytest.raises(formsim.ConfigError) as e:
        formsim.Simulation(edited("duration", "long"), name="my-notebook")
    assert e.value.file == "my-notebook" and e.value.key == "duration"
    assert str(e.value).startswith("my-notebook: key 'duration'")


def test_dict_scenario_bad_set_override_names_set():
    with pytest.raises(formsim.ConfigError) as e:
        formsim.Simulation(BASE, set={"robots.solo.controller.speed": math.nan})
    assert e.value.key == "robots.solo.controller.speed"
    assert "--set" in str(e.value) or e.value.file in ("--set", "<dict>")


@pytest.fixture(scope="module")
def run_file(tmp_path_factory):
    import conftest

    path = str(tmp_path_factory.mktemp("good") / "run.h5")
    subprocess.run([conftest.CLI, "run", SINGLE, "--set", "duration=2", "-o", path],
                   check=True, capture_output=True)
    return path


def damaged_copy(src, dest, keep_fraction):
    with open(src, "rb") as f:
        data = f.read()
    with open(dest, "wb") as f:
        f.write(data[: int(len(data) * keep_fraction)])
    return str(dest)


def expect_file_error(path, text=""):
    with pytest.raises(formsim.FileError) as e:
        formsim.open(path)
    assert e.value.file == str(path), str(e.value)
    assert str(path) in str(e.value)
    assert text in str(e.value), str(e.value)
    assert isinstance(e.value, formsim.ConfigError)  # one except clause catches both
    return e.value


def test_truncated_run_file(run_file, tmp_path):
    expect_file_error(damaged_copy(run_file, tmp_path / "half.h5", 0.5))


def test_run_file_cut_to_its_header(run_file, tmp_path):
    expect_file_error(damaged_copy(run_file, tmp_path / "head.h5", 0.02))


def test_run_file_with_zeroed_middle(run_file, tmp_path):
    path = tmp_path / "zeroed.h5"
    shutil.copy(run_file, path)
    size = os.path.getsize(path)
    with open(path, "r+b") as f:
        f.seek(size // 3)
        f.write(b"\0" * (size // 3))
    expect_file_error(path)


def test_text_file(tmp_path):
    path = tmp_path / "notes.h5"
    path.write_text("not hdf5\n")
    expect_file_error(path)


def test_missing_file(tmp_path):
    expect_file_error(tmp_path / "nothing.h5")


def test_foreign_hdf5_file(tmp_path):
    path = tmp_path / "foreign.h5"
    with h5py.File(path, "w") as f:
        f["x"] = [1.0, 2.0]
    expect_file_error(path, "kind")


def test_unknown_kind(run_file, tmp_path):
    path = tmp_path / "banana.h5"
    shutil.copy(run_file, path)
    with h5py.File(path, "r+") as f:
        f.attrs["kind"] = "banana"
    expect_file_error(path, "banana")


def test_scene_disagreeing_with_robots(run_file, tmp_path):
    path = tmp_path / "renamed.h5"
    shutil.copy(run_file, path)
    with h5py.File(path, "r+") as f:
        f.move("robots/solo", "robots/other")
        f.move("metrics/solo", "metrics/other")
    err = expect_file_error(path)
    assert err.key != ""


def test_truncated_sweep_file(tmp_path):
    good = str(tmp_path / "sweep.h5")
    formsim.sweep(os.path.join(TOP, "experiments", "smoke.yaml"), jobs=1, output=good,
                  quiet=True, seeds=1, set={"duration": 0.2})
    expect_file_error(damaged_copy(good, tmp_path / "cut.h5", 0.6))
