"""The energy method (Rayleigh) and the large-amplitude period: closed forms checked against
the linearized equation of motion and against numeric quadrature of the period integral;
the refusals."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp

from dynsym.closedform.energy import PERIOD_FORMS, large_amplitude_period, rayleigh
from dynsym.closedform.motion import NoClosedForm
from dynsym.errors import ModelError
from dynsym.model.symbols import coordinate, derivative

q = coordinate("q")
qd = derivative(q, 1)
m, k, a, g, l = sp.symbols("m k a g l", positive=True)


def test_rayleigh_on_a_spring_mass_with_a_varying_mass():
    """m_eff is taken at the equilibrium: T = (m + a q^2) q'^2/2 gives p^2 = k/m."""
    answer = rayleigh((m + a * q**2) * qd**2 / 2, k * q**2 / 2 + a * q**4, q)
    assert sp.simplify(answer.value - sp.sqrt(k / m)) == 0
    (energy_method,) = answer.steps
    assert [(t.formula, t.value) for t in energy_method.terms] == [("m_eff", (m,)),
                                                                  ("V''(0)", (k,))]
    assert sp.simplify(energy_method.result[0] - sp.sqrt(k / m)) == 0


def test_rayleigh_refuses_a_point_that_is_not_an_equilibrium():
    with pytest.raises(ModelError, match="not an equilibrium"):
        rayleigh(m * qd**2 / 2, k * (q - 1)**2 / 2, q)
    with pytest.raises(ModelError, match="quadratic form"):
        rayleigh(m * qd**3, k * q**2, q)


@pytest.mark.parametrize("amplitude", [0.3, 1.2, 2.8])
def test_pendulum_period_against_quadrature(amplitude):
    """4 sqrt(l/g) K(sin^2(q0/2)) = 4 Integral_0^q0 dq/sqrt(2 g/l (cos q - cos q0))."""
    numbers = {g: 9.81, l: 0.7}
    period = large_amplitude_period(l**2 * qd**2 / 2, -g * l * sp.cos(q), q,
                                    sp.Float(amplitude)).value
    G, L = 9.81, 0.7
    direct = 4 * mpmath.quad(lambda x: 1 / mpmath.sqrt(2 * G / L * (mpmath.cos(x)
                                                                    - mpmath.cos(amplitude))),
                             [0, amplitude])
    assert abs(float(period.subs(numbers)) - float(direct)) < 1e-8


def test_the_harmonic_period_does_not_depend_on_the_amplitude():
    answer = large_amplitude_period(m * qd**2 / 2, k * q**2 / 2, q, sp.Symbol("A"))
    period = answer.value
    assert sp.simplify(period - 2 * sp.pi * sp.sqrt(m / k)) == 0
    (integral,) = answer.steps
    assert [(t.formula, t.value) for t in integral.terms] == [
        ("m_eff", (m,)), ("V''(0)", (k,)), ("V - V(0)", (k * q**2 / 2,)),
        ("q_0", (sp.Symbol("A"),))]
    assert integral.relation == PERIOD_FORMS[0].formula and integral.result == (period,)
    assert [f.name for f in PERIOD_FORMS] == ["harmonic", "pendulum"]


def test_no_closed_form_period_is_said_so():
    with pytest.raises(NoClosedForm, match="no closed form"):
        large_amplitude_period(m * qd**2 / 2, k * q**2 / 2 + a * q**4, q, 1)
    with pytest.raises(NoClosedForm, match="effective mass varies"):
        large_amplitude_period((m + q**2) * qd**2 / 2, k * q**2 / 2, q, 1)
