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
        0                      -1 - 2i                            1  unstable
        1                      -1 - 3i                           -1  stable
v = 0.5: a real eigenvalue crosses zero; none unstable above
no eigenvalue with a positive real part for 0.5 < v < 1
"""

from __future__ import annotations

import numpy as np

from .sweep import Sweep

#: Width of one eigenvalue's column.
COLUMN = 27


def complex_text(z: complex) -> str:
    """``a + bi`` with 9 significant digits (``a`` alone when real)."""
    if z.imag == 0:
        return f"{z.real:.9g}"
    sign = "+" if z.imag > 0 else "-"
    return f"{z.real:.9g} {sign} {abs(z.imag):.9g}i"


def _crossing_text(sweep: Sweep, crossing) -> str:
    kind = "a complex pair" if crossing.oscillatory else "a real eigenvalue"
    side = "none unstable above" if crossing.stabilizing else "unstable above"
    return f"{sweep.parameter} = {crossing.value:.9g}: {kind} crosses zero; {side}"


def table(sweep: Sweep) -> str:
    """One row per parameter value: the eigenvalues and whether all are stable; then the
    crossings and the stable ranges."""
    lines = [f"eigenvalues in the states {', '.join(sweep.states)}",
             f"{str(sweep.parameter):>9}  eigenvalues"]
    for value, row, verdict in zip(sweep.values, sweep.eigenvalues, sweep.statuses):
        cells = "".join(f"{complex_text(z):>{COLUMN}}  " for z in row)
        lines.append(f"{value:>9.6g}  {cells}{verdict}")
    lines += [_crossing_text(sweep, c) for c in sweep.crossings]
    for low, high in sweep.stable_ranges():
        lines.append(f"no eigenvalue with a positive real part for {low:.9g} < "
                     f"{sweep.parameter} < {high:.9g}")
    if not sweep.stable_ranges():
        lines.append("unstable everywhere in the range")
    return "\n".join(lines)


def to_dict(sweep: Sweep) -> dict:
    """``{"parameter", "states", "values", "status",
    "eigenvalues": [[[re, im], ...], ...], "crossings": [{"value", "oscillatory", "stabilizing"}], "stable_ranges"}``."""
    return {"parameter": str(sweep.parameter), "states": list(sweep.states),
            "status": list(sweep.statuses),
            "values": [float(v) for v in sweep.values],
            "eigenvalues": [[[float(z.real), float(z.imag)] for z in row]
                            for row in np.asarray(sweep.eigenvalues)],
            "crossings": [{"value": c.value, "oscillatory": c.oscillatory,
                           "stabilizing": c.stabilizing} for c in sweep.crossings],
            "stable_ranges": [list(r) for r in sweep.stable_ranges()]}
