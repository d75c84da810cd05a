r"""A simulated motion: times, states and the invariants along them.

Examples
--------
>>> import numpy as np
>>> tr = Trajectory(np.array([0.0, 1.0]), np.array([[0.0, 1.0], [1.0, 1.0]]), ("x", "x'"),
...                 outputs={"energy": np.array([0.5, 0.5])})
>>> tr["x"].tolist(), tr.energy_drift
([0.0, 1.0], 0.0)
>>> print(tr._repr_latex_())
$\displaystyle \begin{array}{l|rr} & t = 0 & t = 1\\ \hline x & 0 & 1\\
\dot{x} & 1 & 1\end{array}$
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import motion


@dataclass(frozen=True, eq=False)
class Trajectory:
    """The motion at the output times.

    Attributes
    ----------
    t : ndarray, shape (m,)
    y : ndarray, shape (m, 2n)
        One row per time, columns in the order of ``names``.
    names : tuple of str
        The coordinates, then their rates (``q'``) or the declared speeds.
    parameters : dict
        The parameter values used (name to float).
    outputs : dict
        Named arrays along the motion: ``energy``, momenta ``p_x ... H_z``, constraint
        errors ``C1, C1', ...`` and point positions ``P.x, P.y, P.z``.
    events : tuple
        ``(label, time, state)`` of every recorded zero crossing, in time order.
    conservative : bool
        True when the energy ``T + V`` should be conserved.
    tree : tuple
        ``(point, parent point)`` pairs: how the model's points hang together.
    message : str
        How the integration ended; ``success`` is False when it failed.
    nfev, steps : int
        Right-hand side evaluations and steps taken (``steps`` is ``None`` for scipy's
        methods, which do not count them).
    seconds : float
        The integration's wall time (not the derivation, nor evaluating the outputs).
    balance : str
        What is checked along the motion, a name in
        :data:`~dynsym.numeric.motion.BALANCES` (``""``: not known).
    switching : tuple of str
        The rates that a switching function of the equations holds (``sign(v)``).
    reached : float or None
        The time the integrator reached: past ``t[-1]`` where it failed between two
        output times (``None``: not known).
    """

    t: np.ndarray
    y: np.ndarray
    names: tuple
    parameters: dict = field(default_factory=dict)
    outputs: dict = field(default_factory=dict)
    events: tuple = ()
    conservative: bool = False
    tree: tuple = ()
    message: str = ""
    success: bool = True
    nfev: int = 0
    steps: int | None = 0
    seconds: float = 0.0
    balance: str = ""
    units: tuple = ()              # the unit of each state, in a model with units
    energy_unit: str = ""          # the unit of its energy, in a model with units
    switching: tuple = ()
    reached: float | None = None

    def __getitem__(self, name: str) -> np.ndarray:
        """A state column (``"q1"``, ``"q1'"``) or an output (``"energy"``, ``"P.x"``)."""
        if name in self.names:
            return self.y[:, self.names.index(name)]
        return self.outputs[name]

    @property
    def n_coordinates(self) -> int:
        return len(self.names) // 2

    @property
    def energy_drift(self) -> float | None:
        """``max |E(t) - E(0)|`` relative to the energy's scale ``max(|E(0)|, max T)``,
        where the energy is known."""
        return motion.energy_drift(self.outputs)

    @property
    def balance_error(self) -> float | None:
        """The relative drift of the conserved quantity (energy or Jacobi integral) or
        the residual of the power balance, as :attr:`balance` says
        (:func:`~dynsym.numeric.motion.balance_error`); ``None`` where nothing is checked."""
        return motion.checked_balance(self.balance, self.t, self.outputs)

    @property
    def constraint_error(self) -> float | None:
        """The largest constraint error along the motion (``None`` without constraints)."""
        return motion.constraint_error(self.outputs)

    @property
    def points(self) -> tuple:
        """Names of the points whose positions are known."""
        return tuple(k[:-2] for k in self.outputs if k.endswith(".x"))

    def positions(self, point: str) -> np.ndarray:
        """``(m, 3)``: the point's position from the origin, Newtonian components."""
        return np.column_stack([self.outputs[f"{point}.{axis}"] for axis in "xyz"])

    def __repr__(self) -> str:
        """One line: the times, the states and how the run ended (the arrays are ``t``,
        ``y`` and ``outputs``; ``trajectory["theta"]`` is one state's)."""
        return (f"<Trajectory t = {self.t[0]:g} .. {self.t[-1]:g} ({len(self.t)} samples), "
                f"states {', '.join(self.names)}: {self.message}>")

    def _repr_latex_(self) -> str:
        """The states at the first and last output times, as a table (Jupyter's display;
        ``plot()`` draws the whole motion)."""
        import sympy as sp              # not at import: a warm simulate never needs sympy

        from ..output.result_latex import unit_latex

        def state(i: int, name: str) -> str:
            base = name.rstrip("'")
            shown = sp.latex(sp.Symbol(base))
            for _ in range(len(name) - len(base)):
                shown = rf"\dot{{{shown}}}"
            unit = self.units[i] if self.units else ""
            return shown + (rf"\;[{unit_latex(unit)}]" if unit else "")

        ends = (0, -1) if len(self.t) > 1 else (0,)
        second = r"\;[\mathrm{s}]" if any(self.units) else ""      # a model with units
        head = " & ".join(f"t = {self.t[k]:.6g}{second}" for k in ends)
        rows = [state(i, name) + " & " + " & ".join(f"{self.y[k, i]:.6g}" for k in ends)
                for i, name in enumerate(self.names)]
        table = (rf"\begin{{array}}{{l|{'r' * len(ends)}}} & {head}\\ \hline "
                 + "\\\\\n".join(rows) + r"\end{array}")
        return f"$\\displaystyle {table}$"

    def to_csv(self, path) -> Path:
        """Write ``t, q1, ..., q1', ...`` (header, then one row per time)."""
        return motion.write_csv(path, self.names, self.t, self.y, self.units)

    def plot(self, path=None):
        """The coordinates against time (and the drift of the conserved quantity or the
        power balance's residual; the constraint error, for a constrained model) as a
        matplotlib figure, shown inline in Jupyter; saved as a PNG at ``path`` when given."""
        from .plots import plot_trajectory
        return plot_trajectory(self, path)

    def animate(self, path, **options):
        """Save a GIF of the points, joined as they hang together."""
        from .animation import animate_trajectory
        return animate_trajectory(self, path, **options)
