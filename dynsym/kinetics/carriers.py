"""Which mass a load at a point acts on.

A force is applied to matter. At a particle's point it loads the particle; at a body's
mass centre, that body; at a point fixed in one body (relative to its centre, in its
frame), that body. A point that moves over the bodies, such as a disc's contact point
``K = G + rim(a, n, r)`` (the lowest point of the rim, which the disc rolls over), is in
no body, but the file ties it to one by its geometry: an applied force there acts on the
body whose mass centre the point is located from (:func:`geometric_carrier`), at the
material point of that body which coincides with it. The equations of motion, their derivations'
steps, the work and the power of the loads then take that force through the body's point
(its velocity ``v_G + w x r_GK``, :func:`working_velocity`), and the Newton-Euler queries
count it, with its moment, for that body.

A point fixed in several bodies and the centre of none (a pin joining two links) is
ambiguous: a query about one of them refuses a force there (:func:`acts_on`).

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... constants r
... coordinates x, q
... frame N
... frame D = rotate(N, y, q)
... point O
... point G = O + x*N.x + r*N.z
... point C = G - r*N.z
... body wheel: frame D, center G, mass 1, inertia 1, 1, 1
... ''')
>>> geometric_carrier(m, "C").name
'wheel'
"""

from __future__ import annotations

from ..errors import Diagnostic, ModelError
from ..expr.simplify import tidy
from ..model.kinetics import Body, Particle
from ..model.model import Model


def fixed_in(model: Model, body: Body, point: str) -> bool:
    """Whether ``point`` is ``body``'s centre or keeps its place in the body's frame
    relative to it (and is no particle's)."""
    if point == body.center:
        return True
    if model.particle_at(point) is not None:
        return False
    k = model.kinematics
    drift = k.dt(k.pos(point, body.center), body.frame)
    return all(tidy(c) == 0 for c in k.express(drift, body.frame))


def _bodies(model: Model) -> list[Body]:
    return [m for m in model.masses if isinstance(m, Body)]


def _own_mass(model: Model, point: str):
    """The particle at ``point`` or the body whose centre it is, if any."""
    return model.particle_at(point) or next(
        (b for b in _bodies(model) if b.center == point), None)


def geometric_carrier(model: Model, point: str) -> Body | None:
    """The body a point that is in none is tied to by the file's geometry: for a point
    that is no mass's own and fixed in no body, the body whose mass centre it is located
    from (its parent in the point tree: ``K = G + rim(...)``); else ``None`` (also for the
    points of a body, which carry their loads themselves, and for a point located from
    a body's other points: a spring's end sliding on a guide from a hinge)."""
    parent = model.point(point).parent
    body = next((b for b in _bodies(model) if b.center == parent), None)
    if body is None or _own_mass(model, point) is not None or any(
            fixed_in(model, b, point) for b in _bodies(model)):
        return None
    return body


def working_body(model: Model, kind: str, point: str) -> Body | None:
    """The body through whose point at ``point`` a load of ``kind`` (see
    :func:`~dynsym.kinetics.loads.labelled_forces`) works: an applied force at a point
    the file ties to a body (:func:`geometric_carrier`); else ``None``, the load working
    through the point itself. Springs, dampers and drag act at the point as placed: their
    forces, and a spring's energy, come from its own position and velocity."""
    return geometric_carrier(model, point) if kind == "applied force" else None


def working_velocity(model: Model, kind: str, point: str, frame: str):
    """The velocity relative to ``frame`` that a load of ``kind`` at ``point`` works
    through: that of its :func:`working_body`'s point there, else the point's own."""
    body = working_body(model, kind, point)
    k = model.kinematics
    return k.vel(point, frame) if body is None else k.material_vel(point, frame, body.name)


def acts_on(model: Model, mass, kind: str, point: str, span=None) -> bool:
    """Whether a load of ``kind`` (see :func:`~dynsym.kinetics.loads.labelled_forces`) at
    ``point`` acts on ``mass`` (a particle or a body): the mass of which the point is the
    own (a particle's point, a body's centre), else the one body it is fixed in, else, for
    an applied force, its :func:`working_body`.

    Raises
    ------
    ModelError
        When ``point`` is fixed in ``mass`` and in another body and is the centre of
        neither: which of them takes the load is not said.
    """
    own = _own_mass(model, point)
    if own is not None or isinstance(mass, Particle):
        return own == mass
    fixed = [b for b in _bodies(model) if fixed_in(model, b, point)]
    if mass in fixed and len(fixed) > 1:
        raise ModelError(Diagnostic(
            f"a load at point {point}, which is fixed in bodies "
            f"{', '.join(b.name for b in fixed)}: which of them it loads is not said",
            span, hint=f"apply it at a body's centre or at a point of {mass.name} alone, "
                       "or ask about the whole system"))
    return fixed == [mass] or (not fixed and working_body(model, kind, point) == mass)
