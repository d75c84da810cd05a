"""What a simulation checks along the motion: T + V for autonomous conservative models,
the Jacobi integral for a hoop turned at a set rate, a power balance for damped and driven
ones and for constraints that do work — decided from the model, checked against closed
forms at the simulated states."""

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import dynsym
from dynsym.cli import EXIT_OK, main
from dynsym.numeric import simulate
from dynsym.numeric.motion import balance_error

from ..models import ROLLING_OFF_A_CIRCLE, oscillator

#: A bead on a circular hoop of radius a turned about the vertical N.z at the set rate w.
HOOP = """\
constants m = 0.5, g = 9.81, a = 0.8, w = 5
coordinates theta
frame N
frame B = rotate(N, z, w*t)
frame A = rotate(B, y, theta)
point O
point P = O - a*A.z
particle P, mass m
gravity -g*N.z
initial theta = 0.3, theta' = 0
"""

#: A damped spring-mass driven by a harmonic force.
DRIVEN = oscillator("m = 2, k = 3, c = 0.4, F0 = 1.5",
                    "force P: F0*cos(2*t)*N.x\ninitial x = 0.2, x' = -1\n")

#: The hoop turned at the rate w by a constraint on its angle phi (a coordinate): the
#: constraint's torque does work, T + V changes.
DRIVEN_HOOP = """\
constants m = 0.5, g = 9.81, a = 0.8, w = 5
coordinates theta, phi
frame N
frame B = rotate(N, z, phi)
frame A = rotate(B, y, theta)
point O
point P = O - a*A.z
particle P, mass m
gravity -g*N.z
constraint phi = w*t
initial theta = 0.3, theta' = 0, phi = 0
"""

#: A damped pendulum whose support S is moved along N.x by a constraint on its abscissa.
SHAKEN = """\
constants m = 1.2, g = 9.81, l = 0.6, A0 = 0.1, W = 4, c = 0.3
coordinates x, theta
frame N
frame P = rotate(N, z, theta)
point O
point S = O + x*N.x
point B = S - l*P.y
particle B, mass m
gravity -g*N.y
torque P: -c*theta'*N.z
constraint x = A0*sin(W*t)
initial theta = 0.4, theta' = 0
"""

#: The hoop driven by a prescribed, varying rate: nothing is conserved.
SPUN_UP = HOOP.replace("rotate(N, z, w*t)", "rotate(N, z, w*t^2/2)")


#: Example 2.5: a mass on a spring and a damper in a slot of axes B known by their
#: prescribed angular velocity omega(t) B.z (``spin``: direction cosines C_B_ij unknown).
SLOT = Path(__file__).resolve().parents[2] / "problems" / "ch2" / \
    "ex2_05_mass_on_spring_in_rotating_viscous_slot.dyn"


def run(text, t_end=5.0):
    return simulate(dynsym.parse(text), t_end, rtol=1e-10, atol=1e-10)


def test_the_hoop_conserves_its_jacobi_integral_not_its_energy():
    tr = run(HOOP)
    theta, rate = tr["theta"], tr["theta'"]
    m, g, a, w = 0.5, 9.81, 0.8, 5.0
    h = m * a ** 2 / 2 * (rate ** 2 - w ** 2 * np.sin(theta) ** 2) - m * g * a * np.cos(theta)
    assert np.allclose(tr["jacobi_integral"], h, rtol=1e-12, atol=1e-12)
    assert tr.balance == "jacobi" and not tr.conservative
    assert tr.balance_error < 1e-8 and tr.energy_drift > 0.1


def test_forces_at_a_rolling_contact_do_no_work_and_t_plus_v_is_conserved():
    """The contact's normal force and friction push the disc's point that rolls: their
    power, Nf and Ff times the slip, vanishes on every motion the rolling admits (it was
    checked at states that slip, and the balance was one of power with them in it)."""
    tr = simulate(dynsym.parse(ROLLING_OFF_A_CIRCLE), 1.0, {"Nf": 2.0, "Ff": -1.0},
                  backend="lambdify", samples=101)
    assert tr.balance == "energy" and tr.conservative and tr.energy_drift < 1e-7


def test_a_damped_driven_oscillator_checks_its_power_balance():
    tr = run(DRIVEN)
    v = tr["x'"]
    power = -0.4 * v ** 2 + 1.5 * np.cos(2 * tr.t) * v         # damper and force on v
    assert np.allclose(tr["power"], power, rtol=1e-12, atol=1e-12)
    assert tr.balance == "power" and tr.balance_error < 1e-8 and tr.energy_drift > 0.1


def test_a_varying_drive_balances_h_with_the_explicit_time():
    tr = run(SPUN_UP)
    theta, time = tr["theta"], tr.t
    m, a, w = 0.5, 0.8, 5.0
    # L = m a^2 (theta'^2 + (w t)^2 sin^2 theta)/2 + m g a cos theta: dh/dt = -dL/dt
    assert np.allclose(tr["power"], -m * a ** 2 * w ** 2 * time * np.sin(theta) ** 2,
                       rtol=1e-12, atol=1e-12)
    assert tr.balance == "power-h" and tr.balance_error < 1e-7


@pytest.mark.parametrize("method, backend", [("kane", "c"), ("lagrange", "lambdify")])
def test_a_constraint_that_drives_the_hoop_has_its_power_in_the_balance(method, backend):
    """T + V changes by the work of the constraint phi = w t: its torque m a^2 d/dt(sin^2
    theta phi') = 2 m a^2 w sin(theta) cos(theta) theta' turns the hoop at w, so
    P = 2 m a^2 w^2 sin(theta) cos(theta) theta' (the bead's motion is the hoop's turned
    by its frame). Without P the residual is T + V's change (1.7 of its scale)."""
    tr = simulate(dynsym.parse(DRIVEN_HOOP + f"eom {method}\n"), 5.0, backend=backend,
                  rtol=1e-10, atol=1e-10)
    theta, rate = tr["theta"], tr["theta'"]
    m, a, w = 0.5, 0.8, 5.0
    power = 2 * m * a ** 2 * w ** 2 * np.sin(theta) * np.cos(theta) * rate
    assert np.allclose(tr["power"], power, rtol=1e-8, atol=1e-8)
    assert np.allclose(theta, run(HOOP)["theta"], atol=1e-7)
    assert tr.balance == "power" and tr.balance_error < 1e-6      # Simpson's on 1001 samples
    unpowered = {k: v for k, v in tr.outputs.items() if k != "power"}
    assert balance_error(tr.t, unpowered) > 0.1 and tr.energy_drift > 0.1


def test_a_shaken_support_adds_its_power_to_the_dampers():
    """The support's force along N.x is the bob's m x_B'' (its only mass), x_B = x +
    l sin(theta), so P = m x_B'' x' - c theta'^2 with x = A0 sin(W t) and theta'' from
    m l^2 theta'' + m l x'' cos(theta) + m g l sin(theta) = -c theta'. With the damper's
    power alone the residual is large."""
    tr = run(SHAKEN)
    theta, rate, time = tr["theta"], tr["theta'"], tr.t
    m, g, l, A0, W, c = 1.2, 9.81, 0.6, 0.1, 4.0, 0.3
    x_rate, x_acc = A0 * W * np.cos(W * time), -A0 * W ** 2 * np.sin(W * time)
    theta_acc = (-g * np.sin(theta) - x_acc * np.cos(theta)) / l - c * rate / (m * l ** 2)
    support = m * (x_acc + l * (theta_acc * np.cos(theta) - rate ** 2 * np.sin(theta)))
    assert np.allclose(tr["power"], support * x_rate - c * rate ** 2, rtol=1e-8, atol=1e-8)
    assert tr.balance == "power" and tr.balance_error < 1e-7
    damper_only = {**tr.outputs, "power": -c * rate ** 2}
    assert balance_error(time, damper_only) > 0.1


@pytest.mark.parametrize("text, line, bound", [
    (HOOP, "Jacobi integral drift (relative): ", 1e-8),
    (DRIVEN, "power balance residual (relative): ", 1e-8),
    (DRIVEN_HOOP, "power balance residual (relative): ", 1e-6),
])
def test_the_summary_names_the_quantity(text, line, bound, tmp_path, capsys):
    path = tmp_path / "model.dyn"
    path.write_text(text, encoding="utf-8")
    assert main(["simulate", str(path), "--t-end", "5", "--rtol", "1e-10",
                 "--atol", "1e-10"]) == EXIT_OK
    report = capsys.readouterr().out
    found = [row for row in report.splitlines() if row.startswith(line)]
    assert len(found) == 1 and "energy drift" not in report
    assert float(found[0][len(line):].split()[0]) < bound


@pytest.mark.parametrize("omega, rate, spin_up", [
    (1 + sp.sin(2 * sp.Symbol("t")), lambda t: 1 + np.sin(2 * t), lambda t: 2 * np.cos(2 * t)),
    (1.5, lambda t: 1.5 + 0 * t, lambda t: 0 * t),     # a float (was a RecursionError)
])
def test_a_slot_spun_at_a_prescribed_rate_balances_its_power(omega, rate, spin_up):
    """Before: NameError C_B_21, the dampers' power written in N's basis held B's direction
    cosines (sum C_B_2j^2 = 1 unseen). The motion is checked against scipy on
    m y'' + c y' + (k - m w^2) y = -m a w' (the notes' (d)), the power against
    dh/dt = -c y'^2 - dL/dt with L = m (w^2 y^2 + (y' + w a)^2)/2 - k y^2/2."""
    m, a, k, c = 1.3, 0.7, 2.0, 0.3
    tr = simulate(dynsym.load(SLOT), 4.0, {"m": m, "a": a, "k": k, "c": c, "Nx": 0.5},
                  {"y": -0.2, "y'": 0.4}, functions={"omega": omega}, backend="lambdify",
                  rtol=1e-10, atol=1e-10, samples=401)
    w, dw = rate(tr.t), spin_up(tr.t)
    exact = solve_ivp(lambda t, s: [s[1], -(c * s[1] + (k - m * rate(t) ** 2) * s[0]
                                           + m * a * spin_up(t)) / m],
                      (0, 4.0), [-0.2, 0.4], t_eval=tr.t, rtol=1e-12, atol=1e-12)
    assert np.allclose(tr["y"], exact.y[0], atol=1e-8)
    y, v = tr["y"], tr["y'"]
    power = -c * v ** 2 - m * (w * dw * y ** 2 + (v + w * a) * dw * a)
    assert np.allclose(tr["power"], power, rtol=1e-12, atol=1e-12)
    assert tr.balance == "power-h" and tr.balance_error < 1e-7


X, Y = sp.symbols("x y", real=True)


def test_the_moduli_are_symengines_and_the_cmath_fallbacks_alike(monkeypatch):
    """Signed points, square roots of negative numbers, |.| and floats: symengine's
    evaluation and the cmath one it falls back to give the same moduli."""
    from dynsym.numeric import balance

    exprs = [sp.sqrt(X - 3) * sp.Abs(Y), sp.cos(X) * Y ** 2 - sp.Float(0.5) * X, X / Y]
    points = np.random.default_rng(3).uniform(-2, 2, (5, 2))
    fast = [balance._moduli([X, Y], exprs)(list(p)) for p in points]

    def missing(*args, **kwargs):
        raise RuntimeError("Not Implemented")
    monkeypatch.setattr(balance.se, "Lambdify", missing)
    slow = [balance._moduli([X, Y], exprs)(list(p)) for p in points]
    np.testing.assert_allclose(fast, slow, rtol=1e-13)
    assert min(row[0] for row in fast) > 0          # sqrt(x - 3) is imaginary here


def test_functions_symengine_lacks_fall_back_to_cmath():
    from dynsym.numeric.balance import _vanishes

    assert _vanishes([sp.sign(X) * X - sp.Abs(X)], [X, Y])
    assert not _vanishes([sp.Heaviside(X) * X - X], [X, Y])            # x < 0 differs
