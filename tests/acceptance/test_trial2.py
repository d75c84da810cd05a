"""A second round of problems written as a user would (``tests/acceptance/trial2/``),
none from the catalogue nor the first round, each checked against an independent value:
sympy.physics.mechanics' Kane equations of the same model at random signed states, closed
forms and eigenvalues worked by hand.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import (Particle, Point, ReferenceFrame, RigidBody,
                                     dynamicsymbols, inertia)

import dynsym
from dynsym.model.symbols import derivative, t

from .mechanics import kane, ours
from .trials import Trial

TRIAL = Trial(Path(__file__).with_name("trial2"))
_derived, _agree = TRIAL.derived, TRIAL.agree


def _printed(name: str, label: str) -> tuple[str, sp.Expr]:
    """The text report's line for the find or solved unknown ``label`` of a trial file,
    and that line read back: a find's as the checker reads an answer (its value at the
    result's instant), a solved unknown's by sympify."""
    from dynsym.check.evaluation import given
    from dynsym.check.reading import read
    from dynsym.check.reference import reference
    from dynsym.output.formats import FORMATS
    model, results = _derived(name)
    out = FORMATS["text"](results)
    found = re.search(rf"^\[\d+\] {re.escape(label)} = .*\n    = (.*)$", out, re.M) \
        or re.search(rf"^    {re.escape(label)} = (.*?)(   \(≈.*)?$", out, re.M)
    shown = found.group(1)
    ref = reference(model, results)
    if label not in {t.name for t in ref.targets}:          # a solved unknown
        return shown, sp.sympify(shown.replace("^", "**"))
    (back,) = given(read(shown), ref[label], ref.model)
    return shown, back


def test_swinging_atwood_machine_agrees_with_sympy_mechanics():
    r, theta = dynamicsymbols("r theta")
    M, m, g, L, d = sp.symbols("M m g L d")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [theta, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    P, Q = O.locatenew("P", -r * A.y), O.locatenew("Q", d * N.x - (L - r) * N.y)
    P.set_vel(N, P.pos_from(O).dt(N)), Q.set_vel(N, Q.pos_from(O).dt(N))
    loads = [(P, -m * g * N.y), (Q, -M * g * N.y)]
    _agree("swinging_atwood", kane([r, theta], [Particle("p", P, m), Particle("q", Q, M)],
                                   loads, N))


def test_foucault_pendulum_agrees_with_sympy_mechanics():
    a, b = dynamicsymbols("a b")
    Omega, lat, Re, l, m, g = sp.symbols("Omega lat Re l m g")
    N = ReferenceFrame("N")
    E = N.orientnew("E", "Axis", [Omega * t, N.z])
    L = E.orientnew("L", "Axis", [sp.pi / 2 - lat, E.y])
    A = L.orientnew("A", "Axis", [a, L.x])
    B = A.orientnew("B", "Axis", [b, A.y])
    O = Point("O")
    O.set_vel(N, 0)
    P = O.locatenew("P", Re * L.z + l * L.z - l * B.z)
    P.set_vel(N, P.pos_from(O).dt(N))
    _agree("foucault", kane([a, b], [Particle("p", P, m)], [(P, -m * g * L.z)], N),
           signed_constants={"Omega", "lat"})


def _linear(name: str, instant: str, **given):
    """The linear model at the instant, the named constants given."""
    from dynsym.eom.reduction import linear_model
    model, _ = _derived(name)
    values = {**dict(model.instant(instant).values),
              **{model.constant(k).symbol: v for k, v in given.items()}}
    return linear_model(model, values)


def _printed_equations(name: str) -> list[str]:
    """The text report's equations of motion of a trial file, each checked: read back as
    the checker reads an answer, it equals the same row derived without simplification,
    at random signed states."""
    from dynsym.output.formats import FORMATS

    from ..output import printed
    model, results = _derived(name)
    rows = [equation for _, equation in printed.text_rows(FORMATS["text"](results))]
    raw = dynsym.derive(model, simplify=False).eom.rows()
    states = printed.states(model)
    for i, row in enumerate(printed.read_back(model, results, rows)):
        assert printed.agree(row, raw[i], states), f"eom_{i + 1}"
    return rows


def test_common_factors_of_a_sum_in_an_equation_as_derived_come_out():
    """The Foucault pendulum's eom_2, kept as derived (its collected form is longer),
    held ``(Omega*Re*cos(lat) + Omega*l*cos(lat))``: every sum's common factors come out."""
    eom_2 = _printed_equations("foucault")[1]
    assert "Omega*Re*cos(lat)" not in eom_2 and "Omega^2*(Re + l)" in eom_2, eom_2


def test_foucault_pendulum_splits_its_frequency_by_twice_the_vertical_rate():
    """About the plumb line (Re = 0: no centrifugal offset), by hand:
    a'' = (Omega^2 - g/l) a + 2 W b', b'' = (W^2 - g/l) b - 2 W a', W = Omega sin(lat)."""
    Omega, lat, l, g = -0.7, 0.8, 1.3, 9.81
    w = Omega * np.sin(lat)
    by_hand = np.array([[0, 0, 1, 0], [0, 0, 0, 1],
                        [Omega**2 - g / l, 0, 0, 2 * w], [0, w**2 - g / l, -2 * w, 0]])
    linear = _linear("foucault", "down", Omega=Omega, lat=lat, l=l, m=2.0)
    assert linear.states == ("a", "b", "a'", "b'")
    np.testing.assert_allclose(linear.matrix, by_hand, atol=1e-12)
    assert linear.unbalanced == 0


@pytest.mark.parametrize("instant, s, first, second", [
    ("about_x", 0.0, 1, 2), ("about_z", 0.0, 0, 1), ("about_z", 1.5, 0, 1),
    ("about_z", -4.0, 0, 1)])
def test_gyrostat_spin_stability_by_hand(instant, s, first, second):
    """Euler's equations with the rotor's momentum J s along B.z and the moments
    A = (I1 + K, I2 + K, I3 + J): the two transverse rates obey
    A_i w_i' = h_i w_j, so lambda^2 = h_1 h_2/(A_1 A_2)."""
    W, J = 2.0, 0.5
    A = np.array([3 + 0.25, 2 + 0.25, 1 + J])
    if instant == "about_x":
        h = ((A[2] - A[0]) * W, (A[0] - A[1]) * W)
    else:
        h = (-J * s + (A[1] - A[2]) * W, J * s + (A[2] - A[0]) * W)
    square = h[0] * h[1] / (A[first] * A[second])
    eigen = _linear("gyrostat", instant, W=W, s=s).essential().eigenvalues()
    for root in np.sqrt(complex(square)) * np.array([1, -1]):
        assert np.abs(eigen - root).min() < 1e-9, (eigen, root)


def test_intermediate_axis_is_unstable():
    eigen = _linear("gyrostat", "about_y", W=2.0, s=0.0).essential().eigenvalues()
    A1, A2, A3 = 3.25, 2.25, 1.5
    assert eigen.real.max() == pytest.approx(2.0 * np.sqrt((A1 - A2) * (A2 - A3) / (A1 * A3)))


def test_two_link_arm_input_matrix_is_the_inverse_mass_matrix_times_the_torques():
    """Q1 = T1 - T2, Q2 = T2 (T2 acts on link 2 and back on link 1): B's lower half is
    M^-1 [[1, -1], [0, 1]], M the mass matrix at the hanging position."""
    m1, m2, l1, l2 = 2.0, 1.0, 1.0, 0.5
    linear = _linear("two_link_arm", "down", m1=m1, m2=m2, l1=l1, l2=l2)
    mass = np.array([[l1**2 * (m1 / 3 + m2), l1 * l2 * m2 / 2],
                     [l1 * l2 * m2 / 2, l2**2 * m2 / 3]])
    assert linear.inputs == ("T1", "T2")
    np.testing.assert_allclose(linear.B[2:], np.linalg.solve(mass, [[1, -1], [0, 1]]))
    np.testing.assert_allclose(linear.B[:2], 0)


def test_bar_striking_a_peg_by_hand():
    """Impulse J at the peg, e the restitution of the struck point's normal velocity:
    J = (1 + e) v/(1/m + d^2/I), I = m a^2/3."""
    from .answers import equal
    _, results = _derived("bar_on_peg")
    m, a, d, v, e = sp.symbols("m a d v e")
    inertia = m * a**2 / 3
    impulse = (1 + e) * v / (1 / m + d**2 / inertia)
    assert equal(results["w"].value, d * impulse / inertia)
    assert equal(results["vG"].value, -v + impulse / m)
    assert equal(results["dT"].value, -(1 - e**2) * v**2 / (2 * (1 / m + d**2 / inertia)))


def test_coupled_pendulums_normal_mode_frequencies():
    from .answers import equal
    _, results = _derived("coupled_pendulums")
    m, l, k = sp.symbols("m l k")
    g = sp.Rational(981, 100)
    assert equal(results["p"].value, sp.sqrt(g / l))
    assert equal(results["p2"].value, sp.sqrt(g / l + 2 * k / m))


def test_torque_free_steady_precession_by_hand():
    """A psi' cos(th0) = C (psi' cos(th0) + n) at constant nutation: psi' =
    C n/((A - C) cos(th0)); the angular momentum's size is A |psi'|."""
    from .answers import equal
    _, results = _derived("torque_free_top")
    A, C, n, th0 = sp.symbols("A C n th0")
    ((_, rate),) = results.solutions[0].values
    assert equal(rate, C * n / ((A - C) * sp.cos(th0)))
    assert equal(results["H"].value, A * sp.Abs(C * n / ((A - C) * sp.cos(th0))))


def test_a_root_of_squares_prints_as_absolute_values():
    """H printed ``A*C*n*sqrt(1/((A - C)^2*cos(th0)^2))``: the root of a product's even
    powers of real factors is their absolute values' (A, C, n > 0 fix no other sign), and
    the printed line reads back to A |psi'|."""
    from .answers import equal
    shown, back = _printed("torque_free_top", "H")
    assert shown == "A*C*n/abs((A - C)*cos(th0))"
    A, C, n, th0 = sp.symbols("A C n th0")
    assert equal(back, A * sp.Abs(C * n / ((A - C) * sp.cos(th0))))


def test_pendulum_of_prescribed_length_by_hand():
    """d/dt(m l^2 theta') = -m g l sin(theta), l = l(t)."""
    from dynsym.model.symbols import derivative
    model, results = _derived("variable_length_pendulum")
    m, g = model.constant("m").symbol, model.constant("g").symbol
    theta, length = model.coordinates[0].function, model.functions[0].function
    (row,) = results.eom.rows()
    expected = (m * length**2 * derivative(theta, 2) + 2 * m * length * length.diff(t)
                * derivative(theta, 1) + m * g * length * sp.sin(theta))
    assert sp.expand(row - expected) == 0


def test_cylinder_rolling_on_a_sliding_wedge_by_hand():
    """With phi = s/r put in: (M + m) x'' + m cos(alpha) s'' = 0 and
    m cos(alpha) x'' + 3/2 m s'' = m g sin(alpha) (the cylinder's turn adds m s''/2)."""
    model, results = _derived("wedge_cylinder")
    rng = np.random.default_rng(3)
    for _ in range(3):
        m, M, r, alpha = rng.uniform(0.3, 2.0, 4)
        state = {c.function: rng.uniform(-2, 2) for c in model.coordinates}
        state.update({derivative(q, 1): rng.uniform(-2, 2) for q in list(state)})
        constants = {model.constant(k).symbol: v for k, v in
                     dict(m=m, M=M, r=r, alpha=alpha, g=9.81).items()}
        x_acc, s_acc, phi_acc = ours(results.eom, state, constants)[:3]
        by_hand = np.linalg.solve([[M + m, m * np.cos(alpha)], [m * np.cos(alpha), 1.5 * m]],
                                  [0, m * 9.81 * np.sin(alpha)])
        np.testing.assert_allclose([x_acc, s_acc], by_hand, rtol=1e-10)
        assert phi_acc == pytest.approx(s_acc / r)


def test_disc_rolling_in_a_circle_turns_steadily_at_the_solved_spin():
    """sympy.physics.mechanics' Kane equations of the same disc (x', y' dependent) at the
    steady state dynsym solved for: no acceleration of the lean, spin or yaw; in the
    small-lean limit the classical tan(phi) = (3/2) v^2/(g rho)."""
    phi, theta, psi, x, y = dynamicsymbols("phi theta psi x y")
    r, m, g = sp.symbols("r m g")
    N = ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [psi, N.z])
    B = A.orientnew("B", "Axis", [phi, A.x])
    D = B.orientnew("D", "Axis", [theta, B.y])
    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x + y * N.y)
    C.set_vel(N, C.pos_from(O).dt(N))
    G = C.locatenew("G", r * B.z)
    G.set_vel(N, G.pos_from(O).dt(N))
    contact = G.locatenew("K", -r * B.z)
    contact.v2pt_theory(G, N, D)
    disc = RigidBody("disc", G, D, m, (inertia(D, m * r**2 / 4, m * r**2 / 2, m * r**2 / 4), G))
    reference = kane([phi, theta, psi, x, y], [disc], [(G, -m * g * N.z)], N,
                     dependent=[x, y], constraints=[contact.vel(N).dot(N.x),
                                                    contact.vel(N).dot(N.y)])
    model, results = _derived("disc_in_a_circle")
    ((_, spin),) = results.solutions[0].values
    for lean, yaw in ((0.4, 2.0), (-0.3, -1.5), (0.2, -3.0)):
        values = {model.constant("ph0").symbol: lean, model.constant("W").symbol: yaw,
                  model.constant("r").symbol: 0.5}
        rate = float(spin.xreplace(values))
        state = {phi: lean, theta: 0.3, psi: -0.7, x: 0.1, y: 0.2, phi.diff(t): 0,
                 theta.diff(t): rate, psi.diff(t): yaw,
                 x.diff(t): 0.5 * np.cos(-0.7) * rate, y.diff(t): 0.5 * np.sin(-0.7) * rate}
        accelerations = reference(state, {r: 0.5, m: 1.3, g: 9.81})
        np.testing.assert_allclose(accelerations[:3], 0, atol=1e-9)
    small = {model.constant("ph0").symbol: 1e-4, model.constant("W").symbol: 0.05,
             model.constant("r").symbol: 0.5}
    speed = -0.5 * float(spin.xreplace(small))
    assert np.tan(1e-4) == pytest.approx(1.5 * speed * 0.05 / 9.81, rel=1e-3)


def test_a_wheel_with_an_off_centre_mass_built_in_python():
    """The Python API: a sympy.physics.mechanics System (a wheel of mass M rolling on a
    line, x = -R theta, a bob m at e from its centre) through dynsym.from_sympy; by hand,
    (3/2 M R^2 + m (R^2 + e^2 + 2 R e sin(theta))) theta'' + m R e cos(theta) theta'^2
    + m g e cos(theta) = 0, and the energy is conserved along the motion."""
    from sympy.physics.mechanics import System
    x, th = dynamicsymbols("x theta")
    M, m, R, e, g = sp.symbols("M m R e g", positive=True)
    N = ReferenceFrame("N")
    D = N.orientnew("D", "Axis", [th, N.z])
    O = Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x + R * N.y)
    C.set_vel(N, C.pos_from(O).dt(N))
    P = C.locatenew("P", e * D.x)
    P.v2pt_theory(C, N, D)
    system = System(N, O)
    system.add_coordinates(th)
    system.add_coordinates(x, independent=False)
    u = dynamicsymbols("u_theta u_x")
    system.add_speeds(u[0])
    system.add_speeds(u[1], independent=False)
    system.add_kdes(th.diff(t) - u[0], x.diff(t) - u[1])
    system.add_bodies(RigidBody("wheel", C, D, M, (inertia(D, 0, 0, M * R**2 / 2), C)),
                      Particle("bob", P, m))
    system.apply_uniform_gravity(-g * N.y)
    system.add_holonomic_constraints(x + R * th)
    model = dynsym.from_sympy(system)
    eom = dynsym.derive(model).eom
    numbers = {M: 2.0, m: 0.7, R: 0.4, e: 0.25, g: 9.81}
    named = {model.constant(str(k)).symbol: v for k, v in numbers.items()}
    for angle, rate in ((0.3, -1.1), (-2.0, 0.8)):
        theta_acc, x_acc = ours(eom, {th: angle, th.diff(t): rate, x: -0.4 * angle,
                                      x.diff(t): -0.4 * rate}, named)
        inertia_ = 1.5 * 2.0 * 0.4**2 + 0.7 * (0.4**2 + 0.25**2 + 2 * 0.4 * 0.25 * np.sin(angle))
        by_hand = -0.7 * 0.25 * np.cos(angle) * (0.4 * rate**2 + 9.81) / inertia_
        assert theta_acc == pytest.approx(by_hand, rel=1e-10)
        assert x_acc == pytest.approx(-0.4 * by_hand, rel=1e-10)
    run = model.simulate(3.0, {str(k): v for k, v in numbers.items()},
                         {"theta": 0.5, "x": -0.2, "theta'": 0.0, "x'": 0.0}, samples=31)
    assert run.energy_drift < 1e-6


@pytest.mark.parametrize("name, answer, correct", [
    ("eom_1", "l1^2*(m1/3 + m2)*q1'' + l1*l2*m2*cos(q1 - q2)/2*q2'' + l1*l2*m2*sin(q1 - q2)"
              "*q2'^2/2 + g*l1*(m1/2 + m2)*sin(q1) = T1 - T2", True),
    ("eom_1", "l1^2*(m1/3 + m2)*q1'' + l1*l2*m2*cos(q1 - q2)/2*q2'' + l1*l2*m2*sin(q1 - q2)"
              "*q2'^2/2 + g*l1*(m1/2 + m2)*sin(q1) = T1 + T2", False),   # the elbow's reaction
    ("M0", "[[l1^2*(m1/3 + m2), l1*l2*m2/2], [l1*l2*m2/2, l2^2*m2/3]]", True),
    ("M0", "[[l1^2*(m1/3 + m2), -l1*l2*m2/2], [-l1*l2*m2/2, l2^2*m2/3]]", False),
])
def test_the_arm_s_answers_are_checked(name, answer, correct):
    verdict = TRIAL.verdict("two_link_arm", name, answer)
    assert verdict.correct is correct, verdict.feedback


def test_chain_sliding_off_a_table_by_hand():
    from .answers import equal
    _, results = _derived("chain_off_table")
    x0, g, L = sp.symbols("x0 g L")
    assert equal(results["X"].value, x0 * sp.cosh(sp.sqrt(g / L) * t))


def test_the_four_bars_equations_have_no_fraction_inside_a_denominator():
    """The eliminated speeds left ``.../(c*cos(q3) - c*sin(q3)*cos(q2)/sin(q2))`` in the
    crank's row: a sum in a denominator that holds a fraction is written over its common
    denominator (``sin(q2)/(c*sin(q2 - q3))``); the printed rows read back equal to the
    unsimplified ones."""
    from dynsym.check.evaluation import given
    from dynsym.check.reading import read
    from dynsym.check.reference import reference
    rows = _printed_equations("four_bar")
    model, results = _derived("four_bar")
    ref = reference(model, results)
    for i, row in enumerate(rows, start=1):
        left, right = row.split(" = ", 1)
        for side in (left, right):
            (back,) = given(read(side), ref[f"eom_{i}"], ref.model)
            nested = [p for p in sp.preorder_traversal(back)
                      if p.is_Pow and p.exp.is_negative and isinstance(p.base, sp.Add)
                      and any(q.is_Pow and q.exp.is_negative for q in sp.preorder_traversal(p.base))]
            assert not nested, (i, nested[:1])


def test_a_function_of_decimals_prints_as_a_number():
    """The four-bar's holding torque printed 9.81*cos(0.513948941644)*cos(1.70034849394)/
    sin(1.186399552296): a function of a decimal is a number, to the digits of its
    argument (13 here), and the product of them one number, which reads back to the exact
    value within those digits."""
    shown, back = _printed("four_bar", "T")
    assert re.fullmatch(r"-1\.\d{12}", shown), shown
    _, results = _derived("four_bar")
    ((_, torque),) = results.solutions[0].values
    assert float(back) == pytest.approx(float(torque), rel=1e-12)


def test_four_bar_holding_torque_by_virtual_work():
    """At rest with the crank up (q1 = pi/2), T dq1 = dV: T = m g b cos(q2) dq2/dq1, and
    the loop gives dq2/dq1 = a cos(q3)/(b sin(q3 - q2)) there. The crank's row holds the
    dependent q2', q3', q2'', q3'', which the loop fixes (the result printed them, in a
    page of sines of decimals)."""
    _, results = _derived("four_bar")
    ((_, torque),) = results.solutions[0].values
    q2, q3 = 0.513948941644, 1.70034849394
    assert float(torque) == pytest.approx(9.81 * np.cos(q2) * np.cos(q3) / np.sin(q3 - q2),
                                          rel=1e-9)


def test_bead_on_a_spring_in_a_turning_tube_frequency_by_hand():
    """About r = k L0/(k - m Omega^2): m r'' = -(k - m Omega^2)(r - r0)."""
    from .answers import equal
    _, results = _derived("spring_in_tube")
    m, k, Omega = sp.symbols("m k Omega")
    assert equal(results["p"].value, sp.sqrt(k / m - Omega**2))
