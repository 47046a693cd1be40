#!/usr/bin/python3
"""AMCL out of the loop: the robot drives its path on the truth while its filter runs.

usage: open_loop_amcl.py SCENARIO.yaml --seeds A-B -o OUTDIR [--set KEY=VALUE ...]

Writes OUTDIR/<seed>.h5, one run file a seed, in which every robot with `localization: amcl`
and a `giovanni` controller steers by its true pose instead of its estimate: the robot drives
exactly the trajectory a robot with `localization: truth` drives (the same bits; tests/analysis/
test_open_loop_amcl.py checks it), so its filter is fed the odometry and the scans of a route
driven correctly, whatever it believes — the open-loop filter of issue 26, which formsim has no
replay of recorded data for. Its estimate, confidence and metrics are recorded as in any run;
analysis/localization_success.py then judges them (the path is always completed, so success is
the filter's final error alone).

How: the run is stepped one tick at a time from Python (formsim.Simulation) and each robot's
true pose is read between ticks; the controller is examples/python/giovanni.py (the built-in
giovanni, bit for bit) fed that pose. The truth at the end of tick k - 1 is the truth the
control phase of tick k sees. This is a measurement harness, not a pattern: inside formsim no
controller can see the truth. giovanni's `goal_tolerance` is not ported and must be 0.
"""

import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli  # noqa: E402  (imports formsim, or exits 2 saying how to get it)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples",
                                "python"))
import giovanni  # noqa: E402

import yaml  # noqa: E402

TYPE = "giovanni_on_truth"
TRUTH = {}   # robot -> its true pose (x, y, theta) at the start of the tick being stepped


class _Pose:
    def __init__(self, pose):
        self.x, self.y, self.theta = pose


class GiovanniOnTruth(giovanni.Giovanni):
    description = "giovanni steering by the robot's true pose (open_loop_amcl.py only)"

    def configure(self, ctx):
        super().configure(ctx)
        self.robot = ctx.robot

    def command(self, obs):
        return super().command(_Pose(TRUTH[self.robot]))


cli.formsim.register_controller(TYPE, GiovanniOnTruth)


def seeds(text):
    m = re.fullmatch(r"(\d+)(?:-(\d+))?", text)
    if not m or (m.group(2) and int(m.group(2)) < int(m.group(1))):
        raise argparse.ArgumentTypeError(f"'{text}' is not a seed or a range A-B")
    a = int(m.group(1))
    return list(range(a, int(m.group(2) or a) + 1))


def overrides(scenario, sets):
    """--set values, plus each AMCL giovanni robot's controller replaced by the truth-fed one."""
    out = {}
    for s in sets:
        key, sep, value = s.partition("=")
        if not sep:
            raise cli.InputError(f"--set {s}: expected KEY=VALUE")
        out[key] = value
    resolved = yaml.safe_load(cli.formsim.Simulation(scenario, set=out).scenario_yaml)
    robots = []
    for name, r in resolved["robots"].items():
        c = r.get("controller", {})
        if r.get("localization") != "amcl" or c.get("type") != "giovanni":
            continue
        if c.get("goal_tolerance", 0) != 0:
            raise cli.InputError(f"{scenario}: robot '{name}': goal_tolerance is not ported to "
                                 "the truth-fed giovanni")
        keys = ("speed", "h", "beta", "e_min", "lookahead")
        out[f"robots.{name}.controller"] = "{" + ", ".join(
            [f"type: {TYPE}"] + [f"{k}: {c[k]!r}" for k in keys if k in c]) + "}"
        robots.append(name)
    if not robots:
        raise cli.InputError(f"{scenario}: no robot with localization: amcl and a giovanni "
                             "controller")
    return out, robots


def run_open_loop(scenario, seed, sets, output):
    """One open-loop run of SCENARIO at SEED into OUTPUT; returns the simulation."""
    values, robots = overrides(scenario, sets)
    sim = cli.formsim.Simulation(scenario, seed=seed, set=values)
    handles = {name: sim.robots[name] for name in robots}
    while not sim.done:
        for name, robot in handles.items():
            TRUTH[name] = tuple(robot.truth)
        sim.step(1)
    sim.save(output, force=True)
    return sim


def main(argv=None):
    ap = argparse.ArgumentParser(prog="open_loop_amcl.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--seeds", type=seeds, required=True, help="a seed or a range A-B")
    ap.add_argument("-o", "--outdir", required=True)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = ap.parse_args(argv)
    os.makedirs(a.outdir, exist_ok=True)
    for seed in a.seeds:
        path = os.path.join(a.outdir, f"{seed}.h5")
        run_open_loop(a.scenario, seed, a.set, path)
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(cli.run_cli(main, "open_loop_amcl.py"))
