"""Whether a file gives units, and in which system: the statements read before a build
decides to check dimensions (:mod:`dynsym.build.dimensions`, imported only then).

Examples
--------
>>> from dynsym.dsl.parser import parse
>>> has_units(parse("constants m [kg]")), has_units(parse("constants m"))
(True, False)
>>> unit_system(parse("units US\\nconstants m [slug]"))
'US'
"""

from __future__ import annotations

from ..dsl import nodes as ex
from ..dsl import syntax as sx


def has_units(statements) -> bool:
    """True when any statement gives a unit (a declaration, a number with one, or the
    system of units)."""
    return any(isinstance(st, sx.UnitsDecl) for st in statements) or any(
        isinstance(node, (ex.Unit, ex.Quantity)) for st in statements
        for root in _roots(st) for node in ex.walk(root))


def unit_system(statements) -> str:
    """The system the first ``units`` statement names (checked by the builder), else SI."""
    from ..units.registry import SYSTEMS     # (called for a file with units alone)
    named = next((st.system.text for st in statements if isinstance(st, sx.UnitsDecl)), "SI")
    return named if named in SYSTEMS else "SI"


def _roots(st: sx.Statement):
    """The expression nodes of a statement, units included."""
    for value in vars(st).values():
        for item in value if isinstance(value, tuple) else (value,):
            if isinstance(item, ex.Node):
                yield item
            elif isinstance(item, sx.ConstantItem):
                yield from (n for n in (item.unit, item.value) if n is not None)
            elif isinstance(item, sx.Assignment):
                yield item.value
            elif isinstance(item, sx.Relation):
                yield from (item.left, item.right)
            elif isinstance(item, tuple):            # a body's (key, value) items
                yield from (n for n in item if isinstance(n, ex.Node))
