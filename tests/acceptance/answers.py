"""Helpers for acceptance tests: catalogue notation, and comparing expressions.

The catalogue writes rates as plain symbols (``thetadot``, ``thetaddot``); here they are the
derivatives of the coordinate functions, so an expected answer can be compared with what
dynsym derives. Comparison is symbolic first (``simplify(a - b) == 0``), then numeric at
seeded random points (every function of time and every derivative frozen to a number),
drawn as the checker draws them (:func:`dynsym.check.sampling.draw`: both signs,
magnitudes 0.1 to 10, a constant declared positive kept positive, time ``t`` too).
"""

from __future__ import annotations

import functools
import random
from pathlib import Path

import pytest
import sympy as sp

import dynsym
from dynsym.check.sampling import draw
from dynsym.model.symbols import coordinate, derivative, freeze, t
from dynsym.output.printing import text

PROBLEMS = Path(__file__).resolve().parents[2] / "problems"


@functools.cache
def results(relative_path: str):
    """Derive a problem file once per test session."""
    return dynsym.derive(dynsym.load(PROBLEMS / relative_path))


@functools.cache
def explained(relative_path: str):
    """A problem file and its unsimplified results with derivations, once per session."""
    model = dynsym.load(PROBLEMS / relative_path)
    return model, dynsym.derive(model, simplify=False, explain=True)


def q(name: str):
    """A coordinate and its first two derivatives: ``theta, thetadot, thetaddot``."""
    f = coordinate(name)
    return f, derivative(f, 1), derivative(f, 2)


def c(*names: str, **assumptions):
    """Constants as dynsym declares them (real; ``positive=True`` where declared > 0)."""
    made = [sp.Symbol(n, real=True, **assumptions) for n in names]
    return made[0] if len(made) == 1 else made


def equal(actual, expected, tolerance: float = 1e-9, samples: int = 4, seed: int = 542
          ) -> bool:
    """True when the expressions agree at seeded random points.

    Functions of time and their derivatives are frozen to symbols first; every symbol gets
    a value by its *name* (either sign unless either side declares it positive), so a
    constant declared ``> 0`` in a problem file matches the plain real symbol of an
    expected answer.
    """
    (a, b), _ = freeze(sp.Tuple(sp.sympify(actual), sp.sympify(expected)))
    if a == b:
        return True
    symbols = a.free_symbols | b.free_symbols
    names = sorted({s.name for s in symbols})
    # a name declared positive (or nonnegative) by either side stays positive, and so does
    # time: the catalogue's motions start at t = 0
    signed = {n: n != t.name and all(not (s.is_positive or s.is_nonnegative)
                                     for s in symbols if s.name == n) for n in names}
    rng = random.Random(seed)
    for _ in range(samples):
        by_name = {n: float(draw(sp.Symbol(n, real=True, positive=None if signed[n] else True),
                                 rng)) for n in names}
        va, vb = (complex(e.evalf(subs={s: by_name[s.name] for s in e.free_symbols}))
                  for e in (a, b))
        if abs(va - vb) > tolerance * (1 + abs(vb)):
            return False
    return True


def assert_vector(result, expected, tolerance: float = 1e-9):
    """Components of a vector result equal ``expected`` (three scalars)."""
    assert result.is_vector, f"{result.query} is a scalar"
    assert len(expected) == 3
    for axis, got, want in zip("xyz", result.components, expected):
        assert equal(got, want, tolerance), f"{result.query}.{axis}: {got} != {want}"


def assert_scalar(result, expected, tolerance: float = 1e-9):
    assert not result.is_vector, f"{result.query} is a vector"
    assert equal(result.value, expected, tolerance), f"{result.query}: {result.value} != {expected}"


def assert_matrix(result, expected, tolerance: float = 1e-9):
    """Entries of a matrix result (``natural_frequencies``, ``stiffness_matrix``, ...) equal
    ``expected`` (a list of rows)."""
    assert result.matrix is not None, f"{result.query} is not a matrix"
    rows = [list(row) for row in result.matrix]
    assert len(rows) == len(expected) and all(len(r) == len(e) for r, e in zip(rows, expected))
    for got_row, want_row in zip(rows, expected):
        for got, want in zip(got_row, want_row):
            assert equal(got, want, tolerance), f"{result.query}: {got} != {want}"


def solved_for(equation, unknown):
    """The single root of ``equation = 0`` for ``unknown`` (say an acceleration).

    Equations of motion are compared this way: a row ``M q'' - f`` and the notes' form may
    differ by a factor or a sign, their accelerations may not.
    """
    roots = sp.solve(sp.sympify(equation), unknown)
    assert len(roots) == 1, f"{len(roots)} roots of {equation} for {unknown}"
    return roots[0]


def assert_same_equation(actual, expected, unknown, tolerance: float = 1e-9):
    """``actual = 0`` and ``expected = 0`` give the same ``unknown``."""
    got, want = solved_for(actual, unknown), solved_for(expected, unknown)
    assert equal(got, want, tolerance), f"{unknown}: {got} != {want}"


__all__ = ["assert_matrix", "assert_same_equation", "assert_scalar", "assert_vector", "c",
           "equal", "q", "results", "solved_for", "t"]


def chapter_case(chapter: str):
    """The ``case(file, name, expected)`` of a chapter's catalogue table: one pytest
    parameter set for the result ``name`` of ``chapter/file``, with the id
    ``exN_MM-name``."""
    def case(file: str, name: str, expected):
        example = "_".join(file.split("_")[:2])
        return pytest.param(f"{chapter}/{file}", name, expected, id=f"{example}-{name}")
    return case


def assert_catalogue(path: str, name: str, expected):
    """The result ``name`` of the problem file ``path`` is the catalogue's answer (a vector
    given as a list of its three components)."""
    result = results(path)[name]
    if isinstance(expected, list):
        assert_vector(result, expected)
    else:
        assert_scalar(result, expected)


def written(values, target) -> str:
    """Values of a checking target (:class:`dynsym.check.reference.Target`) as answer text,
    by dynsym's own printer: a component list, rows of a matrix, or one expression (an
    equation's ``lhs - rhs``, which reads as ``= 0``)."""
    if target.kind == "vector":
        return "[" + ", ".join(text(v) for v in values) + "]"
    if target.kind == "matrix":
        columns = target.shape[1]
        rows = [values[i:i + columns] for i in range(0, len(values), columns)]
        return "[" + ", ".join("[" + ", ".join(text(e) for e in r) + "]" for r in rows) + "]"
    return text(values[0])
