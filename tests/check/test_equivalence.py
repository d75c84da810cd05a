import sympy as sp

from dynsym.check.equivalence import (Decision, Tolerance, constant_ratio, same,
                                      same_equation)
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


def test_constant_ratio():
    assert constant_ratio(-2 * m * sp.sin(th), sp.sin(th)) == -2 * m
    assert constant_ratio(sp.sin(th) * thd, sp.sin(th)) is None
    assert constant_ratio(0, th) is None
