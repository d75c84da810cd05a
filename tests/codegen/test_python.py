"""The generated Python simulator runs with numpy and scipy alone and agrees with dynsym."""

from __future__ import annotations

import subprocess
import sys

import numpy as np

import dynsym
from dynsym.cli import main
from dynsym.codegen import Program, python_program
from dynsym.numeric import simulate

from .helpers import DOUBLE_PENDULUM, read_csv


def test_the_python_simulator_matches_simulate(tmp_path):
    model = dynsym.parse(DOUBLE_PENDULUM)
    script = tmp_path / "sim.py"
    script.write_text(python_program(Program.of(model, {"c": 0.1}, samples=41)),
                      encoding="utf-8")
    run = subprocess.run([sys.executable, "-I", str(script), "2"], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    names, table = read_csv(run.stdout)
    assert names == ["t", "q1", "q2", "q1'", "q2'"]
    reference = simulate(model, 2.0, {"c": 0.1}, samples=41)
    np.testing.assert_allclose(table[:, 1:], reference.y, rtol=1e-6, atol=1e-8)


def test_the_command_writes_the_source(tmp_path, capsys):
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(DOUBLE_PENDULUM, encoding="utf-8")
    out = tmp_path / "sim.py"
    assert main(["code", str(problem), "--lang", "python", "--set", "c=0.3",
                 "-o", str(out)]) == 0
    assert "P = numpy.array([1.0, 0.5, 1.0, 0.7, 9.81, 0.3])" in out.read_text("utf-8")


def test_the_command_lists_missing_values(tmp_path, capsys):
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(DOUBLE_PENDULUM, encoding="utf-8")
    assert main(["code", str(problem), "--lang", "c"]) == 2
    assert "the parameters c have no values" in capsys.readouterr().err
