"""Controllers written in Python in the loop (formsim.Controller, issue 23 item 2): the
contract, parameter validation with the loader's file:line:key errors, plugin files, the
seeded random stream, failures (traceback, NaN), and the Giovanni port bit for bit."""

import math
import os
import shutil
import subprocess

import numpy as np
import pytest

import formsim
from formsim import _core

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(TOP, "examples", "python")
SINGLE = os.path.join(TOP, "scenarios", "eight_single.yaml")
OFFSET = os.path.join(TOP, "scenarios", "eight_offset.yaml")


class Spiral(formsim.Controller):
    params = formsim.params(speed=(0.3, "m/s", (0.0, 2.0), "forward speed"))
    seen = []

    def configure(self, ctx):
        Spiral.seen.append(("configure", ctx.robot, ctx.period, ctx.seed, ctx.max_speed))

    def reset(self, start):
        Spiral.seen.append(("reset", start))

    def command(self, obs):
        Spiral.seen.append(("command", obs.tick, obs.time, obs.pose))
        return self.speed, 0.2 + 0.01 * obs.time


formsim.register_controller("spiral", Spiral)


def solo(controller_yaml):
    return {"robots.solo.controller": controller_yaml}


def test_a_registered_class_drives_the_robot_and_sees_the_contract():
    Spiral.seen.clear()
    sim = formsim.Simulation(SINGLE, set=solo("{type: spiral, speed: 0.25}"))
    start = tuple(sim.robots["solo"].estimate)
    assert sim.step(50) == 50
    configures = [s for s in Spiral.seen if s[0] == "configure"]
    # The loader's dry run and the simulation's own controller.
    assert [c[1] for c in configures] == ["solo", "solo"]
    assert configures[-1][2] > 0 and configures[-1][4] > 0.25
    assert configures[-1][3] == _core.stream_seed(1, "solo", "controller")
    assert ("reset", start) in Spiral.seen
    commands = [s for s in Spiral.seen if s[0] == "command"]
    assert [c[1] for c in commands[:3]] == [0, 1, 2]
    assert commands[10][2] == 10 * sim.dt
    v, omega = sim.robots["solo"].command
    last = commands[-1]
    assert v == 0.25 and omega == 0.2 + 0.01 * last[2]
    # The pose a command saw is the estimate the robot had then, not the truth.
    assert len(last[3]) == 3 and last[3] != tuple(sim.robots["solo"].truth)


def test_a_dict_scenario_uses_a_registered_class_too():
    scenario = {"duration": 1, "robots": {"a": {"start": [0, 0, 0],
                                                "controller": {"type": "spiral", "speed": 0.2}}}}
    sim = formsim.Simulation(scenario)
    sim.run()
    assert sim.robots["a"].command[0] == 0.2 and sim.robots["a"].truth[0] > 0.1


def test_finished_ends_the_run():
    class Stopper(formsim.Controller):
        def command(self, obs):
            self.finished = obs.tick >= 30
            return 0.1, 0.0

    formsim.register_controller("stopper", Stopper)
    sim = formsim.Simulation(SINGLE, set=solo("{type: stopper}"))
    sim.run()
    assert sim.done and sim.tick == 31


def test_inbox_holds_the_leaders_messages():
    got = []

    class Listener(formsim.Controller):
        needs_leader = True

        def command(self, obs):
            got.extend((m.topic, m.sender, m.sent_tick, m.data) for m in obs.inbox)
            return 0.0, 0.0

    formsim.register_controller("listener", Listener)
    sim = formsim.Simulation(OFFSET, set={"robots.follower.controller": "{type: listener}"})
    sim.step(100)
    positions = [g for g in got if g[0] == "position"]
    assert positions and all(g[1] == "leader" and len(g[3]) == 3 for g in positions)
    assert any(g[0] == "path" and len(g[3]) >= 2 for g in got)


class Talker(formsim.Controller):
    values = 2

    def command(self, obs):
        self.send("hello", *([obs.tick] * Talker.values))
        return 0.0, 0.0


formsim.register_controller("talker", Talker)


def test_messages_sent_by_a_python_controller_reach_its_follower():
    got = []

    class Hearer(formsim.Controller):
        def command(self, obs):
            got.extend((m.topic, m.sender, m.sent_tick, m.data) for m in obs.inbox)
            return 0.0, 0.0

    formsim.register_controller("hearer", Hearer)
    Talker.values = 2
    sim = formsim.Simulation(OFFSET, set={"robots.leader.controller": "{type: talker}",
                                          "robots.follower.controller": "{type: hearer}"})
    sim.step(50)
    assert got and all(g[0] == "hello" and g[1] == "leader" for g in got)
    assert all(g[3] == (float(g[2]), float(g[2])) for g in got)
    assert len({g[2] for g in got}) > 30  # one per control step, none repeated
    assert len({g[2] for g in got}) == len(got)


def test_a_message_of_more_than_eight_values_fails_the_run():
    Talker.values = 9
    try:
        sim = formsim.Simulation(OFFSET, set={"robots.leader.controller": "{type: talker}"})
        with pytest.raises(formsim.ControllerError, match="robot 'leader', tick 0.*more than 8"):
            sim.step()
    finally:
        Talker.values = 2


def test_a_laser_reading_controller_gets_the_scan():
    scans = []

    class Looker(formsim.Controller):
        reads_laser = True

        def command(self, obs):
            if obs.scan is not None:
                scans.append(obs.scan)
            return 0.0, 0.0

    formsim.register_controller("looker", Looker)
    sim = formsim.Simulation(os.path.join(TOP, "scenarios", "eight_single_amcl.yaml"),
                             set=solo("{type: looker}"))
    sim.step(50)
    assert scans and isinstance(scans[0], np.ndarray) and scans[0].size > 10
    assert np.all(np.isfinite(scans[-1]))


def test_a_controller_sees_how_sure_amcl_is():
    seen = []

    class Asker(formsim.Controller):
        def command(self, obs):
            seen.append(obs.confidence)
            return 0.3, 0.2  # moves, so that the filter updates

    formsim.register_controller("asker", Asker)
    sim = formsim.Simulation(os.path.join(TOP, "scenarios", "eight_single_amcl.yaml"),
                             set=solo("{type: asker}"))
    sim.step(300)
    first, last = seen[0], seen[-1]
    # Tick 0 has run the first update (localize comes before control): not localized yet.
    assert first["localized"] is False and first["updates"] == 1
    assert last["updates"] >= 3 and last["localized"] is True
    assert last["covariance"].shape == (3, 3) and last["covariance"][0, 0] > 0.0
    assert 0.9 <= last["best_weight"] <= 1.0 + 1e-9 and last["clusters"] >= 1  # weights sum to 1
    assert 0.0 < last["fit"] <= 1.0 and last["recovery"] == 0.0
    got = []  # an odometry robot's localization has nothing to say

    class Quiet(formsim.Controller):
        def command(self, obs):
            got.append(obs.confidence)
            return 0.0, 0.0

    formsim.register_controller("quiet", Quiet)
    sim = formsim.Simulation(os.path.join(TOP, "scenarios", "eight_single.yaml"),
                             set=solo("{type: quiet}"))
    sim.step(2)
    assert got == [None, None]


class Drawer(formsim.Controller):
    draws = {}

    def command(self, obs):
        Drawer.draws.setdefault(self.ctx.robot, []).append(
            (self.random.uniform(), self.random.normal(0.0, 2.0)))
        return 0.0, 0.0


formsim.register_controller("drawer", Drawer)


def draws(seed):
    Drawer.draws = {}
    sim = formsim.Simulation(OFFSET, seed=seed, set={"robots.leader.controller": "{type: drawer}",
                                                     "robots.follower.controller": "{type: drawer}",
                                                     "robots.follower.leader": "null"})
    sim.step(20)
    return Drawer.draws


def test_self_random_is_seeded_by_formsim_per_robot():
    a, b, c = draws(5), draws(5), draws(6)
    assert a == b and a != c
    assert a["leader"] != a["follower"]
    # The stream is the one a C++ controller would seed from ControllerContext::seed.
    r = formsim.Random(_core.stream_seed(5, "follower", "controller"))
    assert a["follower"][0] == (r.uniform(), r.normal(0.0, 2.0))
    u = [x for x, _ in a["leader"]]
    assert all(0.0 <= x < 1.0 for x in u)


class Failing(formsim.Controller):
    def command(self, obs):
        if obs.tick == 7:
            raise ValueError("boom in the controller")
        return 0.1, 0.0


class Nan(formsim.Controller):
    params = formsim.params(value=(0.0, "", (-1.0, 1.0), "unused"))

    def command(self, obs):
        return (0.1, math.nan) if obs.tick == 4 else (0.1, 0.0)


class Infinite(formsim.Controller):
    def command(self, obs):
        return (math.inf, 0.0) if obs.tick == 3 else (0.1, 0.0)


class NotATwist(formsim.Controller):
    def command(self, obs):
        return 0.1


formsim.register_controller("failing", Failing)
formsim.register_controller("nan_cmd", Nan)
formsim.register_controller("inf_cmd", Infinite)
formsim.register_controller("not_a_twist", NotATwist)


@pytest.mark.parametrize("stepping", ["one_by_one", "inside_cpp"])
def test_an_exception_fails_the_run_with_the_traceback(stepping):
    sim = formsim.Simulation(SINGLE, set=solo("{type: failing}"))
    with pytest.raises(formsim.ControllerError) as error:
        if stepping == "one_by_one":
            for _ in range(20):
                sim.step()
        else:
            sim.run()
    text = str(error.value)
    assert "robot 'solo', tick 7" in text and "'failing'" in text
    assert "Traceback" in text and "ValueError: boom in the controller" in text
    assert "test_controllers.py" in text and 'raise ValueError("boom' in text


class Interrupted(formsim.Controller):
    def command(self, obs):
        if obs.tick == 5:
            raise KeyboardInterrupt
        return 0.1, 0.0


class BadConfigure(formsim.Controller):
    def configure(self, ctx):
        raise LookupError("no such table")

    def command(self, obs):
        return 0.0, 0.0


formsim.register_controller("interrupted", Interrupted)
formsim.register_controller("bad_configure", BadConfigure)


@pytest.mark.parametrize("stepping", ["one_by_one", "inside_cpp"])
def test_ctrl_c_inside_a_controller_stays_a_keyboard_interrupt(stepping):
    sim = formsim.Simulation(SINGLE, set=solo("{type: interrupted}"))
    with pytest.raises(KeyboardInterrupt):
        if stepping == "one_by_one":
            for _ in range(10):
                sim.step()
        else:
            sim.run()
    assert sim.tick == 5


def test_an_exception_in_configure_is_a_config_error_with_the_traceback():
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(SINGLE, set=solo("{type: bad_configure}"))
    e = error.value
    assert e.key == "robots.solo.controller.type"
    assert "LookupError: no such table" in str(e) and "Traceback" in str(e)


@pytest.mark.parametrize("kind,tick,shown", [("nan_cmd", 4, "nan"), ("inf_cmd", 3, "inf")])
def test_a_command_that_is_not_finite_fails_naming_robot_and_tick(kind, tick, shown):
    sim = formsim.Simulation(SINGLE, set=solo(f"{{type: {kind}}}"))
    with pytest.raises(formsim.ControllerError) as error:
        sim.run()
    text = str(error.value)
    assert f"robot 'solo', tick {tick}" in text and "not finite" in text and shown in text
    assert sim.tick == tick  # the run stopped there


def test_a_command_that_is_not_a_pair_fails():
    sim = formsim.Simulation(SINGLE, set=solo("{type: not_a_twist}"))
    with pytest.raises(formsim.ControllerError, match=r"tick 0.*returned 0.1, not \(v, omega\)"):
        sim.step()


class Stepper(formsim.Controller):
    sim = None

    def command(self, obs):
        if obs.tick == 3:
            Stepper.sim.step()
        return 0.1, 0.0


formsim.register_controller("stepper", Stepper)


@pytest.mark.parametrize("stepping", ["one_by_one", "inside_cpp"])
def test_a_controller_that_steps_its_simulation_fails_the_run(stepping):
    sim = Stepper.sim = formsim.Simulation(SINGLE, set=solo("{type: stepper}"))
    with pytest.raises(formsim.ControllerError, match="robot 'solo', tick 3") as error:
        if stepping == "one_by_one":
            for _ in range(10):
                sim.step()
        else:
            sim.step(10)
    assert "RecursionError" not in str(error.value)
    Stepper.sim = None


# --- bad input: a scenario file naming a plugin file, errors with file:line:key -----------

PLUGIN = '''
import formsim

class Tuned(formsim.Controller):
    params = formsim.params(
        speed=(0.3, "m/s", (0.0, 2.0), "forward speed"),
        laps=(2, "", (1, 10), "laps"),
        reverse=(False, "", None, "backwards"),
        mode=("fast", "", ("fast", "careful"), "style"),
    )

    def configure(self, ctx):
        if self.mode == "careful" and self.speed > 1.0:
            self.param_error("speed", "careful mode drives at most 1 m/s")

    def command(self, obs):
        return self.speed, 0.0

formsim.register_controller("tuned", Tuned)
'''


def write_scenario(tmp_path, controller_lines, plugin=PLUGIN, plugin_name="ctl.py"):
    """eight_single with `plugins: [ctl.py]` and the given controller lines; returns the path
    and the line number of the controller's first key line."""
    if plugin is not None:
        (tmp_path / plugin_name).write_text(plugin)
    text = open(SINGLE).read()
    head, _, _ = text.partition("    controller:\n")
    head = f"plugins: [{plugin_name}]\n" + head
    first = head.count("\n") + 2
    path = tmp_path / "scenario.yaml"
    path.write_text(head + "    controller:\n" + "".join(f"      {c}\n" for c in controller_lines))
    return str(path), first


BAD = [
    ("string_for_number", ["type: tuned", "speed: fast"], "speed", 1),
    ("list_for_number", ["type: tuned", "speed: [1, 2]"], "speed", 1),
    ("map_for_number", ["type: tuned", "speed: {a: 1}"], "speed", 1),
    ("nan", ["type: tuned", "speed: .nan"], "speed", 1),
    ("inf", ["type: tuned", "speed: .inf"], "speed", 1),
    ("above_range", ["type: tuned", "speed: 2.5"], "speed", 1),
    ("below_range", ["type: tuned", "speed: -0.1"], "speed", 1),
    ("fraction_for_integer", ["type: tuned", "laps: 2.5"], "laps", 1),
    ("integer_out_of_range", ["type: tuned", "laps: 0"], "laps", 1),
    ("number_for_bool", ["type: tuned", "reverse: 3"], "reverse", 1),
    ("not_a_choice", ["type: tuned", "mode: slow"], "mode", 1),
    ("unknown_key", ["type: tuned", "sped: 0.3"], "sped", 1),
    ("bad_combination", ["type: tuned", "mode: careful", "speed: 1.5"], "speed", 2),
    ("unknown_type", ["type: tunde"], "type", 0),
]


def cli_error(cli, path):
    """`formsim validate` of a bad scenario: exit 2 and its one error's text."""
    r = subprocess.run([cli, "validate", path], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert r.stderr.startswith("formsim: error: "), r.stderr
    return r.stderr


@pytest.mark.parametrize("name,lines,key,offset", BAD, ids=[b[0] for b in BAD])
def test_bad_parameters_are_config_errors_with_file_line_key(tmp_path, name, lines, key, offset):
    path, first = write_scenario(tmp_path, lines)
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(path)
    e = error.value
    assert e.file == path and e.line == first + offset, str(e)
    assert e.key == f"robots.solo.controller.{key}", str(e)
    assert f"scenario.yaml:{first + offset}:" in str(e)


@pytest.mark.parametrize("name,lines,key,offset", BAD, ids=[b[0] for b in BAD])
def test_the_cli_gives_the_same_errors_for_bad_parameters(tmp_path, cli, name, lines, key, offset):
    path, first = write_scenario(tmp_path, lines)
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(path)
    # The same text, up to the list of valid types (this process registered more of them).
    assert cli_error(cli, path).startswith(f"formsim: error: {str(error.value).split(';')[0]}")
    assert f"{path}:{first + offset}: key 'robots.solo.controller.{key}'" in str(error.value)


def test_a_good_plugin_file_loads_and_runs(tmp_path):
    path, _ = write_scenario(tmp_path, ["type: tuned", "speed: 0.4", "laps: 3", "mode: careful"])
    sim = formsim.Simulation(path)
    sim.step(10)
    assert sim.robots["solo"].command[0] == 0.4


BAD_PLUGINS = [
    ("syntax_error", "def broken(:\n", "failed to import", "SyntaxError"),
    ("raises_at_import", "import formsim\nraise RuntimeError('not today')\n", "failed to import",
     "RuntimeError: not today"),
    ("registers_nothing", "import formsim\n", "registered no controller", ""),
    ("registers_a_builtin_name", PLUGIN.replace('"tuned", Tuned', '"giovanni", Tuned'),
     "failed to import", "built-in"),
    ("not_a_controller_class", "import formsim\nformsim.register_controller('tuned', int)\n",
     "failed to import", "not a formsim.Controller subclass"),
    ("bad_declaration", PLUGIN.replace("(0.0, 2.0)", "(0.0, float('nan'))"), "failed to import",
     "the range must be a finite"),
    ("default_out_of_range", PLUGIN.replace("(0.3, ", "(3.0, "), "failed to import",
     "not in [0.0, 2.0]"),
]


@pytest.mark.parametrize("name,source,problem,detail", BAD_PLUGINS, ids=[b[0] for b in BAD_PLUGINS])
def test_a_plugin_file_that_fails_is_a_config_error_naming_it(tmp_path, name, source, problem,
                                                               detail):
    path, _ = write_scenario(tmp_path, ["type: tuned"], plugin=source)
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(path)
    e = error.value
    assert e.file == path and e.line == 1 and e.key == "plugins", str(e)
    assert str(tmp_path / "ctl.py") in str(e) and problem in str(e) and detail in str(e)


@pytest.mark.parametrize("name,source,problem,detail", BAD_PLUGINS, ids=[b[0] for b in BAD_PLUGINS])
def test_the_cli_refuses_a_plugin_file_that_fails_with_exit_2_naming_it(tmp_path, cli, name,
                                                                        source, problem, detail):
    path, _ = write_scenario(tmp_path, ["type: tuned"], plugin=source)
    text = cli_error(cli, path)
    assert f"{path}:1: key 'plugins'" in text, text
    assert str(tmp_path / "ctl.py") in text and problem in text and detail in text, text


def test_a_missing_plugin_file_is_a_config_error(tmp_path):
    path, _ = write_scenario(tmp_path, ["type: tuned"], plugin=None)
    with pytest.raises(formsim.ConfigError, match="plugin not found"):
        formsim.Simulation(path)


# --- the examples -----------------------------------------------------------------------

def truth_series(path):
    sim = formsim.Simulation(path)
    rows = []
    while sim.step():
        rows.append(sim.robots["solo"].truth)
    return np.array(rows), sim.hash(), sim.metrics()


def test_the_giovanni_port_reproduces_the_builtin_bit_for_bit(tmp_path):
    shutil.copy(os.path.join(EXAMPLES, "giovanni.py"), tmp_path / "giovanni.py")
    text = open(SINGLE).read().replace("type: giovanni\n", "type: giovanni_py\n")
    assert "type: giovanni_py" in text
    port = tmp_path / "eight_single_py.yaml"
    port.write_text("plugins: [giovanni.py]\n" + text)
    builtin, builtin_hash, builtin_metrics = truth_series(SINGLE)
    ported, ported_hash, ported_metrics = truth_series(str(port))
    assert builtin.shape == ported.shape and builtin.shape[0] > 5000
    assert np.array_equal(builtin, ported)  # every bit of every tick's (x, y, theta)
    assert ported_hash == builtin_hash
    assert ported_metrics == builtin_metrics


def test_the_distance_follower_example_holds_the_formation(tmp_path):
    shutil.copy(os.path.join(EXAMPLES, "distance_follower.py"), tmp_path / "distance_follower.py")
    text = open(os.path.join(TOP, "scenarios", "eight_distance.yaml")).read()
    scenario = tmp_path / "follow.yaml"
    scenario.write_text("plugins: [distance_follower.py]\n" + text)
    sim = formsim.Simulation(str(scenario), set={
        "robots.follower.controller": "{type: follow_py, d_target: 1.0}", "duration": 40})
    sim.run()
    leader, follower = sim.robots["leader"].truth, sim.robots["follower"].truth
    d = math.hypot(leader[0] - follower[0], leader[1] - follower[1])
    assert 0.7 < d < 1.6, d
    # Its formation_goal() gives the follower the formation metrics a C++ follower has.
    m = sim.metrics()["follower"]
    assert math.isfinite(m["formation_error_mean"]) and m["formation_error_mean"] < 1.0


class BadGoal(formsim.Controller):
    needs_leader = True
    goal = None

    def formation_goal(self):
        return BadGoal.goal

    def command(self, obs):
        return 0.0, 0.0


formsim.register_controller("bad_goal", BadGoal)


@pytest.mark.parametrize("goal", [{"along": 1.0}, {"along_track": math.nan},
                                  {"offset": (0.0, -0.6), "along_track": 1.0},
                                  {"offset": (1.0,)}, {"along_track": 1.0, "band": 0.0}, 1.0])
def test_a_bad_formation_goal_is_a_config_error_at_the_type(goal):
    BadGoal.goal = goal
    with pytest.raises(formsim.ConfigError) as error:
        formsim.Simulation(OFFSET, set={"robots.follower.controller": "{type: bad_goal}"})
    assert error.value.key == "robots.follower.controller.type"
    assert "formation_goal() returned" in str(error.value)


def test_the_tutorial_in_docs_is_the_example_file():
    docs = open(os.path.join(TOP, "docs", "python.md")).read()
    example = open(os.path.join(EXAMPLES, "distance_follower.py")).read()
    start = docs.index("class Follow(formsim.Controller):")
    end = docs.index('formsim.register_controller("follow_py", Follow)', start)
    shown = docs[start:end]
    assert shown in example
    assert len(shown.splitlines()) + 3 <= 40  # "in 40 lines", the imports and registration included
