"""A small seeded sample of the verdicts fuzz (:mod:`tests.acceptance.fuzz_answers`): right
answers rearranged are accepted, wrong ones rejected with feedback, on bundled problems
whose results hold every kind of target (vectors in two coordinates, scalars, an equation,
a matrix), piecewise values (abs, cases) and an equation of a constrained model
(a rolling cone). ``python -m tests.acceptance.fuzz_answers`` runs the whole fuzz."""

from __future__ import annotations

import functools
import random

import pytest

import sympy as sp

from dynsym.model.symbols import derivative

from .fuzz_answers import MISTAKES, REWRITES, cases, on_manifold, outcome, really_differs
from .test_check import _param, _reference

#: The sample: (problem file, seed, results answered).
SAMPLE = [("ch1/ex1_13_projectile_from_slewing_gun_turret.dyn", 0, ("v_P", "a_P")),
          ("ch4/ex4_07_spring_lever_system.dyn", 0, ("eom_1", "lin", "Omega", "K0")),
          ("../tests/acceptance/trial3/rod_with_friction.dyn", 0, ("eom_1",)),
          ("../tests/acceptance/trial8/ball_hits_wall.dyn", 0, ("eom_1",)),
          ("../tests/acceptance/trial8/rolling_cone.dyn", 0, ("eom_1", "eom_2"))]


@functools.cache
def _made(path: str, seed: int, names: tuple):
    return cases(path, _reference(path), random.Random(f"{path}:{seed}"), names)


@pytest.mark.parametrize("path, seed, names", [_param(path, seed, names,
                                                      id=path.split("/")[-1][:6])
                                               for path, seed, names in SAMPLE])
def test_every_answer_of_the_sample_gets_its_true_verdict(path, seed, names):
    outcomes = [outcome(case, _reference(path)) for case in _made(path, seed, names)]
    defects = [f"{o.case.change}: {o.case.text} -> {o.feedback}" for o in outcomes if o.defect]
    assert not defects, "\n".join(defects)


def test_the_sample_makes_every_change():
    made = {(case.right, case.change) for sample in SAMPLE for case in _made(*sample)}
    assert {(True, change) for change in (*REWRITES, "unit vectors")} <= made
    assert {(False, change) for change in MISTAKES} <= made


def test_a_wrong_answer_is_decided_on_the_constraint_manifold():
    """The cone's eom_1 is c phi'' = 0 once psi'' = -phi''/sin(alpha) is put in: a term's
    sign flipped is then the equation times a factor that may vanish (wrong), the row plus
    the constraint row is the same equation (it was made a wrong answer, and accepted:
    35 false alarms); the constraint row itself is compared as written."""
    target, constraint = (_reference("../tests/acceptance/trial8/rolling_cone.dyn")[name]
                          for name in ("eom_1", "eom_2"))
    row, (rolling,) = target.values[0], target.constraints
    for got, differs in [(row + rolling, False), (2 * row, False), (-row, False),
                         (row.subs(derivative(_psi(row), 2), 0), True)]:
        assert really_differs(on_manifold(got, target), on_manifold(row, target),
                              True) is differs, got
    alpha = next(s for s in row.free_symbols if s.name == "alpha")
    assert really_differs((alpha - 1) * row, row, True)      # a factor that may vanish
    assert on_manifold(rolling + row, constraint) == rolling + row
    assert really_differs(rolling + row, rolling, True)


def _psi(row):
    return next(f for f in row.atoms(sp.Function) if f.func.__name__ == "psi")
