"""The generated Rust simulator compiles with rustc alone and agrees with dynsym."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.codegen import Program, rust_program
from dynsym.codegen.rust import _Printer
from dynsym.numeric import simulate

from .helpers import DOUBLE_PENDULUM, read_csv

RUSTC = shutil.which("rustc")


@pytest.mark.skipif(RUSTC is None, reason="no Rust compiler")
def test_the_rust_simulator_matches_simulate(tmp_path):
    model = dynsym.parse(DOUBLE_PENDULUM)
    program = Program.of(model, {"c": 0.1}, samples=31, rtol=1e-11, atol=1e-12)
    source = tmp_path / "sim.rs"
    source.write_text(rust_program(program), encoding="utf-8")
    build = subprocess.run([RUSTC, "-O", "-D", "warnings", str(source), "-o",
                            str(tmp_path / "sim")], capture_output=True, text=True,
                           timeout=300)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "sim"), "3"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    names, table = read_csv(run.stdout)
    assert names == ["t", "q1", "q2", "q1'", "q2'"] and table[-1, 0] == 3.0
    reference = simulate(model, 3.0, {"c": 0.1}, samples=31, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(table[:, 1:], reference.y, rtol=1e-7, atol=1e-8)


A, B, Q = sp.symbols("a b q", real=True)


@pytest.mark.parametrize("expr, code", [
    (Q * (A + B), "q*(a + b)"),            # sympy's own printer drops these brackets
    (2 * A**3 + 1, "2_f64*a.powi(3) + 1.0"),
    (1 / (A + B), "(a + b).recip()"),
])
def test_numbers_are_floats_and_sums_keep_their_brackets(expr, code):
    assert _Printer().doprint(expr) == code
