"""The compiled Dormand-Prince 5(4) stepper's accuracy on the harmonic oscillator
``x'' = -x`` (``x = cos t``): its observed order with a fixed step, its error against the
tolerance with adaptive steps, and its acceptance of a step exactly when the embedded error
estimate is within the tolerance (checked against the published tableau, written out here).
"""

from __future__ import annotations

import math
from fractions import Fraction as F

import numpy as np
import pytest

import dynsym
from dynsym.numeric.integration import Settings, integrate
from dynsym.numeric.rhs import make_rhs

OSCILLATOR = dynsym.parse("constants k\ncoordinates x\nframe N\npoint O\n"
                          "point P = O + x*N.x\nparticle P, mass 1\npotential k*x^2/2")

# Dormand & Prince (1980), the tableau of Hairer, Norsett & Wanner, Table II.5.2.
A = [[], [F(1, 5)], [F(3, 40), F(9, 40)], [F(44, 45), F(-56, 15), F(32, 9)],
     [F(19372, 6561), F(-25360, 2187), F(64448, 6561), F(-212, 729)],
     [F(9017, 3168), F(-355, 33), F(46732, 5247), F(49, 176), F(-5103, 18656)],
     [F(35, 384), 0, F(500, 1113), F(125, 192), F(-2187, 6784), F(11, 84)]]
B5 = A[6] + [0]
B4 = [F(5179, 57600), 0, F(7571, 16695), F(393, 640), F(-92097, 339200), F(187, 2100),
      F(1, 40)]


@pytest.fixture(scope="module")
def oscillator():
    f = make_rhs(OSCILLATOR, backend="c")
    return f, f.parameter_vector({"k": 1.0})


def _exact(t) -> np.ndarray:
    return np.array([np.cos(t), -np.sin(t)]).T


def _one_step(h: float):
    """The 5th-order solution and the embedded error estimate of one step of ``h`` from
    ``(1, 0)``, by the tableau."""
    y, stages = np.array([1.0, 0.0]), []
    for row in A:
        stage = y + h * sum((float(a) * k for a, k in zip(row, stages)), np.zeros(2))
        stages.append(np.array([stage[1], -stage[0]]))
    y_new = y + h * sum(float(b) * k for b, k in zip(B5, stages))
    error = h * sum(float(b5 - b4) * k for b5, b4, k in zip(B5, B4, stages))
    return y_new, error


def test_the_fixed_step_method_is_of_order_five(oscillator):
    """Every step accepted (huge tolerances), the step pinned at h: the error at t = 2
    falls by 2^5 per halving of h."""
    f, p = oscillator
    errors = []
    for n in (40, 80, 160):
        h = 2.0 / n
        run = integrate(f, [1.0, 0.0], p, [0.0, 2.0], "dopri5",
                        Settings(rtol=1e6, atol=1e6, first_step=h, max_step=h))
        assert run.success and n <= run.steps <= n + 1
        errors.append(np.linalg.norm(run.y[-1] - _exact(2.0)))
    orders = [math.log2(a / b) for a, b in zip(errors, errors[1:])]
    assert all(4.8 < order < 5.2 for order in orders), orders


@pytest.mark.parametrize("rtol", [1e-4, 1e-6, 1e-8, 1e-10])
def test_the_error_follows_the_tolerance(oscillator, rtol):
    """Over three periods the largest error is a small multiple of the tolerance (it
    measured 7.8 to 11.3 times rtol), and so shrinks in proportion to it."""
    f, p = oscillator
    times = np.linspace(0.0, 20.0, 201)
    run = integrate(f, [1.0, 0.0], p, times, "dopri5", Settings(rtol=rtol, atol=rtol))
    error = np.max(np.abs(run.y - _exact(times)))
    assert run.success and 1.0 * rtol < error < 20.0 * rtol, error / rtol


def test_a_step_is_taken_exactly_as_the_tableau_gives_it(oscillator):
    f, p = oscillator
    h = 0.3
    y_new, _ = _one_step(h)
    run = integrate(f, [1.0, 0.0], p, [0.0, h], "dopri5",
                    Settings(rtol=1e6, atol=1e6, first_step=h, max_step=h))
    np.testing.assert_allclose(run.y[-1], y_new, rtol=0, atol=1e-15)


@pytest.mark.parametrize("norm, rejected", [(0.5, False), (0.95, False), (1.05, True),
                                            (2.0, True), (3.9, True)])
def test_a_step_is_accepted_only_when_its_error_estimate_is_within_tolerance(
        oscillator, norm, rejected):
    """One step of h = 0.3, with atol set so that the estimate's RMS norm is ``norm``:
    kept when below 1, otherwise rejected and retried smaller (each try costs 6
    evaluations after the first)."""
    f, p = oscillator
    h = 0.3
    _, error = _one_step(h)
    atol = math.sqrt(np.mean(error ** 2)) / norm
    run = integrate(f, [1.0, 0.0], p, [0.0, h], "dopri5",
                    Settings(rtol=0.0, atol=atol, first_step=h, max_step=h))
    tries = (run.nfev - 1) // 6
    assert run.success and (tries > run.steps) == rejected, (tries, run.steps)
    assert rejected or run.steps == 1
