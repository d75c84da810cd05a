"""Homework checking on the seed's worked examples (issue 7's acceptance).

For every problem file under ``problems/``, each catalogue answer (the ``CASES`` of the
chapter tests; for results without a catalogue case, the derived result those chapter tests
verify) is written as answer text by dynsym's own text printer and must check as correct.
Three wrong variants are generated from it -- a sign flip, a missing term and a wrong factor
(for equations, which may be scaled freely: a term's sign and a term's factor) -- and each
must be rejected with the matching feedback. A piecewise result (the damping regimes) is
written with ``cases(...)``; its wrong variants are a sign flip in one branch, two
branches' conditions swapped and a missing branch.
"""

from __future__ import annotations

import pytest
import sympy as sp

from dynsym.check.answers import Answer
from dynsym.check.checker import judge
from dynsym.check.reference import reference
from dynsym.check.settings import DEFAULT_RTOL, Settings
from dynsym.output.printing import text

from . import test_ch1, test_ch2, test_ch3, test_ch4
from .answers import PROBLEMS, results

import dynsym

CATALOGUE = {(p.values[0], p.values[1]): p.values[2]
             for module in (test_ch1, test_ch2, test_ch3, test_ch4) for p in module.CASES}
#: The seed's examples (chapters and appendices); the other problems have no finds.
FILES = sorted(str(p.relative_to(PROBLEMS)) for p in PROBLEMS.glob("*/*.dyn"))
_REFERENCES = {}


def _reference(path):
    if path not in _REFERENCES:
        _REFERENCES[path] = reference(dynsym.load(PROBLEMS / path), results(path))
    return _REFERENCES[path]


def _expected(path, target):
    """The catalogue's answer in the target's shape, else the verified derived value."""
    value = CATALOGUE.get((path, target.name))
    if value is None:
        return list(target.values)
    if target.kind == "matrix":
        return [sp.sympify(e) for row in value for e in row]
    return [sp.sympify(v) for v in value] if isinstance(value, (list, tuple)) \
        else [sp.sympify(value)]


def _written(values, target) -> str:
    if target.kind == "vector":
        return "[" + ", ".join(text(v) for v in values) + "]"
    if target.kind == "matrix":
        columns = target.shape[1]
        rows = [values[i:i + columns] for i in range(0, len(values), columns)]
        return "[" + ", ".join("[" + ", ".join(text(e) for e in r) + "]" for r in rows) + "]"
    return text(values[0])


def _terms(value):
    return [t for t in sp.Add.make_args(sp.expand(value)) if t != 0]


def _changed(values, change):
    """``values`` with ``change`` applied to the first entry it applies to."""
    out = list(values)
    for i, v in enumerate(out):
        new = change(v)
        if new is not None:
            out[i] = new
            return out
    return None


def _drop_term(v):
    terms = _terms(v)
    return sp.Add(*terms[:-1]) if terms else None


def _term_sign(v):
    terms = _terms(v)
    return sp.Add(*terms[:-1]) - terms[-1] if len(terms) > 1 else None


def _term_factor(v):
    terms = _terms(v)
    return sp.Add(*terms[:-1]) + 3 * terms[-1] if len(terms) > 1 else None


#: name -> (change of one entry, word the feedback must contain), per kind of target
VARIANTS = {
    "plain": {"sign flip": (lambda v: -v if v != 0 else None, "sign"),
              "missing term": (_drop_term, "missing"),
              "wrong factor": (lambda v: 2 * v if v != 0 else None, "factor")},
    "equation": {"term sign": (_term_sign, "sign"),
                 "missing term": (_drop_term, "missing"),
                 "term factor": (_term_factor, "factor")},
}


def _targets(path):
    """The targets checked for an example: its catalogue cases and equations of motion, or
    (without catalogue cases) its first two results."""
    targets = list(_reference(path).targets)
    chosen = [t for t in targets if (path, t.name) in CATALOGUE or t.name.startswith("eom_")]
    return chosen or list(targets[:2])


def _kind(target) -> str:
    return "equation" if target.kind == "equation" else "plain"


def _verdict(path, name, values):
    ref = _reference(path)
    target = ref[name]
    return judge(ref, Answer(name, _written(values, target)), Settings(), DEFAULT_RTOL)


ANSWERS = [pytest.param(path, t.name, id=f"{path.split('/')[-1][:8]}-{t.name}")
           for path in FILES for t in _targets(path)]


@pytest.mark.parametrize("path, name", ANSWERS)
def test_catalogue_answer_checks_as_correct(path, name):
    verdict = _verdict(path, name, _expected(path, _reference(path)[name]))
    assert verdict.correct and verdict.score == 1.0, f"{name}: {verdict.feedback}"


def _variant_case(path, index):
    """The first target of the example (catalogue first) for which variant ``index`` of
    its kind can be generated, and the wrong values."""
    ordered = _targets(path) + list(_reference(path).targets)
    for target in ordered:
        expected = _expected(path, target)
        change, word = list(VARIANTS[_kind(target)].values())[index]
        wrong = _changed(expected, change)
        if wrong is not None:
            return target, wrong, word
    return None, None, None


@pytest.mark.parametrize("path", FILES)
@pytest.mark.parametrize("index", [0, 1, 2], ids=["sign", "missing-term", "factor"])
def test_wrong_variant_is_rejected_with_its_feedback(path, index):
    target, wrong, word = _variant_case(path, index)
    assert target is not None, "no result of this example allows the variant"
    verdict = _verdict(path, target.name, wrong)
    assert not verdict.correct and verdict.score == 0.0, f"{target.name}: accepted"
    assert word in verdict.feedback, f"{target.name}: {verdict.feedback}"


def _branch_sign(branches):
    (value, condition), *rest = branches
    return [(-value, condition), *rest]


def _swapped_conditions(branches):
    (a, c1), (b, c2), *rest = branches
    return [(a, c2), (b, c1), *rest]


def _missing_branch(branches):
    """Without the branch of measure zero (the critical damping) when there is one:
    the other branches' formulas continue analytically across the boundaries."""
    gone = next((i for i, (_, c) in enumerate(branches) if c.atoms(sp.Eq)), 0)
    return branches[:gone] + branches[gone + 1:]


#: Wrong piecewise answers: name -> (change of the branches, words the feedback must say)
PIECEWISE_VARIANTS = {"branch sign": (_branch_sign, ("the branch for", "sign")),
                      "swapped conditions": (_swapped_conditions, ("condition",)),
                      "missing branch": (_missing_branch, ("is missing",))}

PIECEWISE = [pytest.param(path, t.name, id=f"{path.split('/')[-1][:8]}-{t.name}")
             for path in FILES for t in _reference(path).targets if t.kind == "piecewise"]


def test_some_results_are_piecewise():
    assert PIECEWISE


@pytest.mark.parametrize("path, name", PIECEWISE)
@pytest.mark.parametrize("variant", list(PIECEWISE_VARIANTS))
def test_wrong_piecewise_variant_is_rejected_with_its_feedback(path, name, variant):
    change, words = PIECEWISE_VARIANTS[variant]
    (expected,) = _expected(path, _reference(path)[name])
    wrong = sp.Piecewise(*change(list(expected.args)))
    verdict = _verdict(path, name, [wrong])
    assert not verdict.correct and verdict.score == 0.0, f"{name}: accepted"
    assert all(w in verdict.feedback for w in words), f"{name}: {verdict.feedback}"
