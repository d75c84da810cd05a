"""Generated right-hand sides against the symbolic equations of motion, every back end."""

import numpy as np
import pytest
import sympy as sp

from dynsym.eom import derive_eom
from dynsym.errors import ModelError
from dynsym.model.symbols import derivative, t
from dynsym.numeric.backends import BACKENDS
from dynsym.numeric.rhs import make_rhs

FUNCTIONS = {"forced": {"omega": sp.sin(3 * t) + t ** 2}}


def symbolic_rates(model, eom, y, p, time, functions):
    """``y'`` from the EOM's sympy matrices, numbers substituted, solved by numpy."""
    coords, speeds = eom.coordinates, eom.generalized_speeds
    n = len(coords)
    table = {}
    for name, expr in functions.items():
        f = model.time_function(name)
        for order in (2, 1):
            table[derivative(f, order)] = sp.diff(expr, t, order)
        table[f] = expr
    values = {c.symbol: v for c, v in zip(model.constants, p)}
    values.update({s: v for s, v in zip(speeds, y[n:])})
    values.update({c: v for c, v in zip(coords, y[:n])})
    values[t] = time

    def number(e):
        return sp.sympify(e).xreplace(table).subs(model.kinematic_equations).xreplace(values)

    mass = np.array(sp.Matrix(eom.mass_matrix).applyfunc(number).evalf(), dtype=float)
    forcing = np.array(sp.Matrix(eom.forcing).applyfunc(number).evalf(), dtype=float).ravel()
    rates = [float(number(derivative(c, 1))) for c in coords]
    return np.concatenate([rates, np.linalg.solve(mass, forcing)[:n]])


@pytest.mark.parametrize("backend", sorted(BACKENDS))
@pytest.mark.parametrize("name", ["double", "forced", "top"])
def test_rhs_equals_the_symbolic_equations_at_random_states(models, name, backend):
    model = models[name]
    eom = derive_eom(model)
    f = make_rhs(model, eom=eom, backend=backend, functions=FUNCTIONS.get(name))
    rng = np.random.default_rng(7)
    for _ in range(3):
        y = rng.uniform(-1, 1, len(f.state_names))
        p = rng.uniform(0.5, 2, len(f.parameter_names))
        time = float(rng.uniform(0, 2))
        expected = symbolic_rates(model, eom, y, p, time, FUNCTIONS.get(name, {}))
        assert np.allclose(f(time, y, p), expected, rtol=1e-10, atol=1e-12)


def test_state_and_parameter_order_are_documented(models):
    f = make_rhs(models["double"], backend="lambdify")
    assert f.state_names == ("q1", "q2", "q1'", "q2'")
    assert f.parameter_names == ("m1", "m2", "l1", "l2", "g")
    assert "y = [q1, q2, q1', q2']" in f.doc and "g = 9.81" in f.doc
    top = make_rhs(models["top"], backend="lambdify")
    assert top.state_names == ("a", "b", "c", "w1", "w2", "w3")


def test_parameter_vector_lists_every_missing_value(models):
    f = make_rhs(models["double"], backend="lambdify")
    with pytest.raises(ModelError, match="m1, m2, l1, l2 have no values"):
        f.parameter_vector({})
    with pytest.raises(ModelError, match="unknown parameters zeta"):
        f.parameter_vector({"zeta": 1})
    assert f.parameter_vector({"m1": 1, "m2": 2, "l1": 3, "l2": 4})[-1] == 9.81


def test_prescribed_function_without_a_value_is_refused(models):
    with pytest.raises(ModelError, match="prescribed functions omega have no values"):
        make_rhs(models["forced"], backend="lambdify")


def test_undeclared_function_is_named(models):
    model = models["pendulum"]
    stray = sp.Function("h")(t)
    with pytest.raises(ModelError, match="cannot generate code: h is neither"):
        make_rhs(model, backend="lambdify", events=[stray])


def test_unknown_backend(models):
    with pytest.raises(ModelError, match="unknown back end 'fortran'"):
        make_rhs(models["pendulum"], backend="fortran")
