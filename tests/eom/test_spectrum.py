"""Zero eigenvalues exactly 0: a free coordinate's defective double zero (numerically a
``+-sqrt(eps)`` split) printed as 0 in text, JSON and LaTeX; small genuine eigenvalues
kept."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import dynsym
from dynsym.eom.spectrum import eigenvalues, zero_kernel
from dynsym.output.formats import FORMATS

JORDAN = np.array([[0.0, 1, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, -4, 0]])


def _multiplicity(matrix):
    kernel, k = zero_kernel(matrix)
    return kernel.shape[1], k


def _similar(matrix, seed):
    t = np.random.default_rng(seed).uniform(-1, 1, matrix.shape)
    return t @ matrix @ np.linalg.inv(t)


@pytest.mark.parametrize("seed", range(5))
def test_a_defective_double_zero_is_zero(seed):
    a = _similar(JORDAN, seed)
    assert np.abs(np.linalg.eigvals(a)).min() > 1e-9           # numpy splits it
    assert _multiplicity(a) == (2, 2)
    roots = eigenvalues(a)
    assert sorted(np.abs(roots))[:2] == [0, 0]
    assert sorted(np.abs(roots))[2:] == pytest.approx([2, 2])


def test_a_small_genuine_eigenvalue_is_kept():
    """Beside a free coordinate (a defective double zero), a spring of stiffness ``1e-9``
    under a damping of 1: its slow root ``-1e-9`` stays."""
    a = np.zeros((4, 4))
    a[0, 1], a[2, 3], a[3, 2], a[3, 3] = 1, 1, -1e-9, -1
    q, _ = np.linalg.qr(np.random.default_rng(1).uniform(-1, 1, (4, 4)))
    b = q @ a @ q.T
    assert sorted(np.abs(np.linalg.eigvals(b)))[2] > 2e-9      # the zeros split by 3e-9
    roots = sorted(eigenvalues(b), key=abs)
    assert _multiplicity(b) == (2, 2)
    assert roots[:2] == [0, 0]
    assert roots[2] == pytest.approx(-1e-9, rel=1e-4)
    assert roots[3] == pytest.approx(-1, rel=1e-9)


@pytest.fixture(scope="module")
def coin():
    path = Path(__file__).parents[1] / "acceptance" / "trial5" / "coin_turn.dyn"
    return dynsym.derive(dynsym.load(str(path)))


@pytest.mark.parametrize("fmt", ["text", "json", "latex"])
def test_the_rolling_coin_s_zeros_print_as_zero(coin, fmt):
    """trial5's coin in a steady turn: eight roots, six of them 0 (its heading, spin and
    contact point are free; its yaw's zero was a +-8.0e-9j pair)."""
    roots = [complex(e) for (e,) in coin["lam"].matrix]
    assert sum(z == 0 for z in roots) == 6
    shown = FORMATS[fmt](coin)
    assert "e-9" not in shown and "e-09" not in shown and "10^{-9}" not in shown
    assert "11.6390431" in shown                # (10 significant digits)
