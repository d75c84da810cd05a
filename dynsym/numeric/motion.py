"""What is read off a motion, without numpy: its CSV file, the relative energy drift, the
drift or residual of the balance the model has, and the largest constraint error. Columns
may be lists or numpy arrays.

Examples
--------
>>> energy_drift({"energy": [2.0, 2.0, 1.5], "kinetic_energy": [0.0, 1.0, 4.0]})
0.125
>>> balance_error([0.0, 1.0, 2.0], {"energy": [0.0, 1.0, 4.0], "power": [0.0, 2.0, 4.0]})
0.0
>>> constraint_error({"C1": [0.0, -3e-9], "C1'": [1e-9, 0.0], "energy": [5.0, 5.0]})
3e-09
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

_CONSTRAINT = re.compile(r"C\d+'?")
#: The balances a motion is checked by (see :mod:`dynsym.numeric.balance`): what the
#: summary calls the number, and why that quantity.
BALANCES = {
    "energy": ("energy drift (relative)",
               "T + V is conserved: no explicit time, no non-conservative loads"),
    "jacobi": ("Jacobi integral drift (relative)",
               "h = sum u dL/du - L is conserved, not T + V: a prescribed motion, and a "
               "Lagrangian free of explicit time"),
    "power": ("power balance residual (relative)",
              "T + V - integral of P dt is constant, P the power of the non-conservative "
              "and driving loads and of the constraint forces"),
    "power-h": ("power balance residual (relative)",
                "h - integral of P dt is constant, h = sum u dL/du - L, P = -dL/dt + the "
                "power of the non-conservative loads and of the constraint forces"),
    "none": (None, "nothing conserved is checked: kinematic equations that hold time do "
                   "work the state does not show")}


def is_constraint_error(name: str) -> bool:
    """True for the output names of constraint errors, ``C1``, ``C1'``, ``C2``, ..."""
    return _CONSTRAINT.fullmatch(name) is not None


def constraint_label(name: str) -> str:
    """What users read for the output ``name`` of a constraint error: derive's name of the
    constraint, its rows' ``constraint k``, and for ``Ck'`` (a configuration constraint's
    time derivative) the level.

    >>> constraint_label("C2"), constraint_label("C1'")
    ('constraint 2', 'constraint 1 at velocity level')
    """
    number = name.rstrip("'")[1:]
    return f"constraint {number}" + (" at velocity level" if name.endswith("'") else "")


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


def _quadratic_integral(ts, fs, lo: float, hi: float) -> float:
    """The integral from ``lo`` to ``hi`` of the quadratic through the three points
    ``(ts[j], fs[j])`` (by its Lagrange basis, in times shifted to ``ts[0]``)."""
    total = 0.0
    for j in range(3):
        a, b = (ts[k] - ts[0] for k in range(3) if k != j)
        denominator = 1.0
        for k in range(3):
            if k != j:
                denominator *= ts[j] - ts[k]

        def antiderivative(x, a=a, b=b):
            return x ** 3 / 3 - (a + b) * x ** 2 / 2 + a * b * x
        total += fs[j] * (antiderivative(hi - ts[0]) - antiderivative(lo - ts[0])) / denominator
    return total


def work_done(t, power) -> list:
    """``integral of power dt`` from ``t[0]`` to each ``t[i]``, exact for a quadratic
    ``power``: Simpson's rule on each pair of intervals (of any lengths), the quadratic
    through the neighbouring three points on a lone interval.

    >>> [round(w, 12) for w in work_done([0.0, 0.5, 1.0, 2.0], [0, 1, 4, 16])]  # of 4 t^2
    [0.0, 0.166666666667, 1.333333333333, 10.666666666667]
    """
    t, f = _floats(t), _floats(power)
    work = [0.0] * len(t)
    if len(t) == 2:
        work[1] = (t[1] - t[0]) * (f[0] + f[1]) / 2
        return work
    for i in range(1, len(t)):
        if i % 2 == 0:
            work[i] = work[i - 2] + _quadratic_integral(t[i - 2:i + 1], f[i - 2:i + 1],
                                                        t[i - 2], t[i])
        else:
            j = i - 1 if i + 1 < len(t) else i - 2
            work[i] = work[i - 1] + _quadratic_integral(t[j:j + 3], f[j:j + 3], t[i - 1], t[i])
    return work


def balance_residual(t, outputs: dict, work=None) -> list:
    """``h(t) - h(0)`` (``h`` the ``jacobi_integral`` where there is one, else the
    ``energy``), less ``integral of power dt`` where there is a ``power`` column (``work``
    when given: its :func:`work_done`); empty without the quantity."""
    h = _floats(outputs.get("jacobi_integral", outputs.get("energy", ())))
    if "power" not in outputs or not h:
        work = [0.0] * len(h)
    elif work is None:
        work = work_done(t, outputs["power"])
    return [e - h[0] - w for e, w in zip(h, work)]


def _balance_scale(outputs: dict) -> float:
    """``max(|h|, T)`` over the motion, the scale balances are relative to."""
    h = _floats(outputs.get("jacobi_integral", outputs.get("energy", ())))
    kinetic = _floats(outputs.get("kinetic_energy", (0.0,)))
    return max(max(map(abs, h), default=0.0), max(map(abs, kinetic)), sys.float_info.min)


def balance_error(t, outputs: dict, work=None) -> float | None:
    """The largest :func:`balance_residual`, relative to the scale ``max(|h|, T)``;
    ``None`` without the quantity."""
    residual = balance_residual(t, outputs, work)
    if not residual:
        return None
    return max(map(abs, residual)) / _balance_scale(outputs)


def quadrature_error(t, outputs: dict, work=None) -> float | None:
    """The error of the work ``integral of power dt`` read off the output samples, relative
    to the balance's scale (as :func:`balance_error`), by Richardson's estimate: Simpson's
    rule over every other sample differs from it by about 15 times its error. It is the
    size of a residual that comes from the samples being too few for the power's integral
    (a support shaken faster than they follow), not from the motion. ``None`` without a
    power column or with fewer than 5 samples. ``work`` is the power's :func:`work_done`
    over every sample when it was integrated already.

    >>> t = [i / 8 for i in range(9)]
    >>> quadrature_error(t, {"energy": [1.0] * 9, "power": [x ** 2 for x in t]}) < 1e-12
    True
    """
    if "power" not in outputs or len(t) < 5:
        return None
    t, power = _floats(t), _floats(outputs["power"])
    every = (work_done(t, power) if work is None else work)[::2]
    other = work_done(t[::2], power[::2])
    return max(abs(a - b) for a, b in zip(every, other)) / 15 / _balance_scale(outputs)


def checked_balance(balance: str, t, outputs: dict) -> float | None:
    """:func:`balance_error` where ``balance`` (a name in :data:`BALANCES`) checks a
    quantity, else ``None``."""
    return balance_error(t, outputs) if BALANCES.get(balance, (None,))[0] else None


def balance_report(balance: str, t, outputs: dict) -> tuple:
    """``(error, quadrature)``: :func:`checked_balance`, and for a power balance its
    :func:`quadrature_error` (else ``None``), from one integration of the power over the
    samples.

    >>> t = [i / 8 for i in range(9)]
    >>> balance_report("power", t, {"energy": [x ** 3 / 3 for x in t],
    ...                             "power": [x ** 2 for x in t]})[0] < 1e-15
    True
    >>> balance_report("energy", t, {"energy": [1.0] * 9})
    (0.0, None)
    """
    if not BALANCES.get(balance, (None,))[0]:
        return None, None
    t = _floats(t)
    work = work_done(t, outputs["power"]) if "power" in outputs else None
    quadrature = quadrature_error(t, outputs, work) if balance.startswith("power") else None
    return balance_error(t, outputs, work), quadrature


def constraint_error(outputs: dict) -> float | None:
    """The largest constraint error in ``outputs`` (``None`` without constraints)."""
    errors = [_floats(v) for k, v in outputs.items() if is_constraint_error(k)]
    return max(max(map(abs, e)) for e in errors) if errors else None


#: A constraint residual counts as zero up to this, relative to ``1 + max |y|``.
TOLERANCE = 1e-9


def violations(names, values, state) -> list:
    """``(name, value)`` of the constraint residuals ``values`` (named ``names``) that
    are not zero for the state ``state``, within :data:`TOLERANCE` (what a cached run
    checks its initial state with).

    >>> violations(["C1", "C1'"], [1e-12, 0.7], [0.0, 1.0])
    [("C1'", 0.7)]
    """
    bound = TOLERANCE * (1 + max((abs(v) for v in state), default=0.0))
    return [(n, float(v)) for n, v in zip(names, values) if not abs(v) <= bound]


def csv_header(names, units=()) -> str:
    """The header line of a motion's CSV file: ``t`` and the states ``names``, each with
    its unit when ``units`` (the states') are given. ``dynsym simulate`` and the generated
    simulators write it.

    >>> csv_header(["x", "x'"]), csv_header(["x", "x'"], ["ft", "ft/s"])
    ("t,x,x'", "t [s],x [ft],x' [ft/s]")
    """
    header = ("t",) + tuple(names)
    if units:
        header = tuple(f"{name} [{unit}]" for name, unit in zip(header, ("s",) + tuple(units)))
    return ",".join(header)


def write_csv(path, names, t, y, units=()) -> Path:
    """Write ``t`` and the states ``y`` (one row per time, columns ``names``): the
    :func:`csv_header`, then one row per time, every number with 17 significant digits
    (read back exactly)."""
    row = ",".join(["%.17g"] * (len(names) + 1)) + "\n"
    rows = y.tolist() if hasattr(y, "tolist") else y
    header = csv_header(names, units)

    def write(handle) -> None:
        handle.write(header + "\n")
        handle.writelines(row % (time, *state) for time, state in zip(_floats(t), rows))

    if hasattr(path, "write"):          # a text stream (standard output for ``-o -``)
        write(path)
        return path
    path = Path(path)
    with path.open("w", encoding="utf-8") as handle:
        write(handle)
    return path
