"""formsim.benchmark (docs/benchmark.md): a suite's cells run as sweeps, the report's numbers are
the sweep files' (means and Student-t 95 % intervals over the seeds), a finished benchmark is
not run again, a user's controller joins in one line, and a bad suite is a ConfigError naming
file, line and key."""

import math
import os
import re
import shutil

import numpy as np
import pytest

import formsim
from formsim import benchmark

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIOS = os.path.join(TOP, "scenarios")

SUITE = f"""name: tiny
seeds: 3
networks:
  clean: {{}}
  degraded: {{latency: 10, jitter: 3, loss: 0.05}}
localizations:
  truth: {{localization: truth, encoders.noise_density: 0}}
  odometry: {{localization: odometry, encoders.noise_density: 0.00055}}
controllers:
  distance: {{type: distance_follower, params: {{d_target: "{{distance}}"}}, column_only: true}}
  offset: {{type: offset_follower, params: {{offset: "{{place}}"}}}}
tasks:
  eight:
    what: "the thesis's Eight, O = (1, 1)"
    scenario: {SCENARIOS}/eight_offset.yaml
    places: {{follower: [1, 1]}}
    localization: [truth, odometry]
    set: {{duration: 15}}
  column:
    scenario: {SCENARIOS}/platoon_10.yaml
    places: {{r1: [-2, 0], r2: [-2, 0], r3: [-2, 0], r4: [-2, 0], r5: [-2, 0], r6: [-2, 0],
             r7: [-2, 0], r8: [-2, 0], r9: [-2, 0]}}
    networks: [clean]
    set: {{duration: 10}}
"""


def write(tmp_path, text=SUITE, name="suite.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    from conftest import CLI as cli
    tmp = tmp_path_factory.mktemp("benchmark")
    suite = write(tmp)
    out = str(tmp / "out")
    log = []
    assert benchmark.main([suite, "-o", out, "-j", "2", "--quiet", "--formsim", cli]) == 0
    return suite, out, log


def test_every_cell_is_a_sweep_and_column_only_controllers_skip_other_shapes(ran):
    suite, out, _ = ran
    cells = {c.id for c in benchmark.cells(benchmark.load_suite(suite))}
    assert cells == {"eight.offset.off", "column.distance.off", "column.offset.off"}
    runs = formsim.open(os.path.join(out, "cells", "eight", "offset.off.h5")).runs
    assert len(runs) == 4 * 3 and (runs["status"] == "ok").all()
    # The zip puts each disturbance's seeds together: degraded runs differ between seeds.
    degraded = runs[runs["network.jitter"] == 3]
    assert len(degraded) == 6 and degraded["follower.formation_error_mean"].nunique() > 1


def test_the_table_holds_the_sweep_files_means_and_intervals(ran):
    suite, out, _ = ran
    text = open(os.path.join(out, "benchmark.md")).read()
    runs = formsim.open(os.path.join(out, "cells", "eight", "offset.off.h5")).runs
    group = runs[(runs["robots.follower.localization"] == "odometry") & (runs["network.jitter"] == 3)]
    v = group["follower.formation_error_mean"].to_numpy()
    mean, half = v.mean(), 4.303 * v.std(ddof=1) / math.sqrt(3)  # t(0.975, 2 dof)
    section = text.split("### eight: odometry localization, degraded network")[1].split("###")[0]
    row = [line for line in section.splitlines() if line.startswith("| 1 | offset")][0]
    assert f"| {mean:.3f} ± {half:.3f} |" in row, (row, mean, half)
    assert "| 3/3 |" in row
    # A median-run page per row, which formsim view wrote.
    page = re.search(r"\[seed (\d+)\]\(([^)]+)\)", row)
    assert page and os.path.getsize(os.path.join(out, page.group(2))) > 10_000
    assert os.path.exists(os.path.join(out, "eight.png"))


def test_rows_are_ranked_by_the_first_column(ran):
    _, out, _ = ran
    section = open(os.path.join(out, "benchmark.md")).read().split("### column:")[1]
    rows = [line for line in section.splitlines() if re.match(r"\| \d+ \|", line)]
    assert len(rows) == 2
    firsts = [float(r.split("|")[5].split("±")[0]) for r in rows]
    assert firsts == sorted(firsts)


def test_a_finished_benchmark_runs_nothing_again_and_a_removed_cell_reruns(ran, capsys):
    suite, out, _ = ran
    before = open(os.path.join(out, "benchmark.md")).read()
    assert benchmark.main([suite, "-o", out, "--quiet", "--no-views"]) == 0
    assert "benchmark: eight" not in capsys.readouterr().out
    os.remove(os.path.join(out, "cells", "column", "offset.off.h5"))
    assert benchmark.main([suite, "-o", out, "--quiet", "--no-views"]) == 0
    printed = capsys.readouterr().out
    assert "benchmark: column.offset.off" in printed and "eight.offset" not in printed
    assert open(os.path.join(out, "benchmark.md")).read().split("| median run |")[0] == \
        before.split("| median run |")[0]


def test_a_users_python_controller_joins_in_one_line(tmp_path):
    shutil.copy(os.path.join(TOP, "examples", "python", "distance_follower.py"), tmp_path)
    text = SUITE.replace("controllers:\n", "controllers:\n  mine: {plugin: distance_follower.py, "
                         "type: follow_py, params: {d_target: \"{distance}\"}}\n")
    text = text.replace("seeds: 3", "seeds: 2")
    suite = write(tmp_path, text)
    out = str(tmp_path / "out")
    assert benchmark.main([suite, "-o", out, "-j", "2", "--quiet", "--no-views"]) == 0
    md = open(os.path.join(out, "benchmark.md")).read()
    assert re.search(r"\| \d \| mine \| off \| 2/2 \|", md), md
    runs = formsim.open(os.path.join(out, "cells", "column", "mine.off.h5")).runs
    assert (runs["status"] == "ok").all()


BAD = [
    ("unknown_key", ("seeds: 3", "seeds: 3\nsedes: 4"), 3, "sedes", "unknown key"),
    ("one_seed", ("seeds: 3", "seeds: 1"), 2, "seeds", "an interval needs two"),
    ("seeds_text", ("seeds: 3", "seeds: many"), 2, "seeds", "expected int"),
    ("network_key", ("degraded: {latency: 10,", "degraded: {latenzy: 10,"), 5, "networks.degraded.latenzy", "unknown key"),
    ("localization_without_kind", ("truth: {localization: truth, encoders.noise_density: 0}",
                                   "truth: {encoders.noise_density: 0}"), 7, "localizations.truth",
     "needs 'localization'"),
    ("controller_without_type", ("offset: {type: offset_follower, ", "offset: {"), 11,
     "controllers.offset", "missing key 'type'"),
    ("controller_key", ("column_only: true}", "column_only: true, colour: red}"), 10,
     "controllers.distance.colour", "unknown key"),
    ("plugin_missing", ("offset: {type: offset_follower,", "offset: {plugin: nope.so, type: x,"),
     11, "controllers.offset.plugin", "plugin not found"),
    ("place_of_nobody", ("places: {follower: [1, 1]}", "places: {follower: [1, 1], ghost: [0, 1]}"),
     16, "tasks.eight.places.ghost", "no robot 'ghost'"),
    ("place_of_the_leader", ("places: {follower: [1, 1]}", "places: {follower: [1, 1], leader: [0, 1]}"),
     16, "tasks.eight.places.leader", "has no leader"),
    ("follower_without_place", ("places: {follower: [1, 1]}", "places: {}"), 16,
     "tasks.eight.places", "missing: follower"),
    ("place_not_a_pair", ("places: {follower: [1, 1]}", "places: {follower: [1]}"), 16,
     "tasks.eight.places.follower", "two finite numbers"),
    ("place_nan", ("places: {follower: [1, 1]}", "places: {follower: [.nan, 1]}"), 16,
     "tasks.eight.places.follower", "two finite numbers"),
    ("unknown_localization", ("localization: [truth, odometry]", "localization: [truth, slam]"),
     17, "tasks.eight.localization", "truth, odometry"),
    ("unknown_network", ("networks: [clean]", "networks: [wifi]"), 23, "tasks.column.networks",
     "clean, degraded"),
    ("no_scenario", (f"scenario: {SCENARIOS}/eight_offset.yaml", "scenario: /nowhere.yaml"), 15,
     "tasks.eight.scenario", "cannot read"),
    ("bad_task_name", ("  eight:\n", "  'ei ght':\n"), 13, "tasks.ei ght", "not a name"),
]


@pytest.mark.parametrize("name,edit,line,key,problem", [b for b in BAD if b[1][0] != b[1][1]],
                         ids=[b[0] for b in BAD if b[1][0] != b[1][1]])
def test_a_bad_suite_is_a_config_error_with_file_line_key(tmp_path, name, edit, line, key,
                                                          problem):
    assert edit[0] in SUITE, edit[0]
    suite = write(tmp_path, SUITE.replace(edit[0], edit[1], 1))
    with pytest.raises(formsim.ConfigError) as error:
        benchmark.load_suite(suite)
    e = error.value
    assert (e.file, e.line, e.key) == (suite, line, key), str(e)
    assert problem in str(e) and str(e).startswith(f"{suite}:{line}: key '{key}'"), str(e)


def test_two_followers_in_one_place_are_refused(tmp_path):
    text = SUITE.replace("places: {follower: [1, 1]}", "places: {follower: [1, 1]}").replace(
        "scenario: " + SCENARIOS + "/platoon_10.yaml",
        "scenario: " + SCENARIOS + "/v_formation.yaml").replace(
        "places: {r1: [-2, 0], r2: [-2, 0], r3: [-2, 0], r4: [-2, 0], r5: [-2, 0], r6: [-2, 0],\n"
        "             r7: [-2, 0], r8: [-2, 0], r9: [-2, 0]}",
        "places: {r1: [-1, 1], r2: [-1, 1], r3: [-1, 1], r4: [-1, -1], r5: [-1, 1], "
        "r6: [-1, -1], r7: [-1, 1], r8: [-1, -1]}")
    suite = write(tmp_path, text)
    with pytest.raises(formsim.ConfigError, match="'r1' and 'r2' have the same place behind 'r0'"):
        benchmark.load_suite(suite)


def test_a_bad_controller_parameter_fails_before_any_run(tmp_path):
    suite = write(tmp_path, SUITE.replace('{offset: "{place}"}', '{offset: "{place}", head_margin: -1}'))
    out = tmp_path / "out"
    assert benchmark.main([suite, "-o", str(out), "--quiet", "--no-views"]) == 2
    assert not (out / "cells").exists()


def test_the_interval_is_students_t():
    mean, half = benchmark.interval([1.0, 2.0, 4.0, math.nan])
    assert mean == pytest.approx(7 / 3)
    assert half == pytest.approx(4.303 * np.std([1.0, 2.0, 4.0], ddof=1) / math.sqrt(3))
    assert math.isnan(benchmark.interval([1.0])[1]) and math.isnan(benchmark.interval([])[0])


def test_place_variables_of_a_wedge(tmp_path):
    text = SUITE.replace("scenario: " + SCENARIOS + "/platoon_10.yaml",
                         "scenario: " + SCENARIOS + "/wedge5.yaml").replace(
        "places: {r1: [-2, 0], r2: [-2, 0], r3: [-2, 0], r4: [-2, 0], r5: [-2, 0], r6: [-2, 0],\n"
        "             r7: [-2, 0], r8: [-2, 0], r9: [-2, 0]}",
        "places: {r1: [-1, 1], r2: [-1, -1], r3: [-1, 1], r4: [-1, -1]}")
    suite = benchmark.load_suite(write(tmp_path, text))
    wedge = [t for t in suite.tasks if t.id == "column"][0]
    v = benchmark.place_variables(wedge, "r3")  # behind r1, which is behind r0
    assert v["leader"] == "r1" and v["root"] == "r0" and v["root_place"] == [-2.0, 2.0]
    assert v["distance"] == pytest.approx(math.sqrt(2))
    assert v["bearing"] == pytest.approx(3 * math.pi / 4)
    # Nearest other than its leader and the robots behind it: r0 (2.83 m), not r2 (3.16 m).
    assert v["second"] == "r0" and v["second_distance"] == pytest.approx(math.sqrt(8))
    assert v["followers"] == "r1, r2, r4" and v["siblings"] == ""
    assert benchmark.place_variables(wedge, "r1")["siblings"] == "r2"
    # A controller naming {second} applies to the wedge, not to a lone follower.
    ll = benchmark.Controller(id="ll", type="separation_separation",
                              params={"second": "{second}"})
    eight = [t for t in suite.tasks if t.id == "eight"][0]
    assert benchmark.applies(wedge, ll) and not benchmark.applies(eight, ll)
    assert not benchmark.applies(wedge, suite.controllers[0])  # distance follower: a column only


def test_the_swap_with_filters_is_the_swap_and_a_filter_on_every_robot():
    def lines(name):
        with open(os.path.join(SCENARIOS, name)) as f:
            return [line.split("#")[0].rstrip() for line in f
                    if line.strip() and not line.startswith("#")]
    plain, filtered = lines("swap8.yaml"), lines("swap8_barrier.yaml")
    filters = [line for line in filtered if line.strip().startswith("safety_filter:")]
    assert len(filters) == 8 and len(set(filters)) == 1
    rest = [line for line in filtered if line not in filters]
    assert [line for line in plain if not line.startswith("name:")] == \
        [line for line in rest if not line.startswith("name:")]


def test_a_task_runs_the_filters_it_names_and_off_is_a_name_not_false(tmp_path):
    text = SUITE.replace("controllers:\n", "filters:\n  off: null\n  barrier: {type: barrier}\n"
                         "controllers:\n").replace("    set: {duration: 10}\n",
                                                   "    set: {duration: 10}\n    filters: [off]\n")
    suite = benchmark.load_suite(write(tmp_path, text))
    ids = {c.id for c in benchmark.cells(suite)}
    assert ids == {"eight.offset.off", "eight.offset.barrier", "column.distance.off",
                   "column.offset.off"}
    with pytest.raises(formsim.ConfigError, match="a list of the suite's filters: off, barrier"):
        benchmark.load_suite(write(tmp_path, text.replace("filters: [off]", "filters: [no]")))


LASER_SUITE = f"""name: laser
seeds: 4
localizations:
  odometry: {{localization: odometry, encoders.noise_density: 0.00055}}
  amcl: {{localization: amcl}}
filters:
  barrier: {{type: barrier, safe_distance: 1.0, gamma: 10, look_ahead: 0.05}}
  barrier_laser: {{type: barrier, safe_distance: 1.0, gamma: 10, look_ahead: 0.05,
                  use_laser: true, laser: {{beams: 91, range_max: 4.0, every: 1}}}}
controllers:
  offset: {{type: offset_follower, params: {{offset: "{{place}}", speed_rule: along_track}}}}
tasks:
  column:
    scenario: {SCENARIOS}/platoon_10.yaml
    places: {{r1: [-2, 0], r2: [-2, 0], r3: [-2, 0], r4: [-2, 0], r5: [-2, 0], r6: [-2, 0],
             r7: [-2, 0], r8: [-2, 0], r9: [-2, 0]}}
    localization: [odometry]
    measure: along_track
    set: {{duration: 90}}
  lab:
    scenario: {SCENARIOS}/eight_offset_amcl.yaml
    places: {{follower: [1, 1]}}
    localization: [amcl]
"""


def test_a_laser_filter_brings_a_laser_to_robots_without_one_and_keeps_theirs(tmp_path):
    suite = benchmark.load_suite(write(tmp_path, LASER_SUITE))
    cells = {c.id: c for c in benchmark.cells(suite)}
    column = benchmark.experiment_text(suite, cells["column.offset.barrier_laser"])
    assert column.count('.laser: {"beams": 91, "range_max": 4.0, "every": 1}') == 10
    assert ".laser:" not in benchmark.experiment_text(suite, cells["column.offset.barrier"])
    # The lab's robots have their AMCL laser: it stays as the scenario gives it.
    lab = benchmark.experiment_text(suite, cells["lab.offset.barrier_laser"])
    assert ".laser:" not in lab and lab.count('"use_laser": true') == 2
    benchmark.check_cells(suite)
    with pytest.raises(formsim.ConfigError, match="'laser' is the robots.<name>.laser map"):
        benchmark.load_suite(write(tmp_path, LASER_SUITE.replace(
            "laser: {{beams: 91, range_max: 4.0, every: 1}}".replace("{{", "{").replace("}}", "}"),
            "laser: 91")))


def test_on_odometry_only_the_laser_keeps_a_column_apart(tmp_path):
    # Each robot's odometry drifts its own way, so the poses the filters announce drift apart
    # from the true ones: the broadcast barrier lets followers touch, the laser sees the truth.
    text = LASER_SUITE.split("  lab:")[0]
    suite = benchmark.load_suite(write(tmp_path, text))
    files = benchmark.run_cells(suite, str(tmp_path / "out"), jobs=2, quiet=True, log=lambda m: None)
    contacts = {}
    for cell_id, path in files.items():
        runs = formsim.open(path).runs
        assert len(runs) == 4 and (runs["status"] == "ok").all()
        contacts[cell_id.split(".")[-1]] = runs[[f"r{i}.robot_collisions" for i in range(10)]] \
            .to_numpy().sum(axis=1)
    assert contacts["barrier"].sum() > 0, contacts
    assert (contacts["barrier_laser"] == 0).all(), contacts


def test_a_cell_the_suite_changed_runs_again_and_the_others_do_not(tmp_path):
    text = SUITE.split("  column:")[0].replace("seeds: 3", "seeds: 2") \
        .replace("set: {duration: 15}", "set: {duration: 5}")
    out = str(tmp_path / "out")
    logged = []
    suite = benchmark.load_suite(write(tmp_path, text))
    first = benchmark.run_cells(suite, out, jobs=2, quiet=True, log=logged.append)
    before = formsim.open(first["eight.offset.off"]).runs
    assert len(logged) == 1
    # The same suite again runs nothing; one with a longer duration runs the cell again, and
    # its rows are the new experiment's, not the old file's.
    benchmark.run_cells(suite, out, jobs=2, quiet=True, log=logged.append)
    assert len(logged) == 1
    longer = benchmark.load_suite(write(tmp_path, text.replace("duration: 5", "duration: 6")))
    again = benchmark.run_cells(longer, out, jobs=2, quiet=True, log=logged.append)
    assert len(logged) == 2 and "eight.offset.off" in logged[-1]
    after = formsim.open(again["eight.offset.off"]).runs
    assert (after["ticks"] > before["ticks"]).all()
