"""Symbols of a model: constants, coordinates, derivatives, and freezing them."""

from __future__ import annotations

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from dynsym.model.symbols import (base_of, constant, coordinate, derivative, diff_t,
                                  dummy_for, freeze, is_time_function, on_reals, order_of, t,
                                  time_functions)

th, x = coordinate("theta"), coordinate("x")


def test_time_is_sympy_mechanics_time():
    """One time symbol with sympy.physics.mechanics: a coordinate is its dynamicsymbol."""
    from sympy.physics.mechanics import dynamicsymbols
    assert t == dynamicsymbols._t
    assert th == dynamicsymbols("theta")


def test_constants_are_real_with_optional_sign():
    assert constant("a").is_real and constant("a").is_positive is None
    assert constant("a", "positive").is_positive
    assert constant("a", "nonnegative").is_nonnegative
    assert constant("a", "nonnegative").is_positive is None
    assert constant("a") != constant("a", "positive")     # different assumptions


def test_coordinates_are_plain_functions_of_time_a_sign_kept():
    from sympy.physics.mechanics import dynamicsymbols
    assert th == coordinate("theta")
    assert th.args == (t,)
    assert th.is_real is None
    assert str(th) == "theta(t)"
    r = coordinate("r", "positive")
    assert r.is_positive and r == dynamicsymbols("r", positive=True) != dynamicsymbols("r")


def test_on_reals_supplies_realness_and_swaps_back():
    expr = sp.sqrt(x ** 2) + sp.conjugate(derivative(x, 1)) + sp.re(th)
    assert on_reals(lambda e: e, expr) == sp.Abs(x) + derivative(x, 1) + th
    assert on_reals(sp.expand, expr) == sp.Abs(x) + derivative(x, 1) + th


def test_diff_t_takes_the_functions_real():
    """d|x|/dt = sign(x) x' (not sympy's re/im form for a complex x), by the chain rule
    over every order; analytic expressions by sympy's diff."""
    v = derivative(x, 1)
    assert diff_t(sp.Abs(x) * th) == sp.sign(x) * v * th + sp.Abs(x) * derivative(th, 1)
    assert diff_t(sp.Abs(v) + t * sp.sign(x)) == (sp.sign(v) * derivative(x, 2) + sp.sign(x)
                                                   + 2 * t * sp.DiracDelta(x) * v)
    assert diff_t(sp.sin(th) * t) == sp.diff(sp.sin(th) * t, t)


def test_derivative_orders_and_printing():
    assert derivative(th, 0) == th
    assert derivative(th, 1) == sp.diff(th, t)
    assert derivative(th, 2) == sp.diff(th, t, 2)
    assert str(derivative(th, 2)) == "Derivative(theta(t), (t, 2))"
    assert [order_of(derivative(th, n)) for n in range(4)] == [0, 1, 2, 3]
    assert order_of(sp.Symbol("y")) == 0
    assert base_of(derivative(th, 3)) == th
    assert base_of(th) == th


def test_is_time_function():
    assert is_time_function(th)
    assert not is_time_function(sp.Function("f")(t, x))
    assert not is_time_function(sp.Function("g")(sp.Symbol("s")))
    assert not is_time_function(sp.sin(t))
    assert not is_time_function(derivative(th, 1))
    assert not is_time_function(t)


def test_time_functions_finds_functions_and_derivatives():
    expr = sp.sin(th) * derivative(th, 2) + derivative(x, 1) + sp.cos(t)
    assert time_functions(expr) == {th, derivative(th, 2), x, derivative(x, 1)}
    assert time_functions(3) == set()


def test_dummy_names_use_primes():
    assert dummy_for(th).name == "theta"
    assert dummy_for(derivative(th, 2)).name == "theta''"
    assert dummy_for(th).is_real
    assert dummy_for(th) != dummy_for(th)            # fresh dummies


def test_freeze_replaces_rates_separately_from_coordinates():
    expr = sp.sin(th) * derivative(th, 1) + derivative(th, 2) * x
    frozen, back = freeze(expr)
    assert not time_functions(frozen)
    assert not frozen.atoms(sp.Derivative)
    assert sorted(s.name for s in frozen.free_symbols) == ["theta", "theta'", "theta''", "x"]
    # substituting the coordinate's dummy cannot touch the rate's dummy
    theta_dummy = next(s for s in frozen.free_symbols if s.name == "theta")
    thawed = frozen.subs(theta_dummy, 0).xreplace(back)
    assert thawed == derivative(th, 2) * x


def test_freeze_with_extra_targets():
    frozen, back = freeze(sp.sin(t) * th, extra=(sp.sin(t),))
    assert {s.name for s in frozen.free_symbols} == {"theta", "sin(t)"}
    assert frozen.xreplace(back) == sp.sin(t) * th


# ---- round trip property -------------------------------------------------------------

ATOMS = [th, derivative(th, 1), derivative(th, 2), x, derivative(x, 1), t,
         constant("l", "positive"), sp.Integer(2)]


def _expressions():
    leaf = st.sampled_from(ATOMS)
    return st.recursive(
        leaf,
        lambda inner: st.one_of(
            st.tuples(inner, inner).map(lambda p: p[0] + p[1]),
            st.tuples(inner, inner).map(lambda p: p[0] * p[1]),
            inner.map(sp.sin), inner.map(sp.cos),
            inner.map(lambda e: e ** 2)),
        max_leaves=8)


@settings(max_examples=50, deadline=None)
@given(expr=_expressions())
def test_freeze_round_trip(expr):
    frozen, back = freeze(expr)
    assert not time_functions(frozen)
    assert frozen.xreplace(back) == expr
    assert set(back.values()) == time_functions(expr)
    assert all(isinstance(k, sp.Dummy) for k in back)
