"""What the Fortran, Julia and MATLAB writers share: the tableau, the constants and the
right-hand side's statements."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from sympy.printing.fortran import FCodePrinter
from sympy.printing.julia import JuliaCodePrinter

import dynsym
from dynsym.cli import main
from dynsym.codegen import Program
from dynsym.codegen.layout import (ERROR_WEIGHTS, NODES, STAGES, constants, indented,
                                   rhs_statements, stage_columns)
from dynsym.errors import ModelError

from .helpers import DOUBLE_PENDULUM


def test_the_tableau_is_dormand_prince():
    a = np.array(STAGES)
    np.testing.assert_allclose(a.sum(axis=1), NODES, atol=1e-15)   # c_i = sum_j a_ij
    assert np.allclose(np.tril(a, -1)[:, :6], a[:, :6])             # explicit
    assert sum(a[-1]) == pytest.approx(1) and sum(ERROR_WEIGHTS) == pytest.approx(0)
    # column s of the reshaped matrix is stage s's row
    columns = np.array(stage_columns()).reshape(7, 6).T
    np.testing.assert_array_equal(columns[:, 3], a[3])


def test_the_constants_come_from_the_program():
    program = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 0.2}, samples=11)
    values = dict(constants(program))
    assert (values["NQ"], values["N"], values["NM"], values["NP"]) == (2, 4, 2, 6)
    assert values["P"] == (1.0, 0.5, 1.0, 0.7, 9.81, 0.2) and values["SAMPLES"] == 11
    assert values["HEADER"] == "t,q1,q2,q1',q2'"


def test_the_statements_unpack_only_what_the_equations_use():
    program = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 0.2})
    rhs = rhs_statements(program, JuliaCodePrinter({"human": False}), "{}[{}]", "Julia")
    # c damps along O-P1, whose length is fixed: the equations lack it (p[6])
    assert "p4_ = p[5]" in rhs.unpack and len(rhs.unpack) == 4 + 5
    assert "p5_" not in rhs.names
    assert rhs.rates == ("dy[1] = y2_", "dy[2] = y3_")
    assert {line.split(" = ")[0] for line in rhs.mass} == {"m[1, 1]", "m[1, 2]", "m[2, 1]",
                                                           "m[2, 2]"}
    assert rhs.names[:9] == tuple(line.split(" = ")[0] for line in rhs.unpack)
    assert indented(("a = 1", "b = 2\nc = 3"), "  ") == ["  a = 1", "  b = 2", "  c = 3"]


def test_a_function_the_language_lacks_is_an_error():
    program = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 0.2})
    y0 = program.system.state[0]
    system = dataclasses.replace(program.system, rates=sp.Matrix([sp.besselj(0, y0), y0]))
    program = dataclasses.replace(program, system=system)
    with pytest.raises(ModelError) as info:
        rhs_statements(program, FCodePrinter({"human": False, "source_format": "free"}),
                       "{}({})", "Fortran")
    assert "Fortran has no besselj" in info.value.diagnostics[0].message


@pytest.mark.parametrize("lang, line", [
    ("fortran", "  real(real64) :: P(6) = [real(real64) :: 1.0d0, 0.5d0, 1.0d0, "
                "0.7d0, 9.81d0, 0.3d0]"),
    ("julia", "const P = Float64[1.0, 0.5, 1.0, 0.7, 9.81, 0.3]"),
    ("matlab", "  P = [1.0; 0.5; 1.0; 0.7; 9.81; 0.3];")])
def test_the_command_writes_each_language(tmp_path, lang, line):
    problem = tmp_path / "pendulum.dyn"
    problem.write_text(DOUBLE_PENDULUM, encoding="utf-8")
    out = tmp_path / "sim.out"
    assert main(["code", str(problem), "--lang", lang, "--set", "c=0.3", "-o", str(out)]) == 0
    assert line in out.read_text("utf-8").splitlines()


def test_the_help_lists_the_languages(capsys):
    with pytest.raises(SystemExit):
        main(["code", "--help"])
    usage = " ".join(capsys.readouterr().out.split())
    assert "the simulator's language; one of c, fortran, julia, matlab, python, rust" in usage
