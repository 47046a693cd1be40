"""analysis/cli.py: a script that cannot import the formsim package says in one line how to get
it and exits 2, never with a traceback. An installed copy (scripts/build.sh puts one under
/usr/local) is shadowed here by a package on PYTHONPATH whose import fails."""

import os

from conftest import SCRIPT_ENV, finish, start_script


def test_without_the_package_every_script_says_how_to_get_it(tmp_path):
    broken = tmp_path / "formsim"
    broken.mkdir()
    (broken / "__init__.py").write_text(
        "raise ImportError(\"No module named 'formsim._core'\")\n")
    env = dict(SCRIPT_ENV, PYTHONPATH=str(tmp_path))
    procs = {name: start_script(name, tmp_path / "x.h5", *args, env=env)
             for name, args in [("plot_run.py", ()), ("report.py", ()),
                                ("plot_sweep.py", ("--x", "k", "--y", "r/m")),
                                ("localization_success.py", ())]}
    for name, proc in procs.items():
        result = finish(proc)
        assert result.returncode == 2, (name, result.stderr)
        assert result.stderr.startswith(f"{name}: error: cannot import the formsim Python "
                                        "package (No module named 'formsim._core')"), result.stderr
        assert "scripts/build.sh release" in result.stderr
        assert "PYTHONPATH=build/release/python" in result.stderr
        assert len(result.stderr.splitlines()) == 1 and "Traceback" not in result.stderr
    assert os.listdir(tmp_path) == ["formsim"]   # nothing written beside the fake package
