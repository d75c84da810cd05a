"""PNG plots of a :class:`~dynsym.numeric.trajectory.Trajectory` (matplotlib, Agg; no
pyplot state).

Examples
--------
>>> import numpy as np, tempfile, pathlib
>>> from dynsym.numeric.trajectory import Trajectory
>>> t = np.linspace(0, 1, 5)
>>> tr = Trajectory(t, np.column_stack([t, np.ones(5)]), ("x", "x'"))
>>> path = plot_trajectory(tr, pathlib.Path(tempfile.mkdtemp()) / "x.png")
>>> path.read_bytes()[:4] == b"\\x89PNG"
True
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .motion import is_constraint_error


def _panels(trajectory) -> list:
    """``(title, {label: values})`` for each panel: coordinates; energy drift where the
    energy is conserved; constraint errors where there are constraints."""
    n = trajectory.n_coordinates
    panels = [("coordinates", {name: trajectory.y[:, i]
                               for i, name in enumerate(trajectory.names[:n])})]
    energy = trajectory.outputs.get("energy")
    if trajectory.conservative and energy is not None:
        panels.append(("energy drift E(t) - E(0)", {"E - E0": energy - energy[0]}))
    errors = {k: v for k, v in trajectory.outputs.items() if is_constraint_error(k)}
    if errors:
        panels.append(("constraint error", errors))
    return panels


def plot_trajectory(trajectory, path) -> Path:
    """Save the panels of :func:`_panels` against time as a PNG at ``path``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    panels = _panels(trajectory)
    figure = Figure(figsize=(8, 2.6 * len(panels) + 0.6), layout="constrained")
    FigureCanvasAgg(figure)
    axes = np.atleast_1d(figure.subplots(len(panels), 1, sharex=True))
    for ax, (title, curves) in zip(axes, panels):
        for label, values in curves.items():
            ax.plot(trajectory.t, values, label=label)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small", ncols=min(len(curves), 4))
    axes[-1].set_xlabel("t")
    path = Path(path)
    figure.savefig(path, dpi=100)
    return path
