"""How a frame is oriented relative to its parent: a sequence of steps.

Each step maps the components of a vector in the previous (intermediate) basis to the
next: ``dcm()`` returns ``C`` with ``[v]_next = C [v]_previous`` (sympy's ``B.dcm(A)``
convention, the seed's ``[phi][theta][psi] R = r``, Eq. 1.103), and ``angvel(diff_t)``
returns the angular velocity of the next basis relative to the previous one, in the next
basis. Angular velocities of a sequence add (the seed's Eq. 1.49).

Examples
--------
>>> import sympy as sp
>>> th = sp.Symbol("theta")
>>> AxisRotation((0, 0, 1), th).dcm()
Matrix([
[ cos(theta), sin(theta), 0],
[-sin(theta), cos(theta), 0],
[          0,          0, 1]])
>>> [s.axis for s in euler_steps("zxz", (1, 2, 3))]
[(0, 0, 1), (1, 0, 0), (0, 0, 1)]
"""

from __future__ import annotations

import functools
import operator
from dataclasses import dataclass
from typing import Callable

import sympy as sp

from .symbols import t

DiffT = Callable[[sp.Expr], sp.Expr]

UNIT_AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}

#: The twelve body-fixed rotation sequences: six Tait-Bryan, six proper Euler.
EULER_SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                   "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")


def skew(w) -> sp.Matrix:
    """The cross-product matrix: ``skew(w) @ v == w x v``."""
    x, y, z = w
    return sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])


def unskew(m: sp.Matrix) -> tuple:
    """The vector ``w`` of a skew-symmetric ``m == skew(w)``."""
    return (m[2, 1], m[0, 2], m[1, 0])


#: The unit axes, whose rotations are written out.
_BASIS = tuple(UNIT_AXES.values())


def basis_rotation(i: int, c, s, zeros):
    """The direction cosines of a rotation about the ``i``-th unit axis with cosine ``c``
    and sine ``s`` (Rodrigues' formula written out), in the algebra of ``zeros``.

    Examples
    --------
    >>> import symengine as se
    >>> q = se.Symbol("q")
    >>> basis_rotation(2, se.cos(q), se.sin(q), se.zeros)
    [cos(q), sin(q), 0]
    [-sin(q), cos(q), 0]
    [0, 0, 1]
    <BLANKLINE>
    """
    j, k = (i + 1) % 3, (i + 2) % 3
    m = zeros(3, 3)
    m[i, i], m[j, j], m[k, k], m[j, k], m[k, j] = 1, c, c, s, -s
    return m


@dataclass(frozen=True)
class AxisRotation:
    """A right-handed rotation by ``angle`` about the unit ``axis`` (same components in
    both bases, since the axis is fixed in both)."""

    axis: tuple
    angle: sp.Expr

    @property
    def basis_axis(self) -> int | None:
        """The index (0, 1, 2) of the unit basis axis rotated about, else ``None``."""
        axis = tuple(self.axis)
        if axis in _BASIS and all(isinstance(a, (int, sp.Integer)) for a in axis):
            return _BASIS.index(axis)
        return None

    def dcm(self) -> sp.Matrix:
        c, s = sp.cos(self.angle), sp.sin(self.angle)
        if self.basis_axis is not None and not c.is_Float:
            return basis_rotation(self.basis_axis, c, s, sp.zeros)
        u = sp.Matrix(self.axis)
        active = c * sp.eye(3) + s * skew(self.axis) + (1 - c) * (u * u.T)  # Rodrigues
        return active.T

    def angvel(self, diff_t: DiffT) -> tuple:
        rate = diff_t(self.angle)
        return tuple(rate * sp.sympify(a) for a in self.axis)


@dataclass(frozen=True)
class FixedDcm:
    """A constant change of basis (e.g. relabelling axes), no rotation rate."""

    matrix: sp.ImmutableMatrix

    def dcm(self) -> sp.Matrix:
        return sp.Matrix(self.matrix)

    def angvel(self, diff_t: DiffT) -> tuple:
        return (sp.Integer(0),) * 3


@dataclass(frozen=True)
class ExplicitDcm:
    """A basis given by its direction cosines as functions of time.

    ``angular_velocity`` may be given (components in the new basis); otherwise it is
    computed from ``skew(w) = -C' C^T`` (Poisson's equation).
    """

    matrix: sp.ImmutableMatrix
    angular_velocity: tuple | None = None

    def dcm(self) -> sp.Matrix:
        return sp.Matrix(self.matrix)

    def angvel(self, diff_t: DiffT) -> tuple:
        if self.angular_velocity is not None:
            return self.angular_velocity
        c = sp.Matrix(self.matrix)
        return unskew(-c.applyfunc(diff_t) * c.T)


@dataclass(frozen=True)
class Spin:
    """A basis known only through its angular velocity ``omega`` (components in the new
    basis). Its direction cosines are unknown functions of time ``C_<frame>_<ij>(t)``,
    whose derivatives follow Poisson's equation ``C' = -skew(omega) C``."""

    frame: str
    omega: tuple

    def functions(self) -> sp.Matrix:
        return sp.Matrix(3, 3, lambda i, j: sp.Function(f"C_{self.frame}_{i + 1}{j + 1}",
                                                         real=True)(t))

    def dcm(self) -> sp.Matrix:
        return self.functions()

    def angvel(self, diff_t: DiffT) -> tuple:
        return self.omega

    def derivative_rules(self) -> dict:
        c = self.functions()
        rates = -skew(self.omega) * c
        return {sp.Derivative(c[i, j], t): rates[i, j] for i in range(3) for j in range(3)}


Step = AxisRotation | FixedDcm | ExplicitDcm | Spin


def euler_steps(sequence: str, angles) -> tuple[AxisRotation, ...]:
    """The three body-fixed rotations of an Euler or Tait-Bryan ``sequence`` ("zxz")."""
    if sequence not in EULER_SEQUENCES:
        raise ValueError(f"unknown rotation sequence {sequence!r}")
    return tuple(AxisRotation(UNIT_AXES[a], angle) for a, angle in zip(sequence, angles))


def inverse(step: Step) -> Step:
    """The step that undoes ``step`` (for composing direction cosines only)."""
    if isinstance(step, AxisRotation):
        return AxisRotation(step.axis, -step.angle)
    return FixedDcm(sp.ImmutableMatrix(step.dcm().T))


def merge_rotations(steps) -> list:
    """Merge successive rotations about the same axis: ``R(u, a) R(u, b) = R(u, a + b)``
    (about the last one's axis)."""
    return [run[0] if len(run) == 1 else AxisRotation(
        run[-1].axis, functools.reduce(operator.add, (step.angle for step in run)))
        for run in rotation_runs(steps)]


def rotation_runs(steps) -> list[list]:
    """``steps`` in runs of successive rotations about the same axis, each other step a
    run of its own: the steps :func:`merge_rotations` merges into one.

    Examples
    --------
    >>> a, b, c = sp.symbols("a b c")
    >>> z, x = UNIT_AXES["z"], UNIT_AXES["x"]
    >>> [len(run) for run in rotation_runs([AxisRotation(z, a), AxisRotation(z, b),
    ...                                     AxisRotation(x, c), AxisRotation(z, a)])]
    [2, 1, 1]
    """
    runs: list = []
    for step in steps:
        if runs and isinstance(step, AxisRotation) and isinstance(runs[-1][-1], AxisRotation) \
                and tuple(sp.sympify(a) for a in step.axis) == \
                tuple(sp.sympify(a) for a in runs[-1][-1].axis):
            runs[-1].append(step)
        else:
            runs.append([step])
    return runs


def compose_dcm(steps) -> sp.Matrix:
    """``C`` with ``[v]_child = C [v]_parent`` for a sequence of steps."""
    total = None
    for step in steps:
        total = step.dcm() if total is None else step.dcm() * total
    return sp.eye(3) if total is None else total


def compose_angvel(steps, diff_t: DiffT) -> tuple:
    """Angular velocity of the last basis relative to the first, in the last basis (the
    first step's own: nothing before it to carry over by its direction cosines)."""
    total = None
    for step in steps:
        own = sp.Matrix(step.angvel(diff_t))
        total = own if total is None else step.dcm() * total + own
    return tuple(sp.zeros(3, 1) if total is None else total)
