"""The generated Python simulator runs with numpy and scipy alone and agrees with dynsym."""

from __future__ import annotations

import subprocess
import sys

import pytest

from dynsym.cli import main
from dynsym.codegen import python_program

from .helpers import DOUBLE_PENDULUM, MODELS, assert_matches_simulate, tight_program


@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_python_simulator_matches_simulate(tmp_path, name):
    script = tmp_path / "sim.py"
    script.write_text(python_program(tight_program(name)), encoding="utf-8")
    run = subprocess.run([sys.executable, "-I", str(script), "1.5"], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)


def test_an_end_time_that_is_no_number_is_refused(tmp_path):
    """Exit status 2 and a line, as for the constants (it was a traceback)."""
    script = tmp_path / "sim.py"
    script.write_text(python_program(tight_program(sorted(MODELS)[0])), encoding="utf-8")
    run = subprocess.run([sys.executable, "-I", str(script), "--help"], capture_output=True,
                         text=True, timeout=120)
    assert (run.returncode, run.stdout) == (2, "")
    assert run.stderr == "t_end (argument 1) is not a positive number\n"


def test_the_command_writes_the_source(tmp_path, capsys):
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(DOUBLE_PENDULUM, encoding="utf-8")
    out = tmp_path / "sim.py"
    assert main(["code", str(problem), "--lang", "python", "--set", "c=0.3",
                 "-o", str(out)]) == 0
    assert "P = numpy.array([1.0, 0.5, 1.0, 0.7, 9.81, 0.3])" in out.read_text("utf-8")


def test_the_command_lists_missing_values(tmp_path, capsys):
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(DOUBLE_PENDULUM.replace(", q2' = 0", ""),
                       encoding="utf-8")
    assert main(["code", str(problem), "--lang", "c"]) == 2
    err = capsys.readouterr().err
    assert "q2'" in err and "pendulum.dyn:" in err
