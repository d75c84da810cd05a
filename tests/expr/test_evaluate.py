"""Evaluating expression nodes against a model: kinds, values, functions, errors."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.dsl.parser import parse_expression
from dynsym.errors import LimitError, ModelError
from dynsym.expr.evaluate import BUILTIN_NAMES, Evaluator
from dynsym.queries.functions import FUNCTIONS
from dynsym.dsl.nodes import unparse
from dynsym.expr.values import OPERATIONS, Kind, Location
from dynsym.limits import Limits
from dynsym.model.symbols import constant, coordinate, derivative, t
from dynsym.model.vector import Vector

theta, x = coordinate("theta"), coordinate("x")
l = constant("l", "positive")


def evaluator(model, **kw):
    """An evaluator with the DSL's function table."""
    return Evaluator(model, functions=FUNCTIONS, **kw)


@pytest.fixture(scope="module")
def model():
    return dynsym.parse("""
constants l > 0, w = 3
coordinates theta, x
functions u
frame N
frame A = rotate(N, z, theta)
frame S = spherical(N, theta, x)
point O
point P = O + l*A.x
vector e = A.y
instant I: theta = 0
""")


def ev(model, text, **kw):
    return evaluator(model, **kw).evaluate(parse_expression(text))


def scalar(model, text):
    return evaluator(model).scalar(parse_expression(text))


def test_numbers_are_exact_rationals(model):
    assert scalar(model, "0.1") == sp.Rational(1, 10)
    assert scalar(model, "1e-3") == sp.Rational(1, 1000)
    assert scalar(model, "2E+2") == 200
    assert scalar(model, "3.") == 3


def test_imaginary_literals_are_read_in_answers_only(model):
    """``2.5j`` (how results print the imaginary unit) is exact in an answer, beside the
    model's names; a problem's values are real, so there it is refused at its column."""
    assert ev(model, "2.5j*l - 1j", imaginary=True).data == sp.Rational(5, 2) * sp.I * l - sp.I
    with pytest.raises(ModelError) as caught:
        ev(model, "l + 2j")
    assert caught.value.diagnostics[0].span.column == 5
    assert "an imaginary number (2j) is read in answers only" in str(caught.value)


def test_names_resolve_to_model_symbols(model):
    assert scalar(model, "l") == l
    assert scalar(model, "w") == constant("w")       # the symbol, not its given value
    assert scalar(model, "theta") == theta
    assert scalar(model, "u") == coordinate("u")
    assert scalar(model, "t") == t
    assert scalar(model, "pi") == sp.pi
    assert set(BUILTIN_NAMES) == {"t", "pi", "oo"}
    assert ev(model, "N") == ev(model, "N") and ev(model, "N").kind is Kind.FRAME
    assert ev(model, "P").kind is Kind.POINT and ev(model, "P").data == "P"
    assert ev(model, "e").data == Vector.unit("A", "y")


def test_primes_are_time_derivatives(model):
    assert scalar(model, "theta''") == derivative(theta, 2)
    assert scalar(model, "u'") == derivative(coordinate("u"), 1)


def test_arithmetic(model):
    expr = scalar(model, "l*sin(theta)^2 - x'/2 + 2**3")
    assert sp.simplify(expr - (l * sp.sin(theta) ** 2 - derivative(x, 1) / 2 + 8)) == 0
    assert scalar(model, "-(l - 1)") == 1 - l


def test_unit_vectors_and_aliases(model):
    assert ev(model, "A.x").data == Vector.unit("A", "x")
    assert ev(model, "S.r").data == Vector.unit("S", "x")
    assert ev(model, "S.theta").data == Vector.unit("S", "z")


def test_vector_arithmetic(model):
    v = evaluator(model).vector(parse_expression("2*A.x - N.y/l + e*theta"))
    assert dict(v.parts) == {"A": (2, theta, 0), "N": (0, -1 / l, 0)}
    assert evaluator(model).vector(parse_expression("-A.x")) == Vector.from_components(
        "A", [-1, 0, 0])


def test_point_arithmetic(model):
    loc = ev(model, "P + l*N.z - N.x")
    assert loc.kind is Kind.LOCATION
    assert loc.data == Location("P", Vector.from_components("N", [-1, 0, l]))
    difference = evaluator(model).vector(parse_expression("P - O"))
    assert difference == Vector.from_components("A", [l, 0, 0])


def test_check_mode_only_computes_kinds(model):
    value = ev(model, "vel(P, N) + A.x", compute=False)
    assert value.kind is Kind.VECTOR and value.data is None
    assert ev(model, "dot(A.x, N.x)", compute=False).kind is Kind.SCALAR


def test_operations_table_is_consistent():
    for (op, left, right), result in OPERATIONS.items():
        assert op in "+-*/^" and isinstance(result, Kind)
    assert OPERATIONS[("*", Kind.SCALAR, Kind.VECTOR)] is Kind.VECTOR
    assert ("*", Kind.VECTOR, Kind.VECTOR) not in OPERATIONS


# ---- functions ------------------------------------------------------------------------------

def test_every_registered_function_has_signatures_and_a_doc():
    for name, entry in FUNCTIONS.items():
        assert entry.name == name and entry.signatures and entry.doc
        assert entry.group in {"scalar", "vector", "kinematics", "path", "kinetics", "linearization",
                               "closed form"}


@pytest.mark.parametrize("text, expected", [
    ("sqrt(4)", 2), ("sin(pi/2)", 1), ("cos(0)", 1), ("atan2(1, 1)", sp.pi / 4),
    ("abs(-3)", 3), ("exp(0)", 1), ("log(1)", 0), ("sign(-2)", -1), ("tan(0)", 0),
])
def test_scalar_functions(model, text, expected):
    assert scalar(model, text) == expected


def test_vector_functions(model):
    assert scalar(model, "dot(A.x, N.x)") == sp.cos(theta)
    assert scalar(model, "mag(3*N.x + 4*N.y)") == 5
    cross = evaluator(model).vector(parse_expression("cross(A.x, A.y)"))
    assert model.kinematics.express(cross, "A") == (0, 0, 1)
    unit = evaluator(model).vector(parse_expression("unit(3*N.x + 4*N.y)"))
    assert model.kinematics.express(unit, "N") == (sp.Rational(3, 5), sp.Rational(4, 5), 0)


def test_kinematic_functions(model):
    k = model.kinematics
    vel = evaluator(model).vector(parse_expression("vel(P, N)"))
    assert k.express(vel, "A") == (0, l * derivative(theta, 1), 0)
    assert evaluator(model).vector(parse_expression("pos(P)")) == k.pos("P")
    assert evaluator(model).vector(parse_expression("pos(P, P)")).is_zero
    angvel = evaluator(model).vector(parse_expression("angvel(A, N)"))
    assert k.express(angvel, "N") == (0, 0, derivative(theta, 1))


def test_dt_of_scalars_and_vectors(model):
    assert scalar(model, "dt(theta^2)") == 2 * theta * derivative(theta, 1)
    assert scalar(model, "dt(theta, 3)") == derivative(theta, 3)
    v = evaluator(model).vector(parse_expression("dt(A.x, N, 2)"))
    got = model.kinematics.express(v, "A")
    assert [sp.simplify(g - e) for g, e in zip(
        got, (-derivative(theta, 1) ** 2, derivative(theta, 2), 0))] == [0, 0, 0]
    assert evaluator(model).vector(parse_expression("dt(A.x, A)")).is_zero


@pytest.mark.parametrize("order", ["0", "11", "1.5", "x"])
def test_dt_order_must_be_a_small_whole_number(model, order):
    with pytest.raises(ModelError, match="order of a derivative"):
        scalar(model, f"dt(theta, {order})")


def test_period(model):
    assert scalar(model, "period(sin(3*t))") == 2 * sp.pi / 3
    with pytest.raises(ModelError, match="not periodic"):
        scalar(model, "period(t^2)")


# ---- errors --------------------------------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("zeta", "unknown name 'zeta'"),
    ("thet", "did you mean 'theta'?"),
    ("I + 1", "cannot apply '+' to an instant and a scalar"),
    ("sin", "'sin' is a function"),
    ("l'", "'l' is a constant; it has no time derivative"),
    ("P'", "only coordinates and functions of time take primes"),
    ("zz'", "unknown name 'zz'"),
    ("Q.x", "unknown frame 'Q'"),
    ("P.x", "'P' is a point, not a frame"),
    ("A.w", "frame A has no axis 'w'"),
    ("S.q", "one of x, y, z, r, phi, theta"),
    ("[1, 2, 3]", "a component list needs a basis"),
    ("-N", "cannot negate a frame"),
    ("A.x*A.y", "use dot(u, v) or cross(u, v)"),
    ("1 + A.x", "a scalar and a vector cannot be added"),
    ("P + O", "points do not add"),
    ("frobnicate(1)", "unknown function 'frobnicate'"),
    ("sinn(1)", "did you mean 'sin'?"),
    ("vel(N, P)", "vel cannot take (a frame, a point)"),
    ("vel(Z, N)", "unknown point 'Z'"),
    ("dot(A.x)", "dot cannot take (a vector)"),
    ("vel(P, Q)", "unknown frame 'Q'"),
])
def test_evaluation_errors(model, text, message):
    with pytest.raises(ModelError) as info:
        ev(model, text)
    assert message in str(info.value)


def test_expect_names_the_wanted_kind(model):
    with pytest.raises(ModelError, match="expected a scalar"):
        scalar(model, "A.x")
    with pytest.raises(ModelError, match="expected a vector"):
        evaluator(model).vector(parse_expression("l"))


def test_power_limits(model):
    assert scalar(model, "2^1000") == 2 ** 1000
    with pytest.raises(LimitError, match="exponent 1001"):
        scalar(model, "2^1001")
    with pytest.raises(LimitError):
        scalar(model, "theta^(-5000)")
    with pytest.raises(LimitError, match="digits"):
        scalar(model, "(10^99)^1000")
    with pytest.raises(LimitError):
        evaluator(model, limits=Limits(max_exponent=3)).scalar(parse_expression("l^4"))
    # zero to a big power and small fractions are fine
    assert scalar(model, "(1/2)^10") == sp.Rational(1, 1024)


def test_check_mode_does_not_apply_the_power_limit(model):
    # nothing is computed when only kinds are checked
    assert ev(model, "9^9^9^9", compute=False).kind is Kind.SCALAR


def test_rim_is_the_lowest_point_of_a_tilted_disc(model):
    """A disc with axle A.y (A turned by theta about N.z), tilted: the axle (0, cos, sin)
    in N for a lean; against up = N.z the lowest rim point is r (0, sin, -cos)."""
    tilted = dynsym.parse("constants r, phi\nframe N\nframe B = rotate(N, x, phi)\npoint O\n")
    offset = ev(tilted, "rim(B.y, N.z, r)").data
    components = tilted.kinematics.express(offset, "N")
    phi, r = constant("phi"), constant("r")
    expected = (0, r * sp.sin(phi), -r * sp.cos(phi))
    for got, want in zip(components, expected):
        assert sp.simplify((got - want).subs(phi, sp.Rational(1, 3))) == 0


def test_values_carry_the_closed_form_steps_through_operations_and_calls():
    """Negation, arithmetic and other calls keep the steps of a closed-form call, once."""
    model = dynsym.parse("constants k > 0, m > 0\ncoordinates q\nframe N\npoint O\n"
                         "point P = O + q*N.x")
    frequency = evaluator(model).evaluate(parse_expression("rayleigh(m*q'^2/2, k*q^2/2, q)"))
    assert len(frequency.steps) == 1
    for text in ("-rayleigh(m*q'^2/2, k*q^2/2, q)", "2*rayleigh(m*q'^2/2, k*q^2/2, q)^2",
                 "sqrt(rayleigh(m*q'^2/2, k*q^2/2, q)) + rayleigh(m*q'^2/2, k*q^2/2, q)",
                 "dot(rayleigh(m*q'^2/2, k*q^2/2, q)*N.x, N.x)"):
        value = evaluator(model).evaluate(parse_expression(text))
        assert value.steps == frequency.steps, text
        assert [unparse(call) for call, _ in value.results] == [
            "rayleigh(m*q'^2/2, k*q^2/2, q)"], text
    assert evaluator(model).evaluate(parse_expression("2*q")).steps == ()


# ---- piecewise values -------------------------------------------------------------------

def _model():
    return dynsym.parse("constants k, m > 0\ncoordinates x\nframe N")


def test_cases_is_a_sympy_piecewise_with_the_first_true_branch():
    k = constant("k")
    m = constant("m", "positive")
    value = evaluator(_model()).scalar(
        parse_expression("cases(x if k < 0, -x if k == 0 and m > 1 or k >= 2, 1 otherwise)"))
    expected = sp.Piecewise((x, k < 0), (-x, sp.Or(sp.And(sp.Eq(k, 0), m > 1), k >= 2)),
                            (1, True))
    assert value == expected
    assert value.subs(k, -1) == x and value.subs(k, 1) == 1


def test_cases_needs_scalar_values_and_real_comparisons():
    for text, message in [("cases(N.x if k < 0)", "a value of cases(...) is a vector"),
                          ("cases(1 if N.x < 0)", "a side of a comparison is a vector"),
                          ("cases(1 if sqrt(-1) < 0)", "not real")]:
        with pytest.raises(ModelError, match=message.replace("(", r"\(").replace(")", r"\)")):
            evaluator(_model()).scalar(parse_expression(text))


def test_cases_kinds_are_checked_without_computing():
    value = evaluator(_model(), compute=False).evaluate(
        parse_expression("cases(x if k != 0, 0 otherwise)"))
    assert value.kind is Kind.SCALAR and value.data is None


def test_powers_inside_cases_keep_their_limit():
    with pytest.raises(LimitError):
        evaluator(_model()).scalar(parse_expression("cases(2^(10^6) if k < 0, 1 otherwise)"))


def test_answers_read_I_as_the_imaginary_unit_unless_a_name_I_is_declared(model):
    """Complex eigenvalues print with I (I*sqrt(k)/sqrt(m)); the answer reader did not
    know it. A declared I (a constant, or the fixture's instant) keeps its meaning; in a
    problem file an undeclared I stays an unknown name (a typo for I1 must not become
    the imaginary unit)."""
    free = dynsym.parse("constants k > 0\nframe N")
    answers = Evaluator(free, functions=FUNCTIONS, imaginary=True)
    assert answers.scalar(parse_expression("I*sqrt(k)")) == \
        sp.I * sp.sqrt(constant("k", "positive"))
    with pytest.raises(ModelError, match="unknown name 'I'"):
        scalar(free, "I")
    assert evaluator(model, imaginary=True).evaluate(parse_expression("I")).kind \
        is Kind.INSTANT
    inertia = dynsym.parse("constants I\nframe N")
    assert Evaluator(inertia, imaginary=True).scalar(parse_expression("I")) == constant("I")


@pytest.mark.parametrize("written, suggested", [
    ("theta_0", "th0"),          # an indexed name: the declared name of the same index
    ("thta", "theta"),
    ("x_1", "x1"),
])
def test_an_unknown_name_suggests_the_closest_declared_name_of_its_kind(written, suggested):
    model = dynsym.parse("constants th0, x1, l\ncoordinates theta")
    with pytest.raises(ModelError) as info:
        Evaluator(model, answer=True).scalar(parse_expression(written))
    assert info.value.diagnostics[0].hint == f"did you mean '{suggested}'?"
