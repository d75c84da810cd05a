"""Dimensions of sympy expressions: the check of derived equations of motion."""

from __future__ import annotations

import sympy as sp

from dynsym.model.symbols import coordinate, derivative, t
from dynsym.units.dimension import Dimension
from dynsym.units.registry import FORCE, LENGTH, MASS, NUMBER, TIME

m, k, c, g, l = sp.symbols("m k c g l")
x, th = coordinate("x"), coordinate("theta")
TABLE = {m: MASS, k: FORCE / LENGTH, c: FORCE * TIME / LENGTH, g: LENGTH / TIME ** 2,
         l: LENGTH, x: LENGTH, th: NUMBER}


def _of(expr):
    found = Dimension(TABLE, t)
    return found.of(expr), found.mismatches


def test_a_consistent_row_has_one_dimension():
    row = m * derivative(x, 2) + c * derivative(x, 1) + k * x + m * g * sp.sin(th)
    assert _of(row) == (FORCE, [])


def test_the_odd_term_is_named():
    dimension, mismatches = _of(m * derivative(x, 2) + k * x + m * g * l)
    assert dimension == FORCE
    assert mismatches == [(g * l * m, FORCE * LENGTH, FORCE)]


def test_numbers_and_unknown_symbols_agree_with_anything():
    lam = sp.Symbol("lambda_1")
    assert _of(m * derivative(x, 2) + 2 + lam * x) == (FORCE, [])
    assert _of(sp.sqrt(k / m)) == (TIME ** -1, [])


def test_functions_take_numbers():
    dimension, mismatches = _of(sp.sin(x) * l)
    assert dimension == LENGTH and mismatches == [(x, LENGTH, NUMBER)]
    assert _of(l ** x)[1] == [(x, LENGTH, NUMBER), (l ** x, LENGTH, NUMBER)]
