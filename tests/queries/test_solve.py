"""Solving for unknowns at an instant: staged solving, root selection, the errors."""

from __future__ import annotations

import math

import pytest
import sympy as sp

import dynsym
from dynsym.errors import DynsymError, SolveError
from dynsym.model.symbols import constant, coordinate, derivative
from dynsym.queries.solve import solve

from tests.eom.test_operating import CONICAL
from tests.models import ROLLING_IN_CYLINDER

th = coordinate("theta")
D = lambda f, n=1: derivative(f, n)  # noqa: E731

GUIDE = """
constants r = 2
coordinates theta
frame N
point O
point P = O + r*cos(theta)*N.x + r*sin(theta)*N.y
instant I: theta = pi/6
"""


def solve_first(text):
    model = dynsym.parse(text)
    return solve(model, model.queries[0], {i.name: i for i in model.instants})


def test_staged_solving_rates_then_accelerations_with_a_root_picked_by_where():
    # slotted guide (Example 1.6): a_x = 0 and |a| = 36 give theta'^2 = 9 (two roots);
    # the yoke moves left, so v_x < 0 picks theta' = +3; then theta'' follows linearly
    solution = solve_first(GUIDE + "solve theta', theta'' at I: dot(acc(P, N), N.x) = 0, "
                           "mag(acc(P, N)) = 36 where dot(vel(P, N), N.x) < 0")
    assert solution.unknowns == (D(th), D(th, 2))
    assert solution.values == ((D(th), 3), (D(th, 2), -9 * sp.sqrt(3)))
    assert solution.instant == "I"


def test_the_other_root_with_the_opposite_condition():
    solution = solve_first(GUIDE + "solve theta', theta'' at I: dot(acc(P, N), N.x) = 0, "
                           "mag(acc(P, N)) = 36 where dot(vel(P, N), N.x) > 0")
    # theta'' = -theta'^2 cot(theta) does not depend on the sign of theta'
    assert solution.values == ((D(th), -3), (D(th, 2), -9 * sp.sqrt(3)))


def test_staged_solving_of_angles_rates_and_accelerations_example_1_11b():
    results = dynsym.derive(dynsym.parse("""
coordinates beta, s, phi
frame N
frame D = rotate(N, z, beta)
frame R = rotate(N, z, phi)
point O
point Q = O + 7*N.x
point P = Q + 5*D.x + 5*D.y
point P_rod = O + s*R.x
instant I: beta = 0, beta' = 10, beta'' = 0
solve phi, s, phi', s', phi'', s'' at I: pos(P_rod) = pos(P), vel(P_rod, N) = vel(P, N), acc(P_rod, N) = acc(P, N) where s > 0
"""))
    phi, s = coordinate("phi"), coordinate("s")
    values = dict(results.solutions[0].values)
    # independent check: P = (12, 5), v_P = 10 z x (5, 5), a_P = -100 (5, 5)
    e_r, e_phi = sp.Matrix([12, 5]) / 13, sp.Matrix([-5, 12]) / 13
    v, a = sp.Matrix([-50, 50]), sp.Matrix([-500, -500])
    s_dot, phi_dot = v.dot(e_r), v.dot(e_phi) / 13
    s_ddot = a.dot(e_r) + 13 * phi_dot ** 2
    phi_ddot = (a.dot(e_phi) - 2 * s_dot * phi_dot) / 13
    assert values[s] == 13
    assert sp.simplify(sp.tan(values[phi]) - sp.Rational(5, 12)) == 0
    assert values[D(s)] == s_dot == sp.Rational(-350, 13)
    assert values[D(phi)] == phi_dot
    assert values[D(s, 2)] == s_ddot
    assert values[D(phi, 2)] == phi_ddot
    assert [u for u, _ in results.solutions[0].values] == [phi, s, D(phi), D(s), D(phi, 2),
                                                            D(s, 2)]


PIN = """coordinates beta, s, phi
frame N
frame D = rotate(N, z, beta)
frame R = rotate(N, z, phi)
point O
point P = O + 7*N.x + 5*D.x + 5*D.y
point P_rod = O + s*R.x
instant I: beta = phi
"""


def test_a_vector_equation_is_solved_in_the_frame_of_its_fewest_operations():
    """The pin's angle given as the rod's (``beta = phi``): in N the components are
    products of s with sines and cosines of phi, which sympy's solve ran on without end (a
    mutation fuzz found it) or, with its cache warm, solved as complex logarithms; in R
    they are s = 7 cos(phi) + 5 and 7 sin(phi) = 5."""
    solution = solve_first(PIN + "solve phi, s at I: pos(P_rod) = pos(P) where phi < 1.6")
    values = dict(solution.values)
    phi, s = values[coordinate("phi")], values[coordinate("s")]
    assert sp.simplify(phi - sp.asin(sp.Rational(5, 7))) == 0
    assert sp.simplify(s - 5 - 2 * sp.sqrt(6)) == 0
    x, y = (s * sp.cos(phi) - 7 - 5 * sp.cos(phi) + 5 * sp.sin(phi),    # the equations in N
            s * sp.sin(phi) - 5 * sp.sin(phi) - 5 * sp.cos(phi))
    assert abs(complex(x.evalf(30))) < 1e-25 and abs(complex(y.evalf(30))) < 1e-25


def test_a_solve_with_no_closed_form_ends_within_its_budget_at_its_line(monkeypatch):
    monkeypatch.setattr("dynsym.queries.solve.SOLVE_SECONDS", 0.5)
    model = dynsym.parse(PIN + "solve phi, s at I: cos(phi) + cos(s) + cos(phi + s) = 1, "
                               "sin(phi) + 2*sin(s) - sin(phi - s) = 0\n")
    with pytest.raises(SolveError, match="no closed form for phi, s was found within 0.5 "
                                         "CPU seconds") as info:
        dynsym.derive(model)
    assert info.value.diagnostics[0].span.line == 9
    assert "give one of them a value at the instant" in info.value.diagnostics[0].hint


def test_vector_equations_give_three_component_equations():
    solution = solve_first(GUIDE + "solve theta' at I: vel(P, N) = -3*N.x + 3*sqrt(3)*N.y")
    assert solution.values == ((D(th), 3),)


def test_solving_for_a_constant():
    solution = solve_first("constants c\ncoordinates x\nframe N\ninstant I: x = 2\n"
                           "solve c at I: c*x = 6")
    assert solution.values == ((constant("c"), 3),)


def test_solving_for_an_angle_with_a_where_condition():
    solution = solve_first("coordinates q\nframe N\npoint O\npoint P = O + 2*cos(q)*N.x + "
                           "2*sin(q)*N.y\ninstant I: t = 0\nsolve q at I: dot(pos(P), N.x) = 1 "
                           "where dot(pos(P), N.y) > 0")
    assert solution.values == ((coordinate("q"), sp.pi / 3),)


def test_the_solution_is_used_by_later_finds():
    results = dynsym.derive(dynsym.parse(
        GUIDE + "solve theta' at I: dot(vel(P, N), N.x) = -3\nfind vel(P, N) in N at I"))
    assert results.finds[0].components == (-3, 3 * sp.sqrt(3), 0)


#: The conical pendulum with its steady rate w solved at its instant, where phi' = w.
CONE = CONICAL.replace("th0 = 0.6", "th0 = 0.6, w").replace(
    "phi' = sqrt(g/(l*cos(th0))), theta' = 0", "phi' = w, theta' = 0, theta'' = 0") + \
    "solve w at steady: eom(theta) = 0 where w > 0\n"


def test_a_solved_constant_is_put_into_the_instant_values_that_hold_it():
    """``phi' = w`` with ``w`` solved there: the finds at the instant, eigenvalues among
    them, see w^2 = g/(l cos(th0)) (they saw ``w``: a rate ``w``, eigenvalues in it);
    the cone's small oscillations at w sqrt(1 + 3 cos^2(th0))."""
    results = dynsym.derive(dynsym.parse(
        CONE + "find v = vel(P, N) in A at steady\nfind lam = eigenvalues(steady)"))
    v, lam = results.finds
    w = math.sqrt(9.81 / math.cos(0.6))
    assert [float(c) for c in v.components] == pytest.approx([0, -math.sin(0.6) * w, 0])
    assert sorted(complex(e).imag for (e,) in lam.matrix if abs(complex(e)) > 1e-9) == \
        pytest.approx([-w * math.sqrt(1 + 3 * math.cos(0.6)**2),
                       w * math.sqrt(1 + 3 * math.cos(0.6)**2)])


def test_two_solutions_left_is_an_error():
    with pytest.raises(SolveError, match="2 solutions") as info:
        solve_first(GUIDE + "solve theta', theta'' at I: dot(acc(P, N), N.x) = 0, "
                    "mag(acc(P, N)) = 36")
    assert "theta' = 3" in str(info.value) and "theta' = -3" in str(info.value)
    assert "where" in str(info.value)


def test_two_solutions_left_after_a_where_clause_is_an_error():
    with pytest.raises(SolveError, match="2 solutions"):
        solve_first(GUIDE + "solve theta' at I: theta'^2 = 4 where theta' > -5")


def test_underdetermined_unknowns_are_an_error():
    with pytest.raises(SolveError, match="the equations do not determine"):
        solve_first(GUIDE + "solve theta', theta'' at I: dot(acc(P, N), N.x) = 0")


def test_underdetermined_error_names_the_unknowns_as_written():
    with pytest.raises(SolveError) as info:
        solve_first(GUIDE + "solve theta', theta'' at I: dot(acc(P, N), N.x) = 0")
    message = str(info.value)
    assert "theta'" in message and "_theta" not in message


def test_an_equation_that_does_not_involve_an_unknown_leaves_it_undetermined():
    with pytest.raises(SolveError, match="do not determine"):
        solve_first(GUIDE + "solve theta'' at I: dot(acc(P, N), N.z) = 0")


@pytest.mark.parametrize("relations", ["theta' = 1, theta' = 2", "theta'^2 = -1"])
def test_no_solution_is_an_error(relations):
    with pytest.raises(SolveError, match="no solution at this instant"):
        solve_first(GUIDE + f"solve theta' at I: {relations}")


def test_no_root_satisfying_the_conditions_is_an_error():
    with pytest.raises(SolveError, match="no solution satisfies the 'where' conditions"):
        solve_first(GUIDE + "solve theta' at I: theta'^2 = 4 where theta' > 5")


def test_an_undecidable_condition_is_an_error():
    with pytest.raises(SolveError, match="cannot decide the condition"):
        solve_first("constants c\ncoordinates x\nframe N\ninstant I: t = 0\n"
                    "solve x' at I: x'^2 = c^2 where x' > 0")


def test_a_declared_sign_decides_a_condition():
    solution = solve_first("constants c > 0\ncoordinates x\nframe N\ninstant I: t = 0\n"
                           "solve x' at I: x'^2 = c^2 where x' > 0")
    assert solution.values == ((D(coordinate("x")), constant("c", "positive")),)


def test_a_failed_solve_skips_the_finds_of_its_instant_and_reports_once():
    model = dynsym.parse(GUIDE + "solve theta' at I: theta'^2 = -1\nfind theta' at I\n"
                         "find two = 1 + 1")
    with pytest.raises(DynsymError) as info:
        dynsym.derive(model)
    assert len(info.value.diagnostics) == 1
    assert "no solution" in str(info.value)


def test_the_hint_for_several_solutions_names_the_unknown():
    """A torque-free top's steady precession: the hint named theta', the example's rate,
    whatever was solved for."""
    with pytest.raises(SolveError) as info:
        solve_first("constants c > 0\ncoordinates x, y\nframe N\ninstant I: t = 0\n"
                    "solve y' at I: y'^2 = c*y'")
    assert info.value.diagnostics[0].hint == \
        "add a 'where' condition that picks one (e.g. where y' > 0, or != 0)"


def test_the_hint_for_two_roots_of_a_quadratic_separates_them_whatever_the_signs():
    """A top's steady precession rates are two roots m +- w of signed constants: the hint
    said 'where psi' > 0', which could not be decided either. It names d u < n (m = n/d)
    for the first listed, and either relation picks one root."""
    text = "constants b, c\ncoordinates x\nframe N\ninstant I: t = 0\n" \
           "solve x' at I: x'^2 + b*x' = c^2 + 1"
    with pytest.raises(SolveError) as info:
        solve_first(text)
    hint = info.value.diagnostics[0].hint
    assert hint == "add a 'where' condition that picks one (e.g. where 2*x' < -b, or > " \
                   "for the other)"
    b, c = constant("b"), constant("c")
    for relation, sign in ((">", 1), ("<", -1)):
        solution = solve_first(text + f" where 2*x' {relation} -b")
        ((_, value),) = solution.values
        assert sp.simplify(value - (-b + sign * sp.sqrt(b**2 + 4 * c**2 + 4)) / 2) == 0


def test_a_where_condition_may_exclude_a_root_by_not_equal():
    """The root 0 set aside where the other's sign is unknown (b of either sign)."""
    solution = solve_first("constants a > 0, b\ncoordinates x\nframe N\ninstant I: t = 0\n"
                           "solve x' at I: b*x'^2 = a*x' where x' != 0")
    assert solution.values == ((D(coordinate("x")), constant("a", "positive") / constant("b")),)


def test_the_dependent_accelerations_follow_from_the_constraints():
    """A disc rolling inside a cylinder: Kane's eom(theta) holds phi'', which the instant
    does not give; the rolling fixes it, so theta'' = -2 g/(3 (R - r)) (it was given in
    terms of phi'')."""
    model = dynsym.parse(ROLLING_IN_CYLINDER + "instant side: theta = pi/2\n"
                         "solve theta'' at side: eom(theta) = 0\n")
    solution = solve(model, model.queries[0], {i.name: i for i in model.instants})
    r, R, g = constant("r", "positive"), constant("R", "positive"), constant("g")
    (_, value), = solution.values
    assert sp.simplify(value + 2 * g / (3 * (R - r))) == 0


def test_a_decimal_given_value_is_put_in_after_solving():
    """g = 9.81 put in after solving, as finds do: the root printed
    k*(250*cos(a) + 981*sin(a)/r)/150, every coefficient scaled by g's 100ths."""
    from dynsym.output.printing import text
    solution = solve_first("constants r > 0, g = 9.81, k > 0, a\ncoordinates x\nframe N\n"
                           "instant I: t = 0\n"
                           "solve x' at I: 3*x'*r = 2*g*k*sin(a) + 5*k*r*cos(a)")
    (_, value), = solution.values
    assert text(value) == "k*(5*cos(a) + 19.62*sin(a)/r)/3"


@pytest.mark.parametrize("sign", [1, -1])
def test_a_root_of_a_quantity_of_unknown_sign_is_positive_where_it_is_a_solution(sign):
    """A conical pendulum's rate, psi'^2 = g/(l cos(th0)): the hint's own 'where psi' > 0'
    could not be decided, cos(th0) being of either sign; a real rate needs it positive."""
    solution = solve_first("constants g > 0, l > 0, th0\ncoordinates x\nframe N\n"
                           "instant I: t = 0\nsolve x' at I: l*cos(th0)*x'^2 = g where "
                           f"x' {'>' if sign > 0 else '<'} 0")
    g, l, th0 = constant("g", "positive"), constant("l", "positive"), constant("th0")
    ((_, rate),) = solution.values
    assert sp.simplify(rate - sign * sp.sqrt(g / (l * sp.cos(th0)))) == 0


SLIDER = """
constants F, G
coordinates x, y
frame N
frame B = rotate(N, z, y)
point O
point P = O + x*N.x
point Q = O + B.x
particle P, mass 1
body rod: frame B, center Q, mass 1, inertia 1, 1, 1
instant I: x = 0, x' = 0, x'' = 1, y = 0, y' = 0, y'' = 0
"""


def test_a_constant_the_equations_do_not_determine_is_named():
    """It raised a KeyError (the names were looked up among the frozen functions only)."""
    with pytest.raises(SolveError, match="the equations do not determine G"):
        solve_first(SLIDER + "force P: F*N.x + G*N.y\nsolve F, G at I: dot(newton(P), N.x) = 0")


def test_unknowns_that_no_equation_holds_are_named_when_there_is_no_solution():
    """A force at a point that is not fixed in the body is not the body's: the reactions
    appear in none of newton(rod)'s components."""
    with pytest.raises(SolveError, match="F, G appear in none of them") as info:
        solve_first(SLIDER.replace("y'' = 0", "y'' = 1")
                    + "force P: F*N.x + G*N.y\nsolve F, G at I: newton(rod) = 0")
    assert "fixed in the body's frame" in str(info.value)


def test_a_constant_no_equation_holds_is_named_without_the_hint_about_loads():
    """(trial6) 'k appear in none of them', with the hint about forces at points off the
    body, where k is in no load at all."""
    with pytest.raises(SolveError, match="k appears in none of them") as info:
        solve_first(SLIDER.replace("y'' = 0", "y'' = 1").replace("constants ", "constants k, ")
                    + "solve k at I: newton(rod) = 0")
    assert "fixed in the body's frame" not in str(info.value)


TOGGLE = """
constants m > 0, l > 0, k > 0
coordinates theta
frame N
instant S: theta' = 0
"""


def test_the_hint_for_several_numeric_roots_names_a_condition_that_separates_them():
    """The hint suggested 'where theta > 0' though that was the condition given (both roots
    acos(2/3) and 2 pi - acos(2/3) are positive); it names a bound between them."""
    with pytest.raises(SolveError, match="2 solutions") as info:
        solve_first(TOGGLE + "solve theta at S: 3*cos(theta) = 2 where theta > 0")
    hint = info.value.diagnostics[0].hint
    assert "theta > 0" not in hint and "where theta < 3.1" in hint
    with pytest.raises(SolveError) as info:
        solve_first(TOGGLE.replace(": theta' = 0", ": theta = 0") + "solve theta' at S: theta'^2 = 4")
    assert "where theta' > 0" in info.value.diagnostics[0].hint


def test_an_angle_solved_through_the_half_angle_tangent_is_given_as_an_arc_cosine():
    """sympy's 2*atan(sqrt((4 k l - m)/(4 k l + m))) is acos(m/(4 k l)); a condition on an
    inverse cosine of a positive argument is decided (it lies between 0 and pi/2)."""
    m, k, l = (constant(n, "positive") for n in "mkl")
    equation = "(4*k*l*cos(theta) - m)*sin(theta) = 0"
    solution = solve_first(TOGGLE + f"solve theta at S: {equation} where theta > 0")
    assert solution.values == ((coordinate("theta"), sp.acos(m / (4 * k * l))),)
