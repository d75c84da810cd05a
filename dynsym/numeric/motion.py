"""What is read off a motion, without numpy: its CSV file, the relative energy drift and
the largest constraint error. Columns may be lists or numpy arrays.

Examples
--------
>>> energy_drift({"energy": [2.0, 2.0, 1.5], "kinetic_energy": [0.0, 1.0, 4.0]})
0.125
>>> constraint_error({"C1": [0.0, -3e-9], "C1'": [1e-9, 0.0], "energy": [5.0, 5.0]})
3e-09
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

_CONSTRAINT = re.compile(r"C\d+'?")


def is_constraint_error(name: str) -> bool:
    """True for the output names of constraint errors, ``C1``, ``C1'``, ``C2``, ..."""
    return _CONSTRAINT.fullmatch(name) is not None


def _floats(column) -> list:
    """A column (list or numpy array) as a list of floats."""
    return column.tolist() if hasattr(column, "tolist") else [float(v) for v in column]


def energy_drift(outputs: dict) -> float | None:
    """``max |E(t) - E(0)|`` relative to the energy's scale ``max(|E(0)|, max T)``, where
    ``outputs`` has the ``energy`` (else ``None``)."""
    energy = _floats(outputs.get("energy", ()))
    if not energy:
        return None
    kinetic = _floats(outputs.get("kinetic_energy", (0.0,)))
    scale = max(abs(energy[0]), max(map(abs, kinetic)), sys.float_info.min)
    return max(abs(e - energy[0]) for e in energy) / scale


def constraint_error(outputs: dict) -> float | None:
    """The largest constraint error in ``outputs`` (``None`` without constraints)."""
    errors = [_floats(v) for k, v in outputs.items() if is_constraint_error(k)]
    return max(max(map(abs, e)) for e in errors) if errors else None


def write_csv(path, names, t, y) -> Path:
    """Write ``t`` and the states ``y`` (one row per time, columns ``names``): a header,
    then one row per time, every number with 17 significant digits (read back exactly)."""
    path = Path(path)
    row = ",".join(["%.17g"] * (len(names) + 1)) + "\n"
    rows = y.tolist() if hasattr(y, "tolist") else y
    with path.open("w", encoding="utf-8") as handle:
        handle.write(",".join(("t",) + tuple(names)) + "\n")
        handle.writelines(row % (time, *state) for time, state in zip(_floats(t), rows))
    return path
