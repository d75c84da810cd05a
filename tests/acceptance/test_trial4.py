"""A fourth round of problems written as a user would (``tests/acceptance/trial4/``), none
from the catalogue nor the earlier rounds, on the commands the earlier rounds touched
least: generated simulators, a URDF arm against Pinocchio, ``sweep``, units, ``eigenvalues
--sweep``, an impact with restitution and work, ``--explain`` and the checker's verdicts.
Each is checked against an independent value: sympy.physics.mechanics' Kane equations at
random signed states, Pinocchio, closed forms worked by hand.
"""

from __future__ import annotations

import csv
import io
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
import sympy as sp
from sympy.physics.mechanics import Particle, Point, ReferenceFrame, dynamicsymbols

import dynsym
from dynsym.model.symbols import t

from ..robots import pinocchio_model, states
from .answers import equal
from .mechanics import kane
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial4"))


def test_gondola_on_a_turning_wheel_agrees_with_sympy_mechanics():
    """The hook on the rim at R (cos(Omega t), sin(Omega t)): explicit time."""
    phi = dynamicsymbols("phi")
    R, b, Omega, m, g = sp.symbols("R b Omega m g")
    N = ReferenceFrame("N")
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", R * (sp.cos(Omega * t) * N.x + sp.sin(Omega * t) * N.y)
                    + b * (sp.sin(phi) * N.x - sp.cos(phi) * N.y))
    P.set_vel(N, P.pos_from(O).dt(N))
    TRIAL.agree("ferris_gondola", kane([phi], [Particle("p", P, m)], [(P, -m * g * N.y)], N),
                signed_constants={"Omega", "g"})


def test_gondola_five_terms_add_up_to_the_acceleration():
    """``find a = acc(P, N) via W from H``: the labelled terms sum to the result, which is
    the second derivative of P's position."""
    model, results = TRIAL.derived("ferris_gondola")
    phi = model.coordinates[0].function
    R, b, Omega = (model.constant(n).symbol for n in ("R", "b", "Omega"))
    x = R * sp.cos(Omega * t) + b * sp.sin(phi)
    y = R * sp.sin(Omega * t) - b * sp.cos(phi)
    a = results["a"]
    assert all(equal(c, e) for c, e in zip(a.components, (x.diff(t, 2), y.diff(t, 2), 0)))
    total = [sum(term.components[i] for term in a.terms) for i in range(3)]
    assert all(equal(c, e) for c, e in zip(total, a.components))


def test_cart_with_a_pendulum_on_a_spring_simulator_follows_simulate(tmp_path):
    """``dynsym code --lang python`` with g left as the simulator's argument, run with
    g = 9.81 to 3 s, against ``dynsym simulate --set g=9.81`` at the same times (the
    docs' 1e-8; RK45 against the compiled Dormand-Prince, both to rtol 1e-8)."""
    from dynsym.cli import main
    path = TRIAL.path("cart_pendulum_spring")
    source, reference = tmp_path / "sim.py", tmp_path / "reference.csv"
    assert main(["code", str(path), "--lang", "python", "--t-end", "3", "--samples", "31",
                 "-o", str(source)]) == 0
    assert main(["simulate", str(path), "--set", "g=9.81", "--t-end", "3", "--samples",
                 "31", "-o", str(reference), "--no-progress"]) == 0
    run = subprocess.run([sys.executable, "-I", str(source), "9.81"], capture_output=True,
                         text=True, timeout=120, check=True)
    ours = np.loadtxt(io.StringIO(run.stdout), delimiter=",", skiprows=1)
    expected = np.loadtxt(reference, delimiter=",", skiprows=1)
    assert ours.shape == (31, 5)
    np.testing.assert_allclose(ours, expected, rtol=1e-6, atol=1e-7)


def test_carts_collide_as_momentum_and_restitution_say():
    """v1 = (m1 u1 + m2 u2 - e m2 (u1 - u2))/(m1 + m2), v2 likewise with +e m1; the
    energy lost (1 - e^2) m1 m2 (u1 - u2)^2/(2 (m1 + m2)); the spring's work k d^2/2."""
    model, results = TRIAL.derived("carts_collide")
    m1, m2, e, u1, u2, k, d = (model.constant(n).symbol
                               for n in ("m1", "m2", "e", "u1", "u2", "k", "d"))
    p = m1 * u1 + m2 * u2
    assert equal(results["v1"].value, (p - e * m2 * (u1 - u2)) / (m1 + m2))
    assert equal(results["v2"].value, (p + e * m1 * (u1 - u2)) / (m1 + m2))
    assert equal(results["lost"].value,
                 (1 - e**2) * m1 * m2 * (u1 - u2)**2 / (2 * (m1 + m2)))
    assert equal(results["Wk"].value, k * d**2 / 2)
    assert equal(results["W"].value, k * d**2 / 2)


@pytest.mark.parametrize("answer, correct", [
    ("(1 - e^2)*m1*m2*(u1 - u2)^2/(2*(m1 + m2))", True),
    ("m1*m2*(u1 - u2)^2/(2*(m1 + m2)) - e^2*m1*m2*(u2 - u1)^2/(2*(m1 + m2))", True),
    ("(e^2 - 1)*m1*m2*(u1 - u2)^2/(2*(m1 + m2))", False),          # the sign
    ("(1 - e)*m1*m2*(u1 - u2)^2/(2*(m1 + m2))", False)])           # e, not e^2
def test_the_checker_on_the_energy_lost(answer, correct):
    assert TRIAL.verdict("carts_collide", "lost", answer).correct is correct


@pytest.mark.parametrize("K", [3.0, 5.0, 8.0])
def test_inverted_rod_on_a_torsion_spring_eigenvalues_by_hand(K):
    """(m l^2/3) s^2 + c s + K - m g l/2 = 0 about the top."""
    from dynsym.eom.reduction import linear_model
    model, _ = TRIAL.derived("inverted_rod_torsion_spring")
    values = {**dict(model.instant("up").values), model.constant("K").symbol: K}
    found = np.sort_complex(linear_model(model, values).eigenvalues())
    m, l, g, c = 1.2, 0.9, 9.81, 0.05
    expected = np.sort_complex(np.roots([m * l**2 / 3, c, K - m * g * l / 2]))
    np.testing.assert_allclose(found, expected, atol=1e-9)


def test_us_cart_pendulum_frequencies_by_hand():
    """In ft, slug, s: k = 3 lbf/in = 36 lbf/ft; w^2 the generalized eigenvalues of
    K = diag(k, m g l) and M = [[M + m, m l], [m l, m l^2]]."""
    _, results = TRIAL.derived("us_pendulum_cart")
    M, m, l, k, g = 2.0, 0.5, 3.0, 36.0, 32.174
    w2 = scipy.linalg.eigh(np.diag([k, m * g * l]),
                           np.array([[M + m, m * l], [m * l, m * l**2]]), eigvals_only=True)
    found = np.array([float(row[0]) for row in results["w"].matrix])
    np.testing.assert_allclose(np.sort(found), np.sqrt(np.sort(w2)), rtol=1e-12)
    assert results["w"].unit == "1/s" and results["v"].unit == "ft/s"


def test_a_damped_oscillator_sweep_follows_the_closed_form(tmp_path):
    """x(4) of m x'' + c x' + k x = 0 from x = 0.2 at rest, and the first zero of x' at
    half the damped period, for a grid of k and c."""
    from dynsym.cli import main
    out = tmp_path / "sweep.csv"
    assert main(["sweep", str(TRIAL.path("damped_oscillator")), "--set", "k=10:40:2",
                 "--set", "c=0.5:3:2", "--t-end", "4", "--record", "x", "--record-when",
                 "x'", "-o", str(out), "--jobs", "1", "--no-progress"]) == 0
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 4 and {r["status"] for r in rows} == {"ok"}
    for row in rows:
        k, c, m = float(row["k"]), float(row["c"]), 1.5
        s, wd = c / (2 * m), np.sqrt(k / m - (c / (2 * m))**2)
        x = np.exp(-4 * s) * 0.2 * (np.cos(4 * wd) + s / wd * np.sin(4 * wd))
        assert abs(float(row["x final"]) - x) < 1e-6
        assert abs(float(row["x' first"]) - np.pi / wd) < 1e-5


def test_arm_with_a_slide_has_pinocchios_mass_matrix_and_bias(tmp_path):
    """The URDF (inertials turned by rpy, products of inertia, a prismatic joint, damping)
    converted to DSL and derived by Kane's method: M and f against Pinocchio's crba and
    rnea at random signed states (f = -h - the shoulder's damping)."""
    data = TRIAL.folder.joinpath("arm_with_slide.urdf").read_bytes()
    pm, pd = pinocchio_model(data)
    import pinocchio as pin
    model = dynsym.load(TRIAL.folder / "arm_with_slide.urdf")
    eom = dynsym.derive(model).eom
    q = [c.function for c in model.coordinates]
    given = dict(model.given_values)
    M, f = eom.mass_matrix.subs(given), eom.forcing.subs(given)
    for qq, vv, _ in states(3, count=5):
        state = {**{a.diff(t): b for a, b in zip(q, vv)}, **dict(zip(q, qq))}
        mass = np.array(M.subs(state), dtype=float)
        forcing = np.array(f.subs(state), dtype=float).ravel()
        crba = pin.crba(pm, pd, qq)
        np.testing.assert_allclose(mass, np.triu(crba) + np.triu(crba, 1).T, atol=1e-12)
        bias = pin.rnea(pm, pd, qq, vv, np.zeros(3)) + [0.1 * vv[0], 0, 0]
        np.testing.assert_allclose(forcing, -bias, atol=1e-12)
