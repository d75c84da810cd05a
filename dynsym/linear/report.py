"""Eigenvalue tables as text and as JSON-ready data.

Examples
--------
>>> import numpy as np, sympy as sp
>>> from dynsym.linear.sweep import Crossing, Sweep
>>> s = Sweep(sp.Symbol("v"), np.array([0.0, 1.0]),
...           np.array([[-1 - 2j, 1 + 0j], [-1 - 3j, -1 + 0j]]), ("x", "x'"),
...           (Crossing(0.5, False, True),))
>>> print(table(s))
eigenvalues in the states x, x'
        v  eigenvalues
        0                      -1 - 2j                            1  unstable
        1                      -1 - 3j                           -1  stable
v = 0.5: a real eigenvalue crosses zero; none unstable above
no eigenvalue with a positive real part for 0.5 < v < 1
"""

from __future__ import annotations

import numpy as np

from .sweep import Sweep

#: Width of one eigenvalue's column.
COLUMN = 27

#: A number smaller than this fraction of the largest it is printed with (the eigenvalues of
#: one row, the values of the swept parameter) is zero to rounding, and printed as 0.
ZERO_RTOL = 1e-10


def _part(x: float, scale: float) -> float:
    return 0.0 if abs(x) <= ZERO_RTOL * scale else x + 0.0      # + 0.0: no "-0"


def complex_pair(z: complex) -> list[float]:
    """``[re, im]`` of ``z`` as JSON writes them, ``-0.0`` written ``0.0``.

    Examples
    --------
    >>> complex_pair(complex(-0.0, -2.5))
    [0.0, -2.5]
    """
    return [float(z.real) + 0.0, float(z.imag) + 0.0]


def complex_text(z: complex, scale: float = 0.0) -> str:
    """``a + bj`` (the imaginary unit as ``derive`` prints it and answers read it) with 9
    significant digits (``a`` alone when real), a part that is zero to rounding next to
    ``scale`` (at most :data:`ZERO_RTOL` times it) as 0.

    Examples
    --------
    >>> complex_text(1.16e-81 + 2j, scale=2.0), complex_text(-3e-17 - 1j, scale=1.0)
    ('0 + 2j', '0 - 1j')
    """
    real, imag = _part(z.real, scale), _part(z.imag, scale)
    if imag == 0:
        return f"{real:.9g}"
    sign = "+" if imag > 0 else "-"
    return f"{real:.9g} {sign} {abs(imag):.9g}j"


def scale_of(numbers) -> float:
    """The largest modulus of ``numbers`` (0 for none): what rounding is measured against."""
    return float(np.max(np.abs(numbers))) if len(numbers) else 0.0


def table(sweep: Sweep) -> str:
    """One row per parameter value: the eigenvalues and whether all are stable; then the
    crossings and the stable ranges. Numbers zero to rounding (relative to the row's
    largest eigenvalue, or to the largest parameter value) print as 0."""
    lines = [f"eigenvalues in the states {', '.join(sweep.states)}",
             f"{str(sweep.parameter):>9}  eigenvalues"]
    span = scale_of(sweep.values)
    for value, row, verdict, steady in zip(sweep.values, sweep.eigenvalues, sweep.statuses,
                                           sweep.steady):
        cells = "".join(f"{complex_text(z, scale_of(row)):>{COLUMN}}  " for z in row)
        verdict += "" if steady else " (no equilibrium)"
        lines.append(f"{_part(float(value), span):>9.6g}  {cells}{verdict}")
    return "\n".join(lines + sweep.conclusions())


def to_dict(sweep: Sweep) -> dict:
    """``{"parameter", "states", "values", "status", "unbalanced",
    "eigenvalues": [[[re, im], ...], ...], "crossings": [{"value", "oscillatory", "stabilizing"}],
    "critical_damping": [{"value", "pairs_below", "pairs_above", "at"}], "stable_ranges"}``
    (``"unbalanced"``: at each value, the generalized forces the instant leaves
    unbalanced, 0 at an equilibrium or a steady motion; ``"critical_damping"``: where
    eigenvalues meet on the real axis, with the numbers of complex pairs on either side and
    the points of the axis where they meet)."""
    return {"parameter": str(sweep.parameter), "states": list(sweep.states),
            "status": list(sweep.statuses),
            "values": [float(v) for v in sweep.values],
            "unbalanced": [float(u) for u in sweep.unbalanced or [0.0] * len(sweep.values)],
            "eigenvalues": [[complex_pair(z) for z in row]
                            for row in np.asarray(sweep.eigenvalues)],
            "crossings": [{"value": c.value, "oscillatory": c.oscillatory,
                           "stabilizing": c.stabilizing} for c in sweep.crossings],
            "critical_damping": [{"value": c.value, "pairs_below": c.pairs_below,
                                  "pairs_above": c.pairs_above, "at": list(c.at)}
                                 for c in sweep.critical_damping],
            "stable_ranges": [list(r) for r in sweep.stable_ranges()]}

