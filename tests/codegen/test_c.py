"""The generated C simulator compiles with only libm and reproduces dynsym's own run."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest

import dynsym
from dynsym.codegen import Program, c_program
from dynsym.numeric import codegen, simulate

from .helpers import (DOUBLE_PENDULUM, MODELS, assert_matches_simulate, not_run,
                      read_csv, tight_program)

COMPILER = shutil.which("cc") or shutil.which("gcc")


@pytest.mark.skipif(COMPILER is None, reason=not_run("a C compiler (cc or gcc)", "C"))
def test_the_c_simulator_matches_simulate(tmp_path):
    model = dynsym.parse(DOUBLE_PENDULUM)
    program = Program.of(model, {"c": 0.1}, t_end=4.0, samples=81)
    source = tmp_path / "sim.c"
    source.write_text(c_program(program), encoding="utf-8")
    build = subprocess.run([COMPILER, "-std=c99", "-O2", "-Wall", "-Werror", str(source),
                            "-o", str(tmp_path / "sim"), "-lm"], capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "sim"), "3"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    names, table = read_csv(run.stdout)
    assert names == ["t", "q1", "q2", "q1'", "q2'"]
    assert table[-1, 0] == 3.0 and len(table) == 81
    reference = simulate(model, 3.0, {"c": 0.1}, samples=81, method="dopri5", backend="c")
    np.testing.assert_allclose(table[:, 1:], reference.y, rtol=1e-10, atol=1e-12)
    refused = subprocess.run([str(tmp_path / "sim"), "--help"], capture_output=True,
                             text=True, timeout=60)      # it ran to t = 0 (atof)
    assert (refused.returncode, refused.stdout) == (2, "")
    assert refused.stderr == "t_end (argument 1) is not a positive number\n"


@pytest.mark.skipif(COMPILER is None, reason=not_run("a C compiler (cc or gcc)", "C"))
@pytest.mark.parametrize("name", sorted(MODELS))
def test_every_model_compiles_warning_free_and_matches(tmp_path, name):
    """The double pendulum, a 3-D heavy top and a spring under a unit step (a function C99
    lacks: the unit defines it)."""
    _compiles_warning_free_and_matches(tmp_path, c_program(tight_program(name)), name)


def _compiles_warning_free_and_matches(tmp_path, text: str, name: str) -> None:
    source = tmp_path / "sim.c"
    source.write_text(text, encoding="utf-8")
    build = subprocess.run([COMPILER, "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror",
                            str(source), "-o", str(tmp_path / "sim"), "-lm"],
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "sim"), "1.5"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)


@pytest.mark.skipif(COMPILER is None, reason=not_run("a C compiler (cc or gcc)", "C"))
def test_a_right_hand_side_in_parts_compiles_warning_free_and_matches(tmp_path, monkeypatch):
    monkeypatch.setattr(codegen, "PART_STATEMENTS", 3)
    text = c_program(tight_program("heavy top"))
    assert text.count("DYNSYM_PART dynsym_rhs_") > 1
    _compiles_warning_free_and_matches(tmp_path, text, "heavy top")
