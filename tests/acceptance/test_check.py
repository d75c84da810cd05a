"""Homework checking on the seed's worked examples (issue 7's acceptance).

For every problem file under ``problems/``, each catalogue answer (the ``CASES`` of the
chapter tests) is written as answer text by dynsym's own text printer and must check as
correct. A result without a catalogue case is only read back: dynsym's own printed value
(verified by the chapter tests) must check as correct against itself, a round-trip test of
the printer and the answer reader, not an independent value.
Three wrong variants are generated from it -- a sign flip, a missing term and a wrong factor
(for equations, which may be scaled freely: a term's sign and a term's factor) -- and each
must be rejected with the matching feedback. A piecewise result (the damping regimes) is
written with ``cases(...)``; its wrong variants are a sign flip in one branch, two
branches' conditions swapped and a missing branch.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import sympy as sp

from dynsym.check.answers import Answer
from dynsym.check.checker import COMPARATORS, judge
from dynsym.check.equivalence import Tolerance
from dynsym.check.evaluation import given
from dynsym.check.reading import read
from dynsym.check.reference import reference
from dynsym.check.settings import DEFAULT_RTOL, Settings

from . import test_ch1, test_ch2, test_ch3, test_ch4
from .answers import PROBLEMS, equal, results, written

import dynsym

CATALOGUE = {(p.values[0], p.values[1]): p.values[2]
             for module in (test_ch1, test_ch2, test_ch3, test_ch4) for p in module.CASES}
#: The seed's examples (chapters and appendices); the other problems have no finds.
FILES = sorted(str(p.relative_to(PROBLEMS)) for p in PROBLEMS.glob("*/*.dyn"))
_REFERENCES = {}

#: The names and kinds of every example's results, in order, as the tests are collected
#: from them: read from this file rather than derived while collecting (which took 40 CPU
#: seconds in every worker); ``test_the_index_of_results_is_current`` derives and compares,
#: ``python -m tests.acceptance.test_check`` writes it again.
INDEX_FILE = Path(__file__).with_name("results_index.json")
INDEX = json.loads(INDEX_FILE.read_text(encoding="utf-8")) if INDEX_FILE.exists() else {}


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


def _live_index(path) -> list:
    """``[[name, kind], ...]`` of the example's results, derived."""
    return [[t.name, t.kind] for t in _reference(path).targets]


def _targets(path) -> list[str]:
    """The names of the targets checked for an example (from the index): its catalogue
    cases and equations of motion, or (without catalogue cases) its first two results."""
    names = [name for name, _ in INDEX.get(path, ())]
    chosen = [n for n in names if (path, n) in CATALOGUE or n.startswith("eom_")]
    return chosen or names[:2]


def _kind_of(path, name) -> str | None:
    return dict(map(tuple, INDEX.get(path, ()))).get(name)


def _kind(target) -> str:
    return "equation" if target.kind == "equation" else "plain"


def _verdict(path, name, values):
    ref = _reference(path)
    target = ref[name]
    return judge(ref, Answer(name, written(values, target)), Settings(), DEFAULT_RTOL)


def _param(path, *values, id=None):
    """A case of the example ``path``, run on the worker that holds its other cases (its
    results derived once)."""
    return pytest.param(path, *values, marks=pytest.mark.xdist_group(path),
                        id=id or f"{path.split('/')[-1][:8]}-{values[0]}")


@pytest.mark.parametrize("path", [_param(path, id=path) for path in FILES])
def test_the_index_of_results_is_current(path):
    assert INDEX.get(path) == _live_index(path), (
        f"{INDEX_FILE.name} is stale for {path}: write it again with "
        "python -m tests.acceptance.test_check")


ANSWERS = [_param(path, name) for path in FILES for name in _targets(path)
           if (path, name) in CATALOGUE]
#: Results without a catalogue case: dynsym's printed value is read back (round trip).
ROUND_TRIPS = [_param(path, name) for path in FILES for name in _targets(path)
               if (path, name) not in CATALOGUE]


@pytest.mark.parametrize("path, name", ANSWERS)
def test_catalogue_answer_checks_as_correct(path, name):
    verdict = _verdict(path, name, _expected(path, _reference(path)[name]))
    assert verdict.correct and verdict.score == 1.0, f"{name}: {verdict.feedback}"


@pytest.mark.parametrize("path, name", ROUND_TRIPS)
def test_printed_result_reads_back_as_correct(path, name):
    verdict = _verdict(path, name, list(_reference(path)[name].values))
    assert verdict.correct and verdict.score == 1.0, f"{name}: {verdict.feedback}"


def _abs_of(kind):
    return lambda v: v.replace(kind, lambda *args: sp.Abs(kind(*args)))


def _abs_rates(v):
    return v.xreplace({d: sp.Abs(d) for d in v.atoms(sp.Derivative)})


#: Sign and quadrant errors, made mechanically from an answer: name -> change of an entry.
HOSTILE_VARIANTS = {"negated": lambda v: -v, "abs of sin": _abs_of(sp.sin),
                    "abs of cos": _abs_of(sp.cos), "abs of a rate": _abs_rates,
                    "a term's sign": lambda v: _term_sign(v) or v}

#: Every catalogued result that is a value (equations and piecewise results have their own
#: variants above and below).
VALUES = [_param(path, name) for path, name in CATALOGUE
          if path in FILES and _kind_of(path, name) in ("scalar", "vector", "matrix")]


def _read(path, name, written: str) -> tuple:
    """The checker's values of an answer text (the model's symbols and assumptions)."""
    ref = _reference(path)
    return given(read(written), ref[name], ref.model)


def _accepted(path, name, values: tuple) -> bool:
    """The checker's comparison (without the feedback) accepts ``values``."""
    target = _reference(path)[name]
    compare = COMPARATORS[target.kind]
    return compare(values, target, Tolerance(DEFAULT_RTOL)).decision.equal


@pytest.mark.parametrize("path, name", VALUES)
def test_sign_and_quadrant_variants_are_rejected_where_they_differ(path, name):
    """Each variant of the catalogue answer is rejected when it differs from it at
    independent signed points (16, another seed) -- and accepted when it does not (``|sin
    q|`` where only ``sin(q)^2`` occurs)."""
    target = _reference(path)[name]
    expected = _expected(path, target)
    right = _read(path, name, written(expected, target))
    for variant, change in HOSTILE_VARIANTS.items():
        wrong = [change(v) for v in expected]
        if wrong == expected:
            continue
        got = _read(path, name, written(wrong, target))
        differs = not all(equal(w, r, samples=16, seed=7) for w, r in zip(got, right))
        outcome = "rejected" if differs else "accepted"
        assert _accepted(path, name, got) != differs, f"{variant} not {outcome}: {wrong}"


#: Answers undefined everywhere (once right: the points where they were undefined were
#: skipped), for a value in every entry (a piecewise result too) and for an equation as its
#: left-hand side.
UNDEFINED = ["oo", "-oo", "0*oo", "log(0)", "tan(pi/2)"]


def _everywhere(value: str, target) -> str:
    if target.kind == "equation":
        return f"{value} = 0"
    return written([sp.Symbol("X")] * len(target.values), target).replace("X", value)


@pytest.mark.parametrize("path", [_param(path, id=path) for path in FILES])
def test_undefined_answers_are_rejected(path):
    for target in map(_reference(path).__getitem__, _targets(path)):
        for value in UNDEFINED:
            written = _everywhere(value, target)
            assert not _accepted(path, target.name, _read(path, target.name, written)), \
                f"{target.name} = {written} accepted"


def _variant_case(path, index):
    """The first target of the example (catalogue first) for which variant ``index`` of
    its kind can be generated, and the wrong values."""
    reference = _reference(path)
    ordered = [reference[name] for name in _targets(path)] + list(reference.targets)
    for target in ordered:
        expected = _expected(path, target)
        change, word = list(VARIANTS[_kind(target)].values())[index]
        wrong = _changed(expected, change)
        if wrong is not None:
            return target, wrong, word
    return None, None, None


@pytest.mark.parametrize("path", [_param(path, id=path) for path in FILES])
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

PIECEWISE = [_param(path, name) for path in FILES for name, kind in INDEX.get(path, ())
             if kind == "piecewise"]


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


if __name__ == "__main__":
    lines = [f" {json.dumps(path)}: {json.dumps(_live_index(path))}" for path in FILES]
    INDEX_FILE.write_text("{\n" + ",\n".join(lines) + "\n}\n", encoding="utf-8")
    print(f"wrote {INDEX_FILE}")
