"""The linear oscillator: impulse and step responses, the superposition integral against
dsolve for piecewise, impulsive and smooth forcing, the damping regimes; impulses of gated
forcing; the refusals."""

from __future__ import annotations

import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from dynsym.closedform.impulse import convolution, impulse, pieces
from dynsym.closedform.motion import NoClosedForm
from dynsym.closedform.oscillator import LinearOscillator
from dynsym.errors import ModelError
from dynsym.model.symbols import coordinate, derivative, t

x = coordinate("x")
D = derivative
m, c, k = sp.Integer(2), sp.Integer(1), sp.Integer(5)
H = sp.Heaviside


def _oscillator(forcing):
    return LinearOscillator.of(m * D(x, 2) + c * D(x, 1) + k * x - forcing, x)


def test_four_segment_ramps_against_numeric_integration():
    """The seed's (m): a piecewise-linear force as superposed ramps, against solve_ivp."""
    forcing = 3 * t - 4 * (t - 1) * H(t - 1) + 2 * (t - 2) * H(t - 2) - (t - 3) * H(t - 3)
    answer = _oscillator(forcing).response(sp.Rational(1, 2), 0)
    force = sp.lambdify(t, forcing.replace(H, lambda a, *_: sp.Piecewise((1, a >= 0), (0, True))))
    numeric = solve_ivp(lambda time, s: [s[1], (float(force(time)) - 1 * s[1] - 5 * s[0]) / 2],
                        (0, 4.5), [0.5, 0], rtol=1e-11, atol=1e-12, dense_output=True,
                        max_step=0.05)
    for time in (0.4, 1.3, 2.6, 3.2, 4.4):
        assert abs(float(answer.value.subs(t, time)) - numeric.sol(time)[0]) < 1e-7
    equation, impulse, superposition = answer.steps
    assert impulse.principle.startswith("impulse response")
    assert [t.formula for t in superposition.terms] == ["x_free",
                                                        "Integral F(tau) g(t - tau) dtau"]
    assert sp.simplify(sum(t.value[0] for t in superposition.terms) - answer.value) == 0


def test_an_impulse_kicks_the_rate():
    g = _oscillator(0).impulse_response()
    response = convolution(7 * sp.DiracDelta(t - 2), g)
    assert sp.simplify(response.subs(t, 3.5) - 7 * g.subs(t, 1.5)) == 0
    assert response.subs(t, 1) == 0


def test_the_step_response_integrates_the_impulse_response():
    osc = _oscillator(0)
    h = osc.step_response()
    assert sp.simplify(h.diff(t) - osc.impulse_response()) == 0
    assert sp.limit(h, t, sp.oo) == 1 / k


def test_impulse_of_gated_forcing():
    F0, T = sp.symbols("F0 T", positive=True)
    pulse = 2 * F0 * t / T * (H(t) - H(t - T / 2)) + 2 * F0 * (1 - t / T) * (H(t - T / 2)
                                                                          - H(t - T))
    assert sp.simplify(impulse(pulse, 0, T) - F0 * T / 2) == 0
    assert sp.simplify(impulse(pulse, 0, 3 * T) - F0 * T / 2) == 0
    assert [p.start for p in pieces(pulse)].count(T / 2) == 2


def test_products_of_steps_and_nonlinear_equations_are_refused():
    with pytest.raises(NoClosedForm, match="product of steps"):
        pieces(H(t - 1) * H(t - 2))
    with pytest.raises(ModelError, match="not linear"):
        LinearOscillator.of(m * D(x, 2) + k * x**3, x)
    with pytest.raises(ModelError, match="not of the form"):
        pieces(H(1 - t))


def test_regimes_solve_the_equation_in_each_branch():
    for damping in (1, 2 * sp.sqrt(10), 12):          # under-, critically, overdamped
        osc = LinearOscillator.of(m * D(x, 2) + damping * D(x, 1) + k * x, x)
        branch = osc.regimes(1, -1).value        # numbers pick the branch
        assert not isinstance(branch, sp.Piecewise)
        residual = m * branch.diff(t, 2) + damping * branch.diff(t) + k * branch
        assert sp.simplify(residual) == 0
        assert sp.simplify(branch.subs(t, 0) - 1) == 0
        assert sp.simplify(branch.diff(t).subs(t, 0) + 1) == 0


def test_steady_response_to_a_periodic_forcing():
    """Each harmonic of the steady response balances the same harmonic of the forcing's
    Fourier series (the triangle wave of Example 4.3 on a damped spring-mass)."""
    p = sp.Integer(1)
    wave = 1 - t / p + ((t / p - 1) - (1 - t / p)) * H(t - p)
    osc = _oscillator(wave)
    x_ss = osc.steady_response(p, 3).value
    series = sp.Rational(1, 2) + sum(4 / ((2 * j - 1)**2 * sp.pi**2)
                                     * sp.cos((2 * j - 1) * sp.pi * t) for j in (1, 2))
    residual = m * x_ss.diff(t, 2) + c * x_ss.diff(t) + k * x_ss - series
    assert all(abs(float(residual.subs(t, time))) < 1e-12 for time in (0.1, 0.7, 1.3))
    equation, fourier, responses = osc.steady_response(p, 3).steps
    assert [term.formula for term in fourier.terms][:2] == ["a_0",
                                                           "a1 cos(w1 t) + b1 sin(w1 t)"]
    difference = fourier.result[0] - series
    assert all(abs(float(difference.subs(t, time))) < 1e-12 for time in (0.1, 0.7))
    assert responses.result == (x_ss,) and len(responses.terms) == 4


def test_the_regimes_steps_give_the_roots_and_each_branch():
    c_ = sp.Symbol("c", positive=True)
    osc = LinearOscillator.of(D(x, 2) + c_ * D(x, 1) + x, x)
    answer = osc.regimes(1, 0)
    equation, roots, regimes = answer.steps
    assert [(t.formula, t.value[0]) for t in equation.terms] == [("m", 1), ("c", c_), ("k", 1)]
    assert equation.result == (0,)                       # free: no forcing
    for root in roots.result[0]:                         # p^2 + c p + 1 = 0
        assert sp.simplify(root**2 + c_ * root + 1) == 0
    assert [term.formula for term in regimes.terms] == ["x_underdamped", "x_critical",
                                                        "x_overdamped"]
    assert regimes.result == (answer.value,)
    assert [branch for branch, _ in answer.value.args] == [t.value[0] for t in regimes.terms]
