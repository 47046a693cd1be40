"""The bad-input suite's scenario cases (tests/data/invalid/scenario/*.yaml, docs/testing.md)
loaded from Python: each is a formsim.ConfigError carrying the message and the file:line the
CLI must print for it (exit 2), never another exception or a crash."""

import glob
import os

import pytest

import formsim

TOP = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def read_case(path):
    """(expected text, line or 0, set= overrides) from a case file's leading comments."""
    expect, line, overrides = "", 0, {}
    with open(path) as f:
        for text in f:
            if not text.startswith("# "):
                break
            if text.startswith("# expect: "):
                expect = text[len("# expect: "):].rstrip("\n")
            elif text.startswith("# line: "):
                line = int(text[len("# line: "):])
            elif text.startswith("# exit: "):
                assert int(text[len("# exit: "):]) == 2, path
            elif text.startswith("# args: "):
                args = text[len("# args: "):].split()
                assert args[:2] == ["validate", "{file}"] and len(args) % 2 == 0, path
                for flag, value in zip(args[2::2], args[3::2]):
                    assert flag == "--set", path
                    key, _, text_value = value.partition("=")
                    overrides[key] = text_value  # a str is YAML text, as on the command line
    return expect, line, overrides


CASES = sorted(glob.glob(os.path.join(TOP, "tests", "data", "invalid", "scenario", "*.yaml")))


def test_the_suite_is_there():
    assert len(CASES) >= 80


@pytest.mark.parametrize("path", CASES, ids=[os.path.basename(c)[:-5] for c in CASES])
def test_case_is_a_config_error_with_the_clis_message(path):
    expect, line, overrides = read_case(path)
    with pytest.raises(formsim.ConfigError) as error:
        sim = formsim.Simulation(path, set=overrides)
        sim.step(3)  # what a file that loads would do next (none should get here)
    text = str(error.value)
    assert expect in text
    if line:
        assert f"{os.path.basename(path)}:{line}:" in text
        if error.value.file == path:  # else the line is in a file it names (a map, a CSV)
            assert error.value.line == line
