"""The state matrix of a constrained model in its independent states.

At an operating point (:mod:`dynsym.eom.operating`) the constraints are linearized,
``G dq = 0`` and ``A du + B_q dq = 0``, which gives the coordinates and speeds from the
independent ones: ``dq = C_q dq_i`` with ``dq_d = -G_d^-1 G_i dq_i``, and
``du = P du_i + D dq`` with ``P = [I; -A_d^-1 A_i]`` (the admissible speeds) and
``D = [0; -A_d^-1 B_q]``. The equations ``E = A^T lambda`` projected on the admissible
motions, ``P^T E = 0``, linearize to ``P^T (dE - d(A^T) lambda0) = 0`` (Kane's equations
with the constraint forces' stiffness ``H = d(A^T lambda0)/dq``; the variation of ``P``
drops out because ``A P = 0``). With ``X = [[C_q, 0], [D C_q, P]]`` mapping the
independent states ``z = (dq_i, du_i)`` to ``(dq, du)``:

    dq'    = [K_q, K_u] X z                                   (the kinematic equations)
    du_i'  = -(P^T M P)^-1 P^T (M D dq' + [E_q - H, E_u] X z + E_r dr)

where ``dr`` are the changes of the model's inputs (``inputs F, T``), which gives the
input matrix ``B``: ``z' = A z + B dr`` with ``B = [0; -(P^T M P)^-1 P^T E_r]``.

This is the linearization of Peterson, Gede and Hubbard (2014), "Symbolic linearization of
equations of motion of constrained multibody systems", Multibody Syst. Dyn. 33, written
with the multipliers of the operating point instead of the derivatives of the projection.

Examples
--------
>>> import dynsym, numpy as np
>>> m = dynsym.parse('''
... constants r = 1, m = 2, g = 9.81
... coordinates x, theta
... frame N
... frame D = rotate(N, z, theta)
... point O
... point G = O + x*N.x
... body disc: frame D, center G, mass m, inertia disc(r)
... spring G, O: 3
... constraint x' + r*theta' = 0
... instant rest: x = 0, theta = 0
... ''')
>>> linear = linear_model(m, dict(m.instant("rest").values))
>>> linear.states
('x', 'theta', "x'")
>>> np.round(sorted(np.linalg.eigvals(linear.matrix).imag), 6)   # 3/(m + m/2) = 1
array([-1.,  0.,  1.])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import Diagnostic, ModelError, Span
from ..model.model import Model
from ..output.model_latex import linear_model_latex
from .inputs import input_point
from .operating import OperatingPoint, located, operating_point
from .spectrum import eigenvalues
from .system import ConstrainedSystem


#: Relative unbalanced generalized force below which an operating point is steady.
STEADY_TOLERANCE = 1e-8


@dataclass(frozen=True)
class LinearModel:
    """``z' = matrix z + input_matrix r`` in the independent states ``states`` (names:
    coordinates, then the speeds' names with a prime or a declared speed's name), at
    ``point``; ``inputs`` names the columns of ``input_matrix`` (the model's inputs)."""

    matrix: np.ndarray
    states: tuple
    point: OperatingPoint
    input_matrix: np.ndarray | None = None
    inputs: tuple = ()

    @property
    def B(self) -> np.ndarray:
        """The input matrix (``len(states)`` rows, one column per input)."""
        if self.input_matrix is None:
            return np.zeros((len(self.states), 0))
        return self.input_matrix

    def _repr_latex_(self) -> str:
        """The states, inputs and matrices (Jupyter's display)."""
        return f"$\\displaystyle {linear_model_latex(self)}$"

    @property
    def unbalanced(self) -> float:
        """The size of the generalized forces the operating point leaves unbalanced
        (``|E_i - A_i^T lambda|`` in the independent rows), relative to the model's scale
        of mass and stiffness; 0 (below :data:`STEADY_TOLERANCE`) at an equilibrium or a
        steady motion. Elsewhere the linearized motion has a constant forcing: it drifts
        from the point, and the eigenvalues describe the motion about a shifted
        equilibrium, if there is one."""
        pieces = self.point.pieces
        scale = max([1.0] + [float(np.abs(pieces[k]).max(initial=0.0)) for k in ("E_a", "E_q")])
        size = self.point.steady_residual / scale
        return size if size > STEADY_TOLERANCE else 0.0

    def eigenvalues(self, zeros: bool = False) -> np.ndarray:
        """The eigenvalues, sorted by real part, then imaginary part; with ``zeros`` those
        the matrix says are zero exactly 0 (:func:`~dynsym.eom.spectrum.eigenvalues`: a
        report at one instant), else the solver's (a sweep reads the signs of the small
        ones near a crossing)."""
        return _sorted(eigenvalues(self.matrix) if zeros else np.linalg.eigvals(self.matrix))

    def essential(self, tolerance: float = 1e-9) -> "LinearModel":
        """Without the states nothing depends on (zero columns, e.g. a position on the
        ground or a wheel's angle): each removed state only adds an eigenvalue 0, so the
        rest keeps its eigenvalues (see :func:`essential_states`)."""
        return self.restricted(essential_states([self.matrix], tolerance))

    def restricted(self, keep) -> "LinearModel":
        """The model in the states ``keep`` (indices) only."""
        keep = list(keep)
        return LinearModel(self.matrix[np.ix_(keep, keep)],
                           tuple(self.states[k] for k in keep), self.point,
                           self.B[keep, :], self.inputs)


def essential_states(matrices, tolerance: float = 1e-9) -> list:
    """Indices of the states some other state depends on, in every one of ``matrices``.

    A state whose column is zero (below ``tolerance`` times the largest entry) among the
    states kept is removed, repeatedly; the submatrix of the rest has the same eigenvalues
    but for the zeros of the removed states (the matrix is block triangular)."""
    keep = list(range(matrices[0].shape[0]))
    scales = [max(np.abs(a).max(), 1.0) for a in matrices]
    while True:
        idle = [k for k in keep
                if all(np.abs(a[keep, k]).max(initial=0.0) <= tolerance * s
                       for a, s in zip(matrices, scales))]
        if not idle:
            return keep
        keep = [k for k in keep if k not in idle]


def _sorted(values) -> np.ndarray:
    return np.array(sorted(values, key=lambda z: (round(z.real, 12), z.imag)))


#: The problem of an operating point where the linearized equations have no value.
UNDEFINED = Diagnostic("the equations are not defined at the operating point",
                       hint="a direction of zero length? (a spring or damper whose ends meet)")


def reduce(system: ConstrainedSystem, point: OperatingPoint, names: tuple,
           inputs: tuple = ()) -> LinearModel:
    """The state and input matrices in ``(dq_i, du_i)`` at ``point`` (``names``: the
    states' names, ``inputs``: the inputs')."""
    p = point.pieces
    n = len(point.q)
    qi, qd = list(point.independent_coordinates), list(point.dependent_coordinates)
    ui, ud = list(point.independent_speeds), list(point.dependent_speeds)
    C_q = _embed(n, qi, qd, -_solve(p["G"][:, qd], p["G"][:, qi]))
    P = _embed(n, ui, ud, -_solve(p["A"][:, ud], p["A"][:, ui]))
    D = np.zeros((n, n))
    D[ud, :] = -_solve(p["A"][:, ud], p["B_q"])
    X = np.block([[C_q, np.zeros((n, len(ui)))], [D @ C_q, P]])
    rates = np.hstack([p["K_q"], p["K_u"]]) @ X
    M = p["E_a"]
    stiffness = np.hstack([p["E_q"] - p["H_lambda"], p["E_u"]]) @ X
    if not all(np.isfinite(x).all() for x in (rates, M, stiffness)):
        raise ModelError(UNDEFINED)
    reduced_mass = P.T @ M @ P
    if 1 / np.linalg.cond(reduced_mass) < 1e-14:
        raise ModelError(Diagnostic("the mass matrix in the independent speeds is singular "
                                    "at the operating point",
                                    hint="a massless degree of freedom, or coordinates "
                                         "singular at this configuration (spherical angles "
                                         "at the pole)?"))
    dependent = D @ rates
    dependent[ud, :] -= _solve(p["A"][:, ud], _moving_constraints(system, point, X))
    accelerations = -np.linalg.solve(reduced_mass, P.T @ (M @ dependent + stiffness))
    forced = -np.linalg.solve(reduced_mass, P.T @ p["E_r"])
    return LinearModel(np.vstack([rates[qi, :], accelerations]), names, point,
                       np.vstack([np.zeros((len(qi), forced.shape[1])), forced]), inputs)


def _moving_constraints(system: ConstrainedSystem, point: OperatingPoint,
                        X: np.ndarray) -> np.ndarray:
    """What the reference motion adds to the linearized acceleration constraints
    ``A da + d(rest) = 0`` beyond ``B_q dq'`` (columns: the independent states): the rates
    of ``B_q`` and ``A`` along the motion times ``dq`` and ``du``, and ``d(A a0)/dq dq``.
    Zero at an equilibrium; in a steady turn the constraints' axes turn with the heading
    (a cart's wheels, a disc rolling in a circle), and the dependent accelerations change
    with it (central differences along the motion; ``B_q`` is linear in the speeds, so
    ``d(A a0)/dq`` is ``B_q`` at ``u = a0`` less ``B_q`` at ``u = 0``)."""
    p, n = point.pieces, len(point.q)
    correction = np.zeros((p["A"].shape[0], n))
    rates = p["K_u"] @ point.u
    if not correction.size or not (rates.any() or point.a.any()):
        return correction @ X[:n]

    def at(q, u, time):
        return system.evaluate(q, u, point.a, point.multipliers, point.parameters, time)
    along = np.zeros((p["A"].shape[0], n))
    if rates.any():
        step = 1e-3 / np.linalg.norm(np.append(rates, 1.0))
        pieces = {k: at(point.q + k * step * rates, point.u, point.time + k * step)
                  for k in (-2, -1, 1, 2)}

        def rate(name):         # central differences, Richardson's extrapolation: O(h^4)
            return (8 * (pieces[1][name] - pieces[-1][name])
                    - (pieces[2][name] - pieces[-2][name])) / (12 * step)
        correction += rate("B_q")
        along = rate("A")
    if point.a.any():
        correction += at(point.q, point.a, point.time)["B_q"] - at(
            point.q, np.zeros(n), point.time)["B_q"]
    return correction @ X[:n] + along @ X[n:]


def _solve(block, rhs) -> np.ndarray:
    return np.linalg.solve(block, rhs) if block.size else np.zeros((0, rhs.shape[1]))


def _embed(n: int, independent, dependent, solved) -> np.ndarray:
    """The n x len(independent) matrix with I in the independent rows and ``solved`` in
    the dependent ones."""
    out = np.zeros((n, len(independent)))
    out[independent, range(len(independent))] = 1.0
    if dependent:
        out[dependent, :] = solved
    return out


def state_names(system: ConstrainedSystem, point: OperatingPoint) -> tuple:
    """The independent states' names: coordinates, then speeds."""
    state = system.state
    return tuple([str(state.q[i]) for i in point.independent_coordinates]
                 + [str(state.u[i]) for i in point.independent_speeds])


def linear_model(model: Model, values: dict, system: ConstrainedSystem | None = None,
                 at: Span | None = None) -> LinearModel:
    """The linearized model about the instant's ``values`` (see the module's text).

    Parameters
    ----------
    model : Model
    values : dict
        The instant's values: coordinates, rates, accelerations, constants, ``t``.
    system : ConstrainedSystem, optional
        The compiled equations, to reuse across many operating points.
    at : Span, optional
        The instant's line, where the problems of its values are reported.
    """
    try:
        system = system or ConstrainedSystem.of(model)
    except ModelError as error:      # no coordinates, prescribed functions: at the instant
        raise ModelError(located(error, at)) from None
    point = operating_point(system, model, input_point(model, values), at)
    try:
        linear = reduce(system, point, state_names(system, point), model.inputs)
    except ModelError as error:      # a singular mass matrix: at the instant
        raise ModelError(located(error, at)) from None
    _check_time_invariant(system, linear, at)
    return linear


#: The step along the reference motion, and the largest relative rate of change of the
#: state matrix's essential part that still counts as constant.
DRIFT_STEP, DRIFT_TOLERANCE = 1e-6, 1e-5


def _check_time_invariant(system: ConstrainedSystem, linear: LinearModel,
                          at: Span | None = None) -> None:
    """Refuse a linearization that changes along the reference motion (in the states
    that matter): its eigenvalues would say nothing about stability. This happens when a
    coordinate that moves at the operating point (a wheel's angle) enters the equations,
    e.g. speeds measured in a spinning wheel's axes, or when nothing moves and the
    equations hold time explicitly (a support driven by ``a*cos(w*t)``)."""
    keep = essential_states([linear.matrix])
    later = reduce(system, linear.point.advanced(system, DRIFT_STEP), linear.states)
    change = np.abs(later.matrix - linear.matrix)[np.ix_(keep, keep)].max(initial=0.0)
    scale = max(np.abs(linear.matrix).max(), 1.0)
    if change / DRIFT_STEP > DRIFT_TOLERANCE * scale:
        point = linear.point
        rates = point.pieces["K_u"] @ point.u
        moving = [str(q) for q, r in zip(system.state.q, rates) if abs(r) > 1e-12]
        if not moving:
            raise ModelError(Diagnostic(
                "the linearization changes with time: the equations hold t explicitly "
                "(a prescribed motion or load), so its eigenvalues at one instant say "
                "nothing about stability", at,
                hint="a periodically driven system's stability is a Floquet problem: "
                     "simulate it from near the instant (dynsym simulate)"))
        raise ModelError(Diagnostic(
            "the linearization changes along the reference motion (it is not a steady "
            "motion in these variables)", at,
            hint="the coordinates moving there (" + ", ".join(moving) + ") must not enter "
                 "the equations: measure speeds in axes that do not spin with a wheel"))
