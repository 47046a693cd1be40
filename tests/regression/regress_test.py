#!/usr/bin/python3
"""formsim regress proven both ways, plus its report, exit codes and determinism.

usage: regress_test.py FORMSIM TEST_NAME

  translated    eight_offset moved 0.5 m (path, starts and walls) passes the ensemble case
  rotated       eight_offset rotated 90 degrees about the origin passes the ensemble case
  worse         bonus: 0 and a 2 m head_margin fail it (exit 1, the moved metrics named)
  arrival_order folding the leader's points in arrival order fails a jittered eight_offset
  junit         the --junit report parses and names each case, failures with their table
  bad_input     a malformed CASES.yaml exits 2 naming file:line:key; a missing baseline exits 2
  jobs          --update with -j1 and -j2 writes identical baselines
  generated     tests/regression/cases.yaml is what scripts/thesis_runs.py cases generates
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import h5py
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.normpath(os.path.join(HERE, "..", ".."))
CASES = os.path.join(HERE, "cases.yaml")


def regress(formsim, *args):
    proc = subprocess.run([formsim, "regress", *args], capture_output=True, text=True)
    return proc.returncode, proc.stdout + proc.stderr


def moved_scenario(formsim, tmp, transform):
    """scenarios/eight_offset.yaml with its path, starts and walls mapped by `transform`."""
    with open(os.path.join(TOP, "scenarios", "eight_offset.yaml")) as f:
        doc = yaml.safe_load(f)
    run = os.path.join(tmp, "orig.h5")
    subprocess.run([formsim, "run", os.path.join(TOP, "scenarios", "eight_offset.yaml"), "-o", run,
                    "--force"], check=True, capture_output=True)
    with h5py.File(run) as h5:
        path = h5["robots/leader/path"][()].reshape(-1, 2).tolist()
    # PyYAML reads YAML 1.1, where `off` is false; formsim's YAML reader keeps it a word.
    for robot in doc["robots"].values():
        controller = robot.get("controller") or {}
        for key, value in controller.items():
            if value is False and key == "point_filter":
                controller[key] = "off"
    leader = doc["robots"]["leader"]
    leader["path"] = {"type": "points", "points": [list(transform(p, 0.0)[:2]) for p in path]}
    for robot in doc["robots"].values():
        robot["start"] = list(transform(robot["start"][:2], robot["start"][2]))
    for wall in doc["world"]["walls"]:
        wall["points"] = [list(transform(p, 0.0)[:2]) for p in wall["points"]]
    out = os.path.join(tmp, "moved.yaml")
    with open(out, "w") as f:
        yaml.safe_dump(doc, f)
    return out


def moved_cases(tmp, scenario, case="eight_offset"):
    """A CASES.yaml whose case `case` runs `scenario` against formsim's own baseline of it."""
    with open(CASES) as f:
        doc = yaml.safe_load(f)
    (entry,) = [c for c in doc["cases"] if c["id"] == case]
    entry["scenario"] = scenario
    doc["cases"] = [entry]
    doc["tolerances"] = os.path.join(HERE, "tolerances.yaml")
    doc["baselines"] = os.path.join(tmp, "baselines")
    os.makedirs(doc["baselines"])
    # Same case, another scenario file on purpose: carry the baseline over with the signature the
    # moved case has (the only line that names the scenario).
    with open(os.path.join(HERE, "baselines", case + ".csv")) as f:
        text = f.read()
    old = [c for c in yaml.safe_load(open(CASES))["cases"] if c["id"] == case][0]["scenario"]
    text = text.replace("# signature: scenario=" + old, "# signature: scenario=" + scenario)
    with open(os.path.join(doc["baselines"], case + ".csv"), "w") as f:
        f.write(text)
    path = os.path.join(tmp, "cases.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(doc, f)
    return path


def check(cond, what, report=""):
    if not cond:
        print(f"FAIL: {what}\n{report}")
        sys.exit(1)
    print(f"ok: {what}")


def test_translated(formsim, tmp):
    scenario = moved_scenario(formsim, tmp, lambda p, th: (p[0] + 0.5, p[1], th))
    rc, out = regress(formsim, moved_cases(tmp, scenario), "-j", "2")
    check(rc == 0, "eight_offset translated by 0.5 m passes the ensemble case", out)


def test_rotated(formsim, tmp):
    def rot(p, th):
        return (-p[1], p[0], th + math.pi / 2)
    scenario = moved_scenario(formsim, tmp, rot)
    rc, out = regress(formsim, moved_cases(tmp, scenario), "-j", "2")
    check(rc == 0, "eight_offset rotated by 90 degrees passes the ensemble case", out)


def test_worse(formsim, tmp):
    for override, metric in [("robots.follower.controller.bonus=0", "distance_travelled"),
                             ("robots.follower.controller.head_margin=2", "formation_error_mean")]:
        rc, out = regress(formsim, CASES, "--case", "eight_offset", "--set", override, "-j", "2")
        named = [line for line in out.splitlines() if f" {metric} " in line]
        check(rc == 1 and named and "FAIL eight_offset" in out,
              f"--set {override} fails eight_offset and names {metric}", out)
        print("\n".join(named))
    # beta at the lower bound of (2.6), a weak heading correction, fails the deterministic case.
    rc, out = regress(formsim, CASES, "--case", "eight_single", "--set",
                      "robots.solo.controller.beta=2.02")
    check(rc == 1 and " tracking_error_rms " in out,
          "beta=2.02 fails eight_single and names tracking_error_rms", out)


def test_arrival_order(formsim, tmp):
    # The defect issue 10 fixed, put back: under link jitter the leader's first two points can
    # arrive swapped, and a follower folding them in arrival order builds its track backwards.
    # An ensemble baseline of eight_offset with 2 ticks of jitter (followers in leader order)
    # must fail when the follower folds points in arrival order.
    with open(CASES) as f:
        doc = yaml.safe_load(f)
    (entry,) = [c for c in doc["cases"] if c["id"] == "eight_offset"]
    entry["id"] = "eight_offset.jitter"
    entry["scenario"] = os.path.join(TOP, "scenarios", "eight_offset.yaml")
    entry["set"] = ["network.jitter=2"]
    doc["cases"] = [entry]
    doc["tolerances"] = os.path.join(HERE, "tolerances.yaml")
    doc["baselines"] = os.path.join(tmp, "baselines")
    os.makedirs(doc["baselines"])
    cases = os.path.join(tmp, "cases.yaml")
    with open(cases, "w") as f:
        yaml.safe_dump(doc, f)
    rc, out = regress(formsim, cases, "--update", "-j", "2")
    check(rc == 0, "a jittered eight_offset baseline is written", out)
    rc, out = regress(formsim, cases, "--set", "robots.follower.controller.point_order=arrival",
                      "-j", "2")
    named = [line for line in out.splitlines() if " formation_error_mean " in line]
    check(rc == 1 and named and "FAIL eight_offset.jitter" in out,
          "point_order=arrival fails the jittered eight_offset and names formation_error_mean",
          out)
    print("\n".join(named))


def test_junit(formsim, tmp):
    report = os.path.join(tmp, "report.xml")
    # 20 ticks of link latency: the follower hears the leader 0.2 s late; eight_single has no link.
    rc, out = regress(formsim, CASES, "--case", "eight_single", "--case", "eight_offset", "--set",
                      "network.latency=20", "--junit", report, "-j", "2")
    check(rc == 1, "a 0.2 s link latency fails eight_offset (junit run)", out)
    root = ET.parse(report).getroot()
    check(root.tag == "testsuites" and root.get("tests") == "2" and root.get("failures") == "1",
          "testsuites counts 2 tests and 1 failure", ET.tostring(root).decode())
    cases = {c.get("name"): c for c in root.iter("testcase")}
    check(set(cases) == {"eight_single", "eight_offset"}, "one testcase per case")
    check(cases["eight_single"].find("failure") is None, "eight_single has no failure")
    failure = cases["eight_offset"].find("failure")
    check(failure is not None and "outside tolerance" in failure.get("message")
          and "formation_error_mean" in failure.text and "tolerance" in failure.text,
          "eight_offset's failure carries the table of what moved")
    rc, out = regress(formsim, CASES, "--case", "eight_single", "--junit", report)
    root = ET.parse(report).getroot()
    check(rc == 0 and root.get("failures") == "0", "a passing run's report has no failure", out)


def test_bad_input(formsim, tmp):
    bad = os.path.join(tmp, "cases.yaml")
    with open(bad, "w") as f:
        f.write("tolerances: [{name: all, kind: rel, tol: 0.1}]\ncases:\n"
                "  - id: a\n    scenario: ../../nowhere.yaml\n    mode: deterministic\n")
    rc, out = regress(formsim, bad)
    check(rc == 2 and f"{bad}:4" in out and "cases[0].scenario" in out,
          "a missing scenario exits 2 naming file:line:key", out)
    shutil.copy(os.path.join(TOP, "scenarios", "eight_single.yaml"), tmp)
    with open(bad, "w") as f:
        f.write("tolerances: [{name: all, kind: rel, tol: 0.1}]\ncases:\n"
                "  - id: a\n    scenario: eight_single.yaml\n    mode: ensembel\n")
    rc, out = regress(formsim, bad)
    check(rc == 2 and f"{bad}:5" in out and "cases[0].mode" in out,
          "a misspelt mode exits 2 naming file:line:key", out)
    with open(bad, "w") as f:
        f.write("tolerances: [{name: all, kind: rel, tol: 0.1}]\ncases:\n"
                "  - id: a\n    scenario: eight_single.yaml\n    mode: deterministic\n")
    rc, out = regress(formsim, bad)
    check(rc == 2 and "--update" in out, "a missing baseline exits 2 and says --update", out)


def test_jobs(formsim, tmp):
    texts = []
    for jobs in ("1", "2"):
        cases = os.path.join(tmp, f"j{jobs}", "cases.yaml")
        os.makedirs(os.path.dirname(cases))
        with open(CASES) as f:
            doc = yaml.safe_load(f)
        doc["cases"] = [c for c in doc["cases"] if c["id"] == "eight_single_amcl"]
        doc["cases"][0]["scenario"] = os.path.join(TOP, "scenarios", "eight_single_amcl.yaml")
        doc["cases"][0]["ensemble"] = {"members": 4}
        doc["tolerances"] = os.path.join(HERE, "tolerances.yaml")
        with open(cases, "w") as f:
            yaml.safe_dump(doc, f)
        rc, out = regress(formsim, cases, "--update", "-j", jobs)
        check(rc == 0, f"--update -j{jobs}", out)
        with open(os.path.join(os.path.dirname(cases), "baselines", "eight_single_amcl.csv")) as f:
            texts.append([line for line in f if not line.startswith("# formsim regress baseline")])
    check(texts[0] == texts[1], "baselines written with -j1 and -j2 are identical")


def test_generated(formsim, tmp):
    proc = subprocess.run(["/usr/bin/python3", os.path.join(TOP, "scripts", "thesis_runs.py"),
                           "cases", "--check", CASES], capture_output=True, text=True)
    check(proc.returncode == 0, "tests/regression/cases.yaml matches experiments/thesis.yaml",
          proc.stderr)


def main():
    formsim, name = os.path.abspath(sys.argv[1]), sys.argv[2]
    with tempfile.TemporaryDirectory(prefix="formsim-regress-",
                                     dir=os.environ.get("TEST_TMPDIR")) as tmp:
        globals()[f"test_{name}"](formsim, tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
