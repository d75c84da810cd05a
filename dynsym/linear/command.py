"""The ``dynsym eigenvalues`` and ``dynsym linearize`` subcommands' work: a study from a
file, an instant and an optional sweep of one constant, reported as text or JSON, with an
optional plot; the matrices ``A`` and ``B`` of the linearized model at an instant.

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
from ..output.letters import free_letter
from ..queries.answers import instant_with_solves
from .report import complex_pair, complex_text, scale_of, table, to_dict
from .sweep import ParameterStudy, status


#: The letters the text names the state and the input vectors by: the first that no
#: coordinate, constant or input of the model is called (a ball and beam's coordinate r
#: beside "inputs r: T" read as one thing)
STATE_LETTERS, INPUT_LETTERS = ("z", "x", "s", "y"), ("r", "u", "w", "v")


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


def _operating_values(path, instant: str, sets, data: bytes | None = None):
    """The model in ``path`` (read from ``data`` when given), the values at ``instant``
    (with the ``--set`` constants under them, the file's solves at it applied) and the
    instant."""
    from ..numeric.options import simulation_options

    model = load(path, data=data)
    given = simulation_options(model, sets=sets)
    if given.functions:
        raise ModelError(Diagnostic("--set gives a prescribed function: the linearization "
                                    "is about a steady motion, with constants only"))
    if model.kind_of(instant) != "instant":
        named = [i.name for i in model.instants if i.name]
        raise ModelError(Diagnostic(f"the model has no instant named {instant!r}",
                                    expected="one of " + ", ".join(named) if named
                                    else "an instant declared in the file (instant S: ...)"))
    at = instant_with_solves(model, instant)
    values = {**{model.constant(name).symbol: value for name, value in given.params.items()},
              **dict(at.values)}
    return model, values, at


def study(path, instant: str, grid: Grid | None = None, fmt: str = "text",
          plot=None, sets=(), data: bytes | None = None) -> str:
    """The report of the eigenvalues at ``instant`` of the model in ``path``: at that
    instant alone, or over ``grid`` (then with the crossings, stable ranges and a figure
    written to ``plot`` if given); ``sets`` are ``--set name=value`` texts giving
    constants (over the model's values, under the instant's); ``data`` are the file's
    bytes when the caller has read them already (standard input)."""
    model, values, at = _operating_values(path, instant, sets, data)
    if grid is None:
        linear = linear_model(model, values, at=at.span).essential()
        eigen = linear.eigenvalues(zeros=True)
        if fmt == "json":
            return json.dumps({"states": list(linear.states), "status": status(eigen),
                               "eigenvalues": [complex_pair(z) for z in eigen],
                               "unbalanced": linear.unbalanced}, indent=2)
        states = ", ".join(linear.states) or ("none: no state acts on another there, "
                                              "every eigenvalue is 0")
        return "\n".join([f"eigenvalues in the states {states}"]
                         + [f"   {complex_text(z, scale_of(eigen))}" for z in eigen]
                         + [status(eigen)] + _unbalanced_note(instant, linear))
    constants = {c.name: c.symbol for c in model.constants}
    if grid.name not in constants:
        raise ModelError(Diagnostic(f"'{grid.name}' is not a constant of the model",
                                    expected="one of " + ", ".join(constants)))
    from ..numeric.options import range_sign_problems
    problems = range_sign_problems(model, "--sweep", grid.name, (grid.start, grid.stop))
    if problems:
        raise ModelError(problems)
    result = ParameterStudy(model, values, constants[grid.name], at.span).sweep(grid.values)
    if plot is not None:
        from .plot import plot_sweep
        plot_sweep(result, plot)
    return json.dumps(to_dict(result), indent=2) if fmt == "json" else table(result)


def _unbalanced_note(instant: str, linear) -> list[str]:
    """The line that says ``instant`` is no equilibrium or steady motion, if it is not."""
    if not linear.unbalanced:
        return []
    return [f"note: {instant} is not an equilibrium or a steady motion: it leaves "
            f"generalized forces unbalanced (relative size {linear.unbalanced:.3g}), so the "
            "linearized motion has a constant forcing and drifts from it"]


def _rows(matrix) -> list:
    """The matrix as lists of floats, ``-0.0`` written ``0.0``."""
    return [[float(x) + 0.0 for x in row] for row in np.asarray(matrix)]


def _matrix_text(name: str, matrix, columns) -> list:
    rows = _rows(matrix)
    cells = [[f"{x:.10g}" for x in row] for row in rows]
    width = max([len(c) for row in cells for c in row] + [len(c) for c in columns] + [1])
    head = f"{name} ({len(rows)} x {len(columns)})".ljust(12)
    lines = [head + " ".join(c.rjust(width) for c in columns)]
    return lines + ["".ljust(12) + " ".join(c.rjust(width) for c in row) for row in cells]


def linearization(path, instant: str, fmt: str = "text", sets=(),
                  data: bytes | None = None) -> str:
    """``z' = A z + B r`` at ``instant`` of the model in ``path``: ``A`` in the independent
    states, ``B`` with one column per input (``inputs F, T``), as text or JSON (``"states",
    "inputs", "A", "B"``, and the eigenvalues of ``A``); ``sets`` and ``data`` as for
    :func:`study`.

    Examples
    --------
    >>> import json, tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "mass.dyn"
    >>> _ = path.write_text('''constants m = 2, k = 8
    ... inputs F
    ... coordinates x
    ... frame N
    ... point O
    ... point P = O + x*N.x
    ... particle P, mass m
    ... spring O, P: k
    ... force P: F*N.x
    ... instant rest: x = 0
    ... ''')
    >>> report = json.loads(linearization(path, "rest", "json"))
    >>> report["states"], report["inputs"], report["A"], report["B"]
    (['x', "x'"], ['F'], [[0.0, 1.0], [-4.0, 0.0]], [[0.0], [0.5]])
    """
    model, values, at = _operating_values(path, instant, sets, data)
    linear = linear_model(model, values, at=at.span)
    eigen = linear.eigenvalues(zeros=True)
    if fmt == "json":
        return json.dumps({"instant": instant, "states": list(linear.states),
                           "inputs": list(linear.inputs), "A": _rows(linear.matrix),
                           "B": _rows(linear.B),
                           "eigenvalues": [complex_pair(z) for z in eigen],
                           "unbalanced": linear.unbalanced}, indent=2)
    inputs = ", ".join(linear.inputs) or "none (declare them with: inputs F, T)"
    taken = {c.name for c in model.coordinates} | {c.name for c in model.constants} \
        | set(linear.inputs)
    z, r = (free_letter(letters, taken) for letters in (STATE_LETTERS, INPUT_LETTERS))
    return "\n".join([f"linearized at {instant}: {z}' = A {z} + B {r}",
                      f"states {z}: {', '.join(linear.states)}", f"inputs {r}: {inputs}"]
                     + _matrix_text("A", linear.matrix, linear.states)
                     + (_matrix_text("B", linear.B, linear.inputs) if linear.inputs else [])
                     + ["eigenvalues of A: "
                        + ", ".join(complex_text(z, scale_of(eigen)) for z in eigen)]
                     + _unbalanced_note(instant, linear))
