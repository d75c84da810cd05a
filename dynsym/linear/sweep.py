"""Eigenvalues of a linearized model over a parameter, and where stability changes.

The classic use is a vehicle's eigenvalues against its speed: the model is linearized at
each value of the parameter (one compiled system serves them all), the states nothing
depends on are dropped (their eigenvalues are zero), and the values where the largest
real part changes sign are found by root finding (Brent's method) between grid points;
so are, by bisection, the values where two real eigenvalues meet and become a complex
pair or a pair splits into two real ones (a mode critically damped: an oscillator's
``c = 2*sqrt(k*m)``).

Examples
--------
>>> import dynsym, numpy as np
>>> m = dynsym.parse('''
... constants k = 4, c
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... particle P, mass 1
... spring P, O: k
... damper P, O: c
... instant rest: x = 0
... ''')
>>> c = next(k.symbol for k in m.constants if k.name == "c")
>>> study = ParameterStudy(m, dict(m.instant("rest").values), c)
>>> result = study.sweep(np.linspace(-1, 1, 4))
>>> [(x.value, x.oscillatory, x.stabilizing) for x in result.crossings]
[(0.0, True, True)]
>>> result.stable_ranges()
[(0.0, 1.0)]
>>> wide = study.sweep(np.linspace(-6, 6, 5))
>>> [(round(x.value, 9), x.pairs_below, x.pairs_above) for x in wide.critical_damping]
[(-4.0, 0, 1), (4.0, 1, 0)]
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from ..errors import ModelError, Span
from ..model.model import Model
from ..eom.reduction import LinearModel, essential_states, linear_model
from ..eom.system import ConstrainedSystem
from ..output.latex import escape_text

#: Root finding stops when the bracket is this narrow.
ROOT_TOLERANCE = 1e-13
#: Real parts within this fraction of the spectrum's size (at least 1) count as zero.
NEUTRAL = 1e-12
#: Imaginary parts within this fraction of the spectrum's size (at least 1) count as zero
#: when complex pairs are counted: rounding splits a double real eigenvalue into a pair
#: about ``sqrt(eps)`` of the size apart.
REAL = 1e-7
#: Two eigenvalues within this fraction of the spectrum's size (at least 1) of each other,
#: where a bisection on their kind ends, have met (they are ``sqrt`` of the bracket apart).
MEETING = 1e-4


def margin(eigenvalues) -> float:
    """The largest real part less the zero tolerance: positive exactly when unstable."""
    eigenvalues = np.asarray(eigenvalues, dtype=complex)
    scale = max(1.0, float(np.abs(eigenvalues).max(initial=0.0)))
    return float(eigenvalues.real.max(initial=-np.inf)) - NEUTRAL * scale


def status(eigenvalues) -> str:
    """``"stable"`` (every real part negative), ``"neutral"`` (none positive, some zero:
    a conserved quantity or an undamped oscillation; no eigenvalue at all, when every
    state was left out as one nothing depends on, whose eigenvalues are 0) or
    ``"unstable"``."""
    eigenvalues = np.asarray(eigenvalues, dtype=complex)
    if not eigenvalues.size:
        return "neutral"
    if margin(eigenvalues) > 0:
        return "unstable"
    scale = max(1.0, float(np.abs(eigenvalues).max(initial=0.0)))   # as margin's zero
    return "stable" if eigenvalues.real.max() < -NEUTRAL * scale else "neutral"


def complex_pairs(eigenvalues) -> int:
    """The number of complex pairs among ``eigenvalues`` (imaginary parts beyond
    :data:`REAL` of their size): the oscillating modes.

    Examples
    --------
    >>> complex_pairs([-1 + 2j, -1 - 2j, -3, -3 + 1e-12j])
    1
    """
    eigenvalues = np.asarray(eigenvalues, dtype=complex)
    scale = max(1.0, float(np.abs(eigenvalues).max(initial=0.0)))
    return int(np.count_nonzero(eigenvalues.imag > REAL * scale))


def _size(eigenvalues) -> float:
    """The spectrum's size: its largest magnitude, at least 1."""
    return max(1.0, float(np.abs(np.asarray(eigenvalues, dtype=complex)).max(initial=0.0)))


def _closest_pair(eigenvalues) -> tuple:
    """The two closest of ``eigenvalues`` and their distance (``None, None, inf`` for
    fewer than two)."""
    z = np.asarray(eigenvalues, dtype=complex)
    if z.size < 2:
        return None, None, np.inf
    apart = np.abs(z[:, None] - z[None, :]) + np.diag(np.full(z.size, np.inf))
    i, j = np.unravel_index(np.argmin(apart), apart.shape)
    return z[i], z[j], float(apart[i, j])


def _meet_off_the_origin(eigenvalues) -> bool:
    """Whether the two closest of ``eigenvalues`` nearly coincide (within :data:`MEETING`
    of the spectrum's size) away from 0."""
    first, second, distance = _closest_pair(eigenvalues)
    if first is None:
        return False
    scale = _size(eigenvalues)
    return bool(distance <= MEETING * scale and abs(first + second) / 2 > MEETING * scale)


def _meeting_points(eigenvalues, count: int) -> tuple:
    """The ``count`` points of the real axis where pairs of ``eigenvalues`` meet (the
    closest pairs' middles, real parts, ascending), off the origin.

    Examples
    --------
    >>> _meeting_points([-2 + 1e-6j, -2 - 1e-6j, 3 + 1e-6, 3 - 1e-6, -9], 2)
    (-2.0, 3.0)
    """
    z = list(np.asarray(eigenvalues, dtype=complex))
    scale, points = _size(z), []
    while len(points) < count and len(z) > 1:
        first, second, distance = _closest_pair(z)
        middle = (first + second) / 2
        if distance > MEETING * scale:
            break
        z.remove(first)
        z.remove(second)
        if abs(middle) > MEETING * scale:
            points.append(round(float(middle.real), 12))
    return tuple(sorted(points))


def _same_meeting(nearer, eigenvalues) -> bool:
    """Whether the two of ``nearer`` closest to where the closest pair of
    ``eigenvalues`` is are at most as far apart, and there (within :data:`MEETING` of the
    size)."""
    there, other, apart = _closest_pair(eigenvalues)
    z = np.asarray(nearer, dtype=complex)
    if there is None or z.size < 2:
        return False
    centre = (there + other) / 2
    first, second = z[np.argsort(np.abs(z - centre))[:2]]
    return bool(abs(first - second) <= apart
                and abs((first + second) / 2 - centre) <= MEETING * _size(eigenvalues))


@dataclass(frozen=True)
class CriticalDamping:
    """A parameter value where eigenvalues meet on the real axis: real ones become complex
    pairs, or pairs split into real ones; ``pairs_below`` and ``pairs_above`` count the
    complex pairs on either side, ``at`` the points of the real axis where they meet
    (ascending). The modes concerned are critically damped there when every point is
    negative; a point above zero is a growing mode on the edge of oscillating (the
    bicycle's weave), and an undamped gyroscopic system meets at ``-a`` and ``a`` at once.

    Examples
    --------
    >>> CriticalDamping(4.0, 1, 0, (-4.0,)).text("c")
    'c = 4: two eigenvalues meet on the real axis at -4 (a critically damped mode); two real above, a complex pair below'
    >>> CriticalDamping(0.5, 0, 2, (-3.0, 3.0)).text("n")
    'n = 0.5: 4 eigenvalues meet in pairs on the real axis at -3 and 3 (2 modes on the edge of oscillating, 1 decaying and 1 growing); 2 complex pairs above, 4 real below'
    """

    value: float
    pairs_below: int
    pairs_above: int
    at: tuple = ()
    beyond: str = ""        # "below" or "above": the side outside the grid, at its end

    def text(self, parameter) -> str:
        """What meets where, what the modes are, and the eigenvalues on either side."""
        change = abs(self.pairs_above - self.pairs_below)
        meeting = "two eigenvalues meet" if change == 1 else \
            f"{2 * change} eigenvalues meet in pairs"
        shown = dict.fromkeys(f"{p:.6g}" for p in self.at)   # like modes meet at one point
        where = f" at {' and '.join(shown)}" if shown else ""
        pairs = "a complex pair" if change == 1 else f"{change} complex pairs"
        reals = "two real" if change == 1 else f"{2 * change} real"
        above, below = (pairs, reals) if self.pairs_above > self.pairs_below else (reals, pairs)
        sides = {"below": f"{above} above", "above": f"{below} below"}.get(
            self.beyond, f"{above} above, {below} below")    # none told beyond the grid
        return (f"{parameter} = {self.value:.9g}: {meeting} on the real axis{where} "
                f"({self._modes(change)}); {sides}")

    def _modes(self, change: int) -> str:
        growing = sum(p > 0 for p in self.at)
        if not growing:
            return "a critically damped mode" if change == 1 else \
                f"{change} critically damped modes"
        if change == 1:
            return "a growing mode on the edge of oscillating"
        decaying = len(self.at) - growing
        kinds = f"{decaying} decaying and {growing} growing" if decaying else "all growing"
        return f"{change} modes on the edge of oscillating, {kinds}"


@dataclass(frozen=True)
class Crossing:
    """A parameter value where the largest real part of the eigenvalues is zero:
    ``oscillatory`` when the eigenvalue crossing there is a complex pair (a Hopf
    bifurcation, like the bicycle's weave), else a real one (a divergence: capsize).
    ``stabilizing`` when no eigenvalue has a positive real part just above the value."""

    value: float
    oscillatory: bool
    stabilizing: bool


@dataclass(frozen=True, eq=False)
class Sweep:
    """Eigenvalues ``eigenvalues[i]`` (sorted) at ``parameter = values[i]``, in ``states``;
    ``unbalanced[i]`` the generalized forces the instant leaves unbalanced there
    (:attr:`~dynsym.eom.reduction.LinearModel.unbalanced`: 0 at an equilibrium or a steady
    motion; none given, every value is one); ``critical_damping`` the values where
    eigenvalues meet on the real axis (:class:`CriticalDamping`)."""

    parameter: sp.Symbol
    values: np.ndarray
    eigenvalues: np.ndarray
    states: tuple
    crossings: tuple
    unbalanced: tuple = ()
    critical_damping: tuple = ()

    @property
    def steady(self) -> tuple:
        """Whether the instant is an equilibrium or a steady motion at each value."""
        return tuple(not u for u in self.unbalanced) or (True,) * len(self.values)

    @property
    def statuses(self) -> tuple:
        """:func:`status` at each value: stable, neutral or unstable."""
        return tuple(status(row) for row in self.eigenvalues)

    def conclusions(self) -> list[str]:
        """The crossings, the critically damped modes, then the stable ranges (or that
        there is none), as lines."""
        lines = [self.crossing_text(c) for c in self.crossings]
        lines += [c.text(self.parameter) for c in self.critical_damping]
        lines += self._unsteady_text()
        lines += [f"no eigenvalue with a positive real part for {low:.9g} < "
                  f"{self.parameter} < {high:.9g}" for low, high in self.stable_ranges()]
        return lines if self.stable_ranges() else lines + ["unstable everywhere in the range"]

    def unsteady_ranges(self) -> list:
        """The runs of grid values ``(first, last)`` where the instant is no equilibrium
        or steady motion (its eigenvalues then describe a linearized motion that drifts)."""
        runs, start = [], None
        for i, steady in enumerate((*self.steady, True)):
            if not steady and start is None:
                start = i
            elif steady and start is not None:
                runs.append((float(self.values[start]), float(self.values[i - 1])))
                start = None
        return runs

    def _unsteady_text(self) -> list[str]:
        return [f"not an equilibrium or a steady motion for {low:.9g} <= {self.parameter} <= "
                f"{high:.9g} (generalized forces unbalanced): there the linearized motion "
                "drifts, and its eigenvalues tell no stability"
                for low, high in self.unsteady_ranges()]

    def crossing_text(self, crossing: Crossing) -> str:
        """``v = 4.29238254: a complex pair crosses zero; none unstable above``."""
        kind = "a complex pair" if crossing.oscillatory else "a real eigenvalue"
        side = "none unstable above" if crossing.stabilizing else "unstable above"
        return f"{self.parameter} = {crossing.value:.9g}: {kind} crosses zero; {side}"

    def _repr_latex_(self) -> str:
        """The sweep in a few lines of LaTeX (Jupyter's display): the states and the grid,
        the crossings and the stable ranges, as the report's table ends."""
        def line(words: str) -> str:
            return rf"\text{{{escape_text(words)}}}"

        values = self.values
        lines = [line(f"eigenvalues in the states {', '.join(self.states)}, for "
                      f"{self.parameter} from {values[0]:.6g} to {values[-1]:.6g} "
                      f"({len(values)} values)")]
        lines += [line(words) for words in self.conclusions()]
        return "$\\displaystyle \\begin{array}{l}" + " \\\\\n".join(lines) + "\\end{array}$"

    def stable_ranges(self) -> list:
        """The intervals of the parameter (within the grid) where no eigenvalue has a
        positive real part."""
        edges = [self.values[0]] + [c.value for c in self.crossings] + [self.values[-1]]
        stable = [margin(self.eigenvalues[0]) <= 0] + [c.stabilizing for c in self.crossings]
        return [(float(edges[i]), float(edges[i + 1])) for i, s in enumerate(stable) if s]


@dataclass(frozen=True, eq=False)
class ParameterStudy:
    """A model linearized at an instant (``values``), as a function of the constant
    ``parameter``; the equations are compiled once, on first use."""

    model: Model
    values: dict
    parameter: sp.Symbol
    span: Span | None = None        # the instant's line, where its problems are reported

    @functools.cached_property
    def system(self) -> ConstrainedSystem:
        return ConstrainedSystem.of(self.model)

    def at(self, value: float) -> LinearModel:
        """The linear model at ``parameter = value`` (its problems say at which value)."""
        try:
            return linear_model(self.model, {**self.values, self.parameter: value},
                                self.system, self.span)
        except ModelError as error:
            raise ModelError([replace(d, message=f"at {self.parameter} = {value:.9g}: "
                                                 f"{d.message}")
                              for d in error.diagnostics]) from None

    def sweep(self, grid) -> Sweep:
        """Eigenvalues over ``grid``, with the stability changes inside it."""
        grid = np.asarray(grid, dtype=float)
        models = [self.at(value) for value in grid]
        keep = essential_states([lm.matrix for lm in models])
        reduced = [lm.restricted(keep) for lm in models]
        eigen = np.array([lm.eigenvalues() for lm in reduced])
        stable = [margin(row) <= 0 for row in eigen]
        crossings = tuple(self._crossing(keep, grid[i], grid[i + 1], stable[i + 1])
                          for i in range(len(grid) - 1) if stable[i] != stable[i + 1])
        pairs = [complex_pairs(row) for row in eigen]
        meetings = tuple(
            replace(meeting, beyond="below" if meeting.value == grid[0] else
                    "above" if meeting.value == grid[-1] else "")
            for i in range(len(grid) - 1) if pairs[i] != pairs[i + 1]
            for meeting in self._meetings(keep, grid[i], grid[i + 1], pairs[i], pairs[i + 1]))
        return Sweep(self.parameter, grid, eigen, reduced[0].states, crossings,
                     tuple(lm.unbalanced for lm in models), meetings)

    def _eigenvalues(self, keep, value) -> np.ndarray:
        """The eigenvalues at ``parameter = value`` in the states ``keep``."""
        return self.at(value).restricted(keep).eigenvalues()

    def _meetings(self, keep, low, high, below: int, above: int) -> list[CriticalDamping]:
        """Where the number of complex pairs changes between ``low`` (``below`` pairs) and
        ``high`` (``above``), by bisection: the count is a step, with no sign to root-find
        (near a meeting, the pair's imaginary parts grow as the root of the distance). A
        middle count unlike both ends splits the search: two modes meeting between the
        same grid points are both found.

        None where no two eigenvalues meet off the origin: a pair meeting at 0 (an undamped
        mode turning unstable, ``+-sqrt(a)`` as ``a`` changes sign) is the crossing's, and a
        count that changes through a value where the instant is no operating point (the
        bisection reaches it) or where eigenvalues pass through infinity is no meeting."""
        tolerance = ROOT_TOLERANCE * max(1.0, abs(low), abs(high))
        ends = (low, high)
        try:
            while high - low > tolerance:
                middle = (low + high) / 2
                if middle in (low, high):
                    break
                count = complex_pairs(self._eigenvalues(keep, middle))
                if count not in (below, above):
                    return self._meetings(keep, low, middle, below, count) \
                        + self._meetings(keep, middle, high, count, above)
                if count == below:
                    low = middle
                else:
                    high = middle
            value = (low + high) / 2
            there = self._eigenvalues(keep, value)
            # a double eigenvalue that splits in proportion to the distance from it (two
            # like modes parted by a gyroscopic coupling) keeps its count until the pair
            # is REAL apart, past the meeting: an end of the bracket where that pair is
            # as close, at the same place, is where they meet
            for end in ends:
                at_end = self._eigenvalues(keep, end)
                if _same_meeting(at_end, there):
                    value, there = end, at_end
        except ModelError:
            return []
        if not _meet_off_the_origin(there):
            return []
        return [CriticalDamping(0.0 if abs(value) < ROOT_TOLERANCE else float(value),
                                below, above, _meeting_points(there, abs(above - below)))]

    def _largest(self, keep, value) -> float:
        return float(self._eigenvalues(keep, value).real.max())

    def _crossing(self, keep, low, high, stabilizing: bool) -> Crossing:
        """The root of the largest real part in ``[low, high]``; of the :func:`margin`
        when one side is neutral (its largest real part is zero up to rounding). Whether
        it is oscillatory is read just past the root on the unstable side: an undamped
        mode whose pair meets at 0 and parts along the real axis (a governor's arms
        leaving the shaft, ``+-i sqrt(a)`` as ``a`` turns negative) keeps an imaginary
        part of ``sqrt(a)`` at the root, as large as the root's tolerance allows; past
        it that mode is real, a divergence, where a Hopf pair stays complex."""
        def target(p):
            return self._largest(keep, p)
        if not target(low) * target(high) < 0:
            def target(p):
                return margin(self._eigenvalues(keep, p))
        root = brentq(target, low, high, xtol=ROOT_TOLERANCE, rtol=4 * np.finfo(float).eps)
        root = 0.0 if abs(root) < ROOT_TOLERANCE else root     # within the tolerance
        step = min(1e-6 * max(1.0, abs(root)), (high - low) / 2)
        beyond = min(max(root - step if stabilizing else root + step, low), high)
        there = self._eigenvalues(keep, beyond)
        critical = there[np.argmax(there.real)]
        return Crossing(float(root), bool(abs(critical.imag) > 1e-9), stabilizing)
