"""The dimensions of derived results: each row of the equations of motion checked term by
term and given its unit (a force for a length coordinate, a moment for an angle).

Examples
--------
>>> import dynsym
>>> from dynsym.eom import derive_eom
>>> model = dynsym.parse('''constants m [kg], k [N/m], l [m]
... coordinates x [m], theta
... frame N
... frame B = rotate(N, z, theta)
... point O
... point P = O + x*N.x
... point Q = O + l*B.x
... particle P, mass m
... particle Q, mass m
... spring O, P: k''')
>>> eom_units(model, derive_eom(model, "kane"))
('N', 'N*m')
"""

from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.model import Model
from ..model.symbols import t
from ..expr.dimensions import model_lookup
from ..units.dimension import Dimension
from ..units.registry import (MOMENT, NUMBER, TIME, dimension_of_unit, dimension_text,
                              factor, unit_text)


def table(model: Model) -> dict:
    """Each constant's symbol and each coordinate's, function's and speed's function of
    time -> its dimension (a name declared without a unit is a number)."""
    def of(unit):
        return NUMBER if unit is None else dimension_of_unit(unit)
    out = {c.symbol: of(c.unit) for c in model.constants}
    out.update({c.function: of(c.unit) for c in model.coordinates + model.functions})
    out.update({s.function: NUMBER / TIME for s in model.speeds})
    return out


def state_units(model: Model, names) -> tuple:
    """The unit of each state ``q``, ``q'`` or speed in ``names``, in the model's system
    (an angle in ``rad``); ``()`` for a model without units.

    Examples
    --------
    >>> import dynsym
    >>> model = dynsym.parse("units US\\ncoordinates x [in], theta\\nframe N")
    >>> state_units(model, ("x", "theta", "x'", "theta'"))
    ('ft', 'rad', 'ft/s', 'rad/s')
    """
    if not model.uses_units:
        return ()
    dims = {name: NUMBER / TIME for name in (s.name for s in model.speeds)}
    dims.update((c.name, NUMBER if c.unit is None else dimension_of_unit(c.unit))
                for c in model.coordinates)
    def unit(name: str) -> str:
        base = name.rstrip("'")
        dimension = dims[base] / TIME ** (len(name) - len(base))
        text = unit_text(dimension, model.unit_system)
        return "rad" if text == "1" else "rad/" + text[2:] if text.startswith("1/") else text
    return tuple(unit(name) for name in names)


def value_units(model: Model, targets) -> tuple:
    """The unit of each value given to ``targets`` (a constant's symbol, a coordinate's
    function of time or its derivative, a speed, ``t``) in the model's system, as a find
    of it prints (``"1"`` for a number, ``None`` where unknown); ``()`` for a model
    without units: the units of a ``solve``'s or an impact's values.

    Examples
    --------
    >>> import dynsym
    >>> model = dynsym.parse("units US\\nconstants l [in]\\ncoordinates x [in], theta")
    >>> x, theta = (c.function for c in model.coordinates)
    >>> value_units(model, (x, x.diff(t), theta.diff(t, 2), model.constants[0].symbol, t))
    ('ft', 'ft/s', '1/s^2', 'ft', 's')
    """
    if not model.uses_units:
        return ()
    found = Dimension(table(model), time=t)
    dimensions = (found.of(target) for target in targets)
    return tuple(None if d is None else unit_text(d, model.unit_system) for d in dimensions)


def declared(model: Model, name: str) -> tuple:
    """``(unit, factor)`` of a constant, coordinate or function declared in a unit other
    than the system's (``factor`` converts a value in that unit to the system), for
    showing its value in it; ``()`` when there is none or it is the system's.

    Examples
    --------
    >>> import dynsym
    >>> model = dynsym.parse("units US\\nconstants l [in], h [ft]\\ncoordinates theta [deg]")
    >>> declared(model, "l"), declared(model, "h"), declared(model, "theta")
    (('in', 1/12), (), ('deg', pi/180))
    """
    unit = model.unit_of(name) if model.uses_units else None
    if unit is None or factor(unit, model.unit_system) == 1:
        return ()
    return unit, factor(unit, model.unit_system)


def energy_unit(model: Model) -> str:
    """The unit of an energy in the model's system (``"N*m"``, ``"lbf*ft"``); ``""`` for
    a model without units.

    Examples
    --------
    >>> import dynsym
    >>> energy_unit(dynsym.parse("units US\\nconstants m [slug]")), energy_unit(dynsym.parse(""))
    ('lbf*ft', '')
    """
    return unit_text(MOMENT, model.unit_system) if model.uses_units else ""


def parameter_units(model: Model, names) -> tuple:
    """The unit of each constant in ``names`` in the model's system (where its number
    is), ``"1"`` for a number; ``()`` for a model without units.

    Examples
    --------
    >>> import dynsym
    >>> parameter_units(dynsym.parse("constants l [ft], g = 9.81 [m/s^2], e"), ("l", "g", "e"))
    ('m', 'm/s^2', '1')
    """
    if not model.uses_units:
        return ()
    lookup = model_lookup(model)
    return tuple(unit_text(lookup(name), model.unit_system) for name in names)


def eom_units(model: Model, eom) -> tuple:
    """The SI unit of each equation of motion (``None`` where unknown).

    Raises
    ------
    ModelError
        At the model's ``eom`` line, naming each term whose dimension differs from the
        others' in its row.
    """
    found = Dimension(table(model), t)
    units, problems = [], []
    for number, equation in enumerate(eom.equations(), start=1):
        found.mismatches = []
        terms = [m * x for m, x in equation.terms] + list(sp.Add.make_args(equation.right))
        dimension = found.of(sp.Add(*terms, evaluate=False))
        units.append(None if dimension is None else unit_text(dimension, model.unit_system))
        problems += [Diagnostic(f"eom_{number} ({equation.label}): the term {term} has the "
                                f"dimension of {dimension_text(d, model.unit_system)}, the "
                                f"others of {dimension_text(other, model.unit_system)}",
                                model.eom_span)
                     for term, d, other in found.mismatches]
    if problems:
        raise ModelError(problems)
    return tuple(units)
