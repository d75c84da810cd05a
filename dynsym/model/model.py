"""The model: frozen values for everything a DSL file declares, and what it asks.

A :class:`Model` owns the frame tree and the point tree. Kinematic quantities are not
stored here; they are computed from the model by :class:`dynsym.model.Kinematics`
(available as ``model.kinematics``, cached per model). Models are changed only by making
new ones (``model.add(element)``), so a result can never depend on the order in which
things were set.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.orientation import AxisRotation
>>> from dynsym.model.symbols import coordinate
>>> m = Model().add(Frame("N")).add(Point("O"))
>>> m = m.add(Coordinate("theta", coordinate("theta")))
>>> m = m.add(Frame("A", "N", (AxisRotation((0, 0, 1), coordinate("theta")),)))
>>> m.newtonian.name, m.frame("A").parent, m.origin_of("A")
('N', 'N', 'O')
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, replace

import sympy as sp

from ..errors import Span
from ..dsl.nodes import Node
from .kinetics import (Body, Constraint, Damper, Drag, Force, Gravity, Load, Particle,
                       Potential, Spring, Torque, TorsionSpring)
from .engine import Kinematics
from .orientation import Spin, Step
from .symbols import constant
from .vector import Vector


@dataclass(frozen=True)
class Constant:
    """A real constant; ``value`` is its given value (in SI), if any; ``unit`` the unit
    it was declared in (DSL text such as ``"N/m"``), if any."""

    name: str
    symbol: sp.Symbol
    value: sp.Expr | None = None
    unit: str | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Coordinate:
    """A generalized coordinate, a function of time (declared in ``unit``, if any)."""

    name: str
    function: sp.Expr
    unit: str | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class GivenFunction:
    """A prescribed function of time (a given rate, a forcing history), in ``unit``."""

    name: str
    function: sp.Expr
    unit: str | None = None
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Speed:
    """A generalized speed: a component of a frame's angular velocity relative to the
    Newtonian frame, in the frame's own basis (declared with ``frame ... speeds w1, w2,
    w3``; one speed on a rotation about one axis is the component along that axis)."""

    name: str
    function: sp.Expr
    frame: str
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Frame:
    """A reference frame: a parent, an orientation relative to it, and an origin point.

    ``origin`` is ``None`` when the frame shares its parent's origin; the Newtonian frame's
    origin is the first point declared. ``aliases`` maps extra axis names (``r``, ``phi``,
    ``theta`` of a spherical frame) to ``x``, ``y``, ``z``.
    """

    name: str
    parent: str | None = None
    steps: tuple[Step, ...] = ()
    origin: str | None = None
    kind: str = "frame"
    aliases: tuple[tuple[str, str], ...] = ()
    speeds: tuple = ()             # the speed functions giving the angular velocity
    kinematics: tuple = ()         # (angle rate, its expression in the speeds) pairs
    span: Span | None = field(default=None, compare=False, repr=False)

    def axis(self, name: str) -> str | None:
        """``x``, ``y`` or ``z`` for an axis name or alias; ``None`` if unknown."""
        if name in ("x", "y", "z"):
            return name
        return dict(self.aliases).get(name)


@dataclass(frozen=True)
class Point:
    """A point located by ``offset`` from ``parent`` (the first point has no parent)."""

    name: str
    parent: str | None = None
    offset: Vector = Vector()
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class NamedVector:
    """A vector given a name with ``vector NAME = ...``."""

    name: str
    value: Vector
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Instant:
    """Values at an instant: ``((target, value), ...)`` where a target is a constant, a
    coordinate, one of its derivatives, or time ``t``."""

    name: str | None
    values: tuple[tuple[sp.Expr, sp.Expr], ...] = ()
    span: Span | None = field(default=None, compare=False, repr=False)

    def merged(self, other: "Instant") -> "Instant":
        """This instant with ``other``'s values added (``other`` wins on a clash)."""
        mine = dict(self.values)
        mine.update(other.values)
        return replace(self, values=tuple(mine.items()))


def via_clause(via: str | None, origin: str | None) -> str:
    """`` via B from Q`` as ``find acc(P, N) via B from Q`` writes it (`` via B`` without
    an origin), ``""`` without a moving frame: what the printed query ends with.

    Examples
    --------
    >>> via_clause("B", "Q"), via_clause("B", None), via_clause(None, None)
    (' via B from Q', ' via B', '')
    """
    if not via:
        return ""
    return f" via {via}" + (f" from {origin}" if origin else "")


@dataclass(frozen=True)
class Find:
    """``find [name =] expr [in frame] [via frame [from point]] [at ...]``."""

    index: int
    expr: Node
    name: str | None = None
    frame: str | None = None
    via: str | None = None
    via_origin: str | None = None
    instant: str | None = None
    values: Instant = Instant(None)
    unit: str | None = None        # the SI unit of the result, in a file with units
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Equation:
    """``left op right`` inside a ``solve``; ``op`` is ``=`` or an inequality."""

    op: str
    left: Node
    right: Node
    span: Span | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Solve:
    """``solve unknowns at instant: equations [where conditions]``: adds the solution to
    the instant for the statements that follow."""

    unknowns: tuple[sp.Expr, ...]
    instant: str
    equations: tuple[Equation, ...]
    conditions: tuple[Equation, ...] = ()
    span: Span | None = field(default=None, compare=False, repr=False)


Element = (Constant | Coordinate | GivenFunction | Speed | Frame | Point | NamedVector | Instant
           | Particle | Body | Load | Constraint)

_COLLECTION = {Constant: "constants", Coordinate: "coordinates", GivenFunction: "functions",
               Speed: "speeds",
               Frame: "frames", Point: "points", NamedVector: "vectors", Instant: "instants",
               Particle: "masses", Body: "masses", Constraint: "constraints",
               **{load: "loads" for load in (Gravity, Force, Torque, Spring, Damper,
                                             TorsionSpring, Drag, Potential)}}
#: Elements whose names are declared in the model's name space -> what they are called.
_KIND = {Constant: "constant", Coordinate: "coordinate", GivenFunction: "function",
         Speed: "speed", Frame: "frame", Point: "point", NamedVector: "vector",
         Instant: "instant", Body: "body"}
_NAMED = tuple(_KIND)


#: The largest relative tolerance a problem (or an instructor's check file) may set.
MAX_CHECK_RTOL = 0.5


class Transient(dict):
    """A memo that pickles empty: what it holds (symengine objects among them) is derived
    again after unpickling, in the process that needs it (a Dask worker's grader).

    Examples
    --------
    >>> import pickle
    >>> memo = Transient(kane="derived")
    >>> pickle.loads(pickle.dumps(memo))
    {}
    """

    def __reduce__(self):
        return (Transient, ())


@dataclass(frozen=True)
class Model:
    """Everything a problem declares, in declaration order, and its queries.

    The first frame is the Newtonian (inertial) frame and the first point is fixed at its
    origin.
    """

    constants: tuple[Constant, ...] = ()
    coordinates: tuple[Coordinate, ...] = ()
    functions: tuple[GivenFunction, ...] = ()
    speeds: tuple[Speed, ...] = ()
    frames: tuple[Frame, ...] = ()
    points: tuple[Point, ...] = ()
    vectors: tuple[NamedVector, ...] = ()
    instants: tuple[Instant, ...] = ()
    masses: tuple[Particle | Body, ...] = ()
    loads: tuple[Load, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    eom_method: str | None = None
    eom_span: Span | None = field(default=None, compare=False, repr=False)
    initial: Instant | None = None
    queries: tuple[Find | Solve, ...] = ()
    source_name: str = "<model>"
    check_rtol: float | None = None      # the problem's tolerance for checking answers
    unit_system: str | None = None       # "SI", "US" or "IPS" when the file gives units
    inputs: tuple[str, ...] = ()         # constants or functions that are inputs (``inputs F, T``)

    # ---- building -------------------------------------------------------------------
    def add(self, element: Element) -> "Model":
        """A new model with ``element`` appended to its collection.

        Raises
        ------
        ValueError
            If the name is already used by another element.
        """
        named = isinstance(element, _NAMED) and element.name
        owner = self.kind_of(element.name) if named else None
        if owner is not None and not (isinstance(element, Instant) and owner == "instant"):
            raise ValueError(f"the name {element.name!r} is already declared as a {owner}")
        attr = _COLLECTION[type(element)]
        items = getattr(self, attr)
        if isinstance(element, Instant):
            items = tuple(i for i in items if i.name != element.name)
        model = replace(self, **{attr: items + (element,)})
        self._move_tables(model, element)
        return model

    def _move_tables(self, model: "Model", element: Element) -> None:
        """Give ``model`` (this one with ``element`` added) this model's lookup tables, if
        built, extended by ``element``: adding n elements one by one then costs O(n), not
        the O(n^2) of rebuilding them per model. This model loses them and rebuilds them
        (from its own elements) if asked again."""
        index = self.__dict__.pop("_index", None)
        if index is not None:
            if type(element) in _KIND:
                index[element.name] = (_KIND[type(element)], element)
            model.__dict__["_index"] = index
        given = self.__dict__.pop("given_values", None)
        if given is not None:
            if isinstance(element, Constant) and element.value is not None:
                given[element.symbol] = element.value
            model.__dict__["given_values"] = given

    def ask(self, query: Find | Solve) -> "Model":
        """A new model with ``query`` appended to the queries."""
        return replace(self, queries=self.queries + (query,))

    def with_eom(self, method: str, span: Span | None = None) -> "Model":
        """A new model whose equations of motion are derived by ``method`` (asked for at
        ``span``)."""
        return replace(self, eom_method=method, eom_span=span)

    def with_check_rtol(self, rtol: float) -> "Model":
        """A new model whose answers are checked with the relative tolerance ``rtol``."""
        return replace(self, check_rtol=rtol)

    def with_units(self, system: str = "SI") -> "Model":
        """A new model whose dimensions are checked (its file gives units) and whose
        numbers are in ``system``."""
        return replace(self, unit_system=system)

    @property
    def uses_units(self) -> bool:
        """True when the file gives units: its dimensions are checked."""
        return self.unit_system is not None

    def unit_of(self, name: str) -> str | None:
        """The unit a constant, coordinate or function was declared in, if any."""
        entry = self._index.get(name)
        return getattr(entry[1], "unit", None) if entry else None

    def with_inputs(self, names: tuple[str, ...]) -> "Model":
        """A new model in which the constants or prescribed functions ``names`` are
        inputs too."""
        return replace(self, inputs=self.inputs + tuple(names))

    @property
    def input_symbols(self) -> tuple[sp.Symbol, ...]:
        """The inputs' symbols, in declaration order: a constant's own, and for a
        prescribed function ``F`` the real symbol ``F`` that stands for its value ``F(t)``
        (:attr:`input_functions`)."""
        values = {str(f.func): value for f, value in self.input_functions.items()}
        return tuple(values[name] if name in values else self.constant(name).symbol
                     for name in self.inputs)

    @property
    def input_functions(self) -> dict:
        """``{F(t): F}``: the inputs that are prescribed functions, each to the real symbol
        of its value."""
        return {f.function: constant(f.name) for f in self.functions if f.name in self.inputs}

    def with_initial(self, initial: Instant) -> "Model":
        """A new model whose motion starts (at t = 0) from ``initial``."""
        return replace(self, initial=initial)

    # ---- lookups --------------------------------------------------------------------
    @functools.cached_property
    def _index(self) -> dict[str, tuple[str, object]]:
        return {item.name: (_KIND[type(item)], item)
                for attr in ("constants", "coordinates", "functions", "speeds", "frames",
                             "points", "vectors", "instants", "masses")
                for item in getattr(self, attr) if type(item) in _KIND}

    def kind_of(self, name: str) -> str | None:
        """``"frame"``, ``"point"``, ``"constant"``, ... or ``None`` if undeclared."""
        entry = self._index.get(name)
        return entry[0] if entry else None

    def _get(self, name: str, kind: str):
        entry = self._index.get(name)
        if entry is None or entry[0] != kind:
            raise KeyError(f"no {kind} named {name!r}")
        return entry[1]

    def frame(self, name: str) -> Frame:
        return self._get(name, "frame")

    def point(self, name: str) -> Point:
        return self._get(name, "point")

    def constant(self, name: str) -> Constant:
        return self._get(name, "constant")

    def vector(self, name: str) -> NamedVector:
        return self._get(name, "vector")

    def instant(self, name: str) -> Instant:
        return self._get(name, "instant")

    def body(self, name: str) -> Body:
        return self._get(name, "body")

    def body_with_frame(self, frame: str) -> Body | None:
        """The body whose frame is ``frame``, if any."""
        return next((b for b in self.masses if isinstance(b, Body) and b.frame == frame),
                    None)

    def spin_frame_of(self, name: str) -> Frame | None:
        """The frame known only by its angular velocity whose direction cosine is the
        function ``name`` (``C_B_13``), if any."""
        return next((f for f in self.frames for step in f.steps if isinstance(step, Spin)
                     and name in {str(c.func) for c in step.functions()}), None)

    def particle_at(self, point: str) -> Particle | None:
        """The particle at ``point``, if any."""
        return next((p for p in self.masses if isinstance(p, Particle) and p.point == point),
                    None)

    @property
    def generalized_coordinates(self) -> tuple[sp.Expr, ...]:
        """The coordinates, as functions of time, in declaration order."""
        return tuple(c.function for c in self.coordinates)

    def time_function(self, name: str) -> sp.Expr:
        """The function of time for a coordinate, speed or prescribed function ``name``."""
        entry = self._index.get(name)
        if entry is None or entry[0] not in ("coordinate", "function", "speed"):
            raise KeyError(f"no coordinate or function named {name!r}")
        return entry[1].function

    @property
    def newtonian(self) -> Frame:
        """The first frame declared."""
        if not self.frames:
            raise LookupError("the model has no frame")
        return self.frames[0]

    @property
    def origin(self) -> Point:
        """The first point declared, fixed at the Newtonian frame's origin."""
        if not self.points:
            raise LookupError("the model has no point")
        return self.points[0]

    def origin_of(self, frame: str) -> str:
        """Name of the point fixed in ``frame`` that serves as its origin."""
        current = self.frame(frame)
        while current.origin is None and current.parent is not None:
            current = self.frame(current.parent)
        return current.origin if current.origin is not None else self.origin.name

    def ancestors(self, frame: str) -> tuple[str, ...]:
        """``frame`` and its parents up to the Newtonian frame."""
        chain = [frame]
        while (parent := self.frame(chain[-1]).parent) is not None:
            chain.append(parent)
        return tuple(chain)

    def point_ancestors(self, point: str) -> tuple[str, ...]:
        """``point`` and the points it is located from, down to the first point."""
        chain = [point]
        while (parent := self.point(chain[-1]).parent) is not None:
            chain.append(parent)
        return tuple(chain)

    @functools.cached_property
    def derivative_rules(self) -> dict:
        """Known time derivatives of auxiliary functions (direction cosines of frames
        given by their angular velocity)."""
        rules = {}
        for frame in self.frames:
            for step in frame.steps:
                if isinstance(step, Spin):
                    rules.update(step.derivative_rules())
            rules.update(frame.kinematics)
        return rules

    @functools.cached_property
    def kinematic_equations(self) -> dict:
        """``{q': expression in the speeds}`` for the coordinates governed by speeds."""
        return {rate: expr for frame in self.frames for rate, expr in frame.kinematics}

    @functools.cached_property
    def given_values(self) -> dict:
        """Constants with given values: ``{symbol: value}``."""
        return {c.symbol: c.value for c in self.constants if c.value is not None}

    @functools.cached_property
    def kinematics(self):
        """The kinematics engine of this model (computed on first use, then cached)."""
        return Kinematics(self)

    @functools.cached_property
    def derived(self) -> "Transient":
        """A memo for what the layers above derive from this model (its equations of
        motion, by method), kept with the model and never pickled with it."""
        return Transient()
