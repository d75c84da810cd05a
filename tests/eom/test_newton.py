"""Newton-Euler's equations: built from the same small pieces as Kane's (the projected
momentum rates are the negated generalized inertia forces), so that both give one form."""

from __future__ import annotations

import pytest

import dynsym
from dynsym.eom import derive_eom

from ..models import DOUBLE_PENDULUM, SYMMETRIC_TOP


@pytest.mark.parametrize("text", [DOUBLE_PENDULUM, SYMMETRIC_TOP],
                         ids=["double_pendulum", "symmetric_top"])
def test_newton_euler_has_kane_s_form_entry_for_entry(text):
    model = dynsym.parse(text)
    newton, kane = derive_eom(model, "newton"), derive_eom(model, "kane")
    assert newton.method == "newton"
    assert list(newton.mass_matrix) == list(kane.mass_matrix)
    assert list(newton.forcing) == list(kane.forcing)
