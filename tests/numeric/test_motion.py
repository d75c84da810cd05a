"""What is read off a motion: the balance's report shares one integration of the power."""

import math
import random

import pytest

from dynsym.numeric import motion


def _shaken(samples: int) -> tuple:
    """A power balance sampled too coarsely for a fast term: h and P over signed values."""
    draw = random.Random(7)
    a, w = draw.uniform(-2, 2), draw.uniform(20, 40)
    t = [10 * i / (samples - 1) for i in range(samples)]
    power = [a * math.cos(w * x) - 0.3 * x for x in t]
    h = [1.5 + a * math.sin(w * x) / w - 0.15 * x * x for x in t]
    return t, {"energy": h, "kinetic_energy": [abs(v) for v in h], "power": power}


@pytest.mark.parametrize("samples", [5, 6, 101, 1001])
def test_the_report_is_the_error_and_the_quadrature_read_apart(samples, monkeypatch):
    t, outputs = _shaken(samples)
    expected = (motion.balance_error(t, outputs), motion.quadrature_error(t, outputs))
    calls = []
    real = motion.work_done
    monkeypatch.setattr(motion, "work_done", lambda *a: calls.append(len(a[0])) or real(*a))
    assert motion.balance_report("power", t, outputs) == expected
    assert calls == [samples, len(t[::2])]        # every sample once, every other once


def test_a_balance_that_checks_nothing_reports_nothing():
    t, outputs = _shaken(11)
    assert motion.balance_report("none", t, outputs) == (None, None)
    assert motion.balance_report("", t, outputs) == (None, None)
    error, quadrature = motion.balance_report("energy", t, outputs)
    assert error == motion.balance_error(t, outputs) and quadrature is None
