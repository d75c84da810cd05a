"""Unit text to pint units, their dimension and their factor to SI.

The DSL's grammar reads the text in brackets (``[m/s^2]``) and builds a canonical string
of validated names; pint (its default registry: SI, US customary and more) parses that
string, never raw input. Numbers with units are converted to the file's system of units,
SI (metre, kilogram, second) unless it says ``units US`` (foot, slug, second; force in
pound-force) or ``units IPS`` (inch, slinch = lbf*s^2/in, second), angles to radians: the
model's numbers are coherent whatever units the file is written in.

Examples
--------
>>> factor("ft/s^2")
381/1250
>>> factor("ft/s^2", "US"), factor("lbf", "US"), factor("deg", "US")
(1, 1, pi/180)
>>> dimension_text(dimension_of_unit("lbf/ft"))
'a stiffness (N/m)'
>>> dimension_text(dimension_of_unit("N/m"), "US")
'a stiffness (lbf/ft)'
"""

from __future__ import annotations

import difflib
import functools
import math
import re
from collections.abc import Mapping
from typing import TYPE_CHECKING

import sympy as sp

if TYPE_CHECKING:
    import pint


class Exponents(Mapping):
    """A dimension: base dimensions (``"[length]"``) to their exponents, immutable; the
    exponent of a base it lacks is 0. Products, quotients and powers of dimensions are
    dimensions. pint is imported only where a unit is read (a file without units never
    pays for its import), so the dimensions of results are these plain values.

    Examples
    --------
    >>> FORCE == MASS * LENGTH / TIME ** 2, FORCE["[length]"], FORCE["[current]"]
    (True, 1, 0)
    >>> dict(MOMENT / LENGTH ** 3), NUMBER == Exponents({"[time]": 0})
    ({'[length]': -1, '[mass]': 1, '[time]': -2}, True)
    """

    __slots__ = ("_powers",)

    def __init__(self, powers=()):
        self._powers = tuple(sorted((name, _exponent(power))
                                    for name, power in dict(powers).items() if power != 0))

    def __getitem__(self, name: str):
        return dict(self._powers).get(name, 0)

    def __contains__(self, name) -> bool:
        return any(name == base for base, _ in self._powers)

    def __iter__(self):
        return (name for name, _ in self._powers)

    def __len__(self) -> int:
        return len(self._powers)

    def __hash__(self) -> int:
        return hash(self._powers)

    def __eq__(self, other) -> bool:
        return isinstance(other, Mapping) and dict(self.items()) == dict(other.items())

    def __mul__(self, other: Exponents) -> Exponents:
        return Exponents({name: self[name] + other[name] for name in {*self, *other}})

    def __truediv__(self, other: Exponents) -> Exponents:
        return self * other ** -1

    def __pow__(self, power) -> Exponents:
        return Exponents({name: p * power for name, p in self._powers})

    def __repr__(self) -> str:
        return f"Exponents({dict(self._powers)!r})"


def _exponent(power) -> int | float:
    """An exponent as a Python number, whole ones as int: sympy's numbers (a derivative's
    order) would not compare equal across types (``Float(2.0) != Integer(2)``)."""
    power = float(power)
    return int(power) if power.is_integer() else power


#: Dimensions with names.
NUMBER = Exponents({})
LENGTH = Exponents({"[length]": 1})
MASS = Exponents({"[mass]": 1})
TIME = Exponents({"[time]": 1})
FORCE = MASS * LENGTH / TIME ** 2
MOMENT = FORCE * LENGTH

#: Units suggested when a name is unknown (pint knows many more).
COMMON_UNITS = ("m", "cm", "mm", "km", "ft", "inch", "kg", "g", "slug", "lb", "s", "min", "h",
                "N", "lbf", "J", "W", "rad", "deg", "rpm", "Hz")


@functools.cache
def registry() -> pint.UnitRegistry:
    """pint's default registry (imported and built once, on first use), its parsed
    definitions kept in the cache folder's ``units/`` (:func:`dynsym.cache.private`):
    building it from pint's definition files takes 0.25 CPU s, from the kept ones 0.01.
    Kept definitions that pint cannot read (a damaged file) are removed and the registry
    is built from pint's files."""
    import pint

    from .. import cache            # (like pint, loaded by the first unit read)
    kept = cache.private("units")
    if kept is not None:
        try:
            return pint.UnitRegistry(cache_folder=kept)
        except Exception:      # whatever reading a damaged file raises inside pint
            import shutil
            shutil.rmtree(kept, ignore_errors=True)
    return pint.UnitRegistry()


def is_unit(name: str) -> bool:
    """True when pint knows ``name`` as a unit (not a constant such as ``c``).

    Examples
    --------
    >>> is_unit("slug"), is_unit("mm2")
    (True, False)
    """
    units = registry()
    from pint.errors import PintError
    try:
        return name in units and units.parse_units(name) is not None
    except (PintError, ValueError, AttributeError, TypeError):
        return False


def suggest(name: str) -> str | None:
    """A hint naming the common unit closest to ``name``, if any."""
    close = difflib.get_close_matches(name, COMMON_UNITS, n=1)
    return f"did you mean '{close[0]}'?" if close else None


@functools.cache
def unit(text: str) -> pint.Unit:
    """The pint unit of canonical text built from validated names (``"(m)/(s**2)"``)."""
    return registry().parse_units(text)


@functools.cache
def dimension_of_unit(text: str) -> Exponents:
    """The dimension of the unit ``text`` (pint's dimensionality of it), empty for a
    dimensionless unit (``rad``)."""
    return Exponents(dict(unit(text).dimensionality))


def _exact(number: float) -> sp.Expr:
    """A conversion factor as an exact number: a short decimal, a fraction with a small
    denominator, or one times pi (degrees, revolutions per minute)."""
    short = f"{number:.12g}"
    if math.isclose(float(short), number, rel_tol=1e-15):
        return sp.Rational(short)
    for constant in (sp.Integer(1), sp.pi):        # 2500/381 (metres in feet), pi/180
        ratio = sp.Rational(number / float(constant)).limit_denominator(100000)
        if math.isclose(float(ratio * constant), number, rel_tol=1e-14):
            return ratio * constant
    return sp.Rational(f"{number:.15g}")


#: The systems a file's numbers may be in: the units of length, mass and time.
SYSTEMS = {"SI": ("m", "kg", "s"), "US": ("ft", "slug", "s"), "IPS": ("inch", "slinch", "s")}
_BASE = ("[length]", "[mass]", "[time]")


@functools.cache
def factor(text: str, system: str = "SI") -> sp.Expr:
    """The number that converts a value in unit ``text`` to ``system``, exact where it
    can be."""
    dimension = dimension_of_unit(text)
    target = "*".join(f"{name}**{dimension[base]}" for name, base in zip(SYSTEMS[system], _BASE)
                      if dimension[base]) or "radian"
    return _exact(float(registry().Quantity(1, unit(text)).to(target).magnitude))


#: Dimensions with names: base-dimension exponents -> what it is, its SI unit.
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
_OTHER_BASES = {"[current]": "A", "[temperature]": "K", "[substance]": "mol",
                "[luminosity]": "cd"}


def _key(dimension) -> frozenset:
    return frozenset((name, float(power)) for name, power in dict(dimension).items()
                     if power != 0)


_BY_KEY = {_key(dims): (what, text) for dims, what, text in _NAMED}


def _in_system(text: str, system: str) -> str:
    """SI unit text with its names replaced by ``system``'s (``N*s/m`` -> ``lbf*s/ft``)."""
    length, mass, _ = SYSTEMS[system]
    force = "N" if system == "SI" else "lbf"
    names = {"m": length, "kg": mass, "N": force,
             "W": "W" if system == "SI" else f"{force}*{length}/s"}
    return re.sub(r"[A-Za-z]+", lambda match: names.get(match.group(), match.group()), text)


def _power(name: str, power: float) -> str:
    power = sp.nsimplify(abs(power))
    return name if power == 1 else f"{name}^{power}" if power.is_Integer else f"{name}^({power})"


def unit_text(dimension, system: str = "SI") -> str:
    """The unit of ``dimension`` in ``system`` as DSL unit text (``"m/s^2"``, ``"N"``).

    Examples
    --------
    >>> unit_text(dimension_of_unit("ft*lbf*s"))
    'kg*m^2/s'
    >>> unit_text(dimension_of_unit("m^3/s"), "US")
    'ft^3/s'
    >>> unit_text(dimension_of_unit("W"), "IPS")
    'lbf*inch/s'
    """
    named = _BY_KEY.get(_key(dimension))
    if named is not None:
        return _in_system(named[1], system)
    length, mass, time = SYSTEMS[system]
    names = {"[mass]": mass, "[length]": length, "[time]": time, **_OTHER_BASES}
    items = sorted(dict(dimension).items(), key=lambda item: list(names).index(item[0])
                   if item[0] in names else len(names))
    up = [_power(names.get(n, n), p) for n, p in items if p > 0]
    down = [_power(names.get(n, n), p) for n, p in items if p < 0]
    text = "*".join(up) or "1"
    if down:
        text += "/" + (down[0] if len(down) == 1 else "(" + "*".join(down) + ")")
    return text


def dimension_name(dimension, system: str = "SI") -> str:
    """``dimension`` in words, ``"a force"``, or as its unit in ``system`` when it has no
    name (``"m^3"``): for a value whose own unit may be any of that dimension's.

    Examples
    --------
    >>> dimension_name(dimension_of_unit("in/s")), dimension_name(dimension_of_unit("ft^3"))
    ('a velocity', 'm^3')
    """
    named = _BY_KEY.get(_key(dimension))
    return named[0] if named is not None else unit_text(dimension, system)


def dimension_text(dimension, system: str = "SI") -> str:
    """``dimension`` in words with its unit, ``"a force (N)"``, or as the unit alone when
    it has no name (``"m^3"``)."""
    named = _BY_KEY.get(_key(dimension))
    if named is not None:
        return f"{named[0]} ({_in_system(named[1], system)})"
    return unit_text(dimension, system)
