"""The generated Rust simulator compiles with rustc alone and agrees with dynsym."""

from __future__ import annotations

import shutil
import subprocess

import pytest
import sympy as sp

from dynsym.codegen import rust_program
from dynsym.codegen.rust import _Printer

from .helpers import MODELS, assert_matches_simulate, not_run, tight_program

RUSTC = shutil.which("rustc")


@pytest.mark.skipif(RUSTC is None, reason=not_run("rustc", "Rust"))
@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_rust_simulator_matches_simulate(tmp_path, name):
    source = tmp_path / "sim.rs"
    source.write_text(rust_program(tight_program(name)), encoding="utf-8")
    build = subprocess.run([RUSTC, "-O", "-D", "warnings", str(source), "-o",
                            str(tmp_path / "sim")], capture_output=True, text=True,
                           timeout=300)
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(tmp_path / "sim"), "1.5"], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)
    refused = subprocess.run([str(tmp_path / "sim"), "--help"], capture_output=True,
                             text=True, timeout=60)      # it panicked (parse().expect)
    assert (refused.returncode, refused.stdout) == (2, "")
    assert refused.stderr == "t_end (argument 1) is not a positive number\n"


A, B, Q = sp.symbols("a b q", real=True)


@pytest.mark.parametrize("expr, code", [
    (Q * (A + B), "q*(a + b)"),            # sympy's own printer drops these brackets
    (2 * A**3 + 1, "2_f64*a.powi(3) + 1.0"),
    (1 / (A + B), "(a + b).recip()"),
])
def test_numbers_are_floats_and_sums_keep_their_brackets(expr, code):
    assert _Printer().doprint(expr) == code
