"""Constraints in the equations of motion: the velocity form ``A u + b = 0``, the choice of
dependent speeds, the acceleration-level rows, Kane's projection and Lagrange's
multipliers."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.eom import derive_eom
from dynsym.eom.constraints import (acceleration_rest, dependent_speeds, project,
                                    velocity_form)
from dynsym.eom.state import State
from dynsym.errors import ModelError
from dynsym.model.kinetics import Constraint
from dynsym.model.symbols import coordinate, derivative, t

from ..kinetics.helpers import same

D = derivative
x, y, z = (coordinate(n) for n in "xyz")
m, g, l, a, v = sp.symbols("m g l a v", real=True)

HEADER = """
constants m, g, l, a, v
coordinates x, y, z
frame N
point O
point P = O + x*N.x + y*N.y + z*N.z
particle P, mass m
gravity -g*N.y
"""


def _model(*constraints):
    return dynsym.parse(HEADER + "".join(f"constraint {c}\n" for c in constraints))


def _form(model, fast=None):
    state = State.of(model, fast)
    A, b = velocity_form(model, state)
    return state, A, b, state.back_matrix(A), state.back_matrix(b)


# ---- the model's constraints ------------------------------------------------------------

def test_constraint_kinds():
    model = _model("x^2 + y^2 = l^2", "z = a*sin(t)", "x' + v*y' = t")
    assert [c.kind for c in model.constraints] == ["configuration", "configuration",
                                                   "motion"]
    assert model.constraints[0].residual == x**2 + y**2 - l**2


def test_a_vector_constraint_gives_its_nonzero_components():
    model = _model("pos(P) = l*N.x")
    assert [c.residual for c in model.constraints] == [x - l, y, z]


# ---- velocity form -----------------------------------------------------------------------

@pytest.mark.parametrize("fast", [True, False], ids=["symengine", "sympy"])
def test_velocity_form(fast):
    """Configuration constraints are differentiated (b = dg/dt), motion constraints kept."""
    model = _model("x^2 + y^2 = l^2", "z = a*sin(t)", "x' + v*y' = t")
    _, _, _, A, b = _form(model, fast)
    assert A == sp.Matrix([[2 * x, 2 * y, 0], [0, 0, 1], [1, v, 0]])
    assert b == sp.Matrix([0, -a * sp.cos(t), -t])


def test_acceleration_rest():
    """``d/dt(A u + b) = A a + rest``."""
    model = _model("x^2 + y^2 = l^2", "z = a*sin(t)", "x' + v*y' = t")
    state, A, b, _, _ = _form(model)
    rest = state.back_matrix(acceleration_rest(state, A, b))
    assert rest == sp.Matrix([2 * D(x, 1)**2 + 2 * D(y, 1)**2, a * sp.sin(t), -1])


# ---- dependent speeds ------------------------------------------------------------------------

@pytest.mark.parametrize("constraints, independent, dependent", [
    (["x^2 + y^2 = l^2"], [0, 2], [1]),                 # the last speed it can be solved for
    (["x = l"], [1, 2], [0]),                           # z and y do not appear: x is dependent
    (["x' + v*y' = 0", "z' = x'"], [0], [1, 2]),
    (["x^2 + y^2 = l^2", "z = a*sin(t)", "x' + v*y' = t"], [], [0, 1, 2]),
    # a constant pivot rather than the last one: x' = -cos(z) z', not z' = -x'/cos(z)
    (["x' + cos(z)*z' = 0"], [1, 2], [0]),
    (["x' + cos(z)*z' = 0", "y' + z*sin(x)*z' = 0"], [2], [0, 1]),
])
def test_dependent_speeds_are_the_last_ones_possible(constraints, independent, dependent):
    state, A, *_ = _form(_model(*constraints))
    assert dependent_speeds(state, A) == (independent, dependent)


def _unchecked(first, second):
    """A model with ``second`` added from Python, past the DSL's independence check."""
    return _model(first).add(Constraint(second, "configuration"))


def test_dependent_constraints_are_refused():
    state, A, *_ = _form(_unchecked("x = l", 2*x - 3*l))
    with pytest.raises(ModelError, match="not independent"):
        dependent_speeds(state, A)


def test_dependent_constraints_are_refused_by_derive_eom():
    with pytest.raises(ModelError, match="not independent"):
        derive_eom(_unchecked("x + y = l", 2*x + 2*y - l), "kane")


def test_dependent_constraints_are_refused_at_their_line():
    with pytest.raises(ModelError, match=r":10:12: error: this constraint is not independent "
                                         r"of the constraints before it \(line 9\)"):
        _model("x + y = l", "2*x + 2*y = l")


# ---- the constrained equations ------------------------------------------------------------------

PENDULUM = HEADER.replace("coordinates x, y, z", "coordinates x, y").replace(
    " + z*N.z", "") + "constraint x^2 + y^2 = l^2\n"


@pytest.mark.parametrize("method", ["kane", "newton"])
def test_projection_onto_the_admissible_motions(method):
    """``E_x + C E_y = 0`` with ``y' = C x'``, C = -x/y; then the constraint at
    acceleration level."""
    eom = derive_eom(dynsym.parse(PENDULUM), method)
    assert eom.mass_matrix.shape == (2, 2) and eom.forcing.shape == (2, 1)
    rows = eom.rows()
    E_x, E_y = m * D(x, 2), m * D(y, 2) + m * g
    assert same(rows[0], E_x - x / y * E_y)
    assert same(rows[1], 2 * x * D(x, 2) + 2 * y * D(y, 2) + 2 * D(x, 1)**2 + 2 * D(y, 1)**2)


def test_project_directly():
    model = dynsym.parse(PENDULUM)
    state = State.of(model)
    A, b = velocity_form(model, state)
    rest = acceleration_rest(state, A, b)
    algebra = state.algebra
    M = algebra.Matrix([[state.convert(m), 0], [0, state.convert(m)]])
    f = algebra.Matrix([0, state.convert(-m * g)])
    M2, f2, independent = project(state, M, f, A, rest)
    M2, f2 = state.back_matrix(M2), state.back_matrix(f2)
    assert independent == [0]           # the first row is x's equation
    assert same(M2[0, 0], m) and same(M2[0, 1], -m * x / y)
    assert M2[1, :] == sp.Matrix([[2 * x, 2 * y]])
    assert same(f2[0], m * g * x / y)


def test_lagrange_keeps_multipliers():
    eom = derive_eom(dynsym.parse(PENDULUM), "lagrange")
    lam = sp.Symbol("lambda_1")
    assert eom.multipliers == (lam,)
    assert eom.mass_matrix == sp.Matrix([[m, 0, -2 * x], [0, m, -2 * y], [2 * x, 2 * y, 0]])
    # the multiplier is the constraint force per unit gradient: at rest, hanging, the
    # tension m g balances gravity, lambda = -m g/(2 l)
    values = {x: 0, y: -l, D(x, 1): 0, D(y, 1): 0}
    solution = eom.mass_matrix.subs(values).LUsolve(eom.forcing.subs(values))
    assert sp.simplify(solution[2] + m * g / (2 * l)) == 0
    assert solution[0] == 0 and solution[1] == 0


def test_a_rheonomic_constraint_drives_the_motion():
    """z = a sin(t): every method gives z'' = -a sin(t)."""
    model = _model("z = a*sin(t)")
    for method in ("kane", "lagrange", "newton"):
        accelerations = derive_eom(model, method).accelerations()
        assert sp.simplify(accelerations[2] + a * sp.sin(t)) == 0, method
        assert sp.simplify(accelerations[1] + g) == 0, method


def test_a_motion_constraint_at_acceleration_level():
    """x' = v y' (a nonholonomic-style constraint, here integrable) gives x'' = v y''."""
    model = _model("x' = v*y'")
    for method in ("kane", "lagrange", "newton"):
        xa, ya, za = derive_eom(model, method).accelerations()
        assert sp.simplify(xa - v * ya) == 0, method
        # gravity along y drives both: (1 + v^2) m y'' = -m g
        assert sp.simplify(ya + g / (1 + v**2)) == 0, method
        assert za == 0


#: A ball rolling on a table turning at the rate Omega, its contact written in the table's
#: axes: the block of the dependent speeds x', y' is the table's rotation.
TURNTABLE = """
constants m > 0, r > 0, Omega, g
coordinates x, y, a, b, c
frame N
frame T = rotate(N, z, Omega*t)
frame B = euler(N, xyz, a, b, c) speeds w1, w2, w3
point O
point G = O + x*N.x + y*N.y + r*N.z
point C = G - r*N.z
body ball: frame B, center G, mass m, inertia sphere(r)
gravity -g*N.z
rolls B on T at C
eom kane
initial x = 1, y = 0, x' = 0, y' = 0.5, a = 0, b = 0, c = 0, w3 = 0
"""


def _denominators(expr) -> set:
    """The bases of negative powers in ``expr``."""
    return {p.base for p in sp.sympify(expr).atoms(sp.Pow) if p.exp.is_negative}


@pytest.mark.parametrize("fast", [True, False])
def test_a_block_of_constant_determinant_is_inverted_without_pivots(fast):
    from dynsym.eom.constraints import elimination

    model = dynsym.parse(TURNTABLE)
    state = State.of(model, fast=fast)
    A, _ = velocity_form(model, state)
    independent, dependent, C = elimination(state, A)
    assert [state.us[i] for i in dependent] == [state.us[0], state.us[1]]     # x', y'
    algebra = state.algebra
    A_d = algebra.Matrix([[row[j] for j in dependent] for row in A.tolist()])
    A_i = algebra.Matrix([[row[j] for j in independent] for row in A.tolist()])
    pivoted = -A_d.LUsolve(A_i)
    assert any(_denominators(state.back(e)) for e in pivoted)     # 1/cos(Omega*t) ...
    for mine, theirs in zip(C, pivoted):
        assert not _denominators(state.back(mine))
        assert same(state.back(mine), state.back(theirs))


def test_a_block_whose_determinant_varies_is_divided_by_it_alone():
    """The adjugate over the determinant, not the pivots: a crank-slider's block
    [[-L sin(phi), -1], [-L cos(phi), 0]] gave 1/sin(phi) (a removable singularity at
    phi = 0, where a simulation then stopped at once), the determinant being -L cos(phi)."""
    from dynsym.eom.constraints import _adjugate_inverse

    model = dynsym.parse(HEADER + "constraint x*x' + y' = 0\n")
    state = State.of(model)
    A, _ = velocity_form(model, state)
    (entry,) = _adjugate_inverse(state, state.algebra.Matrix([[A[0, 0]]]))
    assert sp.simplify(state.back(entry) * x - 1) == 0                   # det = x
    phi = state.algebra.sympify(sp.Symbol("phi"))
    block = state.algebra.Matrix([[-2 * sp.sin(phi), -1], [-2 * sp.cos(phi), 0]])
    inverse = _adjugate_inverse(state, block)
    assert all(not e.has(sp.sin(phi) ** -1) for e in inverse)
    assert sp.simplify(sp.Matrix(inverse) * sp.Matrix(block) - sp.eye(2)) == sp.zeros(2, 2)


def test_a_ball_on_a_turntable_circles_at_two_sevenths_of_its_rate():
    """The textbook result: the centre of a uniform ball rolling without slipping on a
    table turning at Omega moves on a circle at the rate (2/7) Omega."""
    from dynsym.numeric import simulate

    model = dynsym.parse(TURNTABLE)
    eom = derive_eom(model)
    turning = [d for e in (*eom.mass_matrix, *eom.forcing) for d in _denominators(e)
               if "Omega" in {s.name for s in d.free_symbols}]
    assert not turning            # (1/cos(b) is the Euler angles' own, in the rates of a, c)
    omega, period = 1.5, 2 * sp.pi.evalf() / (2 * 1.5 / 7)
    tr = simulate(model, float(period), {"m": 1.0, "r": 0.1, "Omega": omega, "g": 9.81},
                  rtol=1e-10, atol=1e-10, samples=401)
    x, y = tr["x"], tr["y"]
    centre = complex(x[:-1].mean(), y[:-1].mean())    # samples over one whole turn
    radius = abs(complex(x[0], y[0]) - centre)
    assert np.ptp(np.abs(x + 1j * y - centre)) < 1e-6 * radius
    turned = np.unwrap(np.angle(x + 1j * y - centre))
    assert abs((turned[-1] - turned[0]) - 2 * np.pi) < 1e-5
