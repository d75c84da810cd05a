"""Results of a derivation: frozen values that print as text, LaTeX (Jupyter) or JSON.

Examples
--------
>>> import dynsym
>>> results = dynsym.derive(dynsym.parse('''
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... find w = angvel(A, N) in N
... '''))
>>> results["w"].components
(0, 0, Derivative(theta(t), t))
>>> results.to_dict()["finds"][0]["components"]
['0', '0', 'Derivative(theta(t), t)']
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import sympy as sp

from ..errors import Span
from ..expr.decimals import as_given
from ..model.model import via_clause
from ..output.formats import text_report
from ..output.printing import SympyText, sympy_text, text


def _steps_dict(steps) -> list:
    """The steps of a result as JSON data (the derivation printer, imported by the first
    result with steps)."""
    from ..output.derivation import steps_dict
    return steps_dict(steps)


def _latex_printer():
    """:mod:`dynsym.output.result_latex`, imported by the first LaTeX display (Jupyter's,
    or ``dynsym derive --format latex``): a text or JSON report starts without it."""
    from ..output import result_latex
    return result_latex


def in_units(values, units=(), factors=()) -> tuple:
    """``(target, value, unit)`` of each ``(target, value)`` pair as the file gives it:
    the value divided by its unit's factor to the system's (a coordinate declared in
    ``mm``: 5, kept as 1/200 m), beside that unit; no ``units`` (a file without them):
    each value as it is, its unit ``None``. The one rule for a find's inline values and a
    solve's.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> in_units(((x, sp.Rational(1, 200)),), ("mm",), (sp.Rational(1, 1000),))
    ((x, 5, 'mm'),)
    >>> in_units(((x, 2),))
    ((x, 2, None),)
    """
    units = units or (None,) * len(values)
    factors = factors or (1,) * len(values)
    return tuple((k, v if f == 1 else v / f, u)
                 for (k, v), u, f in zip(values, units, factors))


@dataclass(frozen=True)
class TermResult:
    """One labelled term of a moving-frame decomposition, in the result's basis (the
    frame ``frame``)."""

    name: str
    formula: str
    latex: str
    components: tuple
    frame: str

    def to_dict(self) -> dict:
        return {"name": self.name, "formula": self.formula,
                "components": [sympy_text(c) for c in self.components]}

    def _repr_latex_(self) -> str:
        return "$\\displaystyle " + _latex_printer().term_result(self) + "$"


@dataclass(frozen=True)
class FindResult:
    """The answer to one ``find``: components in a frame's basis, or a scalar value."""

    index: int
    query: str
    name: str | None = None
    frame: str | None = None
    components: tuple | None = None
    value: sp.Expr | None = None
    matrix: tuple | None = None         # rows, for a matrix result
    terms: tuple[TermResult, ...] = ()
    at: tuple = ()                      # every value used: the instant's and the inline ones
    instant: str | None = None          # as written: the named instant ...
    inline: tuple = ()                  # ... and the inline values
    inline_units: tuple = field(default=(), repr=False)   # (unit, factor) of each inline value
    derivation: object = field(default=None, compare=False, repr=False)   # trace.Derivation
    span: Span | None = field(default=None, compare=False, repr=False)
    steps: tuple = ()                   # closed-form answers' trace.Steps (scalar)
    unit: str | None = None             # its unit in the file's system ("m/s")
    declared: tuple = ()                # (unit, factor to the system) of a bare name
                                        # declared in another unit: it is shown in that
    via: str | None = None              # find vel/acc(P, A) via B [from Q]: B ...
    via_origin: str | None = None       # ... and Q, as written

    def shown(self) -> "FindResult":
        """The result as printed: a bare constant or coordinate declared in a unit other
        than the system's (``x [in]`` in a US file) in its declared unit, its value
        converted (``1/2`` ft is shown as ``6`` in), or the name itself where it has no
        number (``find x`` is ``x [in]``, not ``12*x [in]``, which read as 12 times the
        inches); every other result as it is.

        Examples
        --------
        >>> import dynsym
        >>> model = dynsym.parse("units US\\nconstants l [in] = 6, h [in]\\nfind l\\n"
        ...                      "find 2*l\\nfind h")
        >>> [(f.shown().value, f.shown().unit) for f in dynsym.derive(model).finds]
        [(6, 'in'), (1, 'ft'), (h, 'in')]
        """
        if not self.declared or self.value is None:
            return self
        unit, factor = self.declared
        value = self.value / factor if self.value.is_number else self.value
        return replace(self, value=value, unit=unit, declared=())

    @property
    def asked(self) -> str:
        """The query as the file asks it, with its ``via B [from Q]`` (the moving frame
        and origin of a decomposition into labelled terms).

        Examples
        --------
        >>> FindResult(1, "acc(P, N)", via="B", via_origin="Q").asked
        'acc(P, N) via B from Q'
        """
        return self.query + via_clause(self.via, self.via_origin)

    @property
    def inline_shown(self) -> tuple:
        """``(target, value, unit)`` of each inline value (``find V at x = 5``) as the file
        gives it: a coordinate declared in ``mm`` in millimetres (the value is kept in the
        system's metres); the unit ``None`` in a file without units, for a number without
        dimension (an angle in radians) and for a value that holds symbols (``at t =
        T/2``: its unit is theirs).

        Examples
        --------
        >>> import dynsym
        >>> model = dynsym.parse("constants k [N/m]\\ncoordinates x [mm]\\n"
        ...                      "find k*x at x = 5")
        >>> [(str(k), v, u) for k, v, u in dynsym.derive(model).finds[0].inline_shown]
        [('x(t)', 5, 'mm')]
        """
        units, factors = zip(*self.inline_units) if self.inline_units else ((), ())
        return tuple((k, v, u if u != "1" and sp.sympify(v).is_number else None)
                     for k, v, u in in_units(self.inline, units, factors))

    @property
    def label(self) -> str:
        """The name a checker uses: the given name, or the position (``"3"``)."""
        return self.name or str(self.index)

    @property
    def is_vector(self) -> bool:
        return self.components is not None

    def to_dict(self) -> dict:
        """The JSON contract: ``query``, ``frame`` and ``components``, or ``value``
        (with its ``unit``, as :meth:`shown`)."""
        if self.declared:
            return self.shown().to_dict()
        printer = SympyText()

        def shown(expr) -> str:
            return sympy_text(expr, printer)

        out: dict = {"query": self.asked}
        if self.name:
            out["name"] = self.name
        if self.is_vector:
            out["frame"] = self.frame
            out["components"] = [shown(c) for c in self.components]
        elif self.matrix is not None:
            out["matrix"] = [[shown(e) for e in row] for row in self.matrix]
        else:
            out["value"] = shown(self.value)
        if self.terms:
            out["terms"] = [t.to_dict() for t in self.terms]
        if self.at:
            out["at"] = {shown(k): shown(v) for k, v in self.at}
        if self.steps:
            out["steps"] = _steps_dict(self.steps)
        if self.unit is not None:
            out["unit"] = self.unit
        if self.derivation is not None:
            from ..output.derivation import derivation_dict
            out["derivation"] = derivation_dict(self.derivation)
        return out

    def _repr_latex_(self) -> str:
        return "$\\displaystyle " + _latex_printer().find_result(self.shown()) + "$"

    def __str__(self) -> str:
        if self.is_vector:
            return f"{self.query} = [{', '.join(text(c) for c in self.components)}]"
        if self.matrix is not None:
            rows = "; ".join(", ".join(text(e) for e in row) for row in self.matrix)
            return f"{self.query} = [{rows}]"
        return f"{self.query} = {text(self.shown().value)}"


@dataclass(frozen=True)
class SolveResult:
    """The values a ``solve`` found; they join the instant for later finds."""

    instant: str
    values: tuple[tuple[sp.Expr, sp.Expr], ...]
    span: Span | None = field(default=None, compare=False, repr=False)
    steps: tuple = ()                   # an impact's trace.Steps: impulse-momentum, ...
    kind: str = "solve"                 # or "impact": the state just after an impact
    units: tuple = ()                   # each value's unit, in a file with units ("m/s")
    factors: tuple = ()                 # each unit's factor to the system's

    @property
    def scales(self) -> tuple:
        """Each value's unit's factor to the system's (1 in a file without units)."""
        return self.factors or (1,) * len(self.values)

    @property
    def unit_values(self) -> tuple:
        """``(target, value, unit)`` triples as shown, a value in its unit (a bare name
        in the one it was declared in); the unit ``None`` in a file without units."""
        return in_units(self.values, self.units, self.factors)

    def to_dict(self) -> dict:
        out = {"instant": self.instant, "values": [_solved_value(k, v, u)
                                                   for k, v, u in self.unit_values]}
        if self.kind != "solve":
            out["kind"] = self.kind
        if self.steps:
            out["steps"] = _steps_dict(self.steps)
        return out

    def _repr_latex_(self) -> str:
        return "$\\displaystyle " + _latex_printer().solve_result(self) + "$"


def _solved_value(target, value, unit) -> dict:
    out = {"unknown": text(target), "target": sympy_text(target),
           "value": sympy_text(value)}
    if unit is not None:
        out["unit"] = unit
    return out


@dataclass(frozen=True)
class Results:
    """All results of a model's queries, in file order."""

    items: tuple[FindResult | SolveResult, ...] = ()
    eom: object = None            # EquationsOfMotion, when the model asks for them
    eom_derivation: object = field(default=None, compare=False, repr=False)
    eom_units: tuple = ()         # the SI unit of each row, in a file with units
    eom_given: tuple = ()         # (constant, value): given values the eom keep by name

    @property
    def finds(self) -> tuple[FindResult, ...]:
        return tuple(r for r in self.items if isinstance(r, FindResult))

    @property
    def solutions(self) -> tuple[SolveResult, ...]:
        return tuple(r for r in self.items if isinstance(r, SolveResult))

    def __getitem__(self, key: str | int) -> FindResult:
        """A find by name, or by 1-based position."""
        for find in self.finds:
            if key == find.name or key == find.index or key == str(find.index):
                return find
        raise KeyError(f"no result {key!r}")

    def __len__(self) -> int:
        return len(self.finds)

    @property
    def asked_nothing(self) -> bool:
        """True when the model asks no find, solve, impact or equations of motion.

        Examples
        --------
        >>> Results().asked_nothing
        True
        """
        return not self.items and self.eom is None

    def to_dict(self) -> dict:
        out = {"finds": [f.to_dict() for f in self.finds]}
        if self.solutions:
            out["solutions"] = [s.to_dict() for s in self.solutions]
        if self.eom is not None:
            out["eom"] = self.eom.to_dict()
            if self.eom_units:
                out["eom"]["units"] = list(self.eom_units)
            if self.eom_given:
                out["eom"]["given"] = {str(c): as_given(v) or sympy_text(v)
                                       for c, v in self.eom_given}
        return out

    def __str__(self) -> str:
        """The report ``dynsym derive`` prints (``print(results)``)."""
        return text_report(self)

    def _repr_latex_(self) -> str:
        return _latex_printer().results_block(self)
