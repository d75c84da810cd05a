"""The ``dynsym eigenvalues`` subcommand's work: a study from a file, an instant and an
optional sweep of one constant, reported as text or JSON, with an optional plot.

Examples
--------
>>> from pathlib import Path
>>> disc = Path(__file__).parents[2] / "problems" / "rolling_disc.dyn"
>>> print(study(disc, "upright", Grid("v", 0, 3, 4)).splitlines()[-1])
no eigenvalue with a positive real part for 1.27867119 < v < 3
>>> from dynsym.errors import ModelError
>>> try:                                  # v has no value at the instant
...     study(disc, "upright")
... except ModelError as error:
...     problem, = error.diagnostics        # at the line that declares v
...     print(problem.span.line, problem.message)
6 these constants have no numeric value at the operating point: v
>>> print(study(disc, "upright", sets=["v=2"]).splitlines()[-1])
neutral
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

from ..build.source import load
from ..errors import Diagnostic, ModelError
from ..eom.reduction import linear_model
from .report import complex_text, scale_of, table, to_dict
from .sweep import ParameterStudy, status


@dataclass(frozen=True)
class Grid:
    """``count`` equally spaced values of the constant ``name`` from ``start`` to ``stop``."""

    name: str
    start: float
    stop: float
    count: int

    @staticmethod
    def parse(text: str) -> "Grid":
        """``NAME=START:STOP:COUNT``, e.g. ``v=0:10:101``."""
        name, _, span = text.partition("=")
        parts = span.split(":")
        if not name.strip() or len(parts) != 3:
            raise ValueError("expected NAME=START:STOP:COUNT, e.g. v=0:10:101")
        return Grid(name.strip(), float(parts[0]), float(parts[1]), int(parts[2]))

    @property
    def values(self) -> np.ndarray:
        return np.linspace(self.start, self.stop, self.count)


def study(path, instant: str, grid: Grid | None = None, fmt: str = "text",
          plot=None, sets=()) -> str:
    """The report of the eigenvalues at ``instant`` of the model in ``path``: at that
    instant alone, or over ``grid`` (then with the crossings, stable ranges and a figure
    written to ``plot`` if given); ``sets`` are ``--set name=value`` texts giving
    constants (over the model's values, under the instant's)."""
    from ..numeric.options import simulation_options

    model = load(path)
    given = simulation_options(model, sets=sets)
    if given.functions:
        raise ModelError(Diagnostic("--set gives a prescribed function: the eigenvalues "
                                    "are of a steady motion, with constants only"))
    at = model.instant(instant)
    values = {**{model.constant(name).symbol: value for name, value in given.params.items()},
              **dict(at.values)}
    if grid is None:
        linear = linear_model(model, values, at=at.span).essential()
        eigen = linear.eigenvalues()
        if fmt == "json":
            return json.dumps({"states": list(linear.states), "status": status(eigen),
                               "eigenvalues": [[z.real, z.imag] for z in eigen]}, indent=2)
        verdict = status(eigen)
        return "\n".join([f"eigenvalues in the states {', '.join(linear.states)}"]
                         + [f"   {complex_text(z, scale_of(eigen))}" for z in eigen]
                         + [verdict])
    constants = {c.name: c.symbol for c in model.constants}
    if grid.name not in constants:
        raise ModelError(Diagnostic(f"'{grid.name}' is not a constant of the model",
                                    expected="one of " + ", ".join(constants)))
    result = ParameterStudy(model, values, constants[grid.name], at.span).sweep(grid.values)
    if plot is not None:
        from .plot import plot_sweep
        plot_sweep(result, plot)
    return json.dumps(to_dict(result), indent=2) if fmt == "json" else table(result)
