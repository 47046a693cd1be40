"""Results in Python: run and sweep files read by formsim's own C++ readers, sweeps run by its
runSweep, and scenarios given as dicts. docs/python.md, "Results", describes the API."""

import json
import numbers
import os
import shutil
import tempfile
from collections.abc import Mapping

from . import _core
from ._errors import ConfigError
from ._yaml import number_text

__all__ = ["FileError", "RunFile", "SweepFile", "RunView", "open", "sweep"]


class FileError(ConfigError):
    """A file formsim cannot read: missing, not HDF5, not a formsim file, damaged, or written by
    a newer formsim. ``str(error)`` is the message ``formsim info`` prints; ``.file`` names the
    file, ``.key`` the object or attribute when one is known (``.line`` is 0)."""


class _Run:
    """What a run file and a sweep's stored run share: the series and the scene of one run
    group (``object``: ``"/"`` for a run file, ``"/series/<index>"`` in a sweep file)."""

    def __init__(self, path, object_):
        self.path = str(path)
        self._object = object_
        self._names = None
        self._attrs = None

    def series_names(self):
        """``{robot: [dataset, ...]}``: every series each robot recorded, in name order."""
        if self._names is None:
            self._names = _core.series_names(self.path, self._object)
        return self._names

    def robot_attrs(self):
        """``{robot: {attribute: value}}``: the attributes of each ``/robots/<robot>`` group
        (docs/hdf5_layout.md), each only where the file has it: ``controller``,
        ``localization``, for followers ``leader``, ``formation_kind`` (``along_track`` or
        ``offset``), ``d_target`` and ``band`` (m), for offset followers ``offset_x``,
        ``offset_y`` (m, leader's path frame), and ``finish_time`` (s) where the controller
        finished. Strings are str, numbers float."""
        if self._attrs is None:
            self._attrs = _core.robot_attrs(self.path, self._object)
        return self._attrs

    def series(self, robot, name):
        """The dataset ``/robots/<robot>/<name>`` as a new numpy array with the file's shape and
        element type (``truth`` (N, 3), ``scan`` (S, beams), ``particle_pose`` float32,
        ``particle_offset`` uint64, ``waiting`` uint8, ...; docs/hdf5_layout.md). Raises
        KeyError for a robot or series the run does not have."""
        names = self.series_names()
        if robot not in names:
            raise KeyError(f"no robot {robot!r} in {self.path}; robots: {', '.join(names)}")
        if name not in names[robot]:
            raise KeyError(f"robot {robot!r} recorded no series {name!r} in {self.path}; it "
                           f"has: {', '.join(names[robot])}")
        return _core.read_series(self.path, self._object, robot, name)

    @property
    def time(self):
        """``/time``: the instant of each record row, s."""
        return _core.read_series(self.path, self._object, "", "time")


class RunFile(_Run):
    """A run file (``formsim run -o``), read by ``readRunFile``, the reader of ``formsim info``.

    Attributes: ``metrics`` (``{robot: {metric: value}}``), ``robots`` (names, scenario order),
    ``scene`` (the compiled ``/scene`` as dicts and numpy arrays, None in files older than it),
    ``scenario`` (the resolved scenario's YAML text) and the provenance ``formsim_version``,
    ``git_revision``, ``scenario_name``, ``scenario_file``, ``seed``, ``dt``, ``ticks``,
    ``end_reason`` (``"duration"`` or ``"finished"``)."""

    def __init__(self, path):
        super().__init__(path, "/")
        info = _core.read_run(self.path)
        self.formsim_version = info["formsim_version"]
        self.git_revision = info["git_revision"]
        self.scenario_name = info["scenario_name"]
        self.scenario_file = info["scenario_file"]
        self.scenario = info["scenario"]
        self.end_reason = info["end_reason"]
        self.seed = info["seed"]
        self.dt = info["dt"]
        self.ticks = info["ticks"]
        self.scene = info["scene"]
        self.metrics = info["metrics"]
        if self.scene is not None:
            self.robots = list(self.scene["robots"])
        else:
            self.robots = list(self.series_names())

    def __repr__(self):
        return (f"<formsim.RunFile {self.path!r}: {self.scenario_name!r} seed {self.seed}, "
                f"{self.ticks} ticks, {len(self.robots)} robot(s)>")


class RunView(_Run):
    """One run of a sweep file that kept its series (``formsim sweep --series``):
    ``series(robot, name)``, ``time``, ``robots``, ``scene`` as a :class:`RunFile`'s, and
    ``index``, ``seed``, ``metrics`` from its ``/runs`` row."""

    def __init__(self, sweep_file, index, row):
        super().__init__(sweep_file.path, f"/series/{index}")
        self.index = index
        self.seed = int(row["seed"])
        self.row = row
        self.metrics = {}
        for column, value in row.items():
            if column in sweep_file._metric_columns:
                robot, metric = column.split(".", 1)
                self.metrics.setdefault(robot, {})[metric] = float(value)
        self._scene = None

    @property
    def scene(self):
        """The run's ``/series/<index>/scene``, checked against its robots."""
        if self._scene is None:
            self._scene = _core.read_sweep_scene(self.path, self._object)
        return self._scene

    @property
    def robots(self):
        scene = self.scene
        return list(scene["robots"]) if scene is not None else list(self.series_names())

    def __repr__(self):
        return f"<formsim.RunView {self.path!r} run {self.index}, seed {self.seed}>"


class SweepFile:
    """A sweep file (``formsim sweep -o``), read by ``readSweepFile``, the reader of ``formsim
    export``.

    ``runs`` is ``/runs`` as a pandas DataFrame, one row per run in stored order, indexed by
    the run index (named ``index``), with the columns ``seed``, one per swept parameter (its
    dotted key, float64 or str), ``status`` (ok, broken, failed), ``cause`` (why a broken run
    broke, "" otherwise), ``message``, ``wall_time``, ``ticks`` (simulated; 0 when unknown)
    and then every metric as ``robot.metric``
    (NaN where a run lacks it). ``series(index)`` is a :class:`RunView` of a run whose series
    were kept. Provenance: ``formsim_version``, ``git_revision``, ``experiment`` (resolved YAML),
    ``experiment_hash``, ``experiment_file``, ``scenario`` (the resolved base scenario),
    ``run_count``, ``shard``."""

    def __init__(self, path):
        import pandas as pd

        self.path = str(path)
        t = _core.read_runs(self.path)
        a = t["attrs"]
        self.formsim_version = a["formsim_version"]
        self.git_revision = a["git_revision"]
        self.experiment = a["experiment"]
        self.experiment_hash = a["experiment_hash"]
        self.experiment_file = a["experiment_file"]
        self.scenario = a["base_scenario"]
        self.run_count = a["run_count"]
        self.shard = a["shard"]
        self.param_keys = [k for k, _ in t["params"]]
        self._metric_columns = set()
        columns = {"seed": t["seed"]}
        for key, col in t["params"]:
            columns[key] = col
        columns["status"] = t["status"]
        columns["cause"] = t["cause"]
        columns["message"] = t["message"]
        columns["wall_time"] = t["wall_time"]
        columns["ticks"] = t["ticks"]
        for name, col in t["metrics"]:
            column = name.replace("/", ".", 1)
            self._metric_columns.add(column)
            columns[column] = col
        self.runs = pd.DataFrame(columns, index=pd.Index(t["index"], name="index"), copy=False)
        self.metric_columns = [c for c in self.runs.columns if c in self._metric_columns]
        self.with_series = list(t["series"])

    def series(self, index):
        """The stored series of run ``index`` as a :class:`RunView`; KeyError when the sweep
        did not keep that run's series (``--series``)."""
        index = int(index)
        if index not in self.with_series:
            kept = "no run's" if not self.with_series else f"{len(self.with_series)} runs'"
            raise KeyError(f"{self.path} holds no series of run {index} (it keeps {kept}: "
                           "formsim sweep --series)")
        return RunView(self, index, self.runs.loc[index])

    def __repr__(self):
        return f"<formsim.SweepFile {self.path!r}: {len(self.runs)} of {self.run_count} runs>"


def open(path):  # noqa: A001 - formsim.open, as h5py.File or xarray.open_dataset
    """Reads a formsim run or sweep file: a :class:`RunFile` or a :class:`SweepFile`.

    The whole file is first read in a child process, as ``formsim info`` does
    (io/sandboxed_read.hpp), so a damaged file raises :class:`FileError` naming it instead of
    crashing or hanging Python; so does a file that is not a formsim file."""
    path = os.fspath(path)
    kind = _core.checked_kind(path)
    return RunFile(path) if kind == "run" else SweepFile(path)


def sweep(experiment, jobs=0, output=None, series=False, resume=False, force=False,
          quiet=False, seeds=None, set=None):  # noqa: A002 - the CLI's option name
    """Runs an experiment as ``formsim sweep`` does (the same runSweep, ``jobs`` worker threads,
    0 for every core) and returns its runs as :attr:`SweepFile.runs`.

    ``output`` is the sweep file to write (None: a temporary one, removed once read); ``series``,
    ``resume``, ``force``, ``seeds`` and ``set`` (a dict, as :class:`Simulation`'s) are the
    CLI's ``--series``, ``--resume``, ``--force``, ``--seeds`` and ``--set``. Progress is shown on
    stderr unless ``quiet``. A bad experiment raises :class:`ConfigError`."""
    from . import _overrides

    sets = _overrides(set)
    if seeds is not None and (not isinstance(seeds, numbers.Integral) or isinstance(seeds, bool)
                              or not 1 <= int(seeds) <= 10_000_000):
        raise ConfigError(f"--seeds: {seeds!r} is not an integer from 1 to 10^7", "--seeds", 0,
                          "seeds", f"{seeds!r} is not an integer from 1 to 10^7")
    tmp = None
    if output is None:
        tmp = tempfile.mkdtemp(prefix="formsim-sweep-")
        output = os.path.join(tmp, "sweep.h5")
    try:
        _core.sweep(os.fspath(experiment), os.fspath(output), int(jobs), bool(series),
                    bool(resume), bool(force), bool(quiet),
                    None if seeds is None else int(seeds), sets)
        return SweepFile(output).runs
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)


def _scalar_yaml(value, key):
    if value is None:
        return "null"
    number = number_text(value)
    if number is not None:
        return number
    if isinstance(value, str):
        # A JSON string is a YAML double-quoted scalar: every character kept, nothing parsed.
        return json.dumps(value)
    raise ConfigError(f"key '{key}': a {type(value).__name__} is not a YAML value", "", 0, key,
                      f"a {type(value).__name__} is not a YAML value")


def _flow_yaml(value, key):
    """A dict scenario as YAML flow text the loader parses as it parses a file."""
    if isinstance(value, Mapping):
        items = []
        for k, v in value.items():
            if not isinstance(k, str):
                raise ConfigError(f"key '{key}': key {k!r} is not a string", "", 0, key,
                                  f"key {k!r} is not a string")
            sub = f"{key}.{k}" if key else k
            items.append(f"{json.dumps(k)}: {_flow_yaml(v, sub)}")
        return "{" + ", ".join(items) + "}"
    if isinstance(value, (list, tuple)) or hasattr(value, "tolist"):
        seq = value.tolist() if hasattr(value, "tolist") else value
        if not isinstance(seq, list):  # a numpy scalar
            return _scalar_yaml(seq, key)
        return "[" + ", ".join(_flow_yaml(v, f"{key}[{i}]") for i, v in enumerate(seq)) + "]"
    return _scalar_yaml(value, key)


def _dict_core(scenario, name, seed, overrides):
    """The core Simulation of a dict scenario, loaded through the loader's text entry. Errors
    name ``name`` and the key; their line is 0 (the text is made here, not the user's)."""
    name = "<dict>" if name is None else str(name)
    try:
        text = _flow_yaml(scenario, "")
    except ConfigError as e:
        raise ConfigError(_message(name, e.key, e.message), name, 0, e.key, e.message) from None
    try:
        return _core.Simulation(text, name, seed, overrides)
    except ConfigError as e:
        if e.file != name:
            raise
        raise ConfigError(_message(name, e.key, e.message), name, 0, e.key, e.message) from None


def _message(file, key, message):
    # core/config_error.hpp's format, without a line.
    return f"{file}: " + (f"key '{key}': " if key else "") + message
