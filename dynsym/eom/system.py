"""A constrained model's equations as compiled numeric functions of the state.

The pieces a linearization needs, derived once in the state's algebra and compiled:

* ``E(q, u, a) = M a - f``: Kane's equations for every speed as if no constraint held
  (the constraint forces are what is left over: ``E = A^T lambda``);
* ``g(q) = 0``: the configuration (holonomic) constraints;
* ``A(q) u + b(q) = 0``: every constraint at velocity level (the configuration ones
  differentiated), and the acceleration level ``A a + rest(q, u) = 0``;
* ``q' = rates(q, u)``: the kinematic equations (``q' = u`` unless speeds are declared);
* ``E_r = dE/dr``: how the equations depend on the model's inputs ``r`` (``inputs F, T``),
  which enter neither the constraints nor the kinematic equations;

with their Jacobians, and ``d(A^T lambda)/dq`` (the constraint forces' stiffness).

Examples
--------
>>> import dynsym
>>> bead = dynsym.parse('''
... constants l = 1
... coordinates x, y, z
... frame N
... point O
... point P = O + x*N.x + y*N.y + z*N.z
... particle P, mass 1
... constraint x^2 + y^2 = l^2, z' = x'
... ''')
>>> ConstrainedSystem.of(bead).shape      # 3 speeds, a circle, two velocity constraints
(3, 1, 2)
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import sympy as sp
import symengine as se

from .constraints import acceleration_rest, velocity_form
from .generalized import Projector
from .inputs import with_input_values
from .kane import inertia_terms
from .sampling import changes_with
from ..errors import Diagnostic, ModelError
from ..model.model import Model
from .state import State, with_fallback
from ..model.symbols import t

#: The compiled pieces, in the order of the compiled function's output.
PIECES = ("E", "E_q", "E_u", "E_a", "g", "G", "A", "b", "B_q", "rest", "K_q", "K_u",
          "H_lambda", "E_r")


@dataclass(frozen=True, eq=False)
class ConstrainedSystem:
    """The compiled equations of one model.

    Attributes
    ----------
    state : State
        The frozen coordinates ``q``, speeds ``u`` and rates ``a``.
    parameters : tuple
        The constants (sympy symbols), in the order :meth:`evaluate` takes their values.
    holonomic : int
        The number of configuration constraints (rows of ``g``).
    ignorable : tuple
        The indices of the coordinates no piece depends on (a pendulum's azimuth about
        the vertical): their values change nothing.
    unused : tuple
        The parameters no piece depends on (a constant only an instant or a find uses):
        an operating point needs no value for them.
    """

    state: State
    parameters: tuple
    holonomic: int
    _function: object
    _layout: tuple
    _closure: object = None
    ignorable: tuple = ()
    unused: tuple = ()

    @staticmethod
    def of(model: Model) -> "ConstrainedSystem":
        """Derive and compile the pieces of ``model`` (symengine when it can, else sympy).

        Raises
        ------
        ModelError
            For a model without coordinates (nothing moves), or with prescribed
            functions of time (they have no values to compile).
        """
        if not model.coordinates:
            raise ModelError(Diagnostic(
                "the model has no coordinates: there is no motion to linearize",
                hint="declare the coordinates that move (coordinates x, theta) and the "
                     "masses they carry"))
        _refuse_prescribed(model)
        if model.input_functions:          # their values become symbols in sympy's algebra
            return _build(model, State.of(model, fast=False))
        return with_fallback(lambda fast: _build(model, State.of(model, fast)))

    @property
    def shape(self) -> tuple:
        """``(n, h, m)``: speeds, configuration constraints, velocity constraints."""
        return (len(self.state.u), self.holonomic, dict(self._layout)["A"][0])

    def evaluate(self, q, u, a, multipliers, parameters, time: float = 0.0) -> dict:
        """Every piece at one state, as numpy arrays (``name -> array``)."""
        args = np.concatenate([q, u, a, multipliers, parameters, [time]]).astype(float)
        flat = np.asarray(self._function(args), dtype=float).ravel()
        out, start = {}, 0
        for name, (rows, cols) in self._layout:
            out[name] = flat[start:start + rows * cols].reshape(rows, cols)
            start += rows * cols
        return out

    def closure(self, q, parameters, time: float = 0.0) -> tuple:
        """``(g, G)`` at the coordinates ``q``: the configuration constraints and their
        Jacobian alone (what the search for dependent coordinates evaluates, many times),
        as arrays of ``h`` and ``h x n``."""
        h, n = self.holonomic, len(q)
        if not h:
            return np.zeros(0), np.zeros((0, n))
        args = np.concatenate([q, parameters, [time]]).astype(float)
        flat = np.asarray(self._closure(args), dtype=float).ravel()
        return flat[:h], flat[h:].reshape(h, n)


def _build(model: Model, state: State) -> ConstrainedSystem:
    algebra = state.algebra
    proj = Projector(model, state)
    mass_matrix, rest_forces = inertia_terms(model, state, proj)
    forcing = proj.active_forces() + rest_forces
    accs = algebra.Matrix(list(state.accs))
    residual = mass_matrix * accs - forcing
    holonomic = [state.convert(c.residual) for c in model.constraints
                 if c.kind == "configuration"]
    A, b = velocity_form(model, state)
    n, m = len(state.u), A.rows
    qs, us = list(state.qs), list(state.us)
    if m == 0:
        A, b = algebra.zeros(0, n), algebra.zeros(0, 1)
    lambdas = [algebra.sympify(sp.Symbol(f"lambda_{i}")) for i in range(m)]
    g = algebra.Matrix(holonomic) if holonomic else algebra.zeros(0, 1)
    velocity = A * algebra.Matrix(us) + b
    rest = acceleration_rest(state, A, b) if m else algebra.zeros(0, 1)
    rates = algebra.Matrix([algebra.sympify(r) for r in state.rates])
    forces = A.T * algebra.Matrix(lambdas) if m else algebra.zeros(n, 1)

    if model.input_functions:
        residual, g, A, b, rates = (with_input_values(model, m)
                                    for m in (residual, g, A, b, rates))

    def jac(matrix, symbols):
        return state.jacobian(matrix, symbols) if matrix.rows else algebra.zeros(0, len(symbols))
    inputs = [algebra.sympify(r) for r in model.input_symbols]
    _refuse_inputs_in(model, {"a constraint": (g, A, b), "a kinematic equation": (rates,)},
                      inputs, jac)
    pieces = {"E": residual, "E_q": jac(residual, qs), "E_u": jac(residual, us),
              "E_a": mass_matrix, "g": g, "G": jac(g, qs), "A": A, "b": b,
              "B_q": jac(velocity, qs), "rest": rest, "K_q": jac(rates, qs),
              "K_u": jac(rates, us), "H_lambda": jac(forces, qs),
              "E_r": jac(residual, inputs) if inputs else algebra.zeros(n, 0)}
    parameters = tuple(c.symbol for c in model.constants) + \
        tuple(model.input_functions.values())
    args = qs + us + list(state.accs) + lambdas + \
        [algebra.sympify(p) for p in parameters] + [algebra.sympify(t)]
    layout = tuple((name, (pieces[name].rows, pieces[name].cols)) for name in PIECES)
    exprs = [e for name in PIECES for e in _entries(pieces[name])]
    closure_args = qs + [algebra.sympify(p) for p in parameters] + [algebra.sympify(t)]
    closure = _entries(pieces["g"]) + _entries(pieces["G"])
    used = set().union(*(e.free_symbols for e in exprs))
    system = ConstrainedSystem(state, parameters, len(holonomic),
                               _compile(state, args, exprs), layout,
                               _compile(state, closure_args, closure) if closure else None,
                               unused=tuple(p for p in parameters
                                            if algebra.sympify(p) not in used))
    return replace(system, ignorable=tuple(i for i, q in enumerate(qs)
                                           if q not in used or _unchanged_by(system, i)))


def _unchanged_by(system: ConstrainedSystem, index: int, samples: int = 2) -> bool:
    """Whether no piece changes with coordinate ``index`` at ``samples`` random states
    (:func:`~dynsym.eom.sampling.changes_with`; a symmetric rotor's spin angle enters the
    unsimplified pieces as ``sin(psi)^2 + cos(psi)^2``)."""
    n, _, m = system.shape
    nq, parameters = len(system.state.qs), len(system.parameters)

    def draw(rng):                       # q, u, a, multipliers; constants; t
        return np.concatenate([rng.uniform(-2, 2, nq + 2 * n + m),
                               rng.uniform(0.5, 2, parameters), rng.uniform(0, 2, 1)])

    def evaluate(args):                  # every piece, flat, at the arguments of evaluate()
        return np.asarray(system._function(args), dtype=float)
    return not changes_with(evaluate, draw, index, samples, seed=index)


def _entries(matrix) -> list:
    return [matrix[i, j] for i in range(matrix.rows) for j in range(matrix.cols)]


def _refuse_inputs_in(model: Model, places: dict, inputs: list, jac) -> None:
    """Refuse inputs that enter the constraints or the kinematic equations: B is the
    equations' dependence on the inputs alone."""
    if not inputs:
        return
    for where, matrices in places.items():
        for matrix in matrices:
            if matrix.rows and any(e != 0 for e in _entries(jac(matrix, inputs))):
                raise ModelError(Diagnostic(
                    f"an input ({', '.join(model.inputs)}) enters {where}",
                    hint="inputs may enter forces and torques only"))


def _refuse_prescribed(model: Model) -> None:
    """Refuse prescribed functions of time that are not inputs: they have no value to
    compile."""
    functions = [f.name for f in model.functions if f.name not in model.inputs]
    if functions:
        raise ModelError(Diagnostic(
            "linearizing with constraints needs equations without prescribed functions of "
            f"time ({', '.join(functions)})", hint="write them as expressions in t"))


def _compile(state: State, args, exprs):
    if state.fast:
        return se.Lambdify(args, exprs, backend="lambda", cse=True)
    function = sp.lambdify(args, [sp.sympify(e) for e in exprs], modules="numpy", cse=True)
    return lambda x: np.array(function(*x), dtype=float)
