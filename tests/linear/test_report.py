"""Eigenvalue tables as text and JSON data."""

from __future__ import annotations

import json

import numpy as np
import sympy as sp

from dynsym.linear.report import complex_text, table, to_dict
from dynsym.linear.sweep import Crossing, Sweep

SWEEP = Sweep(sp.Symbol("v"), np.array([0.0, 2.0, 4.0]),
              np.array([[-1 - 1j, -1 + 1j, 2], [-1 - 1j, -1 + 1j, 0.5], [-2 - 1j, -2 + 1j, -1]]),
              ("phi", "phi'", "delta"), (Crossing(3.0, False, True),))


def test_complex_text():
    assert complex_text(-0.775341882196 + 4.464867713788j) == "-0.775341882 + 4.46486771j"
    assert complex_text(-14.078389692798 + 0j) == "-14.0783897"
    assert complex_text(1 - 2j) == "1 - 2j"


def test_numbers_zero_to_rounding_print_as_zero():
    """Relative to the row's largest eigenvalue (and the parameter's largest value)."""
    noisy = Sweep(sp.Symbol("v"), np.array([-1.0, 2.2e-17, 1.0]),
                  np.array([[1.16e-81 - 3j, 1.16e-81 + 3j, -2 + 4e-16j],
                            [-5e-20 + 0j, -1e-9 + 0j, -1 + 0j],
                            [1e-30 + 1e-30j, 1e-30 - 1e-30j, 0j]]), ("x", "x'", "y"), ())
    rows = [line.split() for line in table(noisy).splitlines()[2:5]]
    assert rows[0][:8] == ["-1", "0", "-", "3j", "0", "+", "3j", "-2"]
    assert rows[1][:4] == ["0", "0", "-1e-09", "-1"]
    assert rows[2][1:4] == ["1e-30", "+", "1e-30j"]      # small, but not next to larger ones
    assert "e-81" not in table(noisy) and "e-16" not in table(noisy)


def test_table_rows_and_summary():
    lines = table(SWEEP).splitlines()
    assert lines[0] == "eigenvalues in the states phi, phi', delta"
    assert len(lines) == 2 + 3 + 2
    assert lines[2].split()[0] == "0" and lines[2].endswith("unstable")
    assert lines[4].endswith("stable") and not lines[4].endswith("unstable")
    assert lines[5] == "v = 3: a real eigenvalue crosses zero; none unstable above"
    assert lines[6] == "no eigenvalue with a positive real part for 3 < v < 4"


def test_json_contract():
    data = json.loads(json.dumps(to_dict(SWEEP)))
    assert data["parameter"] == "v" and data["states"] == ["phi", "phi'", "delta"]
    assert data["values"] == [0.0, 2.0, 4.0]
    assert data["eigenvalues"][0][0] == [-1.0, -1.0]
    assert data["status"] == ["unstable", "unstable", "stable"]
    assert data["crossings"] == [{"value": 3.0, "oscillatory": False, "stabilizing": True}]
    assert data["stable_ranges"] == [[3.0, 4.0]]
