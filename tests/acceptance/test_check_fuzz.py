"""A small seeded sample of the verdicts fuzz (:mod:`tests.acceptance.fuzz_answers`): right
answers rearranged are accepted, wrong ones rejected with feedback, on two bundled problems
whose results hold every kind of target (vectors in two coordinates, scalars, an equation,
a matrix). ``python -m tests.acceptance.fuzz_answers`` runs the whole fuzz."""

from __future__ import annotations

import functools
import random

import pytest

from .fuzz_answers import MISTAKES, REWRITES, cases, outcome
from .test_check import _param, _reference

#: The sample: (problem file, seed, results answered).
SAMPLE = [("ch1/ex1_13_projectile_from_slewing_gun_turret.dyn", 0, ("v_P", "a_P")),
          ("ch4/ex4_07_spring_lever_system.dyn", 0, ("eom_1", "lin", "Omega", "K0"))]


@functools.cache
def _made(path: str, seed: int, names: tuple):
    return cases(path, _reference(path), random.Random(f"{path}:{seed}"), names)


@pytest.mark.parametrize("path, seed, names", [_param(path, seed, names,
                                                      id=path.split("/")[1][:6])
                                               for path, seed, names in SAMPLE])
def test_every_answer_of_the_sample_gets_its_true_verdict(path, seed, names):
    outcomes = [outcome(case, _reference(path)) for case in _made(path, seed, names)]
    defects = [f"{o.case.change}: {o.case.text} -> {o.feedback}" for o in outcomes if o.defect]
    assert not defects, "\n".join(defects)


def test_the_sample_makes_every_change():
    made = {(case.right, case.change) for sample in SAMPLE for case in _made(*sample)}
    assert {(True, change) for change in (*REWRITES, "unit vectors")} <= made
    assert {(False, change) for change in MISTAKES} <= made
