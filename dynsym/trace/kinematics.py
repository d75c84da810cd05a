"""The steps of Chapter 1's results, as a worked solution shows them.

- ``angvel(B, N)``: each frame's simple angular velocity relative to its parent, added
  along the frame tree (1.49);
- ``angacc(B, N)``: the angular velocity, then its ``N``-derivative by the transport
  theorem (1.52), the same seen from ``B`` or ``N`` (1.57);
- ``vel(P, N)`` and ``acc(P, N)``: along the chain of points from the first point to
  ``P``, each link ``P = Q + r`` taken in the frame ``r`` is written in, with origin ``Q``:
  ``v_P = v_Q + w x r + (r')_B`` (1.63) and the five-term acceleration (1.66).

Every builder takes the kinematics engine and a ``finish`` callback that turns a vector
into its final components (basis, instant, simplification); the terms of each step add up
to the engine's own result, which each step records.

Examples
--------
>>> import dynsym
>>> m = dynsym.parse('''
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + 2*A.x
... ''')
>>> k = m.kinematics
>>> steps = vel_steps(k, "P", "N", lambda v: k.express(v, "A"))
>>> [term.kind for term in steps[0].terms]
['transport', 'rotation', 'relative']
>>> steps[0].result
(0, 2*Derivative(theta(t), t), 0)
"""

from __future__ import annotations

from typing import Callable

import sympy as sp

from ..kinematics import moving_frame
from ..model.engine import Kinematics
from ..model.vector import Vector
from ..output.printing import latex
from .steps import Step, Term

Finish = Callable[[Vector], tuple]


def _name(name: str) -> str:
    return latex(sp.Symbol(name))


def quantity(letter: str, subject: str, relative_to: str, dots: int = 0) -> str:
    """``\\vec{v}_{P/N}`` and the like; ``dots`` time derivatives over the arrow."""
    symbol = rf"\vec{{{letter}}}"
    if dots:
        symbol = rf"\{'d' * dots}ot{{{symbol}}}"
    return rf"{symbol}_{{{_name(subject)}/{_name(relative_to)}}}"


def _common_frame(k: Kinematics, a: str, b: str) -> str:
    above_b = set(k.model.ancestors(b))
    return next(f for f in k.model.ancestors(a) if f in above_b)


def angvel_steps(k: Kinematics, frame: str, relative_to: str, finish: Finish) -> list[Step]:
    """``w_B/N`` as the sum of the simple angular velocities on the path from ``N`` to
    ``B`` through their common ancestor (1.49)."""
    model = k.model
    common = _common_frame(k, frame, relative_to)
    up = model.ancestors(frame)[:model.ancestors(frame).index(common)]
    down = model.ancestors(relative_to)[:model.ancestors(relative_to).index(common)]
    terms = []
    for f in reversed(up):
        parent = model.frame(f).parent
        terms.append(Term("simple", quantity(r"\omega", f, parent),
                          finish(k.angvel(f, parent))))
    for f in down:
        parent = model.frame(f).parent
        terms.append(Term("simple", "-" + quantity(r"\omega", f, parent),
                          finish(k.angvel(f, parent) * -1)))
    principle = ("addition of angular velocities (1.49)" if len(terms) > 1
                 else "simple angular velocity")
    return [Step(principle, quantity(r"\omega", frame, relative_to), tuple(terms),
                 finish(k.angvel(frame, relative_to)))]


def derivative_terms(k: Kinematics, vector: Vector, frame: str, symbol: str,
                     finish: Finish) -> tuple[Term, ...]:
    """The ``frame``-derivative of ``vector`` part by part (1.52): for the part
    ``[symbol]_P`` written in frame ``P``'s basis, the rates of its components, and
    ``w_P/frame x [symbol]_P`` when ``P`` is not ``frame``."""
    terms = []
    for part_frame, comps in vector.parts:
        part_symbol = rf"\left[{symbol}\right]_{{{_name(part_frame)}}}"
        rates = Vector.from_components(part_frame, [k.diff_t(c) for c in comps])
        terms.append(Term("rates", rf"\left(\frac{{d}}{{dt}}{part_symbol}\right)_{{"
                                   rf"{_name(part_frame)}}}", finish(rates)))
        if part_frame != frame:
            part = Vector(((part_frame, comps),))
            terms.append(Term("rotation",
                              quantity(r"\omega", part_frame, frame) + rf"\times {part_symbol}",
                              finish(k.cross(k.angvel(part_frame, frame), part))))
    return tuple(terms)


def angacc_steps(k: Kinematics, frame: str, relative_to: str, finish: Finish) -> list[Step]:
    """The angular velocity, then its derivative by the transport theorem (1.52, 1.57)."""
    omega = quantity(r"\omega", frame, relative_to)
    terms = derivative_terms(k, k.angvel(frame, relative_to), relative_to, omega, finish)
    return angvel_steps(k, frame, relative_to, finish) + [
        Step("transport theorem (1.52); the same seen from either frame (1.57)",
             quantity(r"\alpha", frame, relative_to), terms,
             finish(k.angacc(frame, relative_to)),
             setting=f"derivative in {relative_to}; [ ]_X is the part written in X's basis")]


def _links(k: Kinematics, point: str):
    """``(Q, P, B)`` for each link ``P = Q + r`` from the first point out to ``point``, with
    ``B`` the frame ``r`` is (first) written in; links with ``r = 0`` are skipped."""
    chain = list(reversed(k.model.point_ancestors(point)))
    for parent, child in zip(chain, chain[1:]):
        offset = k.model.point(child).offset
        if offset.parts:
            yield parent, child, offset.parts[0][0]


def _origin_step(k: Kinematics, letter: str, frame: str, finish: Finish) -> list[Step]:
    """The motion of the first point seen from ``frame`` (none when ``frame`` is the
    Newtonian frame, where the first point is fixed)."""
    origin = k.model.origin.name
    value = (k.vel if letter == "v" else k.acc)(origin, frame)
    if value.is_zero:
        return []
    return [Step("the first point is fixed in the Newtonian frame",
                 quantity(letter, origin, frame), (), finish(value))]


def _link_symbols(letter: str, parent: str, child: str, moving: str, frame: str) -> dict:
    r, w = quantity("r", child, parent), quantity(r"\omega", moving, frame)
    w_rate = quantity(r"\omega", moving, frame, dots=1)
    rate = rf"\left({quantity('r', child, parent, dots=1)}\right)_{{{_name(moving)}}}"
    second = rf"\left({quantity('r', child, parent, dots=2)}\right)_{{{_name(moving)}}}"
    return {"transport": quantity(letter, parent, frame),
            "rotation": rf"{w}\times {r}",
            "relative": rate if letter == "v" else second,
            "euler": rf"{w_rate}\times {r}",
            "centripetal": rf"{w}\times\left({w}\times {r}\right)",
            "coriolis": rf"2\,{w}\times{rate}"}


def _moving_frame_step(k: Kinematics, letter: str, point: str, frame: str, moving: str,
                       origin: str, finish: Finish) -> Step:
    split = (moving_frame.velocity_terms if letter == "v"
             else moving_frame.acceleration_terms)
    symbols = _link_symbols(letter, origin, point, moving, frame)
    terms = tuple(Term(part.name, symbols[part.name], finish(part.value), part.formula)
                  for part in split(k, point, frame, moving, origin))
    principle = ("velocity in a moving frame (1.63)" if letter == "v"
                 else "five-term acceleration in a moving frame (1.66)")
    value = (k.vel if letter == "v" else k.acc)(point, frame)
    return Step(principle, quantity(letter, point, frame), terms, finish(value),
                setting=f"moving frame {moving} with origin {origin}")


def _point_steps(letter: str, k: Kinematics, point: str, frame: str,
                 finish: Finish) -> list[Step]:
    steps = _origin_step(k, letter, frame, finish)
    for parent, child, moving in _links(k, point):
        steps.append(_moving_frame_step(k, letter, child, frame, moving, parent, finish))
    return steps


def vel_steps(k: Kinematics, point: str, frame: str, finish: Finish) -> list[Step]:
    """``v_P/N`` link by link along the chain of points (1.63)."""
    return _point_steps("v", k, point, frame, finish)


def acc_steps(k: Kinematics, point: str, frame: str, finish: Finish) -> list[Step]:
    """``a_P/N`` link by link along the chain of points, five terms each (1.66)."""
    return _point_steps("a", k, point, frame, finish)


def via_steps(letter: str, k: Kinematics, point: str, frame: str, moving: str, origin: str,
              finish: Finish) -> list[Step]:
    """One moving-frame step through the frame the user chose (``find ... via B from Q``)."""
    return [_moving_frame_step(k, letter, point, frame, moving, origin, finish)]
