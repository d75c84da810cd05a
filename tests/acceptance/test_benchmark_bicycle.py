"""The Whipple bicycle of Meijaard, Papadopoulos, Ruina and Schwab (2007): the published
eigenvalues of the benchmark (their Table 2 and section 6) to 1e-6, from
problems/benchmark_bicycle.dyn derived, constrained and linearized by dynsym."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import dynsym
from dynsym.eom.reduction import linear_model
from dynsym.linear.sweep import ParameterStudy
from dynsym.eom.system import ConstrainedSystem

FILE = Path(__file__).resolve().parents[2] / "problems" / "benchmark_bicycle.dyn"


@pytest.fixture(scope="module")
def bicycle():
    model = dynsym.load(FILE)
    speed = next(c.symbol for c in model.constants if c.name == "v")
    return model, speed, ConstrainedSystem.of(model), dict(model.instant("upright").values)


def _eigenvalues(bicycle, v):
    model, speed, system, values = bicycle
    linear = linear_model(model, {**values, speed: v}, system).essential()
    assert linear.states == ("phi", "delta", "phi'", "delta'")
    return linear.eigenvalues()


def test_eigenvalues_at_5_m_per_s(bicycle):
    """(Issue 8 quotes the castering root as -14.0783970; the paper's Table 2 has
    -14.07838969279822.)"""
    castering, weave_low, weave_high, capsize = _eigenvalues(bicycle, 5.0)
    assert abs(castering - (-14.0783897)) < 1e-6
    assert abs(capsize - (-0.322866429)) < 1e-6
    assert abs(weave_low - (-0.775341882 - 4.46486771j)) < 1e-6
    assert abs(weave_high - (-0.775341882 + 4.46486771j)) < 1e-6


def test_eigenvalues_at_rest(bicycle):
    """Two pairs of real roots: the inverted pendulum of the whole bicycle and of the
    front assembly."""
    eigen = _eigenvalues(bicycle, 0.0)
    assert np.abs(eigen.imag).max() < 1e-12
    assert eigen.real == pytest.approx([-5.53094, -3.13164, 3.13164, 5.53094], abs=1e-5)


#: The paper's Table 2 to 14 digits: v -> (castering, capsize, weave real, weave imaginary).
TABLE_2 = {1: (-7.11008014637442, -3.13423125066578, 3.52696170990070, 0.80774027519962),
           5: (-14.07838969279822, -0.32286642900409, -0.77534188219585, 4.46486771378823),
           10: (-24.62459635017404, 0.16105338653172, -3.72016840437287, 10.90681139476287)}


@pytest.mark.parametrize("v", sorted(TABLE_2))
def test_table_2_to_1e_9(bicycle, v):
    """The nonlinear model linearized reproduces the paper's linear model to rounding."""
    castering, capsize, weave_real, weave_imaginary = TABLE_2[v]
    eigen = _eigenvalues(bicycle, float(v))
    expected = [castering, capsize, weave_real + 1j * weave_imaginary,
                weave_real - 1j * weave_imaginary]
    for value in expected:
        assert np.abs(eigen - value).min() < 1e-9


def test_weave_and_capsize_speeds(bicycle):
    """Self-stable between the weave speed (a complex pair crosses) and the capsize
    speed (a real root crosses), found by root finding."""
    model, speed, _, values = bicycle
    study = ParameterStudy(model, values, speed)
    result = study.sweep(np.linspace(0, 10, 21))
    weave, capsize = result.crossings
    assert abs(weave.value - 4.292382) < 1e-6 and weave.oscillatory and weave.stabilizing
    assert abs(capsize.value - 6.024262) < 1e-6
    assert not capsize.oscillatory and not capsize.stabilizing
    assert result.stable_ranges() == [(weave.value, capsize.value)]
    assert result.statuses[10] == "stable"                       # v = 5


def test_weave_starts_to_oscillate(bicycle):
    """The weave's two real roots meet and become a complex pair at v_d = 0.684 m/s (the
    paper's section 6): all four roots real just below, one pair complex just above."""
    model, speed, _, values = bicycle
    (meeting,) = ParameterStudy(model, values, speed).sweep(np.linspace(0, 10, 21)) \
        .critical_damping
    assert abs(meeting.value - 0.684) < 5e-4
    assert (meeting.pairs_below, meeting.pairs_above) == (0, 1)
    (point,) = meeting.at               # the weave grows there: nothing calls it damped
    assert point > 0 and "a growing mode on the edge of oscillating" in meeting.text("v")
    assert np.abs(_eigenvalues(bicycle, meeting.value - 1e-6).imag).max() == 0
    assert np.count_nonzero(_eigenvalues(bicycle, meeting.value + 1e-6).imag > 0) == 1
