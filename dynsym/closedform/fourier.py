"""Fourier series of a periodic forcing (seed 4.24-4.27).

A forcing of period ``2p``, given over one period ``[0, 2p]`` (with steps for its pieces),
is ``F = a0 + sum(a_n cos(n pi t/p) + b_n sin(n pi t/p))`` with ``a0 = 1/(2p)
Integral F``, ``a_n = 1/p Integral F cos(n pi t/p)`` and ``b_n = 1/p Integral F
sin(n pi t/p)`` over the period. The harmonic number may be a symbol: it is taken as a
positive integer while integrating.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import t
>>> p, n = sp.symbols("p n", positive=True)
>>> coefficient(1 - sp.Heaviside(t - p), p, n, sp.sin)     # a square pulse
(1 - (-1)**n)/(pi*n)
"""

from __future__ import annotations

import sympy as sp

from ..model.symbols import t
from .impulse import impulse


def coefficient(forcing, half_period, harmonic, kind) -> sp.Expr:
    """``a_n`` (``kind = sp.cos``) or ``b_n`` (``sp.sin``); with ``harmonic = 0`` and
    ``cos``, the mean value ``a0``."""
    p = half_period
    if harmonic == 0:
        mean = impulse(forcing, 0, 2 * p) / (2 * p) if kind is sp.cos else sp.Integer(0)
        return sp.simplify(mean)
    whole = sp.Dummy("n", integer=True, positive=True)
    wave = kind(whole * sp.pi * t / p)
    value = impulse(sp.expand(forcing * wave), 0, 2 * p) / p
    value = sp.simplify(value)
    return sp.simplify(value.xreplace({whole: harmonic}))
