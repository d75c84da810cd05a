"""The generated Fortran 2008 simulator compiles with gfortran -Wall -Werror -std=f2008
and agrees with dynsym."""

from __future__ import annotations

import shutil
import subprocess

import pytest
import sympy as sp

from dynsym.codegen import fortran_program
from dynsym.codegen.fortran import WIDTH, _continued, _Printer, _real

from .helpers import MODELS, assert_matches_simulate, not_run, tight_program

GFORTRAN = shutil.which("gfortran")
NO_GFORTRAN = not_run("gfortran", "Fortran", ".ci/run installs Debian's gfortran")


@pytest.mark.skipif(GFORTRAN is None, reason=NO_GFORTRAN)
@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_fortran_simulator_matches_simulate(tmp_path, name):
    source = tmp_path / "sim.f90"
    source.write_text(fortran_program(tight_program(name)), encoding="utf-8")
    build = subprocess.run([GFORTRAN, "-std=f2008", "-Wall", "-Werror", "-O2", str(source),
                            "-o", str(tmp_path / "sim")], capture_output=True, text=True,
                           timeout=300, cwd=tmp_path)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "sim"), "1.5"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)


def test_long_expressions_are_continued_within_the_line_limit():
    source = fortran_program(tight_program("heavy top"))
    assert max(len(line) for line in source.splitlines()) <= WIDTH < 132
    assert sum(line.endswith("&") for line in source.splitlines()) > 5


@pytest.mark.skipif(GFORTRAN is None, reason=NO_GFORTRAN)
def test_a_bad_end_time_is_an_error_message(tmp_path):
    source = tmp_path / "sim.f90"
    source.write_text(fortran_program(tight_program("double pendulum")), encoding="utf-8")
    subprocess.run([GFORTRAN, "-std=f2008", str(source), "-o", str(tmp_path / "sim")],
                   check=True, timeout=300, cwd=tmp_path)
    run = subprocess.run([str(tmp_path / "sim"), "soon"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2 and "t_end (argument 1) is not a positive number" in run.stderr


@pytest.mark.parametrize("value, literal", [(0.5, "0.5d0"), (1e-8, "1d-08"), (-2.0, "-2.0d0")])
def test_numbers_are_double_precision(value, literal):
    assert _real(value) == literal


def test_lists_are_broken_with_ampersands():
    lines = _continued("x = [", [f"{i}.0d0" for i in range(60)], tail="]")
    assert all(len(line) <= WIDTH for line in lines) and len(lines) > 3
    assert all(line.endswith(" &") for line in lines[:-1]) and lines[-1].endswith("]")


def test_the_unit_step_is_in_double_precision():
    x = sp.Symbol("x")
    code = _Printer({"source_format": "free"}).doprint(sp.Heaviside(x))
    assert code == "merge(0d0, merge(0.5d0, 1d0, x == 0), x < 0)"
