import pytest
import sympy as sp

from dynsym.check.feedback import (equation_feedback, factor, scalar_feedback, sign_error,
                                   small_angle, terms, vector_feedback)
from dynsym.check.equivalence import Tolerance
from dynsym.model.symbols import coordinate, derivative

from .models import pendulum

th = coordinate("theta")
thd, thdd = derivative(th, 1), derivative(th, 2)
m, g, l, a = sp.symbols("m g l a", positive=True)
exact = l * thdd * sp.cos(th) - l * thd**2 * sp.sin(th) + a


def test_sign_error():
    assert "sign error" in sign_error(-exact, exact)
    assert sign_error(exact + 1, exact) is None


def test_constant_factor_is_named():
    assert "2*m times" in factor(2 * m * exact, exact)
    assert "1/2 times" in factor(exact / 2, exact)
    assert factor(exact * th, exact) is None


@pytest.mark.parametrize("answer, message", [
    (l * thdd * sp.cos(th) + a, "a term is missing: -l*sin(theta)*theta'^2"),
    (exact + 2 * l * thd, "a term is extra: 2*l*theta'"),
    (l * thdd * sp.cos(th) + l * thd**2 * sp.sin(th) + a, "the sign of the term"),
    (l * thdd * sp.cos(th) - 3 * l * thd**2 * sp.sin(th) + a, "off by a constant factor"),
    (l * thdd * sp.sin(th) - l * thd**2 * sp.sin(th) + a, "the term l*cos(theta)*theta'' is "
                                                          "wrong: l*sin(theta)*theta''"),
    (0, "terms are missing"),
])
def test_terms_are_compared_one_by_one(answer, message):
    assert message in terms(answer, exact)


def test_a_term_of_constants_alone_is_not_off_by_a_constant_factor():
    """Where a result holds no coordinate every ratio of two terms is free of the state: a
    root with a sign changed inside (an eigenvalue's sqrt(c^2 - 4 k m)) was said to be 'off
    by a constant factor' (trial6); only a number or a product of constants is named so."""
    c, k = sp.symbols("c k", positive=True)
    expected = -c / (2 * m) + sp.sqrt(c**2 - 4 * k * m) / (2 * m)
    wrong = -c / (2 * m) + sp.sqrt(c**2 + 4 * k * m) / (2 * m)
    said = terms(wrong, expected)
    assert "is wrong: sqrt(c^2 + 4*k*m)/(2*m) was given" in said and "factor" not in said
    assert "off by a constant factor" in terms(-c / (2 * m) + 3 * sp.sqrt(c**2 - 4 * k * m)
                                               / (2 * m), expected)


def test_terms_related_by_sin_squared_plus_cos_squared_are_matched():
    """A top's p_psi = (A sin^2 + C cos^2) psi' + C cos phi', expected as expanded,
    A sin^2 psi' - C sin^2 psi' + C psi' + ...: a wrong sign of C cos^2 psi' was reported
    as two missing terms and an extra one."""
    A, C = sp.symbols("A C", positive=True)
    psi, phi = derivative(coordinate("psi"), 1), derivative(coordinate("phi"), 1)
    s2 = sp.sin(th) ** 2
    expected = A * s2 * psi - C * s2 * psi + C * sp.cos(th) * phi + C * psi
    answer = A * s2 * psi + C * sp.cos(th) * (phi - sp.cos(th) * psi)
    assert terms(answer, expected) == "the sign of the term C*cos(theta)^2*psi' is wrong"


def test_unrelated_answers_get_no_term_feedback():
    assert terms(sp.exp(th), exact) is None
    assert scalar_feedback(sp.exp(th), exact) == "not equal to the expected result"


def test_small_angle_answers_are_recognised():
    assert small_angle(l * thdd - l * thd**2 * th + a, exact)          # sin -> q, cos -> 1
    assert small_angle(l * thdd + a, exact)                             # linearised
    assert small_angle(exact, exact) is None
    assert small_angle(a + 1, a) is None                                # nothing to linearise


def test_vector_feedback_names_the_missing_coriolis_term():
    target = pendulum()["2"]
    coriolis = dict((t.name, t.components) for t in target.terms)["coriolis"]
    answer = tuple(e - c for e, c in zip(target.values, coriolis))
    message = vector_feedback(answer, target.values, target, Tolerance(), [0])
    assert message.startswith("the coriolis term") and "is missing" in message
    doubled = tuple(e + c for e, c in zip(target.values, coriolis))
    assert "counted twice" in vector_feedback(doubled, target.values, target, Tolerance(), [0])


def test_vector_feedback_names_the_component():
    target = pendulum()["omega"]
    answer = (target.values[0], -target.values[1], target.values[2])
    assert vector_feedback(answer, target.values, target, Tolerance(), [1]) == \
        "component B.y is wrong: sign error: this is the negative of the expected result"
    flipped = tuple(-v for v in target.values)
    assert vector_feedback(flipped, target.values, target, Tolerance(), [0, 1, 2]) == \
        "every component is wrong the same way: sign error: this is the negative of the " \
        "expected result"
    doubled = tuple(2 * v for v in target.values)
    assert "every component" in vector_feedback(doubled, target.values, target, Tolerance(),
                                                [0, 1, 2])


def test_equations_are_scaled_before_their_terms_are_compared():
    row = m * l**2 * thdd + m * g * l * sp.sin(th)
    assert "missing: sin(theta)" in equation_feedback(-5 * thdd / (g * l), row, Tolerance()) \
        or "missing" in equation_feedback(-5 * thdd / (g * l), row, Tolerance())
    assert "small-angle" in equation_feedback(thdd + g / l * th, row, Tolerance())
    assert "no theta'' term" in equation_feedback(g * sp.sin(th), row, Tolerance())


def test_an_equation_is_never_scaled_by_a_factor_of_the_state():
    """The answer's x'' and g sin(x) carry an extra cos(x): dividing it through (a factor
    that depends on the state, which cannot turn one equation into another) blamed the
    term x, 'x/cos(x) was given', which the answer never wrote."""
    x, g = coordinate("x"), sp.Symbol("g", positive=True)
    row = derivative(x, 2) + g * sp.sin(x) + x
    said = equation_feedback(sp.cos(x) * (derivative(x, 2) + g * sp.sin(x)) + x, row,
                             Tolerance())
    assert said == ("terms are missing: g*sin(x), x''; terms are extra: cos(x)*x'', "
                    "g*sin(x)*cos(x)")


def test_without_via_the_derivation_names_the_missing_term():
    """A plain ``find acc(P, N)``: its derivation's last step supplies the labelled terms."""
    import dynsym
    from dynsym.check.reference import reference
    ref = reference(dynsym.parse("constants w\ncoordinates s\nframe N\n"
                                 "frame B = rotate(N, z, w*t)\npoint O\npoint P = O + s*B.x\n"
                                 "find a = acc(P, N) in B"))
    target = ref["a"]
    assert [t.name for t in target.terms] == ["transport", "euler", "centripetal",
                                              "relative", "coriolis"]
    coriolis = dict((t.name, t.components) for t in target.terms)["coriolis"]
    answer = tuple(e - c for e, c in zip(target.values, coriolis))
    assert vector_feedback(answer, target.values, target, Tolerance(), [1]) == \
        "the coriolis term 2 w x rho'_r is missing"


def test_an_equation_of_motion_missing_a_load_names_it():
    """The row's terms by physical origin (the Kane trace): drop the spring's and the
    feedback says whose term it was."""
    import dynsym
    from dynsym.check.reference import reference
    ref = reference(dynsym.parse("constants m, k, c\ncoordinates x\nframe N\npoint O\n"
                                 "point P = O + x*N.x\nparticle P, mass m\nspring P, O: k\n"
                                 "point Q = O + N.y\nparticle Q, mass m\neom kane"))
    target = ref["eom_1"]
    assert [t.name for t in target.terms] == ["loads at P", "inertia of particle P"]
    x = coordinate("x")
    m_, k_ = (sp.Symbol(n, real=True) for n in ("m", "k"))
    wrong = 3 * m_ * derivative(x, 2)                      # any nonzero factor; no spring
    assert equation_feedback(wrong, target.values[0], Tolerance(), target.terms) == \
        "the term of the loads at P, 3*k*x, is missing"     # as the answer is scaled


def test_feedback_names_a_missing_term_of_a_newton_equation():
    """The Newton-Euler trace's terms: the weight's, dropped, is named."""
    import dynsym
    from dynsym.check.reference import reference
    from ..eom.test_equations import PENDULUM
    ref = reference(dynsym.parse(PENDULUM + "eom newton"))
    target = ref["eom_1"]
    assert [t.name for t in target.terms] == ["inertia of particle P", "weight"]
    theta = coordinate("theta")
    m, l = (sp.Symbol(n, real=True) for n in ("m", "l"))
    wrong = 2 * m * l**2 * derivative(theta, 2)      # no weight
    assert equation_feedback(wrong, target.values[0], Tolerance(), target.terms) == \
        "the term of the weight, 2*g*l*m*cos(theta), is missing"   # at the answer's scale


def _feedback(name: str, text: str) -> str:
    from dynsym.check.answers import Answer
    from dynsym.check.checker import judge
    from dynsym.check.settings import Settings
    from .models import cart
    verdict = judge(cart(), Answer(name, text), Settings(), 1e-8)
    assert not verdict.correct
    return verdict.feedback


@pytest.mark.parametrize("text, flipped, agreeing", [
    # two terms of one side flipped (they were 'terms are missing ... extra')
    ("(M + m)*x'' - l*m*cos(theta)*theta'' = -l*m*sin(theta)*theta'^2 - k*x",
     "the signs of the terms l*m*cos(theta)*theta'', l*m*sin(theta)*theta'^2 are wrong",
     "relative to the other terms"),
    # the whole right-hand side negated, not the left
    ("(M + m)*x'' + l*m*cos(theta)*theta'' = k*x - l*m*sin(theta)*theta'^2",
     "the signs of the terms k*x, l*m*sin(theta)*theta'^2 are wrong",
     "relative to the other terms"),
    # ... and the equation multiplied by -1 as well: the same two terms are named
    ("-(M + m)*x'' - l*m*cos(theta)*theta'' = -k*x + l*m*sin(theta)*theta'^2",
     "the signs of the terms k*x, l*m*sin(theta)*theta'^2 are wrong",
     "relative to the other terms"),
])
def test_flipped_terms_of_an_equation_are_named_as_sign_errors(text, flipped, agreeing):
    feedback = _feedback("eom_1", text)
    assert feedback.startswith(f"{flipped} {agreeing}"), feedback


def test_one_flipped_term_is_named_relative_to_the_others():
    feedback = _feedback("eom_2", "l*m*cos(theta)*x'' + l^2*m*theta'' = g*l*m*sin(theta)")
    assert "g*l*m*sin(theta)" in feedback and "wrong sign" in feedback, feedback


def test_flipped_terms_of_a_scalar_are_named_without_relative():
    assert terms(l * thdd * sp.cos(th) + l * thd**2 * sp.sin(th) - a, exact) == \
        "the signs of the terms a, l*sin(theta)*theta'^2 are wrong"


def test_a_factor_on_the_only_highest_derivative_term_is_named():
    """Found by the mutation tests: scaling by theta'''s coefficient put the factor on every
    other term ('not equal to the expected result'); the equation is also compared as
    written."""
    L, w, e = sp.symbols("L Omega e", positive=True)
    row = -L**2 * w**2 * m * sp.sin(2 * th) / 6 + L**2 * m * thdd / 3 + L * m * sp.sin(th)
    doubled = row + L**2 * m * thdd / 3
    assert "off by a constant factor" in equation_feedback(doubled, row, Tolerance())


def test_a_dropped_second_order_term_is_missing_not_a_small_angle():
    """Found by the mutation tests: 0 for l*sin(theta)*theta' is its linearised form, but
    was said to be the small-angle form given for the exact one."""
    assert small_angle(0, l * sp.sin(th) * thd) is None
    assert scalar_feedback(0, l * sp.sin(th) * thd) == "a term is missing: l*sin(theta)*theta'"


def test_an_equation_divided_by_the_mass_is_told_its_terms_as_it_wrote_them():
    """A student writes m x'' + c x' + k x = F divided by m. The feedback named the
    terms at the reference's scale: "a term is missing: c*x'" for an equation with
    k*x/m in it, and "-2*F was given" where -2*F/m was."""
    x = coordinate("x")
    m, k, c, F = sp.symbols("m k c F", positive=True)
    expected = m * derivative(x, 2) + c * derivative(x, 1) + k * x - F
    over_m = derivative(x, 2) + c / m * derivative(x, 1) + k / m * x - F / m
    assert equation_feedback(over_m - c / m * derivative(x, 1), expected, Tolerance()) == \
        "a term is missing: c*x'/m"
    assert equation_feedback(over_m - F / m, expected, Tolerance()) == \
        "the term -F/m is off by a constant factor: -2*F/m was given"
    assert equation_feedback(over_m - 2 * k / m * x, expected, Tolerance()) == \
        "the sign of the term k*x/m is wrong relative to the other terms"
