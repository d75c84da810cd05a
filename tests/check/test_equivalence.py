import time

import pytest
import sympy as sp

from dynsym.check.equivalence import (Decision, Tolerance, constant_ratio, same,
                                      same_equation, vanishing_factor)
from dynsym.model.symbols import coordinate, derivative

th = coordinate("theta")
thd, thdd = derivative(th, 1), derivative(th, 2)
m, g, l = sp.symbols("m g l", positive=True)


def test_identities_are_proved_symbolically():
    assert same(sp.sin(2 * th), 2 * sp.sin(th) * sp.cos(th)) == Decision(True, "symbolic")
    assert same((l + m)**3, sp.expand((l + m)**3)).method == "symbolic"


def test_differences_are_found_numerically():
    decision = same(sp.sin(th) * thd, sp.cos(th) * thd)
    assert not decision.equal and decision.method == "numeric"


def test_rates_are_frozen_independently_of_the_angle():
    # theta' is not the derivative of the number theta is frozen to
    assert not same(thd, 0).equal
    assert not same(thd * sp.cos(th), thdd).equal


def test_tolerance_is_relative():
    assert same(sp.Float("3.14159"), sp.pi, Tolerance(rtol=1e-5)).equal
    assert not same(sp.Float("3.14159"), sp.pi, Tolerance(rtol=1e-7)).equal
    assert same(1e6 * l + sp.Float(1e-3), 1e6 * l, Tolerance(rtol=1e-8)).equal


def test_points_are_seeded():
    one = same(sp.sin(th), th, Tolerance(seed=1))
    two = same(sp.sin(th), th, Tolerance(seed=1))
    assert one == two


def test_equations_are_equal_up_to_a_constant_factor():
    row = m * l**2 * thdd + m * g * l * sp.sin(th)
    assert same_equation(-3 * row / m, row).equal
    assert same_equation(thdd + g / l * sp.sin(th), row).equal
    assert not same_equation(thd * row, row).equal           # a factor that may vanish
    assert not same_equation(thdd + g * sp.sin(th), row).equal
    assert same_equation(0, 0).equal and not same_equation(row, 0).equal


@pytest.mark.parametrize("factor, same_one", [
    (m, True), (m * g / l, True), (sp.Rational(-2, 3), True), (1 / (g - l), True),
    (g * sp.Symbol("alpha", real=True) ** 2 + l, True),
    (g - l, False), (sp.Symbol("c", real=True), False), (sp.Symbol("c", real=True) ** 2, False),
    (3 * sp.Symbol("a", positive=True) ** 2 - 1, False),
])
def test_an_equation_times_a_factor_that_may_be_zero_is_not_the_same(factor, same_one):
    """``m (...) = 0`` is the equation when ``m > 0`` is declared, not when ``m`` may be
    zero (``k - c``, an undeclared ``c``, ``c^2``): it was accepted whatever the factor."""
    row = m * l**2 * thdd + m * g * l * sp.sin(th)
    assert same_equation(factor * row, row).equal is same_one
    assert (vanishing_factor(factor * row, row) is None) is same_one


def test_a_vanishing_factor_is_found_past_a_rate_whose_terms_cancel():
    """The first rate's terms cancel (as an equation of a constrained model's does once
    the dependent accelerations are put in): the factor was not found, and ``(m - l)``
    times the equation of the ball on a turntable was accepted."""
    x, y = coordinate("x"), coordinate("y")
    row = m * derivative(y, 2) + g * y + l * (derivative(x, 2) + y) - l * derivative(x, 2)
    assert not same_equation((m - l) * row, row).equal
    assert vanishing_factor((m - l) * row, row) == m - l
    assert same_equation(m * row, row).equal


def test_constant_ratio():
    assert constant_ratio(-2 * m * sp.sin(th), sp.sin(th)) == -2 * m
    assert constant_ratio(sp.sin(th) * thd, sp.sin(th)) is None
    assert constant_ratio(0, th) is None


#: Answers undefined at every point (and so once judged right: such points were skipped).
UNDEFINED = ["oo", "-oo", "0*oo", "log(0)", "tan(pi/2)", "zoo", "nan", "1/(theta - theta)"]


def test_an_answer_undefined_where_the_reference_is_defined_is_wrong():
    for text in UNDEFINED:
        answer = sp.sympify(text, locals={"theta": th})
        for expected in (l * sp.sin(th), sp.Integer(0), thd**2):
            decision = same(answer, expected)
            assert not decision.equal and decision.method == "numeric", (text, expected)
        assert not same_equation(answer, thdd + g / l * sp.sin(th)).equal, text


def test_points_where_only_the_answer_is_defined_decide_nothing_else():
    # the reference is undefined at every point: nothing is decided, nothing is correct
    undefined = 1 / (th - th)
    assert same(l, undefined) == Decision(False, "undecided")
    assert same_equation(thdd, thdd * undefined) == Decision(False, "undecided")


def test_sign_and_quadrant_errors_are_found():
    # coordinates, rates and unconstrained constants are sampled with both signs
    a = sp.Symbol("a", real=True)
    assert not same(l * thd, l * sp.Abs(thd)).equal
    assert not same(l * sp.sqrt(1 - sp.cos(th)**2), l * sp.sin(th)).equal
    assert not same(sp.sqrt(a**2), a).equal
    assert not same(sp.atan(sp.sin(th) / sp.cos(th)), th).equal
    assert not same(sp.Abs(sp.cos(th)), sp.cos(th)).equal
    assert same(sp.sqrt(l**2), l).equal           # l > 0 is declared: its sign is kept
    assert same(sp.Abs(thd)**2, thd**2).equal


def test_magnitudes_beyond_one_are_sampled():
    # equal on [0.3, 1.7] (where cos(theta) > 0), not beyond pi/2
    assert not same(sp.sqrt(1 - sp.sin(th)**2), sp.cos(th)).equal
    assert not same(sp.sqrt(th**2), th).equal


def test_the_catalogue_sign_conventions_still_hold():
    t = sp.Symbol("t", nonnegative=True)           # time keeps its sign
    assert same(sp.sqrt(t**2), t).equal


@pytest.mark.parametrize("name", ["w", "Omega", "a", "b", "c", "k"])
def test_an_equation_that_holds_for_one_sign_of_a_constant_only_is_wrong(name):
    """|w| w is w^2 only for w > 0: the constants were drawn twice, and the answer passed
    whenever both draws were positive (a pendulum on a turning shaft, Omega)."""
    w = sp.Symbol(name, real=True)
    row = derivative(th, 2) + w ** 2 * sp.sin(th) * sp.cos(th)
    assert same_equation(derivative(th, 2) + sp.Abs(w) * w * sp.sin(th) * sp.cos(th),
                         row).equal is False
    assert same_equation(2 * row, row).equal


def test_a_proof_past_its_cpu_seconds_leaves_the_numeric_decision(monkeypatch):
    """A free body's equation of motion kept the proof's simplification busy for minutes
    (the verdicts fuzz, trial7/free_body_6dof): past PROOF_SECONDS the identity found at
    random points stands, decided numerically."""
    from dynsym.check import equivalence

    x = coordinate("x")
    row = derivative(x, 2) + sp.sin(x) ** 2 * derivative(x, 1)
    answer = 2 * derivative(x, 2) + (1 - sp.cos(2 * x)) * derivative(x, 1)
    assert same_equation(answer, row) == Decision(True, "symbolic")
    monkeypatch.setattr(equivalence, "PROOF_SECONDS", 1e-4)

    def slow(expr):
        end = time.process_time() + 5.0
        while time.process_time() < end:
            pass
    monkeypatch.setattr(equivalence, "tidy", slow)
    started = time.process_time()
    assert same_equation(answer, row) == Decision(True, "numeric")
    assert time.process_time() - started < 2.0
