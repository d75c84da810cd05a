"""Natural frequency and period from the energy of one degree of freedom (seed 3.4, 3.8,
4.6).

For undamped harmonic motion about an equilibrium ``q = 0``, ``Vmax = Tmax`` with
``q'max = p qmax`` gives ``p^2 = V''(0)/m_eff``, ``m_eff = d^2T/dq'^2`` (the energy method;
with an assumed shape of a continuous body it is Rayleigh's method). At large amplitude
the period of a conservative oscillation released from rest at ``q0`` is
``4 Integral_0^q0 dq/sqrt(2 (V(q0) - V(q))/m_eff)``; for the potentials of
:data:`PERIOD_FORMS` it has a closed form (the pendulum's, ``V = A (1 - cos q)``, is
``4 sqrt(m_eff/A) K(sin(q0/2)^2)`` with the complete elliptic integral of the first kind).

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> th = coordinate("theta")
>>> m, g, l = sp.symbols("m g l", positive=True)
>>> rayleigh(m*l**2*derivative(th, 1)**2/2, m*g*l*(1 - sp.cos(th)), th).value
sqrt(g)/sqrt(l)
>>> th0 = sp.Symbol("theta0", positive=True)
>>> large_amplitude_period(m*l**2/2*derivative(th, 1)**2, -m*g*l*sp.cos(th), th, th0).value
4*sqrt(l)*elliptic_k(sin(theta0/2)**2)/sqrt(g)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.symbols import derivative
from ..expr.values import Answer
from .answer import NoClosedForm, step, term


def _fail(message: str, hint: str | None = None, kind=ModelError):
    raise kind(Diagnostic(message, hint=hint))


def _frozen(T, V, q):
    """T and V in plain symbols ``Q`` (the coordinate) and ``U`` (its rate)."""
    Q, U = sp.Dummy("q", real=True), sp.Dummy("u", real=True)
    mapping = {derivative(q, 1): U, q: Q}
    return sp.sympify(T).xreplace(mapping), sp.sympify(V).xreplace(mapping), Q, U


def _effective(T, V, Q, U):
    """``(m_eff(q), V''(0))``, checking that T is a quadratic form in the rate and that
    ``q = 0`` is an equilibrium."""
    if sp.simplify(T.subs(U, 0)) != 0 or sp.simplify(sp.diff(T, U, 3)) != 0 \
            or sp.simplify(sp.diff(T, U).subs(U, 0)) != 0:
        _fail("the kinetic energy is not a quadratic form in the rate",
              hint="the energy method needs T = m_eff(q) q'^2/2")
    if sp.simplify(sp.diff(V, Q).subs(Q, 0)) != 0:
        _fail("q = 0 is not an equilibrium: dV/dq is not zero there",
              hint="measure the coordinate from the equilibrium")
    return sp.simplify(sp.diff(T, U, 2)), sp.simplify(sp.diff(V, Q, 2).subs(Q, 0))


def rayleigh(T, V, q) -> Answer:
    """The natural frequency ``p = sqrt(V''(0)/m_eff(0))`` of small oscillations in ``q``.

    Parameters
    ----------
    T, V : sympy expressions
        Kinetic energy (quadratic in ``q'``) and potential energy, in ``q`` and ``q'``.
    q : the coordinate ``q(t)``, with an equilibrium at ``q = 0``.
    """
    T, V, Q, U = _frozen(T, V, q)
    mass, stiffness = _effective(T, V, Q, U)
    mass = sp.simplify(mass.subs(Q, 0))
    p = sp.sqrt(sp.factor(stiffness / mass))
    return Answer(p, (step("energy method: Tmax = Vmax with q'max = p qmax", "p", p,
                           _energy_terms(mass, stiffness),
                           r"\sqrt{\frac{V''(0)}{m_{\mathrm{eff}}}}"),))


def _energy_terms(mass, stiffness) -> tuple:
    """The effective mass and the stiffness about the equilibrium, as terms."""
    return (term("effective mass, the second derivative of T in the rate",
                 r"m_{\mathrm{eff}}", mass, "m_eff"),
            term("stiffness, the second derivative of V at q = 0", "V''(0)", stiffness))


@dataclass(frozen=True)
class PeriodForm:
    """A potential ``A*shape(q)`` (``A = V''(0)``) whose large-amplitude period is known:
    ``period(m_eff, A, q0)``, in LaTeX ``formula``."""

    name: str
    shape: Callable
    period: Callable
    formula: str


#: The potentials with a closed-form period at any amplitude.
PERIOD_FORMS = (
    PeriodForm("harmonic", lambda q: q**2 / 2,
               lambda m, a, q0: 2 * sp.pi * sp.sqrt(m / a),
               r"2\pi\sqrt{\frac{m_{\mathrm{eff}}}{V''(0)}}"),
    PeriodForm("pendulum", lambda q: 1 - sp.cos(q),
               lambda m, a, q0: 4 * sp.sqrt(m / a) * sp.elliptic_k(sp.sin(q0 / 2) ** 2),
               r"4\sqrt{\frac{m_{\mathrm{eff}}}{V''(0)}}\,"
               r"\operatorname{K}\!\left(\sin^2\frac{q_0}{2}\right)"),
)


def large_amplitude_period(T, V, q, amplitude) -> Answer:
    """The period of the free oscillation released from rest at ``q = amplitude``.

    Raises
    ------
    NoClosedForm
        When the effective mass varies with ``q`` or the potential is none of
        :data:`PERIOD_FORMS` (the period integral is then numeric).
    """
    T, V, Q, U = _frozen(T, V, q)
    mass, stiffness = _effective(T, V, Q, U)
    if mass.has(Q):
        _fail("the effective mass varies with the coordinate: no closed-form period",
              hint="integrate the motion numerically", kind=NoClosedForm)
    change = V - V.subs(Q, 0)
    for form in PERIOD_FORMS:
        if sp.simplify(change - stiffness * form.shape(Q)) == 0:
            period = form.period(mass, stiffness, amplitude)
            terms = (*_energy_terms(mass, stiffness),
                     term(f"the potential, of the {form.name} form", "V - V(0)",
                          change.subs(Q, q)),
                     term("amplitude", "q_0", amplitude))
            return Answer(period, (step(f"energy integral of the {form.name} potential: four "
                                        "times the time from q = 0 to the amplitude",
                                        r"\tau", period, terms, form.formula),))
    _fail("the period integral 4 Integral(dq/sqrt(2 (V(q0) - V(q))/m_eff)) has no closed "
          "form for this potential", hint="integrate the motion numerically",
          kind=NoClosedForm)
