"""Answers judged by dimension first: in a problem with units, an answer whose terms
disagree, or whose dimension is not the result's, gets that as feedback before any
numeric comparison.

Examples
--------
>>> import dynsym
>>> from dynsym.check.reading import read
>>> from dynsym.check.reference import reference
>>> ref = reference(dynsym.parse('''constants l [m], w [rad/s]
... coordinates theta
... frame N
... frame B = rotate(N, z, theta)
... point O
... point P = O + l*B.x
... find a = dot(acc(P, N), B.y)'''))
>>> dimension_feedback(read("l*theta'"), ref["a"], ref.model)
'your answer has the dimension of a velocity (m/s); an acceleration (m/s^2) is asked'
>>> print(dimension_feedback(read("l*theta'' + w*theta'"), ref["a"], ref.model))
the term w*theta' has the dimension of an angular acceleration (1/s^2), the others of an acceleration (m/s^2)
"""

from __future__ import annotations

from ..expr.dimensions import Dimensions, is_plain, model_lookup
from ..model.model import Model
from ..units.registry import dimension_text
from .reading import Reading
from .reference import Target


def dimension_feedback(reading: Reading, target: Target, model: Model) -> str | None:
    """What is wrong with the answer's dimensions, or ``None``. An equation's sides must
    agree (it may be scaled, so its dimension is free); a matrix's entries are not
    checked; numbers alone (``6.45``) are in the problem's units, and so are all numbers
    when the result is at given values (``120*r`` for a velocity when the rate is 60)."""
    if not model.uses_units or target.kind == "matrix" or \
            all(is_plain(node) for node in reading.nodes):
        return None
    system = model.unit_system
    valued = bool(target.at or model.given_values)
    dims = Dimensions(model_lookup(model), system, numbers_agree=valued)
    if reading.is_equation:
        dims.agree(reading.left, reading.right)
        found = None
    else:
        found = dims.of(reading.left, target.dimension)
    if dims.errors:
        return "; ".join(d.message for d in dims.errors)
    if found is not None and target.dimension is not None and found != target.dimension:
        return (f"your answer has the dimension of {dimension_text(found, system)}; "
                f"{dimension_text(target.dimension, system)} is asked")
    return None
