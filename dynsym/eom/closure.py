"""Coordinates left out, solved from the configuration constraints (a loop closure).

A state given in part (``dynsym simulate``'s initial state, the instant of ``dynsym
linearize`` and ``dynsym eigenvalues``) leaves the dependent coordinates to the
configuration constraints ``g(x) = 0``. They are searched by least squares from
:data:`STARTS` starting points: the given start first, then seeded random ones over
signed ranges; roots whole turns apart are one configuration. One root is taken;
several (a four-bar's two assembly modes, the two sides of a bead's circle) are listed
for the user to choose; none, or a root the constraints do not fix (their Jacobian there
of lower rank), is refused.

Examples
--------
>>> import numpy as np
>>> from dynsym.errors import ModelError
>>> circle = lambda x: np.array([0.6**2 + x[0]**2 - 1])        # x^2 + y^2 = 1 at x = 0.6
>>> roots = closure_roots(circle, np.zeros(1), 1.0)
>>> sorted(round(float(r[0]), 6) for r in roots)
[-0.8, 0.8]
>>> try:
...     solve_closure(circle, np.zeros(1), ["y"], "the initial state lacks",
...                   lambda pairs: " ".join(f"--init {n}={v:.12g}" for n, v in pairs))
... except ModelError as error:
...     print(error.diagnostics[0].message)
...     print(error.diagnostics[0].hint)
the initial state lacks y: the configuration constraints allow y = -0.8 or y = 0.8
choose one: --init y=-0.8; or --init y=0.8
>>> line = lambda x: np.array([x[0] - 2 * 0.3])                 # y = 2 x
>>> solve_closure(line, np.zeros(1), ["y"], "lacks", str).round(12)
array([0.6])
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ..errors import Diagnostic, ModelError, Span

#: Starting points of the search.
STARTS = 24
#: Residual (relative to the scale of the state) below which a root is taken.
ROOT_TOLERANCE = 1e-10
#: Roots closer than this (relative to the scale) are one root.
SAME_ROOT = 1e-7
#: Roots listed in the message that asks for a choice.
LISTED = 4


def closure_roots(g: Callable, start, scale: float, jacobian: Callable | None = None) -> list:
    """The distinct roots of ``g(x) = 0`` found from ``start`` and from seeded random
    starts in ``[-3, 3] * scale``; ``jacobian(x)`` is ``dg/dx`` (finite differences
    without it). Roots that differ by whole turns (``2 pi`` in each coordinate that
    differs) are one, the one nearest ``start`` kept: a configuration, not its angles'
    periodic copies."""
    # scipy.optimize (0.3 s to import) here, where a root is searched: every dynsym derive
    # imports this module (the DSL's linearize), and searches none
    from scipy.optimize import least_squares

    start = np.asarray(start, dtype=float)
    rng = np.random.default_rng(0)
    starts = [start] + [rng.uniform(-3, 3, len(start)) * scale for _ in range(STARTS - 1)]
    roots: list = []
    for x0 in starts:
        found = least_squares(g, x0, jac=jacobian or "2-point",
                              xtol=1e-14, ftol=1e-14, gtol=1e-14)
        if np.linalg.norm(g(found.x)) > ROOT_TOLERANCE * scale:
            continue
        same = [i for i, r in enumerate(roots) if _same(found.x, r, scale)]
        if not same:
            roots.append(found.x)
        elif np.linalg.norm(found.x - start) < np.linalg.norm(roots[same[0]] - start):
            roots[same[0]] = found.x
    return roots


def _same(x, y, scale: float) -> bool:
    """Whether the roots ``x`` and ``y`` are one configuration: equal up to whole turns
    (``2 pi``) of each coordinate, as angles are."""
    turns = (x - y) / (2 * np.pi)
    return bool(np.all(np.abs(turns - np.round(turns)) * 2 * np.pi <= SAME_ROOT * scale))


def solve_closure(g: Callable, start, names: list, what: str,
                  example: Callable[[list], str], *, scale: float = 1.0,
                  jacobian: Callable | None = None, span: Span | None = None) -> np.ndarray:
    """The one root of ``g(x) = 0`` (the coordinates ``names``) found by
    :func:`closure_roots`.

    ``what`` begins the messages (``"the initial state lacks"``); ``example(pairs)`` is
    how the user gives the coordinates (``(name, value)`` pairs: ``--init y=0.8``, ``y =
    0.8 at the instant``), shown in the hints.

    Raises
    ------
    ModelError
        At ``span``: no root found; the constraints do not fix the coordinates there;
        several roots (the first :data:`LISTED` named, each in the hint as the user
        gives it, to copy).
    """
    roots = closure_roots(g, start, scale, jacobian)
    lacking = ", ".join(names)
    them = "it" if len(names) == 1 else "them"
    if not roots:
        raise ModelError(Diagnostic(
            f"{what} {lacking}, and no value satisfies the configuration constraints with "
            "the coordinates given", span,
            hint="check the given coordinates, or give every coordinate"))
    slope = jacobian(roots[0]) if jacobian else _jacobian(g, roots[0])
    if np.linalg.matrix_rank(np.atleast_2d(slope), tol=1e-8 * scale) < len(names):
        raise ModelError(Diagnostic(
            f"{what} {lacking}", span,
            hint=f"the configuration constraints do not fix {them}: give {them}, e.g. "
                 + example([(name, 0.0) for name in names])))
    if len(roots) > 1:
        ordered = sorted(roots, key=tuple)
        choices = " or ".join(", ".join(f"{n} = {v:.6g}" for n, v in zip(names, r))
                              for r in ordered[:LISTED])
        raise ModelError(Diagnostic(
            f"{what} {lacking}: the configuration constraints allow {choices}"
            f"{' or more' if len(roots) > LISTED else ''}", span,
            hint="choose one: " + "; or ".join(example(list(zip(names, map(float, r))))
                                               for r in ordered[:LISTED])))
    return roots[0]


def _jacobian(g: Callable, x, step: float = 1e-7) -> np.ndarray:
    """``dg/dx`` at ``x`` by central differences."""
    columns = []
    for j in range(len(x)):
        dx = np.zeros(len(x))
        dx[j] = step * max(1.0, abs(x[j]))
        columns.append((g(x + dx) - g(x - dx)) / (2 * dx[j]))
    return np.array(columns).T
