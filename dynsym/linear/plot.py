"""The eigenvalues of a sweep against the parameter: real parts, imaginary parts, and
the stable range shaded (the benchmark bicycle's familiar figure).

Examples
--------
>>> import numpy as np, sympy as sp, tempfile, pathlib
>>> from dynsym.linear.sweep import Crossing, Sweep
>>> s = Sweep(sp.Symbol("v"), np.linspace(0, 1, 3),
...           np.array([[0.5 + 1j, 0.5 - 1j], [0j, 0j], [-0.5 + 1j, -0.5 - 1j]]),
...           ("x", "x'"), (Crossing(0.5, True, True),))
>>> path = pathlib.Path(tempfile.mkdtemp()) / "eigen.png"
>>> plot_sweep(s, path).exists()
True
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..streams import binary_target, is_stdio


def vertical_limit(eigen) -> float:
    """The half-height of the figure: every real and imaginary part of the eigenvalues
    (finite ones) fits, with a margin; 1 when all are zero.

    Examples
    --------
    >>> vertical_limit(np.array([[49 + 0j, -49 + 0j], [33j, -33j]]))
    51.45
    """
    eigen = np.asarray(eigen)
    parts = np.abs(np.concatenate([eigen.real.ravel(), eigen.imag.ravel()]))
    parts = parts[np.isfinite(parts)]
    largest = parts.max(initial=0.0)
    return round(1.05 * float(largest), 12) if largest > 0 else 1.0


def plot_sweep(sweep, path, title: str | None = None, limit: float | None = None) -> Path:
    """Write the figure (:func:`sweep_figure`) to ``path`` (PNG, or any format
    matplotlib knows by the suffix; ``-``: a PNG on standard output)."""
    figure = sweep_figure(sweep, title, limit)
    figure.savefig(binary_target(path), format="png" if is_stdio(path) else None)
    return Path(path)


def sweep_figure(sweep, title: str | None = None, limit: float | None = None):
    """The eigenvalues against the swept constant, as a matplotlib ``Figure``.

    Real parts are drawn as dots, the imaginary parts (plotted where nonzero) as a lighter
    line of dots; the stable ranges are shaded, the values where the instant is no
    equilibrium hatched in gray, the crossings marked (red, dashed: the value below the
    axis) and where eigenvalues meet on the real axis (gray, dotted: the value above).
    ``limit`` clips the vertical axis to ``[-limit, limit]``; by default every part fits
    (:func:`vertical_limit`). The legend sits below the axes, where it hides no point
    (in the upper right corner it hid a bead on a hoop's largest eigenvalues).
    """
    limit = vertical_limit(sweep.eigenvalues) if limit is None else limit
    from matplotlib.figure import Figure       # no pyplot: no global backend state

    figure = Figure(figsize=(7, 5), dpi=120, layout="constrained")
    axes = figure.subplots()
    values = np.asarray(sweep.values)
    eigen = np.asarray(sweep.eigenvalues)
    for low, high in sweep.stable_ranges():
        axes.axvspan(low, high, color="tab:green", alpha=0.15, lw=0,
                     label="no positive real part" if low == sweep.stable_ranges()[0][0] else None)
    half = (values[-1] - values[0]) / max(len(values) - 1, 1) / 2
    for k, (low, high) in enumerate(sweep.unsteady_ranges()):
        axes.axvspan(max(low - half, values[0]), min(high + half, values[-1]), color="gray",
                     alpha=0.2, lw=0, hatch="//", label=None if k else "no equilibrium")
    count = eigen.shape[1]
    grid = np.repeat(values, count)
    axes.plot(grid, eigen.real.ravel(), ".", color="black", ms=3, label="real part")
    imaginary = np.abs(eigen.imag.ravel())
    shown = imaginary > 1e-9
    axes.plot(grid[shown], imaginary[shown], ".", color="tab:blue", ms=3,
              label="imaginary part")
    for k, crossing in enumerate(sweep.crossings):
        axes.axvline(crossing.value, color="tab:red", lw=0.8, ls="--",
                     label=None if k else "stability changes")
        axes.annotate(f"{crossing.value:.4g}", (crossing.value, -limit * 0.95),
                      color="tab:red", ha="center", fontsize=8)
    for k, meeting in enumerate(sweep.critical_damping):
        axes.axvline(meeting.value, color="dimgray", lw=0.8, ls=":",
                     label=None if k else "eigenvalues meet on the real axis")
        axes.annotate(f"{meeting.value:.4g}", (meeting.value, limit * 0.9),
                      color="dimgray", ha="center", fontsize=8)
    axes.axhline(0, color="gray", lw=0.6)
    axes.set_xlim(values[0] - half, values[-1] + half)     # the end points whole, not cut
    axes.set_ylim(-limit, limit)
    axes.set_xlabel(str(sweep.parameter))
    axes.set_ylabel("eigenvalues")
    axes.set_title(title or f"eigenvalues against {sweep.parameter} "
                            f"(states {', '.join(sweep.states)})", fontsize=9)
    figure.legend(loc="outside lower center", ncols=3, fontsize=8)
    return figure
