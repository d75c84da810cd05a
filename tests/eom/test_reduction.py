"""The reduced state matrix: closed forms (a pendulum in Cartesian coordinates, a block
on a curved rail, the rolling disc), sympy's Linearizer on the same rolling disc, the
essential states, and the state_matrix / eigenvalues queries on constrained models."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom.reduction import LinearModel, essential_states, linear_model
from dynsym.errors import ModelError
from dynsym.model.symbols import derivative

from ..models import SHAKEN_SUPPORT
from .linear_models import CARTESIAN_PENDULUM, PROBLEMS, RAIL, constant, parse, problem


def _linear(model, instant, **extra):
    values = dict(model.instant(instant).values)
    values.update({constant(model, k): v for k, v in extra.items()})
    return linear_model(model, values)


def test_cartesian_pendulum():
    """w^2 = g/l: the tension's stiffness d(A^T lambda)/dq is what restores."""
    linear = _linear(parse(CARTESIAN_PENDULUM), "bottom")
    assert linear.states == ("x", "x'")
    assert np.allclose(linear.matrix, [[0, 1], [-9.81 / 0.7, 0]])


def test_rail_valley():
    """On y = h sin(k x) at the valley, w^2 = g h k^2 (the curvature times g)."""
    linear = _linear(parse(RAIL), "valley")
    assert linear.states == ("x", "x'")
    eigen = linear.eigenvalues()
    assert eigen.imag == pytest.approx([-math.sqrt(9.81 * 0.2 * 9), math.sqrt(9.81 * 0.2 * 9)])
    assert eigen.real == pytest.approx([0, 0], abs=1e-12)


@pytest.fixture(scope="module")
def disc():
    return problem("rolling_disc.dyn")


@pytest.mark.parametrize("v", [0.0, 0.5, 1.0, 2.0])
def test_rolling_disc_closed_form(disc, v):
    """Upright at spin rate W = v/r: lambda^2 (Id + m r^2) = m g r - (Ia + m r^2) Ia W^2/Id
    (lean against the gyroscopic and centripetal couples; yaw from the axial momentum),
    and a zero for the yaw rate's conserved momentum."""
    r, m, g = 0.5, 2.0, 9.81
    ia, id_ = m * r**2 / 2, m * r**2 / 4
    square = (m * g * r - (ia + m * r**2) * ia * (v / r)**2 / id_) / (id_ + m * r**2)
    eigen = _linear(disc, "upright", v=v).eigenvalues()
    moving = eigen[np.abs(eigen) > 1e-9]
    root = np.sqrt(complex(square))
    assert np.allclose(np.sort_complex(moving), np.sort_complex([-root, root]), atol=1e-9)


def test_rolling_disc_essential_states(disc):
    """Rolling, the yaw rate couples to the lean; at rest it does not."""
    assert _linear(disc, "upright", v=1).essential().states == ("phi", "phi'", "psi'")
    assert _linear(disc, "upright", v=0).essential().states == ("phi", "phi'")


@functools.cache
def _sympy_disc():
    """The same disc by sympy.physics.mechanics: its Kane equations, coordinates and
    speeds (lean, spin, yaw, then the contact's x', y', dependent) and the contact's x', y'
    from the others."""
    from sympy.physics.mechanics import (KanesMethod, Point, ReferenceFrame, RigidBody,
                                         dynamicsymbols, inertia)
    r, m, g = 0.5, 2.0, 9.81
    q = dynamicsymbols("q1:6")                   # lean, spin, yaw, x, y
    u = dynamicsymbols("u1:6")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [q[2], N.z])
    B = A.orientnew("B", "Axis", [q[0], A.x])
    D = B.orientnew("D", "Axis", [q[1], B.y])
    A.set_ang_vel(N, u[2] * N.z)
    B.set_ang_vel(A, u[0] * A.x)
    D.set_ang_vel(B, u[1] * B.y)
    C = Point("C")
    C.set_vel(N, u[3] * N.x + u[4] * N.y)
    G = C.locatenew("G", r * B.z)
    rates = {qi.diff(): ui for qi, ui in zip(q, u)}
    G.set_vel(N, C.vel(N) + (r * B.z).dt(N).subs(rates))
    contact = G.vel(N) + D.ang_vel_in(N).cross(-r * B.z)
    kane = KanesMethod(N, q, u[:3], kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)],
                       u_dependent=u[3:],
                       velocity_constraints=[contact.dot(N.x), contact.dot(N.y)])
    disc = RigidBody("disc", G, D, m, (inertia(D, m * r**2 / 4, m * r**2 / 2, m * r**2 / 4), G))
    kane.kanes_equations([disc], [(G, -m * g * N.z)])
    block, rest = sp.linear_eq_to_matrix([contact.dot(N.x), contact.dot(N.y)], u[3:])
    return kane, q, u, (block, rest)


def _sympy_state_matrix(kane, q, u, point: dict) -> np.ndarray:
    """sympy's Linearizer's state matrix at ``point`` (every q, u and u' given)."""
    return np.array(kane.linearize(A_and_B=True, op_point=point)[0].evalf(), dtype=float)


def test_rolling_disc_agrees_with_sympy_linearizer(disc):
    """Same states (q1..q5, u1..u3), same matrix."""
    ours = _linear(disc, "upright", v=1.5)
    assert ours.states == ("phi", "theta", "psi", "x", "y", "phi'", "theta'", "psi'")
    kane, q, u, _ = _sympy_disc()
    point = {qi: 0 for qi in q} | {ui: 0 for ui in u} | {u[1]: 1.5 / 0.5, u[3]: 1.5}
    point |= {ui.diff(): 0 for ui in u}
    assert np.allclose(ours.matrix, _sympy_state_matrix(kane, q, u, point), atol=1e-9)


def test_rolling_disc_in_a_steady_turn_agrees_with_sympy_linearizer(disc):
    """Leaning at 0.3 and spinning at 8, the yaw rate that holds the lean (sympy's
    equations): the contact's axes turn with the heading, and so do the dependent
    accelerations and the constraint forces. The state matrix was off by 2.7 (spurious
    real eigenvalues +-0.26) and the turn refused as 'changes along the reference
    motion'; now it is sympy's, eigenvalues +-11.64j."""
    from scipy.optimize import brentq
    from sympy.physics.mechanics import msubs
    kane, q, u, (block, rest) = _sympy_disc()
    lean, spin = 0.3, 8.0
    mass, forcing = (sp.lambdify([q, u], msubs(matrix, {ui.diff(): 0 for ui in u}))
                     for matrix in (kane.mass_matrix_full, kane.forcing_full))
    block, rest = (sp.lambdify([q, u[:3]], m) for m in (block, rest))
    coordinates = [lean, 0, 0, 0, 0]

    def state(yaw):
        """The speeds and the speeds' rates at the yaw rate ``yaw``."""
        given = [0, spin, yaw]
        speeds = given + list(np.linalg.solve(np.array(block(coordinates, given), dtype=float),
                                              np.ravel(rest(coordinates, given))))
        rates = np.linalg.solve(np.array(mass(coordinates, speeds), dtype=float),
                                np.ravel(forcing(coordinates, speeds)))
        return speeds, rates[5:]
    yaw = brentq(lambda w: state(w)[1][0], -5, -0.05)
    speeds, accelerations = state(yaw)
    point = dict(zip(q, coordinates)) | dict(zip(u, speeds)) | {
        ui.diff(): a for ui, a in zip(u, accelerations)}
    values = dict(disc.instant("upright").values)
    values |= {disc.time_function("phi"): lean, constant(disc, "v"): 1,
               derivative(disc.time_function("theta"), 1): spin,
               derivative(disc.time_function("psi"), 1): yaw}
    ours = linear_model(disc, values)
    assert ours.point.steady_residual < 1e-9
    assert np.allclose(ours.matrix, _sympy_state_matrix(kane, q, u, point), atol=1e-9)
    moving = ours.eigenvalues()[np.abs(ours.eigenvalues()) > 1e-9]
    assert np.abs(moving.real).max() < 1e-9


def test_essential_states_drop_only_unused_states():
    a = np.array([[0.0, 1.0, 0.0], [-2.0, 0.0, 0.0], [3.0, 0.0, 0.0]])   # x3 unused
    assert essential_states([a]) == [0, 1]
    kept = LinearModel(a, ("x1", "x2", "x3"), None).essential()
    assert kept.states == ("x1", "x2")
    assert np.allclose(np.sort_complex(kept.eigenvalues()), [-1j * 2**0.5, 1j * 2**0.5])
    chain = np.array([[0.0, 0.0], [1.0, 0.0]])           # x2 unused, then x1 too
    assert essential_states([chain]) == []


QUERIES = CARTESIAN_PENDULUM + """
find A = state_matrix(bottom)
find lambda = eigenvalues(bottom)
"""


def test_queries_on_a_constrained_model():
    results = dynsym.derive(dynsym.parse(QUERIES), simplify=False)
    matrix = sp.Matrix(results["A"].matrix)
    assert matrix.shape == (2, 2) and float(matrix[1, 0]) == pytest.approx(-9.81 / 0.7)
    values = [complex(row[0]) for row in results["lambda"].matrix]
    assert sorted(v.imag for v in values) == pytest.approx([-(9.81 / 0.7)**0.5,
                                                            (9.81 / 0.7)**0.5])


def test_second_order_matrices_of_a_constrained_model_are_refused():
    from dynsym.errors import ModelError
    with pytest.raises(ModelError, match="state_matrix and eigenvalues"):
        dynsym.derive(dynsym.parse(CARTESIAN_PENDULUM + "find mass_matrix(bottom)\n"))


def test_undefined_direction_is_reported():
    """A spring whose ends meet at the operating point has no direction."""
    from dynsym.errors import ModelError
    text = RAIL + "spring P, O: 1, 0.5\ninstant start: x = 0, x' = 0\n"
    with pytest.raises(ModelError, match="not defined at the operating point"):
        _linear(parse(text), "start")


def test_massless_freedom_is_reported_at_the_instant():
    """(the error had no place: dynsym eigenvalues printed it without file and line)"""
    from dynsym.errors import ModelError
    model = parse(RAIL.replace("particle P, mass m", "particle P, mass 0"))
    at = model.instant("valley")
    with pytest.raises(ModelError, match="singular") as info:
        linear_model(model, dict(at.values), at=at.span)
    assert info.value.diagnostics[0].span == at.span


def _disc_with_speeds(frame_line, instant_rates):
    text = (PROBLEMS / "rolling_disc.dyn").read_text()
    text = text.replace("frame D = rotate(B, y, theta) origin G", frame_line)
    return parse(text.replace("phi' = 0, psi' = 0, theta' = v/r", instant_rates))


def test_declared_speed_gives_the_same_eigenvalues(disc):
    """The spin speed w = angvel(D, N) . B.y instead of theta': the same motion, the
    same eigenvalues (the kinematic equation theta' = w - psi' sin(phi) enters)."""
    model = _disc_with_speeds("frame D = rotate(B, y, theta) origin G speeds w",
                              "phi' = 0, psi' = 0, w = v/r")
    for v in (1.0, 2.0):
        ours = _linear(model, "upright", v=v)
        assert "w" in ours.states
        assert np.allclose(ours.eigenvalues(), _linear(disc, "upright", v=v).eigenvalues(),
                           atol=1e-9)


def test_speeds_in_spinning_axes_are_refused():
    """Speeds along the spinning disc's own axes make the linear model change with the
    spin angle: no steady motion in those variables."""
    from dynsym.errors import ModelError
    model = _disc_with_speeds("frame D = euler(N, zxy, psi, phi, theta) origin G speeds "
                              "w1, w2, w3", "w1 = 0, w3 = 0, w2 = v/r")
    with pytest.raises(ModelError, match="changes along the reference motion") as info:
        _linear(model, "upright", v=1.0)
    assert "theta" in str(info.value)


def test_a_linearization_that_holds_time_is_refused_at_the_instant(tmp_path, capsys):
    """A pendulum on a support driven by a*cos(w*t): nothing moves at the instant, the
    equations hold t, and the error says so at the instant's line (it named a spinning
    wheel's axes and an empty list of moving coordinates)."""
    from dynsym.cli import main

    path = tmp_path / "kapitza.dyn"
    path.write_text(SHAKEN_SUPPORT, encoding="utf-8")
    assert main(["eigenvalues", str(path), "up", "--set", "m=1", "--set", "l=1"]) == 2
    err = capsys.readouterr().err
    assert f"{path}:11:9: error: the linearization changes with time" in err
    assert "Floquet" in err and "()" not in err


def test_a_model_without_coordinates_is_refused_at_its_instant():
    model = dynsym.parse("constants R\nframe N\npoint O\npoint P = O + R*cos(t)*N.x\n"
                         "instant I: t = 1\n")
    with pytest.raises(ModelError, match="no coordinates") as caught:
        linear_model(model, {}, at=model.instants[0].span)
    assert caught.value.diagnostics[0].span.line == 5
