"""A disc written with rim(): the textbook contact vector without absolute values, and
equations of motion equal to the textbook file's, that can start upright."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.model.symbols import freeze

ROOT = Path(__file__).parents[2]
TEXTBOOK = (ROOT / "problems" / "rolling_disc.dyn").read_text()

# The same disc, its centre placed from the contact with rim() and the coordinates in
# another order (so that the last speeds, the spin and yaw rates, are not the ones the
# rolling constraints are best solved for).
RIM = """
constants r = 0.5, m = 2, g = 9.81
coordinates x, y, phi, theta, psi
frame N
frame A = rotate(N, z, psi)
frame B = rotate(A, x, phi)
point O
point C = O + x*N.x + y*N.y
point G = C - rim(B.y, N.z, r)
frame D = rotate(B, y, theta) origin G
body disc: frame D, center G, mass m, inertia disc(r, y)
gravity -g*N.z
rolls disc on N at C
initial x = 0, y = 0, phi = 0, theta = 0, psi = 0, phi' = 0, theta' = 8, psi' = 0, x' = 4, y' = 0
"""


@pytest.fixture(scope="module")
def rim():
    return dynsym.parse(RIM)


def test_rim_is_the_textbook_contact_vector_without_abs(rim):
    """Before: r*cos(phi)/Abs(cos(phi)) along B.z."""
    k = rim.kinematics
    assert k.express(k.pos("G", "C"), "B") == (0, 0, sp.Symbol("r", real=True))
    assert not rim.constraints[0].residual.has(sp.Abs)


def _accelerations(model, values: dict) -> dict:
    """The solved accelerations ``{name'': value}`` at a state given by names."""
    eom = derive_eom(model, "kane")
    frozen, back = freeze(sp.Matrix.hstack(sp.Matrix(eom.mass_matrix), sp.Matrix(eom.forcing)))
    numbers = {s: values[s.name] for s in frozen.free_symbols}
    system = np.array(frozen.xreplace(numbers).evalf().tolist(), dtype=float)
    solution = np.linalg.solve(system[:, :-1], system[:, -1])
    return {str(q.func): a for q, a in zip(eom.coordinates, solution)}


def test_rim_disc_equations_equal_the_textbook_at_random_signed_states(rim):
    textbook = dynsym.parse(TEXTBOOK)
    rng = np.random.default_rng(3)
    for _ in range(3):
        values = {name: rng.uniform(-1.4, 1.4) for name in ("x", "y", "phi", "theta", "psi")}
        values.update({name + "'": rng.uniform(-2, 2) for name in ("phi", "theta", "psi")})
        values.update(r=0.5, m=2.0, g=9.81)
        # the contact's rates from the no-slip rows: x' = r cos(psi) theta', y' likewise
        values["x'"] = 0.5 * np.cos(values["psi"]) * values["theta'"]
        values["y'"] = 0.5 * np.sin(values["psi"]) * values["theta'"]
        mine, theirs = _accelerations(rim, values), _accelerations(textbook, values)
        assert mine.keys() == theirs.keys()
        for name in mine:
            assert mine[name] == pytest.approx(theirs[name], rel=1e-9, abs=1e-9)


def test_rim_disc_equations_have_no_trigonometric_denominators(rim):
    """The dependent speeds are x', y' (a constant block), not the spin and yaw rates
    (before: 1/cos(psi) and tan(theta) terms, and no motion from upright)."""
    eom = derive_eom(rim, "kane")
    for expr in list(eom.mass_matrix) + list(eom.forcing):
        denominators = sp.fraction(sp.together(expr))[1]
        assert not denominators.free_symbols - {sp.Symbol("r", real=True)}


def test_rim_disc_simulates_from_upright(rim):
    """Before: 'the state is no longer finite; 0 steps' (Abs brought sign and impulses)."""
    run = rim.simulate(0.2, backend="lambdify", method="RK45", samples=11)
    assert run.success and np.isfinite(run.y).all()
    assert run["phi"][-1] == pytest.approx(0, abs=1e-6)       # upright and rolling stays
