"""The value every method returns, EquationsOfMotion: the JSON contract, rows, the
equation of one coordinate, accelerations and simplification; and derive_eom's checks."""

from __future__ import annotations

import pickle

import pytest
import sympy as sp

import dynsym
from dynsym.eom import METHODS, EquationsOfMotion, derive_eom
from dynsym.errors import ModelError
from dynsym.model.symbols import coordinate, derivative

from ..kinetics.helpers import same
from ..models import ATWOOD_PULLEY, CARTESIAN_PENDULUM, DOUBLE_PENDULUM, pendulum

D = derivative
x, y, theta, phi = (coordinate(n) for n in ("x", "y", "theta", "phi"))
m, g, l, k = sp.symbols("m g l k", real=True)
CONTRACT = {"method", "coordinates", "mass_matrix", "forcing"}

PENDULUM = pendulum()


SPEEDS = """
constants m, k, I1, I2, I3
coordinates a, b, c, x
frame N
frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3
point O
point G = O + x*N.x
body top: frame B, center G, mass m, inertia I1, I2, I3
spring G, O: k
"""


@pytest.fixture(scope="module")
def pendulum():
    return dynsym.parse(PENDULUM)


# ---- to_dict: the JSON contract ----------------------------------------------------------

@pytest.mark.parametrize("method", sorted(METHODS))
def test_to_dict_has_the_contract_keys(pendulum, method):
    out = derive_eom(pendulum, method).to_dict()
    assert set(out) == CONTRACT
    assert out["method"] == method
    assert out["coordinates"] == ["theta"]
    assert out["mass_matrix"] == [["l**2*m"]]
    assert out["forcing"] == ["-g*l*m*cos(theta(t))"]


def test_to_dict_strings_parse_back(pendulum):
    out = derive_eom(pendulum).to_dict()
    names = {"theta": sp.Function("theta"), "t": sp.Symbol("t")}
    forcing = sp.sympify(out["forcing"][0], locals=names)
    assert forcing == -sp.Symbol("g") * sp.Symbol("l") * sp.Symbol("m") * sp.cos(
        sp.Function("theta")(sp.Symbol("t")))


def test_to_dict_lists_the_multipliers_of_lagrange():
    out = derive_eom(dynsym.parse(CARTESIAN_PENDULUM), "lagrange").to_dict()
    assert set(out) == CONTRACT | {"multipliers", "rows"}
    assert out["multipliers"] == ["lambda_1"]
    assert out["rows"] == ["x", "y", "constraint 1"]         # as the text labels them
    assert len(out["mass_matrix"]) == 3 and all(len(row) == 3 for row in out["mass_matrix"])
    assert len(out["forcing"]) == 3


@pytest.mark.parametrize("method", ["kane", "newton"])
def test_projected_methods_have_no_multipliers(method):
    eom = derive_eom(dynsym.parse(CARTESIAN_PENDULUM), method)
    out = eom.to_dict()
    assert set(out) == CONTRACT | {"rows"}
    assert out["rows"] == ["x", "constraint 1"]              # y' is the dependent rate
    assert eom.multipliers == () and eom.unknowns == (D(x, 2), D(y, 2))
    # the last row is the constraint at acceleration level: 2 x x'' + 2 y y'' = -2 v^2
    assert out["mass_matrix"][1] == ["2*x(t)", "2*y(t)"]
    assert same(eom.forcing[1], -2 * D(x, 1)**2 - 2 * D(y, 1)**2)


def test_to_dict_with_speeds_lists_them_and_the_kinematic_equations():
    eom = derive_eom(dynsym.parse(SPEEDS))
    out = eom.to_dict()
    assert set(out) == CONTRACT | {"speeds", "kinematic_equations", "rows"}
    assert out["coordinates"] == ["a", "b", "c", "x"]
    assert out["rows"] == ["w1", "w2", "w3", "x"]            # the rows are the speeds'
    assert out["speeds"] == ["w1(t)", "w2(t)", "w3(t)", "Derivative(x(t), t)"]
    rates = [entry["rate"] for entry in out["kinematic_equations"]]
    assert rates == ["Derivative(a(t), t)", "Derivative(b(t), t)", "Derivative(c(t), t)"]
    assert all(set(entry) == {"rate", "value"} for entry in out["kinematic_equations"])
    assert "w1(t)" in out["kinematic_equations"][0]["value"]


# ---- rows, row, unknowns ---------------------------------------------------------------------

def test_rows_are_mass_matrix_times_unknowns_minus_forcing(pendulum):
    eom = derive_eom(pendulum)
    assert eom.unknowns == (D(theta, 2),)
    assert eom.rows() == sp.Matrix([m * l**2 * D(theta, 2) + g * l * m * sp.cos(theta)])


def test_rows_of_lagrange_carry_the_multipliers():
    eom = derive_eom(dynsym.parse(CARTESIAN_PENDULUM), "lagrange")
    lam = sp.Symbol("lambda_1")
    assert eom.unknowns == (D(x, 2), D(y, 2), lam)
    rows = eom.rows()
    assert sp.expand(rows[0] - (m * D(x, 2) - 2 * lam * x)) == 0
    assert sp.expand(rows[1] - (m * D(y, 2) + m * g - 2 * lam * y)) == 0


def test_row_of_a_coordinate():
    model = dynsym.parse("constants m, k, c\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + x*N.x\npoint Q = O + y*N.y\nparticle P, mass m\n"
                         "particle Q, mass 2*m\nspring P, O: k\ndamper Q, O: c")
    eom = derive_eom(model)
    c = sp.Symbol("c", real=True)
    assert sp.expand(eom.row(x) - (m * D(x, 2) + k * x)) == 0
    assert same(eom.row(y), 2 * m * D(y, 2) + c * D(y, 1))


def test_row_of_a_declared_speed_and_of_a_governed_coordinate():
    model = dynsym.parse(SPEEDS)
    eom = derive_eom(model)
    a, _, _, x_ = model.generalized_coordinates
    assert sp.expand(eom.row(x_) - (m * D(x_, 2) + k * x_)) == 0
    w3 = coordinate("w3")
    I1, I2, I3 = sp.symbols("I1 I2 I3", real=True)
    w1, w2 = coordinate("w1"), coordinate("w2")
    assert same(eom.row(w3), I3 * D(w3, 1) - (I1 - I2) * w1 * w2)
    with pytest.raises(ValueError, match="no equation of its own"):
        eom.row(a)


# ---- accelerations ---------------------------------------------------------------------------

def test_accelerations(pendulum):
    (acc,) = derive_eom(pendulum).accelerations()
    assert acc == -g * sp.cos(theta) / l


def test_accelerations_of_a_constrained_system_agree_between_methods():
    model = dynsym.parse(CARTESIAN_PENDULUM)
    solved = {method: derive_eom(model, method).accelerations() for method in METHODS}
    assert len(solved["lagrange"]) == 2                    # the multiplier is left out
    for method in ("lagrange", "newton"):
        for a, b in zip(solved[method], solved["kane"]):
            assert same(a, b)


def test_accelerations_without_simplification(pendulum):
    eom = derive_eom(pendulum)
    raw = eom.accelerations(simplify=False)
    assert all(same(a, b) for a, b in zip(raw, eom.accelerations()))


MASSLESS = """
constants m, k
coordinates x, y
frame N
point O
point P = O + x*N.x
point Q = O + y*N.x
particle P, mass m
spring P, Q: k
spring Q, O: k
"""


def test_singular_mass_matrix_names_the_massless_coordinate():
    eom = derive_eom(dynsym.parse(MASSLESS))
    with pytest.raises(ModelError) as info:
        eom.accelerations()
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.message == "the mass matrix is singular"
    assert diagnostic.hint.startswith("no mass moves with y: a massless coordinate")


def test_singular_mass_matrix_without_a_zero_row_has_no_hint():
    """Two coordinates that always move together: singular, but every row has mass."""
    model = dynsym.parse("constants m\ncoordinates x, y\nframe N\npoint O\n"
                         "point P = O + (x + y)*N.x\nparticle P, mass m")
    with pytest.raises(ModelError, match="singular") as info:
        derive_eom(model).accelerations()
    assert info.value.diagnostics[0].hint is None


def test_massless_coordinate_hint_with_speeds_declared_out_of_order():
    model = dynsym.parse("constants m, k\ncoordinates a, x, b, c\nframe N\n"
                         "frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3\npoint O\n"
                         "point Q = O + x*N.x\n"
                         "body top: frame B, center O, mass m, inertia 1, 2, 3\n"
                         "spring Q, O: k")
    with pytest.raises(ModelError) as info:
        derive_eom(model).accelerations()
    assert "no mass moves with x:" in info.value.diagnostics[0].hint


# ---- simplified ------------------------------------------------------------------------------



def test_simplified_keeps_the_equations():
    eom = derive_eom(dynsym.parse(DOUBLE_PENDULUM), "lagrange")
    tidy = eom.simplified()
    assert isinstance(tidy, EquationsOfMotion)
    assert (tidy.method, tidy.coordinates, tidy.multipliers) == (eom.method, eom.coordinates,
                                                                 eom.multipliers)
    for a, b in zip(list(tidy.mass_matrix) + list(tidy.forcing),
                    list(eom.mass_matrix) + list(eom.forcing)):
        assert same(a, b)
    size = lambda e: sum(sp.count_ops(x) for x in list(e.mass_matrix) + list(e.forcing))  # noqa: E731
    assert size(tidy) < size(eom)
    m2, l2 = sp.symbols("m2 l2", real=True)
    assert tidy.mass_matrix[1, 1] == l2**2 * m2
    assert isinstance(tidy.mass_matrix, sp.ImmutableMatrix)


def test_simplified_keeps_multipliers_and_speeds():
    lagrange = derive_eom(dynsym.parse(CARTESIAN_PENDULUM), "lagrange").simplified()
    assert lagrange.multipliers == (sp.Symbol("lambda_1"),)
    speeds = derive_eom(dynsym.parse(SPEEDS)).simplified()
    assert set(speeds.to_dict()) == CONTRACT | {"speeds", "kinematic_equations", "rows"}


# ---- derive_eom ------------------------------------------------------------------------------

def test_derive_eom_uses_the_models_method():
    model = dynsym.parse(PENDULUM + "eom lagrange")
    assert derive_eom(model).method == "lagrange"
    assert derive_eom(model, "newton").method == "newton"
    assert derive_eom(dynsym.parse(PENDULUM)).method == "kane"


@pytest.mark.parametrize("text, method, message", [
    (PENDULUM, "hamilton", "unknown method 'hamilton'"),
    ("constants m\nframe N\npoint O\nparticle O, mass m", None, "no coordinates"),
    ("coordinates x\nframe N\npoint O\npoint P = O + x*N.x", None, "no particle or body"),
])
def test_derive_eom_refuses(text, method, message):
    with pytest.raises(ModelError, match=message):
        derive_eom(dynsym.parse(text), method)


def test_lagrange_refuses_declared_speeds():
    with pytest.raises(ModelError, match="Lagrange's equations need the coordinates' rates"):
        derive_eom(dynsym.parse(SPEEDS), "lagrange")


def test_row_of_a_constrained_model_is_its_independent_speed_row():
    """Kane's rows with a constraint are the independent speeds' (then the constraint's):
    eom(x) is x's row, eom(beta) of the dependent speed a clear error, not another row."""
    model = dynsym.parse(ATWOOD_PULLEY)
    eom = derive_eom(model, "kane")
    x_, beta = model.generalized_coordinates
    assert [e.label for e in eom.equations()] == ["x", "constraint 1"]
    assert eom.row(x_) == eom.rows()[0]
    with pytest.raises(ValueError, match="beta has no equation of its own"):
        eom.row(beta)
    source = ATWOOD_PULLEY + "eom kane\nfind eom(beta)\n"
    line = source.count("\n")
    with pytest.raises(dynsym.errors.DynsymError, match=f"<m>:{line}:6: error: beta has no "):
        dynsym.derive(dynsym.parse(source, "<m>"))


def test_equations_are_derived_once_per_model_and_method_and_not_pickled():
    model = dynsym.parse(DOUBLE_PENDULUM)
    kane = derive_eom(model, "kane")
    assert derive_eom(model, "kane") is kane
    assert derive_eom(model, "lagrange") is not kane
    assert kane.simplified() is kane.simplified()
    again = pickle.loads(pickle.dumps(model))      # a Dask worker's copy: derived anew
    assert again.derived == {}
    fresh = derive_eom(again, "kane")
    assert fresh is not kane
    assert all(sp.simplify(a - b) == 0 for a, b in zip(fresh.forcing, kane.forcing))


SHAKEN = """
constants m, l, g
functions F
coordinates q
frame N
frame A = rotate(N, z, q)
point O
point S = O + F*N.x
point P = S + l*A.x
particle P, mass m
gravity -g*N.y
"""


@pytest.mark.parametrize("method", sorted(METHODS))
def test_matrices_with_a_table_are_the_matrices_with_it_replaced(method):
    """``matrices_with`` converts the derivation's symengine matrices once, each symbol
    straight to its value in the table (what generated code reads), where the model form
    and an ``xreplace`` of it built the tree twice (2.5 of the 48-link pendulum's
    simulation CPU s): equal at random signed points to the model form replaced, a
    prescribed function's second derivative replaced whole (the support's shaking)."""
    import random

    model = dynsym.parse(SHAKEN)
    eom = METHODS[method](model)
    q = model.coordinates[0].function
    shaking = model.functions[0].function
    time = sp.Symbol("t")
    names = sp.symbols("s0:6", real=True)
    table = {q: names[0], D(q, 1): names[1], D(q, 2): names[2],
             **{c.symbol: s for c, s in zip(model.constants, names[3:])},
             shaking: sp.sin(2 * time), D(shaking, 1): 2 * sp.cos(2 * time),
             D(shaking, 2): -4 * sp.sin(2 * time)}
    mass, forcing = eom.matrices_with(table)
    assert "mass_matrix" not in eom.__dict__            # the model form was not built
    assert not (mass.atoms(sp.Function) | forcing.atoms(sp.Function)) - {
        sp.sin(2 * time), sp.cos(2 * time), sp.sin(names[0]), sp.cos(names[0])}
    rng = random.Random(5)
    for _ in range(3):
        point = {s: rng.uniform(-2, 2) for s in (*names, time)}
        for ours, model_form in ((mass, eom.mass_matrix), (forcing, eom.forcing)):
            expected = sp.Matrix(model_form).xreplace(table).xreplace(point)
            for a, b in zip(sp.Matrix(ours).xreplace(point), expected):
                assert float(a) == pytest.approx(float(b), rel=1e-12, abs=1e-12)
