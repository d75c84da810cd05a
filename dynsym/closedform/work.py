"""Work of forces between configurations, the conservative test and the potential function
(seed 3.1-3.27).

A force ``F`` at a point ``P`` does the work ``W = Integral(F . dr)`` along ``P``'s path.
Written in the model's coordinates, ``dr = sum(dr/dq_i dq_i)`` and the integrand is
``sum(Q_i dq_i)`` with the generalized forces ``Q_i = F . dr/dq_i`` (``= F . dv/dq_i'``).
The path between two configurations (two instants) is the straight line in the
coordinates, ``q(s) = q1 + s (q2 - q1)``; with Cartesian coordinates it is the straight
segment in space. The force is conservative when ``sum(Q_i dq_i)`` is exact: every
``dQ_j/dq_i - dQ_i/dq_j`` vanishes (for Cartesian ``x, y, z`` these are the components of
``curl F``, 3.19-3.21); then the work depends on the end points only and the potential
energy is ``V(q) = Integral_q^R Q . dq`` from a reference configuration ``R`` (3.39).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... coordinates x, y
... frame N
... point O
... point P = O + x*N.x + y*N.y
... ''')
>>> x, y = m.generalized_coordinates
>>> F = Vector.from_components("N", [2*x, 0, 0])
>>> work(m, generalized_forces(m, F, "P"), {x: 0, y: 0}, {x: 3, y: 1})
9
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..kinetics.carriers import working_velocity
from ..kinetics.loads import (extra_potential, frame_torques, joint_angvel, labelled_forces,
                              potential_energy)
from ..kinetics.momentum import kinetic_energy, varying_mass
from ..model.model import Model
from ..model.symbols import derivative, freeze, t, time_functions
from ..model.vector import Vector
from ..expr.instant import at_instant
from ..expr.values import Answer
from .answer import NoClosedForm, step, term


def _fail(message: str, hint: str | None = None, kind=ModelError):
    raise kind(Diagnostic(message, hint=hint))


def _partial(vector: Vector, rate) -> Vector:
    return vector.applyfunc(lambda c: sp.diff(c, rate))


def generalized_forces(model: Model, force: Vector, point: str,
                       kind: str = "applied force") -> tuple:
    """``Q_i = F . dv_P/dq_i'`` for each coordinate of ``model``, ``v_P`` the velocity a
    load of ``kind`` at ``point`` works through
    (:func:`~dynsym.kinetics.carriers.working_velocity`: at a contact point, the body's)."""
    k = model.kinematics
    velocity = working_velocity(model, kind, point, model.newtonian.name)
    return tuple(k.dot(force, _partial(velocity, derivative(q, 1)))
                 for q in model.generalized_coordinates)


def load_forces(model: Model, conservative: bool = True) -> tuple:
    """The generalized forces of the loads of the model (forces, couples and ``potential``
    statements; with ``conservative=False`` only the non-conservative ones): the integrand
    of the work done on the whole system."""
    k = model.kinematics
    newtonian = model.newtonian.name
    coords = model.generalized_coordinates
    extra = extra_potential(model) if conservative else sp.Integer(0)
    totals = [-sp.diff(extra, q) for q in coords]
    for kind, point, force in labelled_forces(model, conservative):
        totals = [a + b for a, b in zip(totals, generalized_forces(model, force, point, kind))]
    for frame, couple in frame_torques(model, conservative):
        omega = joint_angvel(model, frame, newtonian)
        totals = [a + k.dot(couple, _partial(omega, derivative(q, 1)))
                  for a, q in zip(totals, coords)]
    return tuple(totals)


def force_work(model: Model, force: Vector, point: str, start: dict, end: dict) -> Answer:
    """The work of ``force`` at ``point`` from ``start`` to ``end`` (see :func:`work`),
    with its generalized forces as the step.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("coordinates x, y\\nframe N\\npoint O\\npoint P = O + x*N.x + y*N.y")
    >>> x, y = m.generalized_coordinates
    >>> answer = force_work(m, Vector.from_components("N", [2*x, 0, 0]), "P", {x: 0}, {x: 3})
    >>> answer.value, [(t.formula, t.value) for t in answer.steps[0].terms]
    (9, [('Q_x', (2*x(t),)), ('Q_y', (0,))])
    """
    forces = generalized_forces(model, force, point)
    value = work(model, forces, start, end)
    terms = tuple(term(f"generalized force of {q.func}", rf"Q_{{{q.func}}}", f, f"Q_{q.func}")
                  for q, f in zip(model.generalized_coordinates, forces))
    return Answer(value, (step("work along the straight path in the coordinates: "
                               "W = Integral(sum Q_i dq_i), Q_i = F . dv/dq_i'", "W", value,
                               terms, r"\int \sum_i Q_i\,dq_i"),))


def load_work(model: Model, start: dict, end: dict) -> Answer:
    """The work of every load from ``start`` to ``end``: the conservative loads' by their
    potential energy, ``V(start) - V(end)`` (path-independent, and exact where the path
    integral of a spring with a natural length would be slow), the others' along the
    straight path. Its steps end with the work-energy principle, ``T1 + V1 + W_nc = T2 +
    V2``, each energy in its state.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("constants m, g\\ncoordinates y\\nframe N\\npoint O\\n"
    ...                  "point P = O + y*N.y\\nparticle P, mass m\\ngravity -g*N.y")
    >>> y = m.generalized_coordinates[0]
    >>> answer = load_work(m, {y: 2, y.diff(): 0}, {y: 0})
    >>> answer.value, [t.formula for t in answer.steps[-1].terms]
    (2*g*m, ['T1', 'V1', 'W_nc', '-V2'])
    """
    given = model.given_values
    V = potential_energy(model)
    V1, V2 = (sp.simplify(at_instant(V, s, given)) for s in (start, end))
    rest = work(model, load_forces(model, conservative=False), start, end)
    value = sp.simplify(V1 - V2 + rest)
    nonconservative = term("work of the non-conservative loads", r"W_{\mathrm{nc}}", rest,
                           "W_nc")
    potentials = (term("potential energy in the first state", "V_1", V1, "V1"),
                  term("potential energy in the second state", "-V_2", -V2, "-V2"))
    steps = (step("work of the loads: the conservative ones by their potential energy",
                  "W", value, (potentials[0], potentials[1], nonconservative)),)
    T1 = _kinetic_energy_at(model, start)
    if T1 is not None:
        steps += (step("work-energy principle (3.4): T2 = T1 + V1 + W_nc - V2", "T_2",
                       sp.simplify(T1 + value),
                       (term("kinetic energy in the first state", "T_1", T1, "T1"),
                        potentials[0], nonconservative, potentials[1])),)
    return Answer(value, steps)


def _kinetic_energy_at(model: Model, state: dict):
    """``T`` in ``state``, or ``None`` where the work-energy principle does not give the
    second state's energy: a mass that changes with the motion, or a rate the state does
    not give."""
    if varying_mass(model) is not None:
        return None
    value = sp.simplify(at_instant(kinetic_energy(model), state, model.given_values))
    return None if time_functions(value) else value


def curl(model: Model, forces) -> sp.Matrix:
    """``C_ij = dQ_j/dq_i - dQ_i/dq_j``: zero when the forces ``Q`` have a potential.

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("coordinates x, y\\nframe N\\npoint O\\npoint P = O + x*N.x + y*N.y")
    >>> x, y = m.generalized_coordinates
    >>> curl(m, (-y, x))                   # a swirl: curl_z = 2
    Matrix([
    [ 0, 2],
    [-2, 0]])
    """
    coords = model.generalized_coordinates
    n = len(coords)
    return sp.Matrix(n, n, lambda i, j: sp.simplify(sp.diff(forces[j], coords[i])
                                                     - sp.diff(forces[i], coords[j])))


def _path(coords, start: dict, end: dict):
    """``(q(s), q'(s), s, upper limit of s)`` of the straight path from ``start`` to
    ``end``; a coordinate the end leaves out keeps its start value; an end at infinity runs
    the coordinates it names to infinity (alone)."""
    s = sp.Dummy("s", nonnegative=True)
    position, step = {}, {}
    infinite = [q for q, v in end.items() if v in (sp.oo, -sp.oo)]
    if infinite and len(end) > len(infinite):
        _fail("a reference at infinity cannot also fix other coordinates",
              hint="give the other coordinates in a separate reference")
    for q in coords:
        a = start.get(q, q)
        b = end.get(q, a)
        step[q] = sp.sign(b) if q in infinite else b - a
        position[q] = a + s * step[q]
    return position, step, s, (sp.oo if infinite else sp.Integer(1))


def _check_rates(forces, rates) -> None:
    """Refuse forces that depend on how fast the path is run (their work is not a
    function of the path): only the direction of the velocity may enter, as in friction."""
    scale = sp.Dummy("lam", positive=True)
    for f in forces:
        scaled = f.xreplace({r: scale * r for r in rates})
        if sp.simplify(sp.diff(scaled, scale)) != 0:
            _fail("the work of a force that depends on the speed is not fixed by the path",
                  hint="integrate the motion instead (motion(...)), or give the force of "
                       "position (and of the direction of motion) alone")


def work(model: Model, forces, start: dict, end: dict) -> sp.Expr:
    """``Integral(sum(Q_i dq_i))`` along the straight path from ``start`` to ``end``
    (``{q: value}``; the rates of the path point from start to end). A coordinate that
    neither end gives keeps its value along the path.

    Raises
    ------
    ModelError
        A force depends on time or on the speed (not only the direction of motion).
    NoClosedForm
        sympy cannot evaluate the integral.
    """
    coords = model.generalized_coordinates
    frozen = {q: sp.Dummy(str(q.func), real=True) for q in coords}
    rates = {derivative(q, 1): sp.Dummy(f"{q.func}'", real=True) for q in coords}
    along = {q: sp.Dummy(str(q.func), real=True) for q in coords}      # on the path
    forces = [sp.sympify(f).xreplace({**rates, **along}) for f in forces]
    if any(t in freeze(f)[0].free_symbols for f in forces):
        _fail("the work along a path is not defined for a force that depends on time",
              hint="use impulse(...) or integrate the motion")
    _check_rates(forces, rates.values())
    ends = [{frozen[q]: sp.sympify(v).xreplace(frozen) for q, v in values.items()
             if q in frozen} for values in (start, end)]
    position, step, s, upper = _path(tuple(frozen.values()), *ends)
    integrand = sum((f * step[frozen[q]] for f, q in zip(forces, coords)), sp.Integer(0))
    integrand = integrand.xreplace({**{rates[derivative(q, 1)]: step[frozen[q]]
                                       for q in coords},
                                    **{along[q]: position[frozen[q]] for q in coords}})
    result = sp.integrate(sp.simplify(integrand), (s, 0, upper), conds="none")
    if result.has(sp.Integral) or result.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
        _fail("the work integral has no closed form (or diverges)",
              hint="check the reference point, or evaluate the work numerically",
              kind=NoClosedForm)
    result = result.xreplace({x: q for q, x in frozen.items()})
    return sp.simplify(result)


def potential_function(model: Model, forces, reference: dict) -> sp.Expr:
    """``V(q) = Integral_q^R Q . dq``, zero at the reference ``R`` (``F = -grad V``).

    Raises
    ------
    ModelError
        The forces are not conservative (their curl is not zero).

    Examples
    --------
    >>> import dynsym
    >>> m = dynsym.parse("coordinates x, y\\nframe N\\npoint O\\npoint P = O + x*N.x + y*N.y")
    >>> x, y = m.generalized_coordinates
    >>> potential_function(m, (-2*x, -3), {x: 0, y: 0})     # a spring and a weight
    x(t)**2 + 3*y(t)
    """
    if not curl(model, forces).is_zero_matrix:
        _fail("the force is not conservative: its curl is not zero, so it has no potential",
              hint="find curl(F, P); the work then depends on the path")
    here = {q: q for q in model.generalized_coordinates}
    return work(model, forces, here, reference)
