"""Controllers written in Python, in the loop: :class:`Controller`, :func:`params` and
:func:`register_controller`. docs/python.md ("Controllers in Python") describes the contract.

A registered class is a controller type like the built-ins: the scenario loader validates its
declared parameters (errors name file, line and key), ``formsim list``-style specs come from
the same declaration, and each robot using it gets its own instance, called by the C++ loop at
every control step.
"""

import importlib.util
import math
import numbers
import os
import sys

from . import _core

Random = _core.Random
Observation = _core.Observation
Message = _core.Message


class ControllerError(RuntimeError):
    """A Python controller failed during a run: it raised (the message holds the Python
    traceback), or returned a command that is not two finite numbers. The message names the
    robot and the tick."""


class _ParamError(Exception):
    """Raised by :meth:`Controller.param_error`; becomes the loader's file:line:key error."""


class _Param:
    __slots__ = ("kind", "name", "default", "unit", "lo", "hi", "meaning", "choices")

    def spec(self):
        return (self.kind, self.name, self.default, self.unit, float(self.lo), float(self.hi),
                self.meaning, list(self.choices))


def _declare(name, decl):
    """One declaration ``(default, unit, range, meaning)``: a float or int default takes a
    finite ``(lo, hi)`` range (an int default makes an integer parameter); a bool takes
    ``None``; a str takes the tuple of allowed strings."""
    if not isinstance(decl, tuple) or len(decl) != 4:
        raise TypeError(f"parameter {name!r}: expected (default, unit, range, meaning), got "
                        f"{decl!r}")
    default, unit, rng, meaning = decl
    if not isinstance(unit, str) or not isinstance(meaning, str):
        raise TypeError(f"parameter {name!r}: unit and meaning are strings")
    p = _Param()
    p.name, p.unit, p.meaning, p.lo, p.hi, p.choices = name, unit, meaning, 0.0, 0.0, ()
    if isinstance(default, bool):
        p.kind, p.default = "bool", default
    elif isinstance(default, str):
        if not isinstance(rng, (tuple, list)) or not rng or \
                not all(isinstance(c, str) for c in rng) or default not in rng:
            raise ValueError(f"parameter {name!r}: a string parameter takes the tuple of its "
                             f"allowed values, holding the default {default!r}")
        p.kind, p.default, p.choices = "choice", default, tuple(rng)
    elif isinstance(default, numbers.Real):
        if not isinstance(rng, (tuple, list)) or len(rng) != 2 or \
                not all(isinstance(b, numbers.Real) and math.isfinite(b) for b in rng) or \
                not rng[0] <= rng[1]:
            raise ValueError(f"parameter {name!r}: the range must be a finite (lo, hi), got "
                             f"{rng!r}")
        p.lo, p.hi = rng
        if isinstance(default, numbers.Integral):
            p.kind, p.default = "integer", int(default)
        else:
            p.kind, p.default = "number", float(default)
        if not (math.isfinite(p.default) and p.lo <= p.default <= p.hi):
            raise ValueError(f"parameter {name!r}: the default {default!r} is not in "
                             f"[{p.lo}, {p.hi}]")
    else:
        raise TypeError(f"parameter {name!r}: the default must be a number, bool or str, got "
                        f"{type(default).__name__}")
    return p


def params(**declared):
    """Declares a controller's parameters, ``name=(default, unit, range, meaning)``::

        params = formsim.params(
            speed=(0.3, "m/s", (0.0, 2.0), "forward speed"),
            laps=(2, "", (1, 10), "laps to drive"),             # an int default: an integer
            reverse=(False, "", None, "drive backwards"),        # a bool
            mode=("fast", "", ("fast", "careful"), "driving style"),  # one of these strings
        )

    The scenario's ``controller:`` map is checked against it as a built-in's is (unknown keys,
    wrong types, out-of-range values and NaN are errors naming file, line and key); each value
    is then an attribute of the controller (``self.speed``)."""
    return {name: _declare(name, decl) for name, decl in declared.items()}


class Controller:
    """Base class of a controller written in Python: the contract of a C++ controller.

    Class attributes: ``params`` (from :func:`params`), ``description`` (one line),
    ``needs_path`` / ``needs_leader`` (the scenario must give the robot a path / a leader),
    ``reads_laser`` (``obs.scan`` holds the laser's ranges).

    Per robot, formsim makes one instance, sets each parameter as an attribute, sets
    ``self.ctx`` (robot, leader, period, path, max_speed, max_angular_speed, seed) and
    ``self.random`` (a :class:`Random` seeded with ``ctx.seed``, the seed a C++ controller gets:
    runs repeat, robots draw different numbers), then calls ``configure(ctx)`` and, before the
    first step, ``reset(start)``. At every control step it calls ``command(obs)`` with an
    :class:`Observation` (``obs.tick``, ``obs.time``, ``obs.pose`` the estimate, ``obs.x``,
    ``obs.y``, ``obs.theta``, ``obs.inbox`` the messages received, ``obs.scan``) and drives
    ``(v, omega)`` (m/s, rad/s) until the next one; ``self.send(topic, *data)`` broadcasts a
    message to the robots that follow this one. ``finished`` (an attribute or property) says
    the task is done; a run ends when every controller is finished.
    """

    params = {}
    description = "a controller written in Python"
    needs_path = False
    needs_leader = False
    reads_laser = False
    finished = False

    def _formsim_setup(self, values, ctx):
        for name, value in values.items():
            setattr(self, name, value)
        self.ctx = ctx
        self.random = Random(ctx.seed)
        self._formsim_outbox = []
        self.configure(ctx)

    def configure(self, ctx):
        """Called once with the context, after the parameters are set."""

    def reset(self, start):
        """Called before the first step with the initial pose estimate (x, y, theta)."""

    def command(self, obs):
        """One control step: returns ``(v, omega)``."""
        raise NotImplementedError("a formsim.Controller defines command(obs)")

    def formation_goal(self):
        """The formation this controller holds, for the formation metrics (asked once, after
        ``configure``, of a robot with a leader): ``None`` (the default: no formation metrics),
        ``{"along_track": d}`` (d m behind the leader on its track) or ``{"offset": (x, y)}``
        (that offset in the leader's path frame), each with an optional ``"band"`` (m, the
        half-width counted as in formation, 0.1 by default)."""
        return None

    def _formsim_goal(self):
        goal = self.formation_goal()
        if goal is None:
            return None
        ok = isinstance(goal, dict) and set(goal) <= {"along_track", "offset", "band"} and \
            len(set(goal) & {"along_track", "offset"}) == 1
        if ok and "offset" in goal:
            o = goal["offset"]
            ok = isinstance(o, (tuple, list)) and len(o) == 2 and \
                all(isinstance(v, numbers.Real) and math.isfinite(v) for v in o)
        if ok and "along_track" in goal:
            v = goal["along_track"]
            ok = isinstance(v, numbers.Real) and math.isfinite(v) and v >= 0
        if ok and "band" in goal:
            v = goal["band"]
            ok = isinstance(v, numbers.Real) and math.isfinite(v) and v > 0
        if not ok:
            raise ValueError(f"formation_goal() returned {goal!r}: expected None, "
                             "{'along_track': d} or {'offset': (x, y)}, optionally with 'band'")
        return goal

    def send(self, topic, *data):
        """Broadcasts a message to the robots that follow this one, after this control step:
        ``topic`` (a str) and up to 8 numbers (``self.send("position", x, y, theta)``)."""
        if not isinstance(topic, str):
            raise TypeError("send(topic, *data): topic is a str")
        self._formsim_outbox.append((topic, tuple(float(x) for x in data)))

    def param_error(self, name, message):
        """Raises, from ``configure``, the file:line:key error of parameter ``name`` (a bad
        combination of values), as a C++ controller's ``params.error`` does."""
        raise _ParamError(name, message)


def register_controller(type, cls):  # noqa: A002 - the scenario's key
    """Registers ``cls`` (a :class:`Controller` subclass) as controller type ``type``.

    Called at the top level of a script or notebook, the type is there for every
    :class:`formsim.Simulation` made afterwards (registering the name again replaces it). Called
    by a Python file named in a scenario's ``plugins:``, it registers into that scenario's
    registry, as a C++ plugin does."""
    if not isinstance(type, str) or not type:
        raise TypeError("register_controller(type, cls): type is a non-empty string")
    if not (isinstance(cls, builtins_type) and issubclass(cls, Controller)):
        raise TypeError(f"register_controller({type!r}, ...): {cls!r} is not a "
                        "formsim.Controller subclass")
    declared = cls.params
    if not isinstance(declared, dict) or \
            not all(isinstance(p, _Param) for p in declared.values()):
        raise TypeError(f"{cls.__name__}.params must come from formsim.params(...)")
    _core.register_controller(type, cls, str(cls.description),
                              [p.spec() for p in declared.values()], bool(cls.needs_path),
                              bool(cls.needs_leader), bool(cls.reads_laser))


builtins_type = type


def _load_plugin(path):
    """Imports a plugin file (as a fresh module each time: every scenario that names it gets
    its registrations)."""
    name = "formsim_plugin_" + os.path.splitext(os.path.basename(path))[0]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot import {path}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module
