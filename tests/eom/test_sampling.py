"""changes_with: a cancelling form does not depend on its entry; a value that is not a
finite number, or cannot be evaluated, counts as a change."""

from __future__ import annotations

import numpy as np

from dynsym.eom.sampling import changes_with


def _draw(rng):
    return rng.uniform(-2, 2, 2)


def test_a_cancelling_form_does_not_change():
    assert not changes_with(lambda x: np.array([np.sin(x[0])**2 + np.cos(x[0])**2]), _draw, 0)
    assert changes_with(lambda x: np.array([x[0] * 1e-6]), _draw, 0)


def test_what_cannot_be_evaluated_is_a_change():
    def symbolic(x):
        raise TypeError("a symbol is left")
    assert changes_with(symbolic, _draw, 0)
    assert changes_with(lambda x: np.array([np.inf]), _draw, 1)
