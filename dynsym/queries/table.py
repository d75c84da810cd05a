"""The DSL's function table by name, its entries imported when first asked for.

Building a model checks every declared name against the table's (a constant may not be
called ``vel``), but needs an entry only where an expression calls a function. The table's
module, :mod:`dynsym.queries.functions`, imports the domain of every query (closed forms,
linearization, instant centres, ...): a model that calls none is built without them.
:data:`FUNCTION_TABLE` answers ``in``, ``len`` and iteration from :data:`FUNCTION_NAMES`
and imports the table at its first entry asked for.

Examples
--------
>>> "vel" in FUNCTION_TABLE, "m" in FUNCTION_TABLE, FUNCTION_TABLE.get("m") is None
(True, False, True)
>>> FUNCTION_TABLE["vel"].group
'kinematics'
"""

from __future__ import annotations

from collections.abc import Mapping
from importlib import import_module

#: The names of :data:`dynsym.queries.functions.FUNCTIONS` (a test holds them equal).
FUNCTION_NAMES = frozenset({
    "abs", "acc", "acos", "amplitude_period", "angacc", "angular_momentum", "angvel",
    "asin", "at", "atan", "atan2", "binormal", "cos", "cosh", "cot", "cross", "csc",
    "curl", "curvature", "damping_matrix", "diff", "dissipation", "dot", "dt",
    "eigenvalues", "energy", "eom", "euler", "exp", "force", "forcing", "fourier_cos",
    "fourier_sin", "free_response", "frequency", "ic", "impulse", "impulse_response",
    "inertia", "input_matrix", "integrate", "kinetic_energy", "limit", "linearize",
    "log", "mag", "mass_centre", "mass_centre_equation", "mass_matrix", "moment",
    "momentum", "motion", "natural_frequencies", "newton", "normal", "period", "pos",
    "potential_energy", "potential_of", "principal_axes", "principal_moments",
    "radius_of_curvature", "rate_from_position", "rayleigh",
    "relative_angular_momentum", "replace", "response", "rim", "sec", "sign", "sin",
    "sinh", "speed", "sqrt", "state_matrix", "steady_response", "step_response",
    "stiffness_matrix", "tan", "tangent", "tangential_acc", "tanh", "torsion", "unit",
    "unit_impulse", "unit_step", "vel", "work"
})


class _FunctionTable(Mapping):
    """The mapping :data:`dynsym.queries.functions.FUNCTIONS`, imported by the first
    lookup of an entry; its names known before."""

    def _table(self) -> dict:
        return import_module("dynsym.queries.functions").FUNCTIONS

    def __getitem__(self, name: str):
        return self._table()[name]

    def get(self, name: str, default=None):
        return self._table()[name] if name in FUNCTION_NAMES else default

    def __contains__(self, name) -> bool:
        return name in FUNCTION_NAMES

    def __iter__(self):
        return iter(sorted(FUNCTION_NAMES))

    def __len__(self) -> int:
        return len(FUNCTION_NAMES)


#: The DSL's function table, for :class:`~dynsym.expr.evaluate.Evaluator` and the builder.
FUNCTION_TABLE = _FunctionTable()
