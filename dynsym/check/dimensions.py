"""Answers judged by dimension: in a problem with units, a wrong answer whose terms
disagree, or whose dimension is not the result's, gets that as its feedback.

The judgment is only made where it is sound: the result's own printed form must have the
result's dimension with terms that agree (it has not where numbers absorbed units, as
``120*r`` for a velocity at a rate of 60, or where sympy wrote ``log(a^m)``); an answer
written in numbers alone is in the problem's units.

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
>>> print(dimension_feedback(read("l*theta'"), ref["a"], ref.model))
your answer has the dimension of a velocity; an acceleration is asked (the problem gives it in [m/s^2]; an answer in any unit of that dimension is converted)
>>> print(dimension_feedback(read("l*theta'' + w*theta'"), ref["a"], ref.model))
the term w*theta' has the dimension of an angular acceleration, the others of an acceleration
"""

from __future__ import annotations

from ..dsl.parser import parse_expression
from ..errors import DynsymError
from ..expr.dimensions import Dimensions, is_plain, model_lookup
from ..model.model import Model
from ..output.printing import text
from ..units.registry import dimension_name, unit_text
from .reading import Reading
from .reference import Target


def _problems(model: Model, nodes, expected, unit: str | None = None):
    """The mismatches of an answer's ``nodes`` (one: its dimension must be ``expected``
    unless ``None``, the problem giving the result in ``unit``; two: the sides of an
    equation must agree), as messages. Dimensions are named without units: an answer may
    be in any unit of the right dimension (``in`` where the problem works in ``ft``)."""
    system = model.unit_system
    dims = Dimensions(model_lookup(model), system, dimension_name)
    if len(nodes) == 2:
        dims.agree(*nodes)
        found = None
    else:
        found = dims.of(nodes[0], expected)
    messages = [d.message for d in dims.errors]
    if not messages and None not in (found, expected) and found != expected:
        unit = unit or unit_text(expected, system)
        messages.append(f"your answer has the dimension of {dimension_name(found, system)}; "
                        f"{dimension_name(expected, system)} is asked (the problem gives "
                        f"it in [{unit}]; an answer in any unit of that dimension is converted)")
    return messages


def _printed(target: Target) -> tuple:
    """The result as it prints, read back: one node, or the equation's two sides."""
    values = [text(v) for v in target.values]
    if target.kind == "equation":
        return parse_expression(values[0]), parse_expression("0")
    return (parse_expression(values[0] if len(values) == 1
                             else "[" + ", ".join(values) + "]"),)


def sound(target: Target, model: Model) -> bool:
    """True when the result's own printed form passes the check it would apply."""
    try:
        return not _problems(model, _printed(target), target.dimension)
    except DynsymError:              # a form the answer grammar does not read
        return False


def dimension_feedback(reading: Reading, target: Target, model: Model) -> str | None:
    """What is wrong with the answer's dimensions, or ``None``. An equation's sides must
    agree (it may be scaled, so its dimension is free); a matrix's entries are not
    checked."""
    if not model.uses_units or target.kind == "matrix" or \
            all(is_plain(node) for node in reading.nodes):
        return None
    expected = None if reading.is_equation else target.dimension
    problems = _problems(model, reading.nodes, expected, target.unit)
    if not problems or not sound(target, model):
        return None
    return "; ".join(problems)
