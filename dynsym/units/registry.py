"""Unit text to pint units, their dimension and their factor to SI.

The DSL's grammar reads the text in brackets (``[m/s^2]``) and builds a canonical string
of validated names; pint (its default registry: SI, US customary and more) parses that
string, never raw input. Numbers with units are converted to SI (metre, kilogram, second,
radian): the model's numbers are coherent whatever units the file is written in.

Examples
--------
>>> factor_to_si("ft/s**2")
381/1250
>>> factor_to_si("deg")
pi/180
>>> dimension_text(dimension_of_unit("lbf/ft"))
'a stiffness (N/m)'
"""

from __future__ import annotations

import difflib
import functools
import math

import pint
import sympy as sp
from pint.util import UnitsContainer

#: Dimensions: pint's immutable maps of base dimensions to exponents.
NUMBER = UnitsContainer({})
LENGTH = UnitsContainer({"[length]": 1})
MASS = UnitsContainer({"[mass]": 1})
TIME = UnitsContainer({"[time]": 1})
FORCE = MASS * LENGTH / TIME ** 2
MOMENT = FORCE * LENGTH

#: Units suggested when a name is unknown (pint knows many more).
COMMON_UNITS = ("m", "cm", "mm", "km", "ft", "inch", "kg", "g", "slug", "lb", "s", "min", "h",
                "N", "lbf", "J", "W", "rad", "deg", "rpm", "Hz")


@functools.cache
def registry() -> pint.UnitRegistry:
    """pint's default registry (built once, on first use)."""
    return pint.UnitRegistry()


def is_unit(name: str) -> bool:
    """True when pint knows ``name`` as a unit (not a constant such as ``c``).

    Examples
    --------
    >>> is_unit("slug"), is_unit("mm2")
    (True, False)
    """
    try:
        return name in registry() and registry().parse_units(name) is not None
    except (pint.errors.PintError, ValueError, AttributeError, TypeError):
        return False


def suggest(name: str) -> str | None:
    """A hint naming the common unit closest to ``name``, if any."""
    close = difflib.get_close_matches(name, COMMON_UNITS, n=1)
    return f"did you mean '{close[0]}'?" if close else None


@functools.cache
def unit(text: str) -> pint.Unit:
    """The pint unit of canonical text built from validated names (``"(m)/(s**2)"``)."""
    return registry().parse_units(text)


def dimension_of_unit(text: str):
    """The dimension of the unit ``text``: pint's ``UnitsContainer`` of base dimensions,
    empty for a dimensionless unit (``rad``)."""
    return unit(text).dimensionality


def _exact(number: float) -> sp.Expr:
    """A conversion factor as an exact number: a short decimal, or a rational multiple
    of pi (degrees, revolutions per minute)."""
    short = f"{number:.12g}"
    if math.isclose(float(short), number, rel_tol=1e-15):
        return sp.Rational(short)
    ratio = sp.Rational(number / math.pi).limit_denominator(100000)
    if math.isclose(float(ratio) * math.pi, number, rel_tol=1e-14):
        return ratio * sp.pi
    return sp.Rational(f"{number:.15g}")


@functools.cache
def factor_to_si(text: str) -> sp.Expr:
    """The number that converts a value in unit ``text`` to SI, exact where it can be."""
    quantity = registry().Quantity(1, unit(text)).to_base_units()
    return _exact(float(quantity.magnitude))


#: Dimensions with names: base-dimension exponents -> (what it is, SI unit).
_NAMED = (
    ({}, "a number", "1"),
    ({"[length]": 1}, "a length", "m"),
    ({"[mass]": 1}, "a mass", "kg"),
    ({"[time]": 1}, "a time", "s"),
    ({"[length]": 1, "[time]": -1}, "a velocity", "m/s"),
    ({"[length]": 1, "[time]": -2}, "an acceleration", "m/s^2"),
    ({"[time]": -1}, "an angular velocity or a frequency", "1/s"),
    ({"[time]": -2}, "an angular acceleration", "1/s^2"),
    ({"[mass]": 1, "[length]": 1, "[time]": -2}, "a force", "N"),
    ({"[mass]": 1, "[length]": 2, "[time]": -2}, "a moment or an energy", "N*m"),
    ({"[mass]": 1, "[time]": -2}, "a stiffness", "N/m"),
    ({"[mass]": 1, "[time]": -1}, "a damping coefficient", "N*s/m"),
    ({"[mass]": 1, "[length]": 2, "[time]": -1}, "an angular momentum", "kg*m^2/s"),
    ({"[mass]": 1, "[length]": 1, "[time]": -1}, "a momentum", "kg*m/s"),
    ({"[mass]": 1, "[length]": 2}, "a moment of inertia", "kg*m^2"),
    ({"[mass]": 1, "[length]": 2, "[time]": -3}, "a power", "W"),
    ({"[mass]": 1, "[length]": -1}, "a quadratic drag coefficient", "N*s^2/m^2"),
    ({"[length]": 2}, "an area", "m^2"),
    ({"[length]": 2, "[time]": -2}, "a velocity squared", "m^2/s^2"),
)
_BASE_SI = {"[mass]": "kg", "[length]": "m", "[time]": "s", "[current]": "A",
            "[temperature]": "K", "[substance]": "mol", "[luminosity]": "cd"}


def _key(dimension) -> frozenset:
    return frozenset((name, float(power)) for name, power in dict(dimension).items()
                     if power != 0)


_BY_KEY = {_key(dims): (what, text) for dims, what, text in _NAMED}


def _power(name: str, power: float) -> str:
    power = sp.nsimplify(abs(power))
    return name if power == 1 else f"{name}^{power}" if power.is_Integer else f"{name}^({power})"


def si_text(dimension) -> str:
    """The SI unit of ``dimension`` as DSL unit text (``"m/s^2"``, ``"N"``, ``"1"``).

    Examples
    --------
    >>> si_text(dimension_of_unit("ft*lbf*s"))
    'kg*m^2/s'
    """
    named = _BY_KEY.get(_key(dimension))
    if named is not None:
        return named[1]
    items = sorted(dict(dimension).items(), key=lambda item: list(_BASE_SI).index(item[0])
                   if item[0] in _BASE_SI else len(_BASE_SI))
    up = [_power(_BASE_SI.get(n, n), p) for n, p in items if p > 0]
    down = [_power(_BASE_SI.get(n, n), p) for n, p in items if p < 0]
    text = "*".join(up) or "1"
    if down:
        text += "/" + (down[0] if len(down) == 1 else "(" + "*".join(down) + ")")
    return text


def dimension_text(dimension) -> str:
    """``dimension`` in words with its SI unit, ``"a force (N)"``, or as the unit alone
    when it has no name (``"m^3"``)."""
    named = _BY_KEY.get(_key(dimension))
    if named is not None:
        return f"{named[0]} ({named[1]})"
    return si_text(dimension)
