"""Linearization about an operating point: the matrices M0, C0, K0, R0, natural
frequencies, the state matrix and its eigenvalues (stability), and linearize() of an
expression."""

from __future__ import annotations

import json
import math
import random
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom.linearize import (eigenvalues, linear_matrices, linearize, natural_frequencies,
                                  operating_point, state_matrix)
from dynsym.eom.state import State
from dynsym.errors import ModelError
from dynsym.expr.roots import PolynomialRoot
from dynsym.model.symbols import coordinate, derivative, freeze

from ..kinetics.helpers import same
from ..models import chain, oscillator, pendulum

D = derivative
x, theta = coordinate("x"), coordinate("theta")
m, k, c, g, l, L = (sp.Symbol(n, positive=True) for n in ("m", "k", "c", "g", "l", "L"))


def _at(model, name="rest"):
    return dict(model.instant(name).values)


#: wall - k - m - k - m - k - wall: the frequencies sqrt(k/m) and sqrt(3k/m).
THREE_SPRINGS = """
constants m > 0, k > 0, L > 0
coordinates x1, x2
frame N
point O
point W = O + L*N.x
point P1 = O + x1*N.x
point P2 = O + x2*N.x
particle P1, mass m
particle P2, mass m
spring P1, O: k
spring P2, P1: k
spring W, P2: k
instant rest: x1 = L/3, x2 = 2*L/3
"""

#: wall - k - m - k - m (free end): w^2 = (3 -+ sqrt(5))/2 k/m.
TWO_SPRINGS = """
constants m > 0, k > 0
coordinates x1, x2
frame N
point O
point P1 = O + x1*N.x
point P2 = O + x2*N.x
particle P1, mass m
particle P2, mass m
spring P1, O: k
spring P2, P1: k
instant rest: x1 = 0, x2 = 0
"""


def test_linear_matrices_of_a_spring_mass_chain():
    model = dynsym.parse(THREE_SPRINGS)
    M0, C0, K0, R0 = linear_matrices(model, _at(model))
    assert M0 == sp.diag(m, m)
    assert C0 == sp.zeros(2)
    assert K0 == sp.Matrix([[2 * k, -k], [-k, 2 * k]])
    assert R0 == sp.zeros(2, 1)                            # an equilibrium


def test_natural_frequencies_of_a_chain_between_walls():
    model = dynsym.parse(THREE_SPRINGS)
    w1, w2 = natural_frequencies(model, _at(model))
    assert same(w1, sp.sqrt(k / m)) and same(w2, sp.sqrt(3 * k / m))


def test_natural_frequencies_of_a_chain_with_a_free_end():
    model = dynsym.parse(TWO_SPRINGS)
    found = natural_frequencies(model, _at(model))
    expected = [sp.sqrt((3 - sp.sqrt(5)) / 2 * k / m), sp.sqrt((3 + sp.sqrt(5)) / 2 * k / m)]
    assert len(found) == 2
    assert all(same(a, b) for a, b in zip(found, expected))


#: A bob on a spring swinging in a plane, g = 9.81 given.
SWINGING_SPRING = Path(__file__).parents[1] / "acceptance" / "trial9b" / "swinging_spring.dyn"


def test_natural_frequencies_keep_a_decimal_given_by_name_for_the_find():
    """trial9b: the swinging spring's swing printed as 3*sqrt(109*k/(100*L0*k + 981*m))
    (g = 9.81 put in before the root was simplified); as eigenvalues do, g stays a name
    until the find puts it in."""
    model = dynsym.load(SWINGING_SPRING)
    swing, bounce = natural_frequencies(model, _at(model, "hanging"))
    g = next(c.symbol for c in model.constants if c.name == "g")
    assert g in swing.free_symbols and g not in bounce.free_symbols
    from dynsym.output.formats import FORMATS
    text = FORMATS["text"](dynsym.derive(model))
    assert "981" not in text and "L0*k + 9.81*m" in text


def _wall_chain(n: int, massless: int | None = None) -> str:
    """n masses (m = 2, one of them massless if asked) in a row between walls, springs
    (k = 3) between neighbours and to the walls (L = n + 1 apart)."""
    lines = ["constants m = 2, k = 3", "coordinates " + ", ".join(f"x{i}" for i in
                                                                     range(1, n + 1)),
             "frame N", "point O", f"point W = O + {n + 1}*N.x"]
    for i in range(1, n + 1):
        lines.append(f"point P{i} = O + x{i}*N.x")
        if i != massless:
            lines.append(f"particle P{i}, mass m")
    lines += ["spring O, P1: k"] + [f"spring P{i}, P{i + 1}: k" for i in range(1, n)]
    lines += [f"spring P{n}, W: k",
              "instant rest: " + ", ".join(f"x{i} = {i}" for i in range(1, n + 1))]
    return "\n".join(lines)


def test_many_numeric_frequencies_are_found_as_decimals_by_a_generalized_eigensolver():
    """Six equal masses between walls: w_j = 2 sqrt(k/m) sin(j pi/14). From
    NUMERIC_PENCIL coordinates on, numeric matrices give decimals (they printed as
    sqrt(1.67044319291304), and the determinant took a minute at 20); a massless point
    only removes an infinite root (five frequencies of the chain of five springs' masses
    with the third massless)."""
    from dynsym.eom.linearize import NUMERIC_PENCIL
    n = max(6, NUMERIC_PENCIL)
    model = dynsym.parse(_wall_chain(n))
    found = natural_frequencies(model, _at(model))
    expected = [2 * (3 / 2) ** 0.5 * math.sin(j * math.pi / (2 * (n + 1)))
                for j in range(1, n + 1)]
    assert all(isinstance(w, sp.Float) for w in found)
    assert [float(w) for w in found] == pytest.approx(expected, rel=1e-12)
    model = dynsym.parse(_wall_chain(n, massless=3))
    fewer = natural_frequencies(model, _at(model))
    M0, _, K0, _ = linear_matrices(model, _at(model))
    lam = sp.Symbol("lam")
    exact = sorted(float(sp.sqrt(r)) for r in sp.Poly((K0 - lam * M0).det(), lam).nroots())
    assert len(fewer) == n - 1 and [float(w) for w in fewer] == pytest.approx(exact, rel=1e-10)


def test_numeric_eigenvalues_are_ordered_by_their_parts_as_shown():
    """An undamped chain's eigenvalues are +-i w_j; their real parts are a solver's
    rounding (1e-16 of either sign), which ordered them -5.4i, -3.4i, 3.4i, 5.4i, -12.5i:
    they are ordered as shown, the real parts zero, by the imaginary parts."""
    n = 6
    model = dynsym.parse(_wall_chain(n))
    found = eigenvalues(model, _at(model))
    w = [2 * (3 / 2) ** 0.5 * math.sin(j * math.pi / (2 * (n + 1))) for j in range(1, n + 1)]
    assert all(sp.re(e) == 0 for e in found)
    assert [float(sp.im(e)) for e in found] == pytest.approx(
        sorted([-x for x in w] + w), rel=1e-10)


#: trial6's two blocks, a soft spring to the wall and a stiff one with a dashpot between.
STIFF_CHAIN = (Path(__file__).parents[1] / "acceptance" / "trial6" / "stiff_chain.dyn") \
    .read_text() + "find lam = eigenvalues(rest)\n"


def test_eigenvalues_without_a_readable_closed_form_are_the_characteristic_roots():
    """trial6/stiff_chain.dyn's eigenvalues in symbols are a quartic's roots: Ferrari's
    formula printed 40,000 characters. They are the roots of det(s I - A) = 0 (times its
    denominator), equal to numpy's eigenvalues of A at random constants; printed as the
    polynomial once, said so; the JSON's entries PolynomialRoot(p, s, i)."""
    from dynsym.eom.linearize import characteristic_polynomial, state_matrix
    from dynsym.expr.roots import shared_polynomial
    from dynsym.output.formats import FORMATS

    model = dynsym.parse(STIFF_CHAIN)
    found = eigenvalues(model, _at(model, "rest"))
    polynomial, s = shared_polynomial(found)
    assert sp.degree(polynomial, s) == 4 == len(found)
    a = state_matrix(model, _at(model, "rest"))
    assert sp.simplify(polynomial / a.charpoly(s).as_expr()).free_symbols <= a.free_symbols
    rng = random.Random(3)
    for _ in range(3):
        sample = {x: rng.uniform(0.2, 3) for x in a.free_symbols}
        expected = np.linalg.eigvals(np.array(a.xreplace(sample), dtype=float))
        values = [complex(e.xreplace(sample).evalf()) for e in found]
        assert all(min(abs(v - x) for x in expected) < 1e-9 for v in values)
        assert all(min(abs(v - x) for v in values) < 1e-9 for x in expected)
    results = dynsym.derive(model)
    shown = FORMATS["text"](results)
    assert "the 4 roots s of det(s*I - A) = 0" in shown and len(shown) < 2000
    assert "m1*m2*s^4 + (c*m1 + c*m2)*s^3 + (k1*m2 + k2*m1 + k2*m2)*s^2 + c*k1*s + k1*k2 = 0" \
        in shown
    assert r"\text{the roots } s \text{ of } m_{1} m_{2} s^{4}" in FORMATS["latex"](results)
    entries = json.loads(FORMATS["json"](results))["finds"][-1]["matrix"]
    read = [sp.sympify(e, locals={"PolynomialRoot": PolynomialRoot, **{
        str(x): x for x in a.free_symbols}, "s": s}) for (e,) in entries]
    assert read == found
    assert characteristic_polynomial(sp.Matrix([[0, 1], [-2, -3]])) == s**2 + 3 * s + 2


def test_natural_frequency_of_a_pendulum():
    model = dynsym.parse("constants m > 0, g > 0, l > 0\ncoordinates theta\nframe N\n"
                         "frame A = rotate(N, z, theta)\npoint O\npoint P = O + l*A.x\n"
                         "particle P, mass m\ngravity g*N.x\ninstant down: theta = 0")
    assert natural_frequencies(model, _at(model, "down")) == [sp.sqrt(g / l)]


def test_natural_frequencies_keep_the_gyroscopic_coupling_of_a_turning_frame():
    """A mass on a spring to the centre of a table turned at Omega, in the table's axes:
    the Coriolis coupling splits the two modes into sqrt(k/m) -+ Omega (it was ignored:
    sqrt(k/m - Omega^2) twice); a damper's symmetric part of C0 stays ignored. A damper
    whose ends meet at the operating point is an error there (it gave no frequency)."""
    text = ("constants m > 0, k > 0, c, L > 0, Omega > 0\ncoordinates x, y\n"
            "frame N\nframe B = rotate(N, z, Omega*t)\npoint O\npoint Q = O + L*B.x\n"
            "point P = O + x*B.x + y*B.y\nparticle P, mass m\nspring P, O: k\n"
            "damper P, Q: c\ninstant S: x = 0, y = 0")
    model = dynsym.parse(text)
    c_, W = model.constant("c").symbol, model.constant("Omega").symbol
    found = natural_frequencies(model, {**_at(model, "S"), c_: 0})
    p = sp.sqrt(k / m)
    sample = {m: 2, k: 3, W: 0.5}
    assert [complex(w.xreplace(sample)) for w in found] == pytest.approx(
        [complex((p - W).xreplace(sample)), complex((p + W).xreplace(sample))])
    damped = natural_frequencies(model, _at(model, "S"))
    assert [complex(w.xreplace({**sample, c_: 0.3})) for w in damped] == pytest.approx([complex((p - W).xreplace(sample)), complex((p + W).xreplace(sample))])


def test_state_matrix_with_declared_speeds_holds_the_kinematic_equations_jacobians():
    """A free body (I = 1, 2, 3) spinning at Omega = 2 about its first Euler axis, speeds
    w1, w2, w3: the angles b, c of xyz turn at the spin, b' = w2 + Omega c,
    c' = w3 - Omega b, so +-2j beside the dynamics' +-2 sqrt(1*2/(2*3)) j (the top block
    was [0, I], as if w were the angles' rates: +-2j was missing), as the constrained
    models' reduction (dynsym eigenvalues) finds."""
    from dynsym.eom.reduction import linear_model
    model = dynsym.parse("constants Omega = 2\ncoordinates a, b, c\nframe N\n"
                         "frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3\npoint O\n"
                         "body racket: frame B, center O, mass 1, inertia 1, 2, 3\n"
                         "instant S: a = 0, b = 0, c = 0, w1 = Omega, w2 = 0, w3 = 0")
    found = [complex(e) for e in eigenvalues(model, _at(model, "S")) if e != 0]
    spin = 2 * math.sqrt(1 / 3)
    assert found == pytest.approx([-2j, -spin * 1j, spin * 1j, 2j])
    reduced = np.linalg.eigvals(np.array(linear_model(model, _at(model, "S")).matrix,
                                         dtype=float))
    assert sorted((z for z in reduced if abs(z) > 1e-9), key=lambda z: z.imag) == \
        pytest.approx(found)


def test_a_massless_coordinate_only_removes_infinite_roots():
    """Two springs in series through a massless point: one frequency, sqrt(k/(2m))."""
    model = dynsym.parse("constants m > 0, k > 0\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x\npoint Q = O + y*N.x\nparticle P, mass m\n"
                         "spring P, Q: k\nspring Q, O: k\ninstant rest: x = 0, y = 0")
    M0, _, K0, _ = linear_matrices(model, _at(model))
    assert M0.det() == 0
    (w,) = natural_frequencies(model, _at(model))
    assert same(w, sp.sqrt(k / (2 * m)))


DAMPED = oscillator("m = {m}, k = {k}, c = {c}", "instant rest: x = 0\n")


def test_state_matrix_of_a_damped_oscillator():
    model = dynsym.parse("constants m, k, c\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\nparticle P, mass m\nspring P, O: k\n"
                         "damper P, O: c\ninstant rest: x = 0")
    mr, kr, cr = sp.symbols("m k c", real=True)
    assert state_matrix(model, _at(model)) == sp.Matrix([[0, 1], [-kr / mr, -cr / mr]])
    M0, C0, K0, _ = linear_matrices(model, _at(model))
    assert (M0, C0, K0) == (sp.Matrix([mr]), sp.Matrix([cr]), sp.Matrix([kr]))


def test_eigenvalues_of_a_damped_oscillator_are_stable():
    model = dynsym.parse(DAMPED.format(m=1, k=4, c=1))
    found = eigenvalues(model, _at(model))
    expected = [-sp.Rational(1, 2) - sp.I * sp.sqrt(15) / 2, -sp.Rational(1, 2)
                + sp.I * sp.sqrt(15) / 2]
    assert len(found) == 2
    assert all(abs(complex(a) - complex(b)) < 1e-12 for a, b in zip(found, expected))
    assert all(sp.re(e) < 0 for e in found)


def test_eigenvalues_with_negative_damping_are_unstable():
    model = dynsym.parse(DAMPED.format(m=1, k=4, c=-1))
    assert all(sp.re(e) > 0 for e in eigenvalues(model, _at(model)))


def test_eigenvalues_of_an_overdamped_oscillator_are_real():
    model = dynsym.parse(DAMPED.format(m=1, k=2, c=3))           # s^2 + 3 s + 2
    found = eigenvalues(model, _at(model))
    assert [float(e) for e in found] == pytest.approx([-2.0, -1.0])
    assert all(e.is_real for e in found)


def test_the_inverted_pendulum_is_unstable():
    model = dynsym.parse("constants m = 2, g = 9.81, l = 1\ncoordinates theta\nframe N\n"
                         "frame A = rotate(N, z, theta)\npoint O\npoint P = O + l*A.x\n"
                         "particle P, mass m\ngravity -g*N.x\ninstant up: theta = 0")
    low, high = eigenvalues(model, _at(model, "up"))
    assert float(high) == pytest.approx(9.81 ** 0.5) and float(low) == pytest.approx(-9.81 ** 0.5)


def test_symbolic_eigenvalues():
    model = dynsym.parse("constants m > 0, k > 0\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\nparticle P, mass m\nspring P, O: k\n"
                         "instant rest: x = 0")
    found = eigenvalues(model, _at(model))
    assert len(found) == 2 and sum(found) == 0
    assert all(sp.simplify(e**2 + k / m) == 0 for e in found)
    assert {sp.im(e).is_positive for e in found} == {True, False}     # undamped: +-i w


def test_forcing_away_from_equilibrium_shifts_it():
    """Gravity along the spring: R0 = -m g at x = 0, the equilibrium is K0^-1 (-R0)."""
    model = dynsym.parse("constants m > 0, k > 0, g > 0\ncoordinates x\nframe N\npoint O\n"
                         "point P = O + x*N.x\nparticle P, mass m\nspring P, O: k\n"
                         "gravity g*N.x\ninstant rest: x = 0")
    M0, C0, K0, R0 = linear_matrices(model, _at(model))
    assert R0 == sp.Matrix([-m * g])
    assert K0.LUsolve(-R0) == sp.Matrix([m * g / k])


def test_operating_point_sets_rates_and_accelerations_to_zero():
    model = dynsym.parse(TWO_SPRINGS + "instant moving: x1 = 0, x2 = 1, x1' = 2")
    state = State.of(model)
    point = operating_point(model, _at(model, "moving"), state)
    x1, x2 = model.generalized_coordinates
    assert point[D(x1, 1)] == 2 and point[D(x2, 1)] == 0
    assert point[D(x1, 2)] == 0 and point[D(x2, 2)] == 0


def test_a_solved_rate_holding_an_acceleration_the_instant_leaves_out_takes_it_as_zero():
    """A steady orbit whose rate a solve found from ``eom(r) = 0`` at an instant that
    gives no ``r''``: the rate holds ``r''``, which the operating point takes as zero, in
    that rate too (it stayed a function of time, and sorting the frequencies raised a
    TypeError). The puck tied through a hole to a hanging mass: w^2 = 3 m2 g/((m1 + m2) r0)."""
    model = dynsym.parse(
        "constants m1 > 0, m2 > 0, r0 > 0, g > 0\ncoordinates r > 0, theta\nframe N\n"
        "point O\npoint P = O + r*cos(theta)*N.x + r*sin(theta)*N.y\n"
        "point Q = O + r*N.z\nparticle P, mass m1\nparticle Q, mass m2\ngravity -g*N.z\n"
        "instant orbit: r = r0, r' = 0\n"
        "solve theta' at orbit: eom(r) = 0 where theta' > 0\n"
        "find w = natural_frequencies(orbit)\n")
    w = dynsym.derive(model)["w"].matrix
    m1, m2, r0, g = (model.constant(n).symbol for n in ("m1", "m2", "r0", "g"))
    expected = sp.Matrix([0, sp.sqrt(3 * m2 * g / ((m1 + m2) * r0))])
    assert (sp.Matrix(w) - expected).applyfunc(sp.simplify).is_zero_matrix


def test_operating_point_needs_every_coordinate():
    model = dynsym.parse(TWO_SPRINGS + "instant half: x1 = 0")
    with pytest.raises(ModelError, match="the operating point gives no value for x2"):
        natural_frequencies(model, _at(model, "half"))


def test_a_find_at_an_incomplete_instant_is_refused_at_its_line():
    """The problem of a find (here its instant's coordinates) is printed at the find's
    line, for each find that asks, with every problem of the file."""
    model = dynsym.parse(TWO_SPRINGS + "instant none: t = 0\nfind mass_matrix(none)\n"
                         "find stiffness_matrix(none)\n")
    with pytest.raises(ModelError) as info:
        dynsym.derive(model)
    errors = [line for line in str(info.value).splitlines() if ": error: " in line]
    assert [line.split(": error: ")[0].split(":")[-2:] for line in errors] == [
        [str(query.span.line), "1"] for query in model.queries]
    assert all(line.endswith("the operating point gives no value for x1, x2")
               for line in errors), errors


def test_operating_point_names_every_missing_coordinate_at_once():
    model = dynsym.parse(TWO_SPRINGS + "instant none: t = 0")
    with pytest.raises(ModelError, match="gives no value for x1, x2\n"):
        natural_frequencies(model, _at(model, "none"))


def test_a_constrained_model_is_not_linearized():
    model = dynsym.parse("constants m, g, l\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x + y*N.y\nparticle P, mass m\ngravity -g*N.y\n"
                         "constraint x^2 + y^2 = l^2\ninstant down: x = 0, y = -l")
    with pytest.raises(ModelError, match="constrained model"):
        linear_matrices(model, _at(model, "down"))


# ---- linearize() of an expression -----------------------------------------------------------

PENDULUM = pendulum("m > 0, g > 0, l > 0", "instant down: theta = -pi/2\n"
                    "instant tilted: theta = pi/6\n"
                    "instant swinging: theta = 0, theta' = 1\n")


@pytest.fixture(scope="module")
def pendulum():
    return dynsym.parse(PENDULUM)


def test_linearize_a_function_of_the_angle(pendulum):
    found = linearize(pendulum, sp.sin(theta), _at(pendulum, "tilted"))
    expected = sp.Rational(1, 2) + sp.sqrt(3) / 2 * (theta - sp.pi / 6)
    assert sp.simplify(found - expected) == 0


def test_linearize_drops_second_order_terms(pendulum):
    found = linearize(pendulum, m * g * l * (1 - sp.cos(theta + sp.pi / 2))
                      + sp.sin(theta + sp.pi / 2) * D(theta, 1)**2, _at(pendulum, "down"))
    assert found == 0


def test_linearize_about_a_rate(pendulum):
    found = linearize(pendulum, D(theta, 1)**2 + sp.cos(theta) * D(theta, 2),
                      _at(pendulum, "swinging"))
    assert sp.expand(found - (2 * D(theta, 1) - 1 + D(theta, 2))) == 0


def test_linearize_the_equation_of_motion(pendulum):
    from dynsym.eom import derive_eom
    row = derive_eom(pendulum).row(theta)
    found = linearize(pendulum, row, _at(pendulum, "down"))
    # m l^2 theta'' + m g l (theta + pi/2) = 0 about the lowest position
    assert sp.expand(found - (m * l**2 * D(theta, 2) + m * g * l * (theta + sp.pi / 2))) == 0


def test_symbolic_input_matrix_of_the_cart_pole_equals_the_numeric_one():
    """B in symbols (any masses, lengths, gravity), then at numbers: the constrained
    reduction's numbers (dynsym.linear) are an independent computation of the same B."""
    import numpy as np

    from dynsym.eom.linearize import input_matrix
    from dynsym.eom.reduction import linear_model

    from .linear_models import cart_pole, hand_cart_pole
    model = dynsym.parse(cart_pole("M > 0, m > 0, l > 0, g"))
    point = _at(model, "upright")
    B = input_matrix(model, point)
    M_, m_, l_ = (model.constant(n).symbol for n in ("M", "m", "l"))
    assert sp.simplify(B[3] - 3 / (l_ * (4 * M_ + m_))) == 0
    values = {model.constant(n).symbol: v for n, v in zip("Mmlg", (2.5, 0.7, 0.3, 1.62))}
    np.testing.assert_allclose(np.array(B.subs(values), dtype=float),
                               hand_cart_pole(2.5, 0.7, 0.3, 1.62)[1], atol=1e-12)
    numeric = linear_model(model, {**point, **values})
    np.testing.assert_allclose(np.array(state_matrix(model, point).subs(values), dtype=float),
                               numeric.matrix, atol=1e-12)


def test_an_input_matrix_without_inputs_has_no_columns():
    from dynsym.eom.linearize import input_matrix
    model = dynsym.parse(THREE_SPRINGS)
    assert input_matrix(model, _at(model)).shape == (4, 0)


def test_the_input_matrix_is_a_query_of_the_dsl():
    from dynsym.eom.linearize import input_matrix

    from .linear_models import cart_pole
    model = dynsym.parse(cart_pole("M > 0, m > 0, l > 0, g") + "find B = input_matrix(upright)\n")
    found = dynsym.derive(model)["B"].matrix
    assert sp.simplify(sp.Matrix(found) - input_matrix(model, _at(model, "upright"))) \
        == sp.zeros(4, 1)


def test_natural_frequencies_at_a_singular_configuration_are_refused_at_the_find():
    """A spherical pendulum at the pole: phi has neither inertia nor stiffness, so
    det(K0 - w^2 M0) is 0 for every w; no frequency (it printed an empty list)."""
    model = dynsym.parse("constants m > 0, g > 0, l > 0\ncoordinates theta, phi\n"
                         "frame N\nframe A = rotate(N, z, phi)\nframe B = rotate(A, y, theta)\n"
                         "point O\npoint P = O - l*B.z\nparticle P, mass m\ngravity -g*N.z\n"
                         "instant pole: theta = 0, phi = 0\nfind w = natural_frequencies(pole)")
    with pytest.raises(ModelError, match="no natural frequency is defined: phi has neither "
                                         "inertia nor stiffness there") as info:
        dynsym.derive(model)
    assert info.value.diagnostics[0].span.line == model.queries[0].span.line


#: A gyroscope precessing about the vertical (phi), its axle tilted by beta, its
#: symmetric rotor spinning by psi: neither phi nor psi enters the equations, though psi
#: does the rows as derived (as cos(psi)^2 + sin(psi)^2).
GYROSCOPE = """constants m = 2, L = 0.1, A = 0.02, C = 0.03, g = 9.81
coordinates phi, beta, psi
frame N
frame P = rotate(N, z, phi)
frame B = rotate(P, y, beta)
frame R = rotate(B, x, psi)
point O
point G = O + L*B.x
body rotor: frame R, center G, mass m, inertia C, A, A
gravity -g*N.z
instant level: beta = 0, phi' = 1.09, psi' = 60
"""


def test_coordinates_the_equations_do_not_depend_on_may_be_left_out():
    """The steady precession m g L = C Omega s: nutation at
    sqrt((C s/I)^2 + Omega^2), I = A + m L^2, and zeros (it was refused as 'gives no value
    for psi', the spin angle, and before that phi)."""
    model = dynsym.parse(GYROSCOPE)
    found = [complex(e) for e in eigenvalues(model, _at(model, "level"))]
    nutation = ((0.03 * 60 / (0.02 + 2 * 0.1**2))**2 + 1.09**2) ** 0.5
    assert [abs(e) for e in found if abs(e) > 1e-9] == pytest.approx([nutation] * 2)
    assert sum(abs(e) < 1e-9 for e in found) == 4


def test_a_coordinate_the_equations_depend_on_is_still_needed():
    model = dynsym.parse(GYROSCOPE.replace("instant level: beta = 0,", "instant level:"))
    with pytest.raises(ModelError, match="the operating point gives no value for beta\n"):
        eigenvalues(model, _at(model, "level"))


def test_numeric_eigenvalues_have_no_parts_that_are_zero_to_rounding():
    """A steady precession's nutation printed as ``-(1.4e-24 + 45.0j)`` and its zeros as
    ``0.0``; a part below 1e-10 of the largest eigenvalue is 0, as the CLI's table has it."""
    model = dynsym.parse(GYROSCOPE)
    found = eigenvalues(model, _at(model, "level"))
    assert all(e == 0 or sp.re(e) == 0 for e in found), found
    assert sum(e == 0 for e in found) == 4


#: Two links under a torsion spring, a damper and an input torque at the pivot, about a
#: moving state: every matrix has entries in q, rates and constants.
_DRIVEN_CHAIN = chain(2).replace("eom kane\n", """inputs T
constants k, c
torque A1: (T - k*q1 - c*q1')*N.z
instant moving: q1 = 1/2, q2 = -1, q1' = -3/2, q2' = 1/3, T = 2
eom kane
""")


def test_the_matrices_found_in_symengine_equal_those_found_in_sympy(monkeypatch):
    """M0, C0, K0, R0 and F0 are differentiated and evaluated in symengine where the
    model allows: the same matrices as sympy's, entry by entry at signed random points."""
    from dynsym.eom import linearize as module
    model = dynsym.parse(_DRIVEN_CHAIN)
    values = _at(model, "moving")
    fast = linear_matrices(model, values, inputs=True)
    monkeypatch.setattr(module, "differentiates_exactly", lambda expr: False)
    slow = linear_matrices(model, values, inputs=True)
    rng = random.Random(3)
    for a, b in zip(fast, slow):
        assert a.shape == b.shape
        difference = (a - b).applyfunc(lambda e: freeze(e)[0])
        for _ in range(3):
            point = {s: rng.uniform(-2, 2) for s in difference.free_symbols}
            assert max((abs(complex(e.xreplace(point))) for e in difference), default=0) < 1e-9
    assert fast[1] != sp.zeros(2) and fast[3] != sp.zeros(2, 1) and fast[4].shape == (2, 1)


def test_a_free_chain_s_rigid_mode_has_the_frequency_zero_as_eigenvalues_round_it():
    """Six masses joined by springs, no wall: the rigid mode's w^2 comes out of the
    generalized eigensolver as ~1e-16 (it printed 8.9e-9); a part below ROUNDING of the
    largest root is zero, the one rule the eigenvalues follow."""
    n = 6
    lines = ["constants m = 2, k = 3",
             "coordinates " + ", ".join(f"x{i}" for i in range(1, n + 1)), "frame N", "point O"]
    for i in range(1, n + 1):
        lines += [f"point P{i} = O + x{i}*N.x", f"particle P{i}, mass m"]
    lines += [f"spring P{i}, P{i + 1}: k" for i in range(1, n)]
    lines += ["instant rest: " + ", ".join(f"x{i} = {i}" for i in range(1, n + 1))]
    model = dynsym.parse("\n".join(lines))
    found = natural_frequencies(model, _at(model))
    expected = [2 * (3 / 2) ** 0.5 * math.sin(j * math.pi / (2 * n)) for j in range(n)]
    assert found[0] == 0
    assert [float(w) for w in found[1:]] == pytest.approx(expected[1:], rel=1e-12)


@pytest.mark.parametrize("find", ["state_matrix(still)", "input_matrix(still)",
                                  "eigenvalues(still)"])
def test_a_massless_coordinate_is_named_at_the_find_that_inverts_the_mass_matrix(find):
    """``state_matrix`` of a model with a massless coordinate was a sympy
    NonInvertibleMatrixError traceback."""
    model = dynsym.parse("constants m > 0, k > 0, c > 0\ninputs F\ncoordinates x, y\n"
                         "frame N\npoint O\npoint P = O + x*N.x\npoint Q = P + y*N.x\n"
                         "particle P, mass m\nspring O, P: k\ndamper P, Q: c\n"
                         "force Q: F*N.x\ninstant still: x = 0, y = 0, F = 0\n"
                         f"find A = {find}")
    with pytest.raises(ModelError, match="the mass matrix is singular at the operating "
                                         "point") as info:
        dynsym.derive(model)
    assert "no mass moves with y" in info.value.diagnostics[0].hint
    assert info.value.diagnostics[0].span.line == model.queries[0].span.line


def test_two_coordinates_along_one_axis_are_named_with_the_rates_that_move_no_mass():
    model = dynsym.parse("constants m = 1, k = 1\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x + y*N.x\nparticle P, mass m\nspring O, P: k\n"
                         "instant still: x = 0, y = 0\nfind A = state_matrix(still)")
    with pytest.raises(ModelError) as info:
        dynsym.derive(model)
    assert info.value.diagnostics[0].hint.startswith(
        "no mass moves at the rates x' = 1, y' = -1 with the others at rest: x and y do "
        "not move the masses independently")
