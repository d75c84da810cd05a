r"""Models in LaTeX (their Jupyter display): a model at a glance, one row per kind of
element, and a linearized model's matrices.

The coordinates (with their units), speeds, prescribed functions, constants (values and
units; the inputs marked), frames (each with the frame it is oriented from), points,
bodies and particles (mass, centre, frame), loads and constraints, as an ``array`` of
two columns: the kind upright, then the elements.

Examples
--------
>>> import dynsym
>>> model = dynsym.parse('''
... constants m = 2, l
... inputs T
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... particle P, mass m
... torque A: T*N.z
... ''')
>>> print(model_latex(model))
\begin{array}{ll}
\text{coordinates} & \theta \\
\text{constants} & m = 2,\; l \\
\text{inputs} & T \\
\text{frames} & N,\; A\ (\text{from } N) \\
\text{points} & O,\; P \\
\text{masses} & \text{particle at } P\text{: } m \\
\text{loads} & \text{torque on } A
\end{array}

A linearized model ``z' = A z + B r`` shows its states, inputs and matrices (six
significant digits):

>>> import numpy as np
>>> from dynsym.eom.reduction import LinearModel
>>> linear = LinearModel(np.array([[0, 1], [-4, -1e-7]]), ("x", "x'"), None,
...                      np.array([[0], [0.5]]), ("F",))
>>> print(linear_model_latex(linear).replace(r",\quad ", "\n"))
\dot{z} = A z + B r
z = \left(x,\; \dot{x}\right)
r = \left(F\right)
A = \begin{bmatrix}0 & 1 \\ -4 & -1 \cdot 10^{-7}\end{bmatrix}
B = \begin{bmatrix}0 \\ 0.5\end{bmatrix}
"""

from __future__ import annotations

import re

import sympy as sp

from ..expr.decimals import as_given
from .latex import escape_text
from .printing import latex
from .result_latex import query, unit_latex


def _name(name: str) -> str:
    return latex(sp.Symbol(name))


def _with_unit(symbol_latex: str, unit: str | None) -> str:
    return symbol_latex if unit is None else rf"{symbol_latex}\;[{unit_latex(unit)}]"


def _constant(c) -> str:
    shown = latex(c.symbol) if c.value is None else \
        f"{latex(c.symbol)} = {as_given(c.value) or latex(c.value)}"
    return _with_unit(shown, c.unit)


def _frame(f) -> str:
    return _name(f.name) if f.parent is None else \
        rf"{_name(f.name)}\ (\text{{from }} {_name(f.parent)})"


def _mass(mass) -> str:
    if hasattr(mass, "frame"):
        return (rf"\text{{{escape_text(mass.name)} at }} {_name(mass.center)}"
                rf"\text{{ in }} {_name(mass.frame)}\text{{: }} {latex(mass.mass)}")
    return rf"\text{{particle at }} {_name(mass.point)}\text{{: }} {latex(mass.mass)}"


def _load(load) -> str:
    kind = re.sub(r"(?<!^)(?=[A-Z])", " ", type(load).__name__).lower()   # torsion spring
    if hasattr(load, "point"):
        return rf"\text{{{kind} at }} {_name(load.point)}"
    if hasattr(load, "first"):
        return rf"\text{{{kind} }} {_name(load.first)}\text{{--}}{_name(load.second)}"
    if hasattr(load, "frame"):
        return rf"\text{{{kind} on }} {_name(load.frame)}"
    return rf"\text{{{kind}}}"


def _rows(model) -> list:
    inputs = set(model.inputs)
    return [
        ("coordinates", [_with_unit(_name(c.name), c.unit) for c in model.coordinates]),
        ("speeds", [_name(s.name) for s in model.speeds]),
        ("functions", [_with_unit(_name(f.name), f.unit) for f in model.functions
                       if f.name not in inputs]),
        ("constants", [_constant(c) for c in model.constants if c.name not in inputs]),
        ("inputs", [_with_unit(_name(n), model.unit_of(n)) for n in model.inputs]),
        ("frames", [_frame(f) for f in model.frames]),
        ("points", [_name(p.name) for p in model.points]),
        ("masses", [_mass(m) for m in model.masses]),
        ("loads", [_load(load) for load in model.loads]),
        ("constraints", [f"{latex(c.residual)} = 0" for c in model.constraints]),
    ]


def model_latex(model) -> str:
    """The model's elements as a LaTeX ``array`` (math mode), one row per kind present."""
    rows = [rf"\text{{{kind}}} & " + r",\; ".join(items) for kind, items in _rows(model)
            if items]
    return "\\begin{array}{ll}\n" + " \\\\\n".join(rows) + "\n\\end{array}"


def _number(x: float) -> str:
    mantissa, _, exponent = f"{float(x) + 0.0:.6g}".partition("e")
    return mantissa if not exponent else rf"{mantissa} \cdot 10^{{{int(exponent)}}}"


def _matrix(matrix) -> str:
    return r"\begin{bmatrix}" + r" \\ ".join(" & ".join(_number(x) for x in row)
                                               for row in matrix) + r"\end{bmatrix}"


def _tuple(names) -> str:
    return r"\left(" + r",\; ".join(query(n) for n in names) + r"\right)"


def linear_model_latex(linear) -> str:
    """``z' = A z + B r`` with its states ``z``, inputs ``r`` (when there are any) and the
    matrices, in math mode."""
    parts = [r"\dot{z} = A z" + (" + B r" if linear.inputs else ""),
             f"z = {_tuple(linear.states)}"]
    if linear.inputs:
        parts.append(f"r = {_tuple(linear.inputs)}")
    parts.append(f"A = {_matrix(linear.matrix)}")
    if linear.inputs:
        parts.append(f"B = {_matrix(linear.B)}")
    return r",\quad ".join(parts)
