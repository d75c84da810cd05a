"""Figures of a :class:`~dynsym.numeric.trajectory.Trajectory` (matplotlib, Agg; no
pyplot state): returned as a figure that Jupyter shows inline, saved as a PNG only when
given a path.

Examples
--------
>>> import numpy as np, tempfile, pathlib
>>> from dynsym.numeric.trajectory import Trajectory
>>> t = np.linspace(0, 1, 5)
>>> tr = Trajectory(t, np.column_stack([t, np.ones(5)]), ("x", "x'"))
>>> figure = plot_trajectory(tr, pathlib.Path(tempfile.mkdtemp()) / "x.png")
>>> [ax.get_xlabel() for ax in figure.axes], figure.axes[0].get_ylabel()
(['time t'], 'coordinates')
>>> figure._repr_png_()[:4] == b"\\x89PNG"
True
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .motion import balance_residual, constraint_label, is_constraint_error

#: The panel of each balance: its title and its curve's label.
PANELS = {"energy": ("energy drift E(t) - E(0)", "E - E0"),
          "jacobi": ("Jacobi integral drift h(t) - h(0)", "h - h0"),
          "power": ("power balance residual E(t) - E(0) - W(t)", "E - E0 - W"),
          "power-h": ("power balance residual h(t) - h(0) - W(t)", "h - h0 - W")}


def _panels(trajectory) -> list:
    """``(title, {label: values})`` for each panel: coordinates; the drift of the
    conserved quantity or the power balance's residual (``W`` the work of the power);
    constraint errors where there are constraints, each labelled as derive names its
    constraint (``constraint 2``)."""
    n = trajectory.n_coordinates
    panels = [("coordinates", {name: trajectory.y[:, i]
                               for i, name in enumerate(trajectory.names[:n])})]
    residual = balance_residual(trajectory.t, trajectory.outputs)
    balance = trajectory.balance or ("energy" if trajectory.conservative else "")
    if balance in PANELS and residual:
        title, label = PANELS[balance]
        panels.append((title, {label: np.array(residual)}))
    errors = {constraint_label(k): v for k, v in trajectory.outputs.items()
              if is_constraint_error(k)}
    if errors:
        panels.append(("constraint error", errors))
    return panels


#: The vertical axis of each panel but a balance's (an energy's).
Y_LABELS = {"coordinates": "coordinates", "constraint error": "residual"}


def _energy_label(unit: str) -> str:
    """A balance panel's vertical axis: an energy in the file's system, or in the model's
    own numbers when the file gives no units."""
    return f"energy [{unit}]" if unit else "energy (model units)"


class InlineFigure(Figure):
    """A figure that Jupyter shows inline (as PNG) without pyplot or ``%matplotlib``."""

    def _repr_png_(self) -> bytes:
        buffer = io.BytesIO()
        self.savefig(buffer, format="png", dpi=100)
        return buffer.getvalue()


def plot_trajectory(trajectory, path=None) -> InlineFigure:
    """The panels of :func:`_panels` against time, each axis labelled; saved as a PNG at
    ``path`` when given (a file name or a binary stream)."""
    panels = _panels(trajectory)
    units = {name: f"{name} [{unit}]" for name, unit in zip(trajectory.names, trajectory.units)}
    figure = InlineFigure(figsize=(8, 2.6 * len(panels) + 0.6), layout="constrained")
    FigureCanvasAgg(figure)
    axes = np.atleast_1d(figure.subplots(len(panels), 1, sharex=True))
    for ax, (title, curves) in zip(axes, panels):
        for label, values in curves.items():
            ax.plot(trajectory.t, values, label=units.get(label, label))
        ax.set_title(title)
        ax.set_ylabel(Y_LABELS.get(title) or _energy_label(trajectory.energy_unit))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small", ncols=min(len(curves), 4))
    axes[-1].set_xlabel("time t [s]" if trajectory.units else "time t")
    if path is not None:
        figure.savefig(path, dpi=100, format="png")
    return figure
