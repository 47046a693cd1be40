"""formsim from Python: load a scenario, step it, read the robots, save the run file.

The package is a thin layer over formsim's C++ core, the very libraries the ``formsim`` command
uses: a scenario is loaded by the same loader, stepped by the same ``Simulation`` and saved by
the same run-file writer, so a run stepped from Python is bit for bit ``formsim run``'s::

    import formsim
    sim = formsim.Simulation("scenarios/eight_offset.yaml", seed=3, set={"network.jitter": 2})
    sim.step()              # one tick
    sim.step(500)           # 500 ticks inside C++
    sim.run()               # to the end
    sim.robots["follower"].truth    # numpy [x, y, theta]
    sim.poses()             # (N, 3) numpy array of every robot's true pose
    sim.metrics()           # {"follower": {"formation_error_mean": ..., ...}, ...}
    sim.save("run.h5")      # the run file `formsim run` writes

Bad scenarios and bad overrides raise :class:`ConfigError` (``.file``, ``.line``, ``.key``).
docs/python.md describes the API.
"""

import numbers
import os
import sys
from collections.abc import Mapping

from ._errors import ConfigError
from ._yaml import number_text

# The core is loaded with RTLD_GLOBAL, as the formsim executable exports its symbols: a C++
# controller plugin named in `plugins:` resolves formsim's symbols (ParamSpec, Path, ...) from it.
_flags = sys.getdlopenflags()
sys.setdlopenflags(_flags | os.RTLD_GLOBAL)
try:
    from . import _core
finally:
    sys.setdlopenflags(_flags)
del _flags
from ._controller import (Controller, ControllerError, Random, params,  # noqa: E402 after _core
                          register_controller)

__version__ = _core.version
__git_revision__ = _core.git_revision

__all__ = ["ConfigError", "Controller", "ControllerError", "FileError", "Random", "Robot",
           "RunFile", "RunView", "Simulation", "SweepFile", "__version__", "open", "params",
           "register_controller", "sweep"]


def _yaml_text(value, key):
    """A Python value as the YAML text ``--set key=TEXT`` would carry: the same loader reads
    it, so it gets the same checks and errors. A str is YAML text already, as on the command
    line. Floats are written in their shortest exact form (repr), so nothing is rounded."""
    number = number_text(value)
    if number is not None:
        return number
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_text(v, key) for v in value) + "]"
    raise ConfigError(f"--set: key '{key}': a {type(value).__name__} is not a YAML scalar or list",
                      "--set", 0, key, f"a {type(value).__name__} is not a YAML scalar or list")


def _seed(seed):
    """``seed=`` checked as ``--seed`` is: an integer from 0 to 2^53 - 1."""
    if seed is None:
        return None
    if isinstance(seed, numbers.Integral) and not isinstance(seed, bool) \
            and 0 <= int(seed) <= _core.max_seed:
        return int(seed)
    problem = f"{seed!r} is not an integer from 0 to 2^53 - 1 = {_core.max_seed}"
    raise ConfigError(f"key 'seed': {problem}", "", 0, "seed", problem)


def _overrides(values):
    """``set=`` as the loader's "dotted.key=value" overrides, in the dict's order."""
    if values is None:
        return []
    if not isinstance(values, Mapping):
        raise TypeError("set= takes a dict of dotted keys to values, e.g. {'network.jitter': 2}")
    out = []
    for key, value in values.items():
        if not isinstance(key, str) or not key or "=" in key:
            raise ConfigError(f"--set: key '{key}': not a dotted key", "--set", 0, str(key),
                              "not a dotted key")
        out.append(f"{key}={_yaml_text(value, key)}")
    return out


class Robot:
    """One robot of a :class:`Simulation`, by name. Each attribute is read from the simulation
    when asked, as a new numpy array (a copy: stepping never changes an array already read)."""

    __slots__ = ("_sim", "_index", "name")

    def __init__(self, sim, index, name):
        self._sim = sim
        self._index = index
        self.name = name

    @property
    def truth(self):
        """The true pose now, numpy ``[x (m), y (m), theta (rad)]``."""
        return self._sim.truth(self._index)

    @property
    def estimate(self):
        """The pose the robot's controller last saw (truth, odometry or AMCL, as configured)."""
        return self._sim.estimate(self._index)

    @property
    def odometry(self):
        """The wheel odometry's pose now, numpy ``[x, y, theta]``."""
        return self._sim.odometry(self._index)

    @property
    def command(self):
        """The controller's last command, numpy ``[v (m/s), omega (rad/s)]``."""
        return self._sim.command(self._index)

    @property
    def scan(self):
        """The latest laser scan's ranges (m, one per beam, counter-clockwise), or None when the
        robot has no laser; empty before the first scan. A due scan that nothing reads (not
        recorded, no controller or filter reading it) is not taken, so then it stays empty."""
        return self._sim.scan(self._index)

    def __repr__(self):
        return f"<formsim.Robot {self.name!r}>"


class _Robots(Mapping):
    """The robots by name, in the scenario's order."""

    def __init__(self, sim):
        self._by_name = {n: Robot(sim, i, n) for i, n in enumerate(sim.names)}

    def __getitem__(self, name):
        try:
            return self._by_name[name]
        except KeyError:
            raise KeyError(f"no robot {name!r}; robots: {', '.join(self._by_name)}") from None

    def __iter__(self):
        return iter(self._by_name)

    def __len__(self):
        return len(self._by_name)


class Simulation:
    """A scenario loaded as ``formsim run`` loads it, stepped from Python.

    ``path`` is a scenario YAML file, or a dict of the same keys (loaded through the loader's
    text entry; its errors name ``name``, default ``"<dict>"``, and the key, line 0; its relative
    paths resolve against the directory of ``name``: the working directory for the default);
    ``seed`` replaces its ``seed:`` (``--seed``); ``set``
    maps dotted keys to values, applied in order like ``--set key=value`` (numbers, booleans,
    lists; a str is YAML text as on the command line). Raises :class:`ConfigError` for a bad
    scenario or override. ``robots`` maps each robot's name to a :class:`Robot`.
    """

    def __init__(self, path, seed=None, set=None, name=None):  # noqa: A002 - the CLI's name
        if isinstance(path, Mapping):  # a dict scenario (docs/python.md, "Dict scenarios")
            self._core = _results._dict_core(path, name, _seed(seed), _overrides(set))
        else:
            self._core = _core.Simulation(str(path), _seed(seed), _overrides(set))
        # The C++ methods themselves, not Python ones calling them: no Python frame per tick.
        self.step = self._core.step
        self.run = self._core.run
        self.poses = self._core.poses
        self.robots = _Robots(self._core)

    # For help() and editors; each instance has the C++ methods themselves (above).
    def step(self, n=1):  # noqa: F811 - replaced per instance
        """Advances ``n`` ticks (default 1), fewer when the run ends first; returns how many (0
        once done). One tick keeps the GIL; ``n > 1`` runs inside C++ with the GIL released and
        stops at a tick boundary on Ctrl-C."""
        return self._core.step(n)

    def run(self):  # noqa: F811
        """Runs to the end (the duration, or every controller finished); returns the ticks
        taken."""
        return self._core.run()

    def poses(self):  # noqa: F811
        """Every robot's true pose now, one new ``(N, 3)`` numpy array in the scenario's robot
        order (rows ``[x, y, theta]``), filled in C++ (no Python object per robot)."""
        return self._core.poses()

    @property
    def tick(self):
        """Ticks simulated so far."""
        return self._core.tick

    @property
    def time(self):
        """Simulated time in seconds, ``tick * dt``: the instant the state describes."""
        return self._core.time

    @property
    def done(self):
        """True once the duration is reached or every controller finished."""
        return self._core.done

    @property
    def name(self):
        """The scenario's name."""
        return self._core.name

    @property
    def seed(self):
        """The run's seed (the file's, or ``seed=``)."""
        return self._core.seed

    @property
    def dt(self):
        """The physics step, s."""
        return self._core.dt

    @property
    def max_ticks(self):
        """The duration in ticks."""
        return self._core.max_ticks

    @property
    def names(self):
        """The robots' names in the scenario's order (the rows of ``poses()``)."""
        return self._core.names

    @property
    def scenario_yaml(self):
        """The resolved scenario (overrides applied, defaults filled) the run file records."""
        return self._core.scenario_yaml

    def metrics(self):
        """Each robot's metrics so far: ``{robot: {metric: value}}`` (docs/scenario.md). After
        ``run()`` they are the run file's ``/metrics``."""
        return self._core.metrics()

    def hash(self):
        """The determinism fingerprint of the result so far (FNV-1a over every recorded value
        and metric), the value tests/integration/determinism_test.cpp pins."""
        return self._core.hash()

    def save(self, path, force=False):
        """Writes the run file ``formsim run`` writes (the same writer: docs/hdf5_layout.md).
        An existing file raises ConfigError unless ``force``; the run must be done first
        (``run()``), so that the file is a whole run."""
        if not self.done:
            raise RuntimeError(f"the run is at tick {self.tick} of {self.max_ticks}; call run() "
                               "before save()")
        self._core.save(str(path), force)

    def __repr__(self):
        if "_core" not in self.__dict__:
            return "<formsim.Simulation (not loaded)>"
        return (f"<formsim.Simulation {self.name!r} seed {self.seed}, tick {self.tick} of "
                f"{self.max_ticks}, {len(self.robots)} robot(s)>")


from . import _results  # noqa: E402 - uses _overrides above
from ._results import FileError, RunFile, RunView, SweepFile, open, sweep  # noqa: E402,F401,A004
