"""The compiled pieces of a constrained model, checked against finite differences of the
pieces themselves and against the unconstrained equations of motion."""

from __future__ import annotations

import numpy as np
import pytest

from dynsym.errors import ModelError
from dynsym.eom.system import ConstrainedSystem

from .linear_models import CARTESIAN_PENDULUM, parse, problem


@pytest.fixture(scope="module")
def disc():
    model = problem("rolling_disc.dyn")
    return model, ConstrainedSystem.of(model)


def _parameters(model, system, **override):
    given = {str(k): float(v) for k, v in model.given_values.items()}
    given.update(override)
    return np.array([given[str(p)] for p in system.parameters])


def _state(n, seed):
    rng = np.random.default_rng(seed)
    return rng.normal(size=n), rng.normal(size=n), rng.normal(size=n)


def test_shapes(disc):
    model, system = disc
    assert system.shape == (5, 0, 2)                  # 5 speeds, no holonomic, 2 rolling
    pieces = system.evaluate(*_state(5, 0), np.zeros(2), _parameters(model, system, v=1))
    assert pieces["E_q"].shape == (5, 5) and pieces["A"].shape == (2, 5)
    assert pieces["H_lambda"].shape == (5, 5) and pieces["g"].shape == (0, 1)


@pytest.mark.parametrize("name, of, wrt", [("E_q", "E", 0), ("E_u", "E", 1),
                                           ("E_a", "E", 2), ("B_q", "velocity", 0)])
def test_jacobians_are_derivatives(disc, name, of, wrt):
    """Each Jacobian equals the central difference of its piece."""
    model, system = disc
    params = _parameters(model, system, v=1)
    base = list(_state(5, 1))
    lam = np.zeros(2)

    def piece(point):
        p = system.evaluate(*point, lam, params)
        return p["E"][:, 0] if of == "E" else p["A"] @ point[1] + p["b"][:, 0]
    jac = system.evaluate(*base, lam, params)[name]
    step = 1e-6
    for j in range(5):
        plus = [x.copy() for x in base]
        minus = [x.copy() for x in base]
        plus[wrt][j] += step
        minus[wrt][j] -= step
        column = (piece(plus) - piece(minus)) / (2 * step)
        assert np.allclose(jac[:, j], column, atol=1e-6)


def test_constraint_force_stiffness(disc):
    """H_lambda = d(A^T lambda)/dq, by central differences."""
    model, system = disc
    params = _parameters(model, system, v=1)
    q, u, a = _state(5, 2)
    lam = np.array([0.7, -1.3])
    h = system.evaluate(q, u, a, lam, params)["H_lambda"]
    for j in range(5):
        dq = np.zeros(5)
        dq[j] = 1e-6
        forward = system.evaluate(q + dq, u, a, lam, params)["A"].T @ lam
        backward = system.evaluate(q - dq, u, a, lam, params)["A"].T @ lam
        assert np.allclose(h[:, j], (forward - backward) / 2e-6, atol=1e-6)


def test_holonomic_pieces():
    """g = x^2 + y^2 - l^2 and G = (2x, 2y); its velocity form is G u."""
    model = parse(CARTESIAN_PENDULUM)
    system = ConstrainedSystem.of(model)
    assert system.shape == (2, 1, 1)
    q, u = np.array([0.3, -0.5]), np.array([0.2, 0.1])
    pieces = system.evaluate(q, u, np.zeros(2), np.zeros(1), _parameters(model, system))
    assert pieces["g"][0, 0] == pytest.approx(0.3**2 + 0.5**2 - 0.49)
    assert np.allclose(pieces["G"], [[0.6, -1.0]])
    assert np.allclose(pieces["A"], pieces["G"]) and pieces["b"][0, 0] == 0
    assert pieces["rest"][0, 0] == pytest.approx(2 * (0.2**2 + 0.1**2))   # d/dt(G) u
    assert np.allclose(pieces["E_a"], 2 * np.eye(2))                       # m I


def test_unconstrained_residual_is_kane():
    """E = M a - f of the pendulum: m a + m g N.y (gravity is the only force)."""
    model = parse(CARTESIAN_PENDULUM)
    system = ConstrainedSystem.of(model)
    a = np.array([0.5, -0.25])
    pieces = system.evaluate(np.array([0.3, -0.6]), np.zeros(2), a, np.zeros(1),
                             _parameters(model, system))
    assert np.allclose(pieces["E"][:, 0], 2 * a + [0, 2 * 9.81])


def test_sympy_algebra_fallback():
    """A function symengine does not differentiate exactly (abs) makes the system compile
    from sympy; the numbers are the same."""
    text = CARTESIAN_PENDULUM.replace("gravity -g*N.y", "force P: -m*g*N.y - 0.1*abs(x)*N.x")
    model = parse(text)
    system = ConstrainedSystem.of(model)
    assert not system.state.fast
    pieces = system.evaluate(np.array([0.3, -0.6]), np.zeros(2), np.zeros(2), np.zeros(1),
                             _parameters(model, system))
    assert np.allclose(pieces["E"][:, 0], [0.03, 2 * 9.81])
    assert np.allclose(pieces["E_q"][0], [0.1, 0])


def test_prescribed_functions_are_refused():
    from dynsym.errors import ModelError
    text = CARTESIAN_PENDULUM.replace("coordinates x, y", "coordinates x, y\nfunctions F")
    text = text.replace("gravity -g*N.y", "gravity -g*N.y\nforce P: F*N.x")
    with pytest.raises(ModelError, match="prescribed functions of time"):
        ConstrainedSystem.of(parse(text))


def test_a_model_without_coordinates_is_refused():
    """A kinematics-only file (a path given in t) has no state: an error, not symengine's
    ShapeError."""
    model = parse("""
constants R
frame N
point O
point P = O + R*cos(t)*N.x + R*sin(t)*N.y
""")
    with pytest.raises(ModelError, match="no coordinates"):
        ConstrainedSystem.of(model)
