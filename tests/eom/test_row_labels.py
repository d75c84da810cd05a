"""Each row of the equations of motion is labelled by the speed (or coordinate) it is the
equation of: declared speeds by their names, constrained models by their independent
speeds and then their constraints; eom(q) picks the row by that label."""

import pytest
import sympy as sp

import dynsym
from dynsym.cli import main
from dynsym.eom import derive_eom
from dynsym.model.symbols import t

from ..numeric.conftest import TOP
from ..numeric.test_initial import SLEIGH


def _row(eom, label):
    return eom.rows()[eom.labels.index(label)]


def test_declared_speeds_label_their_rows():
    model = dynsym.parse(TOP)
    eom = derive_eom(model, "kane")
    assert eom.labels == ("w1", "w2", "w3")
    w1, w2, w3 = (model.time_function(f"w{i}") for i in (1, 2, 3))
    A, C = model.constant("A").symbol, model.constant("C").symbol
    euler = A * sp.diff(w1, t) - (sp.Rational(3, 2) * A - C) * w2 * w3    # Euler
    assert sp.simplify(_row(eom, "w1") / euler).is_number
    assert sp.simplify(_row(eom, "w1") / euler) != 0


def test_constrained_models_label_independent_speeds_and_constraints(tmp_path, capsys):
    model = dynsym.parse(SLEIGH)
    kane, lagrange = derive_eom(model, "kane"), derive_eom(model, "lagrange")
    assert kane.labels == ("x", "theta", "constraint 1")
    assert lagrange.labels == ("x", "y", "theta", "constraint 1")
    # the blade's constraint has no theta' term: Lagrange's theta row carries no multiplier
    assert sp.simplify(_row(kane, "theta") - _row(lagrange, "theta")) == 0
    theta = model.generalized_coordinates[2]
    assert sp.simplify(kane.row(theta) - _row(lagrange, "theta")) == 0
    with pytest.raises(ValueError, match="dependent speed"):
        kane.row(model.generalized_coordinates[1])
    path = tmp_path / "sleigh.dyn"
    path.write_text(SLEIGH + "eom kane\n", encoding="utf-8")
    assert main(["derive", str(path)]) == 0
    out = capsys.readouterr().out
    assert "eom_2 (theta): " in out and "eom_3 (constraint 1): " in out
