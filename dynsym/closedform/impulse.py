"""Impulse, impulse response and the superposition (convolution) integral (seed 4.1-4.23).

A forcing history is written with steps ``unit_step(t - a)`` (Heaviside) and impulses
``unit_impulse(t - a)`` (Dirac). Expanded, it is a sum of *pieces* ``c(t) u(t - a)`` (a term
without a step starts at ``t = 0``) and ``c(t) delta(t - a)``; every integral of the
forcing is taken piece by piece over smooth integrands, ``Integral_0^b c(t) u(t - a) dt =
u(b - a) Integral_a^b c dt``, so sympy never integrates a step.

With the impulse response ``g`` of a linear oscillator (:mod:`.oscillator`) the response
to ``F`` from rest is the convolution ``x = Integral_0^t F(tau) g(t - tau) dtau`` (4.18).

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import t
>>> T, F0 = sp.symbols("T F0", positive=True)
>>> impulse(F0*(sp.Heaviside(t) - sp.Heaviside(t - T)), 0, 2*T)
F0*T
>>> sp.factor(convolution(sp.Heaviside(t - T), t))     # a unit step through g = t (m = 1)
(-T + t)**2*Heaviside(-T + t)/2
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.symbols import t
from .answer import NoClosedForm


def _fail(message: str, hint: str | None = None, kind=ModelError):
    raise kind(Diagnostic(message, hint=hint))


@dataclass(frozen=True)
class Piece:
    """``coefficient(t) * u(t - start)``, or ``* delta(t - start)`` when ``impulsive``."""

    coefficient: sp.Expr
    start: sp.Expr
    impulsive: bool = False


def _start(argument) -> sp.Expr:
    """``a`` of a step or impulse at ``t - a`` (its argument must rise with t)."""
    rate = sp.diff(argument, t)
    if rate.has(t) or not rate.is_positive:
        _fail(f"a step or impulse at {argument} = 0 is not of the form t - a",
              hint="write unit_step(t - a) or unit_impulse(t - a)")
    return sp.simplify(t - argument / rate)


def pieces(forcing) -> tuple[Piece, ...]:
    """The forcing as a sum of gated pieces.

    Examples
    --------
    >>> [(p.coefficient, p.start) for p in pieces(3*t*(1 - sp.Heaviside(t - 2)))]
    [(3*t, 0), (-3*t, 2)]
    """
    found = []
    for term in sp.Add.make_args(sp.expand(sp.sympify(forcing))):
        steps = [f for f in sp.Mul.make_args(term) if isinstance(f, (sp.Heaviside,
                                                                      sp.DiracDelta))]
        if len(steps) > 1:
            _fail("a product of steps or impulses in the forcing",
                  hint="write the forcing as a sum of pieces c(t)*unit_step(t - a)",
                  kind=NoClosedForm)
        if not steps:
            found.append(Piece(term, sp.Integer(0)))
            continue
        gate = steps[0]
        coefficient = term / gate
        found.append(Piece(coefficient, _start(gate.args[0]),
                           isinstance(gate, sp.DiracDelta)))
    return tuple(found)


def integral(integrand, variable, lower, upper):
    result = sp.integrate(integrand, (variable, lower, upper), conds="none")
    if result.has(sp.Integral):
        _fail("sympy finds no closed form for an integral of the forcing",
              hint="evaluate it numerically", kind=NoClosedForm)
    return result


def impulse(forcing, lower, upper) -> sp.Expr:
    """``Integral_lower^upper F dt`` of a forcing history (steps at or after ``lower``)."""
    total = sp.Integer(0)
    for p in pieces(forcing):
        start = sp.Max(p.start, lower) if p.start != 0 else lower
        gate = sp.Heaviside(upper - start)
        if p.impulsive:
            total += p.coefficient.subs(t, p.start) * gate
        else:
            total += gate * integral(p.coefficient, t, start, upper)
    return sp.simplify(total)


def _separated(integrand, tau):
    """``integrand`` as ``[(factor of t, factor of tau), ...]``: the kernel's shifted
    exponentials and sines are expanded so each term splits, and only the factors in
    ``tau`` are integrated (much faster for sympy)."""
    expanded = sp.expand(integrand, trig=True, power_exp=True, mul=True)
    return [term.as_independent(tau, as_Add=False) for term in sp.Add.make_args(expanded)]


def convolution(forcing, response) -> sp.Expr:
    """``Integral_0^t F(tau) g(t - tau) dtau`` for the impulse response ``g`` (in t)."""
    tau = sp.Dummy("tau", real=True)
    total = sp.Integer(0)
    for p in pieces(forcing):
        gate = sp.Heaviside(t - p.start)
        if p.impulsive:
            total += p.coefficient.subs(t, p.start) * response.subs(t, t - p.start) * gate
            continue
        integrand = p.coefficient.subs(t, tau) * response.subs(t, t - tau)
        total += gate * sum((outer * integral(inner, tau, p.start, t)
                             for outer, inner in _separated(integrand, tau)), sp.Integer(0))
    return total
