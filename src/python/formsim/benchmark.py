"""formsim's formation-control benchmark: tasks x controllers x safety filter x disturbances x
seeds, each cell a sweep, ranked in ``benchmark.md`` with 95 % intervals (docs/benchmark.md).

    /usr/bin/python3 -m formsim.benchmark experiments/benchmark.yaml -o out/benchmark [-j 2]

A suite file names the tasks (a scenario whose leader is set and whose followers' places in the
formation are given), the controllers (a controller type and how its parameters follow from a
follower's place: one line brings in a user's controller, C++ or Python, through its plugin),
the safety filters, the localisations and the networks. Every cell (task, controller, filter)
is one ``formsim sweep`` over the disturbances (a zip) and the seeds, written under
``OUT/cells/``; a cell whose sweep file is complete is not run again, and one left half done is
resumed, so the benchmark is resumable like any sweep. The report reads the sweep files only.
"""

import argparse
import math
import os
import re
import subprocess
import sys
from dataclasses import dataclass, field

import numpy as np
import yaml

from ._errors import ConfigError
from ._results import SweepFile, _flow_yaml, sweep

# Two-sided 95 % quantiles of Student's t, by degrees of freedom (1..30; beyond, the normal's).
_T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
         2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
         2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(dof):
    """The 0.975 quantile of Student's t with ``dof`` degrees of freedom."""
    if dof < 1:
        return math.nan
    return _T975[dof - 1] if dof <= len(_T975) else 1.960


def interval(values):
    """(mean, half width of the 95 % interval of the mean) over the finite values."""
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    if v.size == 0:
        return math.nan, math.nan
    if v.size == 1:
        return float(v[0]), math.nan
    return float(v.mean()), t975(v.size - 1) * float(v.std(ddof=1)) / math.sqrt(v.size)


# --- the suite file ------------------------------------------------------------------------

class _Node:
    """A YAML mapping of the suite file, with the line of every key for errors."""

    def __init__(self, file, node, key):
        self.file, self.node, self.key = file, node, key
        if not isinstance(node, yaml.MappingNode):
            raise self.error("expected a map")
        self.items = {}
        for k, v in node.value:
            if k.value in self.items:
                raise ConfigError(self._text(k.start_mark.line + 1, self._sub(k.value),
                                             "repeated key"),
                                  file, k.start_mark.line + 1, self._sub(k.value), "repeated key")
            self.items[k.value] = (k, v)
        self.used = set()

    def _sub(self, name):
        return f"{self.key}.{name}" if self.key else name

    def _text(self, line, key, message):
        return f"{self.file}:{line}: key '{key}': {message}"

    def error(self, message, name=None):
        if name is not None and name in self.items:
            line, key = self.items[name][0].start_mark.line + 1, self._sub(name)
        else:
            line, key = self.node.start_mark.line + 1, self.key if name is None else self._sub(name)
        return ConfigError(self._text(line, key, message), self.file, line, key, message)

    def has(self, name):
        return name in self.items

    def raw(self, name):
        self.used.add(name)
        return self.items[name][1]

    def value(self, name, default=None, kind=None, check=None):
        """The plain value under ``name`` (``default`` when absent, an error when the default is
        None), of Python type ``kind``, passing ``check`` (a function returning a problem)."""
        if name not in self.items:
            if default is None:
                raise self.error(f"missing key '{name}'")
            return default
        node = self.raw(name)
        value = yaml.safe_load(yaml.serialize(node))
        if kind is not None and not (isinstance(value, kind) and not isinstance(value, bool)
                                     or kind is bool and isinstance(value, bool)):
            raise self.error(f"expected {getattr(kind, '__name__', kind)}, got {value!r}", name)
        if check is not None:
            problem = check(value)
            if problem:
                raise self.error(problem, name)
        return value

    def map(self, name):
        return _Node(self.file, self.raw(name), self._sub(name))

    def name_list(self, name, default, valid, what):
        """A list of names as written (`off` stays the text "off", which YAML 1.1 would read as
        false), each one of `valid` (the suite's `what`)."""
        if name not in self.items:
            return list(default)
        node = self.raw(name)
        if not isinstance(node, yaml.SequenceNode) or not node.value or not all(
                isinstance(n, yaml.ScalarNode) and n.value in valid for n in node.value):
            raise self.error(f"a list of the suite's {what}: " + ", ".join(valid), name)
        return [n.value for n in node.value]

    def names(self):
        """The keys of a map of named entries (tasks, controllers, ...), each checked to be a
        name; every key is then valid here."""
        self.valid = tuple(self.items)
        for name in self.items:
            problem = _nonempty_name(name)
            if problem:
                raise self.error(problem, name)
        return list(self.items)

    def finish(self):
        for name in self.items:
            if name not in self.used:
                raise self.error("unknown key; valid keys here: " +
                                 ", ".join(sorted(self.valid)), name)

    valid = ()


@dataclass
class Task:
    id: str
    what: str
    scenario: str
    places: dict          # follower -> (along, left) from its leader, in the leader's frame
    leaders: dict         # robot -> its leader (None for the formation's leader)
    robots: list          # every robot, scenario order
    localization: list
    networks: list
    set: dict = field(default_factory=dict)   # dotted key -> value, before the cell's own
    measure: str = "offset"   # how every follower is judged: robots.<name>.formation's kind
    filters: list = None      # the suite's filter settings it runs with (None: every one)
    lasers: set = field(default_factory=set)   # the robots its scenario gives a laser


@dataclass
class Controller:
    id: str
    type: str
    params: dict
    plugin: str = None
    column_only: bool = False


@dataclass
class Suite:
    file: str
    name: str
    seeds: int
    rank_by: str
    tasks: list
    controllers: list
    filters: dict                                  # name -> safety_filter map, or None
    networks: dict = field(default_factory=dict)   # name -> {latency, jitter, loss}
    # name -> robot keys (under robots.<name>.) set on every robot, e.g. {localization: odometry}
    localizations: dict = field(default_factory=dict)


def _nonempty_name(v):
    return None if isinstance(v, str) and v and all(c.isalnum() or c in "_-" for c in v) \
        else f"{v!r} is not a name (letters, digits, _ and -)"


def _scenario_robots(path, where):
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise where(f"cannot read the scenario {path}: {e}")
    robots = (doc or {}).get("robots") if isinstance(doc, dict) else None
    if not isinstance(robots, dict) or not robots:
        raise where(f"the scenario {path} has no robots")
    return ({name: (spec or {}).get("leader") for name, spec in robots.items()},
            {name for name, spec in robots.items() if (spec or {}).get("laser") is not None})


def load_suite(path):
    """Reads and checks a suite file; errors are ConfigError naming file, line and key."""
    path = os.fspath(path)
    try:
        with open(path) as f:
            root = yaml.compose(f)
    except OSError as e:
        raise ConfigError(f"{path}: cannot read: {e.strerror}", path, 0, "", e.strerror)
    except yaml.YAMLError as e:
        line = e.problem_mark.line + 1 if getattr(e, "problem_mark", None) else 0
        raise ConfigError(f"{path}:{line}: {e}", path, line, "", str(e))
    if root is None:
        raise ConfigError(f"{path}: empty suite file", path, 0, "", "empty suite file")
    here = os.path.dirname(os.path.abspath(path))
    top = _Node(path, root, "")
    top.valid = ("name", "seeds", "rank_by", "filters", "networks", "localizations",
                 "controllers", "tasks")
    name = top.value("name", os.path.splitext(os.path.basename(path))[0], str, _nonempty_name)
    seeds = top.value("seeds", 10, int,
                      lambda v: None if 2 <= v <= 10_000 else "needs 2 to 10000 seeds "
                      "(an interval needs two)")
    rank_by = top.value("rank_by", "formation_error_mean", str)

    networks = {"clean": {}}
    if top.has("networks"):
        nets = top.map("networks")
        networks = {}
        for n in nets.names():
            m = nets.map(n)
            m.valid = ("latency", "jitter", "loss")
            networks[n] = {k: m.value(k, kind=(int, float)) for k in m.valid if m.has(k)}
            m.finish()
        nets.finish()

    localizations = {k: {"localization": k} for k in ("truth", "odometry", "amcl")}
    if top.has("localizations"):
        ll = top.map("localizations")
        localizations = {}
        for n in ll.names():
            v = ll.value(n, kind=dict)
            if "localization" not in v:
                raise ll.error("needs 'localization' (truth, odometry or amcl), and may set "
                               "other keys of every robot (e.g. encoders.noise_density)", n)
            localizations[n] = v
        ll.finish()

    filters = {"off": None}
    if top.has("filters"):
        fl = top.map("filters")
        filters = {}
        for n in fl.names():
            v = fl.value(n)
            if v is not None and not isinstance(v, dict):
                raise fl.error("expected null (no filter) or a safety_filter map", n)
            if v is not None and "laser" in v and not isinstance(v["laser"], dict):
                raise fl.error("'laser' is the robots.<name>.laser map given to every robot "
                               "that has none", n)
            filters[n] = v
        fl.finish()
        if not filters:
            raise top.error("at least one filter setting (e.g. off: null)", "filters")

    controllers = []
    cl = top.map("controllers")
    for cid in cl.names():
        c = cl.map(cid)
        c.valid = ("type", "params", "plugin", "column_only")
        plugin = c.value("plugin", "", str)
        if plugin:
            plugin = os.path.normpath(os.path.join(here, plugin))
            if not os.path.exists(plugin):
                raise c.error(f"plugin not found: {plugin}", "plugin")
        controllers.append(Controller(
            id=cid, type=c.value("type", kind=str), params=c.value("params", {}, dict),
            plugin=plugin or None, column_only=c.value("column_only", False, bool)))
        c.finish()
    cl.finish()
    if not controllers:
        raise top.error("at least one controller", "controllers")

    tasks = []
    tl = top.map("tasks")
    for tid in tl.names():
        t = tl.map(tid)
        t.valid = ("what", "scenario", "places", "localization", "networks", "set", "measure",
                   "filters")
        scenario = os.path.normpath(os.path.join(here, t.value("scenario", kind=str)))
        leaders, lasers = _scenario_robots(scenario, lambda m: t.error(m, "scenario"))
        if not t.has("places") and not any(leaders.values()):
            t.items["places"] = (None, yaml.MappingNode("tag:yaml.org,2002:map", [],
                                                        start_mark=t.node.start_mark))
        pl = t.map("places")
        pl.valid = tuple(pl.items)
        places = {}
        for robot in pl.items:
            if robot not in leaders:
                raise pl.error(f"no robot '{robot}' in {scenario}", robot)
            if not leaders[robot]:
                raise pl.error(f"'{robot}' has no leader in {scenario}: a place is a "
                               "follower's, from its leader", robot)
            xy = pl.value(robot, kind=list)
            if len(xy) != 2 or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                       and math.isfinite(v) for v in xy):
                raise pl.error("expected [along, left], two finite numbers (m)", robot)
            places[robot] = (float(xy[0]), float(xy[1]))
        pl.finish()
        missing = [r for r, lead in leaders.items() if lead and r not in places]
        if missing:
            raise t.error("every follower needs a place; missing: " + ", ".join(missing),
                          "places")
        for a in places:
            for b in places:
                if a < b and leaders[a] == leaders[b] and places[a] == places[b]:
                    raise pl.error(f"'{a}' and '{b}' have the same place behind "
                                   f"'{leaders[a]}'", b)
        loc = t.name_list("localization", [next(iter(localizations))], localizations,
                          "localizations")
        task_filters = t.name_list("filters", filters, filters, "filters")
        nets = t.name_list("networks", networks, networks, "networks")
        tasks.append(Task(id=tid, what=t.value("what", "", str), scenario=scenario,
                          places=places, leaders=leaders, robots=list(leaders), lasers=lasers,
                          localization=loc, networks=nets, set=t.value("set", {}, dict),
                          filters=task_filters,
                          measure=t.value("measure", "offset", str,
                                          lambda v: None if v in ("offset", "along_track")
                                          else "offset or along_track")))
        if tasks[-1].measure == "along_track" and any(left != 0.0 or along >= 0.0 for along, left
                                                      in places.values()):
            raise t.error("along_track measures a column: every place [-d, 0], d > 0", "measure")
        t.finish()
    tl.finish()
    if not tasks:
        raise top.error("at least one task", "tasks")
    top.finish()
    return Suite(file=os.path.abspath(path), name=name, seeds=seeds, rank_by=rank_by,
                 tasks=tasks, controllers=controllers, filters=filters, networks=networks,
                 localizations=localizations)


# --- cells ---------------------------------------------------------------------------------

def _root_place(task, robot):
    """A robot's place from the formation's leader: the places summed along its chain."""
    place, r = [0.0, 0.0], robot
    while task.leaders.get(r):
        a, b = task.places[r]
        place[0] += a
        place[1] += b
        r = task.leaders[r]
    return place, r


def _descends(task, robot, ancestor):
    r = task.leaders.get(robot)
    while r:
        if r == ancestor:
            return True
        r = task.leaders.get(r)
    return False


def place_variables(task, robot):
    """What a controller's parameters may name for a follower (docs/benchmark.md): its leader,
    its place [along, left] from it (m, in the leader's frame), distance and bearing (rad, from
    the leader's heading, counter-clockwise), its place from the formation's leader (the chain's
    sum), the robot nearest its place other than its leader and those behind it (`second`,
    None when there is none: a controller that needs it does not apply to the task), and the
    other followers by name."""
    along, left = task.places[robot]
    root_place, root = _root_place(task, robot)
    second, second_distance = None, None
    for other in task.robots:
        if other in (robot, task.leaders[robot]) or _descends(task, other, robot):
            continue
        d = math.dist(root_place, _root_place(task, other)[0])
        if second is None or d < second_distance - 1e-12:
            second, second_distance = other, d
    followers = [r for r in task.robots if r in task.places and r != robot]
    siblings = [r for r in followers if task.leaders[r] == task.leaders[robot]]
    return {"leader": task.leaders[robot], "place": [along, left], "along": along, "left": left,
            "distance": math.hypot(along, left), "bearing": math.atan2(left, along),
            "root": root, "root_place": root_place, "second": second,
            "second_distance": second_distance, "followers": ", ".join(followers),
            "siblings": ", ".join(siblings)}


def _names(template):
    """The variables a parameter template names."""
    if isinstance(template, str):
        return set(re.findall(r"\{(\w+)\}", template))
    if isinstance(template, dict):
        return set().union(*(_names(v) for v in template.values())) if template else set()
    if isinstance(template, list):
        return set().union(*(_names(v) for v in template)) if template else set()
    return set()


def applies(task, controller):
    """Whether a controller applies to a task: a column-only one needs every place on its
    leader's track, and every variable its parameters name must exist for every follower."""
    if controller.column_only and not all(left == 0.0 for _, left in task.places.values()):
        return False
    names = _names(controller.params)
    return all(place_variables(task, f).get(n) is not None for f in task.places for n in names)


def _fill(template, variables):
    if isinstance(template, str) and template.startswith("{") and template.endswith("}") \
            and template[1:-1] in variables:
        return variables[template[1:-1]]
    if isinstance(template, str):
        return template.format(**variables)
    if isinstance(template, dict):
        return {k: _fill(v, variables) for k, v in template.items()}
    if isinstance(template, list):
        return [_fill(v, variables) for v in template]
    return template


@dataclass
class Cell:
    task: Task
    controller: Controller
    filter: str
    disturbances: list   # (localization, network) in zip order

    @property
    def id(self):
        return f"{self.task.id}.{self.controller.id}.{self.filter}"


# A task without followers (the antipodal swap: every robot on its own path) runs the
# scenario's own controllers, once per filter.
SCENARIO_CONTROLLERS = Controller(id="scenario", type=None, params={})


def cells(suite):
    out = []
    for task in suite.tasks:
        for c in suite.controllers if task.places else [SCENARIO_CONTROLLERS]:
            if task.places and not applies(task, c):
                continue
            for f in task.filters if task.filters is not None else suite.filters:
                out.append(Cell(task, c, f, [(loc, net) for loc in task.localization
                                             for net in task.networks]))
    return out


def _cell_settings(suite, cell):
    """The cell's fixed settings and its disturbances' zip axes ({key: [one value per
    disturbance]}, empty when there is one disturbance: then fixed too)."""
    sets = dict(cell.task.set)
    if cell.controller.plugin:
        sets["plugins"] = [cell.controller.plugin]
    for robot in cell.task.robots:
        if robot in cell.task.places:
            params = _fill(cell.controller.params, place_variables(cell.task, robot))
            sets[f"robots.{robot}.controller"] = {"type": cell.controller.type, **params}
            # One yardstick: every controller judged against the task's places, whatever goal
            # it declares (or none).
            along, left = cell.task.places[robot]
            sets[f"robots.{robot}.formation"] = (
                {"offset": [along, left]} if cell.task.measure == "offset"
                else {"kind": "along_track", "along_track": -along})
        spec = suite.filters[cell.filter]
        if spec is not None:
            # A filter that sees with a laser brings one to robots without (their controllers
            # do not read it: only the filter does); a robot's own laser is kept as it is.
            spec = dict(spec)
            laser = spec.pop("laser", None)
            sets[f"robots.{robot}.safety_filter"] = spec
            if laser is not None and robot not in cell.task.lasers:
                sets[f"robots.{robot}.laser"] = laser
    zip_axes = {}
    robot_keys = sorted({k for loc, _ in cell.disturbances for k in suite.localizations[loc]})
    for robot in cell.task.robots:
        for k in robot_keys:
            values = [suite.localizations[loc].get(k) for loc, _ in cell.disturbances]
            if any(v is None for v in values):
                raise ConfigError(f"{suite.file}: key 'localizations': '{k}' is set by some of "
                                  f"task {cell.task.id}'s localizations and not by others: set "
                                  "it in each", suite.file, 0, "localizations",
                                  f"'{k}' is set by some localizations only")
            zip_axes[f"robots.{robot}.{k}"] = values
    keys = sorted({k for _, net in cell.disturbances for k in suite.networks[net]})
    for k in keys:
        zip_axes[f"network.{k}"] = [suite.networks[net].get(k, 0) for _, net in cell.disturbances]
    if len(cell.disturbances) == 1:  # no axis: the one disturbance is fixed
        sets.update({k: v[0] for k, v in zip_axes.items()})
        zip_axes = {}
    return sets, zip_axes


def experiment_text(suite, cell):
    """The cell's experiment file: the task's scenario with the controller under test on every
    follower, the filter on every robot, and the disturbances as one zip axis."""
    sets, zip_axes = _cell_settings(suite, cell)
    lines = [f"# Written by formsim.benchmark from {suite.file}: cell {cell.id}.",
             f"name: {cell.id}", f"base: {_flow_yaml(cell.task.scenario, 'base')}",
             f"seeds: {suite.seeds}"]
    if sets:
        lines.append("set:")
        lines += [f"  {k}: {_flow_yaml(v, k)}" for k, v in sets.items()]
    if zip_axes:
        lines += ["sweep:", "  zip:"]
        lines += [f"    {k}: {_flow_yaml(v, k)}" for k, v in zip_axes.items()]
    return "\n".join(lines) + "\n"


def check_cells(suite):
    """Loads every cell's scenario under each of its disturbances, as its sweep will (so that a
    bad controller parameter or filter fails the benchmark before any run, not after hours)."""
    from . import Simulation
    for cell in cells(suite):
        for disturbance in cell.disturbances:
            overrides = dict(o.split("=", 1) for o in _overrides_of(suite, cell, disturbance))
            try:
                Simulation(cell.task.scenario, set=overrides)
            except ConfigError as e:
                raise ConfigError(f"{suite.file}: cell {cell.id} ({disturbance[0]}, "
                                  f"{disturbance[1]}): {e}", suite.file, 0,
                                  f"controllers.{cell.controller.id}", str(e)) from None


def run_cells(suite, out, jobs=0, quiet=False, log=print):
    """Writes and runs every cell's sweep (skipping complete ones, resuming half-done ones);
    returns {cell id: sweep file}."""
    files = {}
    for cell in cells(suite):
        folder = os.path.join(out, "cells", cell.task.id)
        os.makedirs(folder, exist_ok=True)
        experiment = os.path.join(folder, f"{cell.controller.id}.{cell.filter}.yaml")
        output = os.path.join(folder, f"{cell.controller.id}.{cell.filter}.h5")
        journal = output + ".journal"
        text = experiment_text(suite, cell)
        if not os.path.exists(experiment) or open(experiment).read() != text:
            # The suite changed this cell (a filter's parameter, a task's set): its runs are
            # of another experiment, so they go, and the cell runs again.
            for stale in (output, journal):
                if os.path.exists(stale):
                    os.remove(stale)
            with open(experiment, "w") as f:
                f.write(text)
        done = os.path.exists(output) and not os.path.exists(journal)
        if not done:
            log(f"benchmark: {cell.id} ({len(cell.disturbances)} disturbances x {suite.seeds} "
                "seeds)")
            sweep(experiment, jobs=jobs, output=output, resume=os.path.exists(journal),
                  quiet=quiet)
        files[cell.id] = output
    return files


# --- the report ----------------------------------------------------------------------------

# The columns of a ranking table: (title, how one run's value comes from its row, unit).
def _over(row, robots, metric, how=np.mean):
    """`how` of the robots' finite values of `metric` in a run's row; NaN when none has one."""
    values = [row.get(f"{r}.{metric}", math.nan) for r in robots]
    values = [v for v in values if v is not None and np.isfinite(v)]
    return float(how(values)) if values else math.nan


def _followers(row, task, metric, how=np.mean):
    return _over(row, task.places, metric, how)


def _leaders(row, task, metric):
    return _over(row, [r for r in task.robots if not task.leaders[r]], metric)


def _every(row, task, metric, how):
    return _over(row, task.robots, metric, how)


def _cpu_per_robot_tick(row, task):
    # µs of the run's wall time per robot and simulated tick (unknown: a file without ticks).
    ticks = row.get("ticks", 0)
    return row.get("wall_time", math.nan) * 1e6 / (ticks * len(task.robots)) if ticks \
        else math.nan


COLUMNS = [
    ("formation error mean (m)", lambda r, t: _followers(r, t, "formation_error_mean")),
    ("formation error RMS (m)", lambda r, t: _followers(r, t, "formation_error_rms")),
    ("formation error max (m)", lambda r, t: _followers(r, t, "formation_error_max", np.max)),
    ("leader tracking RMS (m)", lambda r, t: _leaders(r, t, "tracking_error_rms")),
    ("min separation (m)", lambda r, t: _every(r, t, "min_separation", np.min)),
    # A contact between two robots begins for both of them.
    ("robot contacts", lambda r, t: _every(r, t, "robot_collisions", np.sum) / 2),
    ("other contacts", lambda r, t: _every(r, t, "collisions", np.sum)
     - _every(r, t, "robot_collisions", np.sum)),
    ("contact time (s)", lambda r, t: _every(r, t, "contact_time", np.sum)),
    ("time to formation (s)", lambda r, t: _followers(r, t, "time_to_formation", np.max)),
    ("control effort", lambda r, t: _every(r, t, "control_effort", np.mean)),
    ("wait time (s)", lambda r, t: _followers(r, t, "wait_time", np.sum)),
    ("filter active", lambda r, t: _every(r, t, "filter_active", np.mean)),
    ("brakes", lambda r, t: _every(r, t, "filter_brakes", np.sum)),
    ("CPU µs per robot-tick", _cpu_per_robot_tick),
]


def cell_rows(suite, cell, runs):
    """{(localization, network): {column: [per-run values over seeds]}} of a cell's sweep."""
    n = len(cell.disturbances)
    out = {}
    for k, disturbance in enumerate(cell.disturbances):
        group = runs.iloc[[i for i in range(len(runs)) if (i // suite.seeds) % n == k]] \
            if n > 1 else runs
        values = {title: [] for title, _ in COLUMNS}
        status = list(group["status"])
        for _, row in group.iterrows():
            d = row.to_dict()
            for title, f in COLUMNS:
                values[title].append(f(d, cell.task) if d["status"] == "ok" else math.nan)
        out[disturbance] = (values, status)
    return out


def _fmt(mean, half):
    if not np.isfinite(mean):
        return "–"
    digits = 3 if abs(mean) < 10 else 1
    return f"{mean:.{digits}f} ± {half:.{digits}f}" if np.isfinite(half) else f"{mean:.{digits}f}"


def report(suite, files, out, formsim_cli=None, views=True, log=print):
    """Writes OUT/benchmark.md (a ranking table per task and disturbance, mean ± 95 % interval
    over the seeds), a figure per task, and view pages of each cell's median run."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    lines = [f"# Benchmark `{suite.name}`", "",
             f"Suite: `{os.path.relpath(suite.file, out)}`; {suite.seeds} seeds a cell. Each "
             "value is the mean over the seeds ± the half width of its 95 % interval "
             "(Student's t). Rows are ranked by the first column. A run that failed or broke "
             "counts in *runs ok* and not in the means.", ""]
    by_task = {}
    for cell in cells(suite):
        runs = SweepFile(files[cell.id]).runs
        by_task.setdefault(cell.task.id, []).append((cell, cell_rows(suite, cell, runs), runs))
    for task in suite.tasks:
        entries = by_task.get(task.id, [])
        lines += [f"## {task.id}", "", task.what, ""] if task.what else [f"## {task.id}", ""]
        figure_rows = []
        for disturbance in [(loc, net) for loc in task.localization for net in task.networks]:
            table = []
            for cell, rows, runs in entries:
                values, status = rows[disturbance]
                stats = [interval(values[title]) for title, _ in COLUMNS]
                ok = sum(1 for s in status if s == "ok")
                view = ""
                if views and formsim_cli:
                    view = _median_view(suite, cell, disturbance, runs, values, out, formsim_cli,
                                        log)
                table.append((stats[0][0] if np.isfinite(stats[0][0]) else math.inf, cell,
                              stats, ok, len(status), view))
                figure_rows.append((f"{cell.controller.id}/{cell.filter}",
                                    f"{disturbance[0]}/{disturbance[1]}", stats[0]))
            table.sort(key=lambda t: (t[0], t[1].controller.id, t[1].filter))
            lines += [f"### {task.id}: {disturbance[0]} localization, {disturbance[1]} network",
                      "", "| rank | controller | filter | runs ok | " +
                      " | ".join(title for title, _ in COLUMNS) + " | median run |",
                      "|" + "---|" * (5 + len(COLUMNS))]
            for rank, (_, cell, stats, ok, total, view) in enumerate(table, 1):
                lines.append(f"| {rank} | {cell.controller.id} | {cell.filter} | {ok}/{total} | " +
                             " | ".join(_fmt(m, h) for m, h in stats) + f" | {view} |")
            lines.append("")
        if figure_rows:
            _figure(plt, task, figure_rows, os.path.join(out, f"{task.id}.png"))
            lines += [f"![{task.id}]({task.id}.png)", ""]
    path = os.path.join(out, "benchmark.md")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(path + ".tmp", path)
    return path


def _figure(plt, task, rows, path):
    labels = sorted({r[0] for r in rows})
    groups = sorted({r[1] for r in rows})
    fig, ax = plt.subplots(figsize=(max(6, 0.9 * len(labels) * len(groups) / 2 + 3), 4))
    width = 0.8 / max(len(groups), 1)
    for g, group in enumerate(groups):
        means = [next((r[2][0] for r in rows if r[0] == lab and r[1] == group), math.nan)
                 for lab in labels]
        halves = [next((r[2][1] for r in rows if r[0] == lab and r[1] == group), math.nan)
                  for lab in labels]
        ax.bar(np.arange(len(labels)) + g * width, means, width,
               yerr=[h if np.isfinite(h) else 0 for h in halves], capsize=2, label=group)
    ax.set_xticks(np.arange(len(labels)) + 0.4 - width / 2)
    ax.set_xticklabels(labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("formation error mean (m)")
    ax.set_title(f"{task.id}: mean and 95 % interval over seeds")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _median_view(suite, cell, disturbance, runs, values, out, formsim_cli, log):
    """The run of the median formation error among the cell's ok runs of this disturbance,
    run again (its scenario, seed and overrides) and written as a `formsim view` page."""
    errors = values[COLUMNS[0][0]]
    finite = [(e, i) for i, e in enumerate(errors) if np.isfinite(e)]
    if not finite:
        return ""
    finite.sort()
    _, k = finite[(len(finite) - 1) // 2]
    seed = int(runs["seed"].iloc[k])
    folder = os.path.join(out, "views", cell.task.id)
    os.makedirs(folder, exist_ok=True)
    stem = f"{cell.controller.id}.{cell.filter}.{disturbance[0]}.{disturbance[1]}"
    page = os.path.join(folder, stem + ".html")
    if not os.path.exists(page):
        experiment = os.path.join(out, "cells", cell.task.id,
                                  f"{cell.controller.id}.{cell.filter}.yaml")
        overrides = _overrides_of(suite, cell, disturbance)
        run_file = os.path.join(folder, stem + ".h5")
        args = [formsim_cli, "run", cell.task.scenario, "--seed", str(seed), "-o", run_file,
                "--force"]
        for o in overrides:
            args += ["--set", o]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            log(f"benchmark: the median run of {cell.id} ({experiment}) failed: {r.stderr}")
            return ""
        r = subprocess.run([formsim_cli, "view", run_file, "-o", page, "--force"],
                           capture_output=True, text=True)
        os.remove(run_file)
        if r.returncode != 0:
            log(f"benchmark: view of {cell.id}: {r.stderr}")
            return ""
    return f"[seed {seed}]({os.path.relpath(page, out)})"


def _overrides_of(suite, cell, disturbance):
    """The cell's set: and one disturbance's zip values, as --set overrides."""
    sets, zip_axes = _cell_settings(suite, cell)
    k = cell.disturbances.index(disturbance)
    return [f"{key}={_flow_yaml(v, key)}" for key, v in sets.items()] + \
        [f"{key}={_flow_yaml(v[k], key)}" for key, v in zip_axes.items()]


def _default_cli():
    import shutil
    here = os.path.dirname(os.path.abspath(__file__))
    # A build tree: <build>/python/formsim/ beside <build>/src/cli/formsim.
    built = os.path.join(os.path.dirname(os.path.dirname(here)), "src", "cli", "formsim")
    if os.path.exists(built):
        return built
    return shutil.which("formsim")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m formsim.benchmark",
                                     description="Runs a formation-control benchmark suite and "
                                     "writes OUT/benchmark.md")
    parser.add_argument("suite", help="the suite file (e.g. experiments/benchmark.yaml)")
    parser.add_argument("-o", "--output", required=True, help="output folder")
    parser.add_argument("-j", "--jobs", type=int, default=0, help="runs at once (0: every core)")
    parser.add_argument("--no-views", action="store_true", help="no view pages of median runs")
    parser.add_argument("--formsim", default=None, help="the formsim command for view pages")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    try:
        suite = load_suite(args.suite)
        check_cells(suite)
        os.makedirs(args.output, exist_ok=True)
        files = run_cells(suite, args.output, jobs=args.jobs, quiet=args.quiet)
        path = report(suite, files, args.output, formsim_cli=args.formsim or _default_cli(),
                      views=not args.no_views)
    except ConfigError as e:
        print(f"formsim: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("benchmark: interrupted; run it again to resume", file=sys.stderr)
        return 130
    print(f"benchmark: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
