"""A robot's dynamics as a document in the recursive form, where the closed form explodes:
the robot as its DSL file, then the programs of :mod:`dynsym.eom.recursive` (given: the
output layer sits below the engines) line by line
(each link's velocity, acceleration, force and composite inertia a named intermediate
``x_k``; numbers to :data:`DIGITS` significant digits), the joint forces and the mass
matrix's entries, and forward dynamics.

Examples
--------
>>> from dynsym.model.robot import Body, Joint, Robot
>>> rod = Body(2.0, (0.0, 0.0, -1.0), ((0.0,) * 3,) * 3)
>>> robot = Robot("pendulum", "world", (Joint("q", "revolute", -1, "arm", (0, 1, 0), rod),))
>>> from dynsym.eom import recursive
>>> programs = recursive.inverse_dynamics(robot), recursive.mass_matrix(robot)
>>> doc = robot_document(robot, "coordinates q", programs, "markdown")
>>> [line for line in doc.splitlines() if line.startswith("M_{")]
['M_{q q} &= 2']
"""

from __future__ import annotations

import sympy as sp

from ..model.robot import Robot
from ..model.symbols import coordinate, derivative
from .document import WRITERS
from .latex import aligned, sum_lines
from .printing import latex

RNEA = ("The recursive Newton-Euler algorithm: outward from the base, each link's angular "
        "velocity, angular acceleration and the acceleration of its origin in its own axes "
        "(gravity as the base's acceleration -g), its mass centre's acceleration, the force "
        "m a_G and the moment about the origin; inward, each link's force and moment with "
        "its children's, projected on the joint axis: the joint force tau(q, q', q'').")
CRBA = ("The composite-rigid-body algorithm: inward, the mass, first moment and inertia "
        "about each joint of the bodies it carries; the force of a unit acceleration of "
        "each joint, carried to the base, projected on the axes on the way: M(q).")
#: Significant digits of the numbers shown (the generated code keeps them all).
DIGITS = 6
FORWARD = ("Forward dynamics solves M(q) q'' = tau - h(q, q') (LU with partial pivoting, in "
           "the generated code), with the bias forces h(q, q') = tau(q, q', 0): Coriolis, "
           "centrifugal and gravity forces. Joint damping is not part of tau.")


def _plain(robot: Robot) -> dict:
    """The programs' input symbols as the document's coordinates and rates."""
    out = {}
    for name in robot.coordinates:
        q = coordinate(name)
        out.update({sp.Symbol(f"q_{name}"): q, sp.Symbol(f"v_{name}"): derivative(q, 1),
                    sp.Symbol(f"a_{name}"): derivative(q, 2)})
    return out


def _rows(program, labels: dict, robot: Robot) -> list:
    """``x_k = ...`` for each assignment, then ``label = ...`` for each labelled output."""
    inputs = _plain(robot)

    def shown(expr):
        value = sp.sympify(expr).xreplace(inputs)
        value = value.xreplace({f: sp.Float(f, DIGITS) for f in value.atoms(sp.Float)})
        return value.xreplace({s: sp.Symbol(f"x_{{{s.name[1:]}}}") for s in value.free_symbols
                               if isinstance(s, sp.Symbol) and s.name[:1] == "x"})
    rows = []
    for name, expr in program.assignments:
        rows += aligned(f"x_{{{str(name)[1:]}}}", sum_lines(shown(expr)))
    for index, label in labels.items():
        rows += aligned(label, sum_lines(shown(program.outputs[index])))
    return rows


def robot_document(robot: Robot, dsl: str, programs, fmt: str = "latex") -> str:
    """The document of ``robot`` (``dsl``: its DSL file, listed) as LaTeX or Markdown;
    ``programs`` are its :class:`~dynsym.eom.recursive.StraightLine` programs of the
    inverse dynamics and of the mass matrix."""
    inverse, mass_matrix = programs
    writer = WRITERS[fmt]()
    names = robot.coordinates
    tau = {i: rf"\tau_{{{latex(coordinate(n))}}}" for i, n in enumerate(names)}
    mass = {i * len(names) + j: rf"M_{{{latex(coordinate(a))} {latex(coordinate(b))}}}"
            for i, a in enumerate(names) for j, b in enumerate(names) if j >= i}
    return "\n".join([
        writer.begin(f"The dynamics of the robot {robot.name}"),
        writer.section("The robot"),
        writer.paragraph(f"{robot.dof} joints ({', '.join(names)}), as a DSL file:"),
        writer.listing(dsl),
        writer.section("Inverse dynamics"), writer.paragraph(RNEA),
        writer.math(_rows(inverse, tau, robot)),
        writer.section("The mass matrix"), writer.paragraph(CRBA),
        writer.math(_rows(mass_matrix, mass, robot)),
        writer.section("Forward dynamics"), writer.paragraph(FORWARD),
        writer.end()])
