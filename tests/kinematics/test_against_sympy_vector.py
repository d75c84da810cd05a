"""Acceptance property: the kinematics engine agrees with an independent computation.

Random models -- a Newtonian frame ``N``, a chain (sometimes a tree) of 2-6 frames each
rotated from an earlier frame (about ``x``/``y``/``z``, about a random unit vector with
small-integer components, or by a body-fixed ``euler`` sequence), and points placed from
earlier points by random offsets -- are written as DSL text and parsed with
:func:`dynsym.parse`. The same system is built again, from the same description but not
from the DSL text or any dynsym object, with :mod:`sympy.physics.vector`
(``orient_axis``/``orient_body_fixed``, ``Point.set_pos``, ``pos_from(O).dt(F)``,
``ang_vel_in``, ``ang_acc_in``).

Both are evaluated at three random states (coordinates, their first and second
derivatives, constants and ``t``), derivatives replaced before the functions, and compared
component by component in a random common basis:

- direction cosines, angular velocity and angular acceleration of every frame relative to
  ``N`` and of a few random other pairs;
- position, velocity and acceleration of every point relative to ``N`` and to one rotating
  frame (every frame is a pure rotation about the first point ``O``, so ``O`` is fixed in
  every frame and ``pos_from(O).dt(F)`` is dynsym's ``vel(P, F)``);
- the moving-frame decompositions (``moving_frame.velocity_terms`` and
  ``acceleration_terms`` summed) with a random moving frame and a random origin point,
  against ``vel(P, N)``/``acc(P, N)`` and against sympy.

The models come from ``random.Random(seed)`` for fixed seeds (one test per seed, the same
models on every run), so that a failure is reproducible; its report shows the DSL text,
the state and the numbers of both sides.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

import pytest
import sympy as sp
from sympy.physics.vector import Point as SpPoint
from sympy.physics.vector import ReferenceFrame, dynamicsymbols

import dynsym
from dynsym.kinematics import moving_frame
from dynsym.model.symbols import t as T_DYNSYM

# Written out here rather than imported from dynsym, to stay independent.
EULER_SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                   "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
AXES = ("x", "y", "z")
CONSTANTS = ("c1", "c2", "c3")
COORDINATES = ("q1", "q2", "q3", "q4", "q5", "q6")
EXPLICIT_ANGLES = ("2*t", "sin(t)", "t^2/2", "c1*t", "cos(3*t)/2", "t*q1", "3*t - 1")

REL_TOL = 1e-9
STATES = 3              # random states per model
MAX_EULER = 2           # euler steps per random model (keeps the expressions' size down)
MODELS = 40             # random models (plus the 12 of the Euler-sequence test)


# ---- model descriptions ------------------------------------------------------------------
@dataclass(frozen=True)
class FrameSpec:
    name: str
    parent: str
    kind: str            # "axis" (x/y/z), "unit" (small-integer unit vector), "euler"
    axis: object         # "x"/"y"/"z", (a, b, c) integers, or the Euler sequence
    angles: tuple        # one angle (axis, unit) or three (euler), as expression text


@dataclass(frozen=True)
class PointSpec:
    name: str
    parent: str
    terms: tuple         # ((coefficient text, frame, axis), ...)


@dataclass(frozen=True)
class ModelSpec:
    frames: tuple        # FrameSpec, N excluded
    points: tuple        # PointSpec, O excluded
    pairs: tuple         # ((child, parent, basis), ...) extra frame pairs
    rotating: str        # the rotating frame for vel/acc of the points
    moving: tuple        # (point, moving frame, origin point, basis)
    seed: int            # of the numeric states

    @property
    def frame_names(self) -> tuple:
        return ("N",) + tuple(f.name for f in self.frames)

    @property
    def point_names(self) -> tuple:
        return ("O",) + tuple(p.name for p in self.points)


def _axis_text(frame: FrameSpec) -> str:
    if frame.kind == "axis":
        return frame.axis
    a, b, c = frame.axis
    terms = " + ".join(f"{n}*{frame.parent}.{ax}" for n, ax in zip((a, b, c), AXES) if n)
    return f"({terms})/sqrt({a * a + b * b + c * c})"


def dsl_text(spec: ModelSpec) -> str:
    lines = ["constants " + ", ".join(CONSTANTS),
             "coordinates " + ", ".join(COORDINATES),
             "frame N"]
    for f in spec.frames:
        if f.kind == "euler":
            lines.append(f"frame {f.name} = euler({f.parent}, {f.axis}, "
                         + ", ".join(f.angles) + ")")
        else:
            lines.append(f"frame {f.name} = rotate({f.parent}, {_axis_text(f)}, "
                         f"{f.angles[0]})")
    lines.append("point O")
    for p in spec.points:
        offset = " + ".join(f"({coef})*{frame}.{axis}" for coef, frame, axis in p.terms)
        lines.append(f"point {p.name} = {p.parent} + {offset}")
    return "\n".join(lines) + "\n"


# ---- random models -----------------------------------------------------------------------
def random_angle(rng: random.Random) -> str:
    kind = rng.choice(("coordinate", "coordinate", "explicit", "scaled"))
    if kind == "coordinate":
        return rng.choice(COORDINATES)
    if kind == "explicit":
        return rng.choice(EXPLICIT_ANGLES)
    return f"{rng.choice(CONSTANTS)}*{rng.choice(COORDINATES)}"


def random_coefficient(rng: random.Random) -> str:
    kind = rng.choice(("constant", "coordinate", "product", "product", "number",
                       "function"))
    c, q = rng.choice(CONSTANTS), rng.choice(COORDINATES)
    if kind == "constant":
        return c
    if kind == "coordinate":
        return q
    if kind == "number":
        return str(rng.choice((-3, -2, -1, 1, 2, 3)))
    if kind == "function":
        return rng.choice((f"{c}*sin({q})", f"cos(t)*{c}", f"{q}^2"))
    return f"{rng.choice((c, q))}*{rng.choice(COORDINATES)}"


def random_model(seed: int) -> ModelSpec:
    rng = random.Random(seed)
    frames = []
    names = ["N"]
    for i in range(rng.randint(2, 6)):
        name = f"F{i + 1}"
        # mostly a chain; sometimes a branch from any earlier frame (a tree)
        parent = names[-1] if rng.random() < 0.7 else rng.choice(names)
        eulers = sum(f.kind == "euler" for f in frames)
        kinds = ("axis", "unit", "euler") if eulers < MAX_EULER else ("axis", "unit")
        kind = rng.choice(kinds)
        if kind == "axis":
            frames.append(FrameSpec(name, parent, kind, rng.choice(AXES),
                                    (random_angle(rng),)))
        elif kind == "unit":
            axis = (0, 0, 0)
            while not any(axis):
                axis = tuple(rng.randint(-3, 3) for _ in range(3))
            frames.append(FrameSpec(name, parent, kind, axis, (random_angle(rng),)))
        else:
            frames.append(FrameSpec(name, parent, kind, rng.choice(EULER_SEQUENCES),
                                    tuple(random_angle(rng) for _ in range(3))))
        names.append(name)
    frame_names = tuple(names)
    points = []
    point_names = ["O"]
    for i in range(rng.randint(1, 3)):
        parent = rng.choice(point_names)
        terms = tuple((random_coefficient(rng), rng.choice(frame_names), rng.choice(AXES))
                      for _ in range(rng.randint(1, 2)))
        points.append(PointSpec(f"P{i + 1}", parent, terms))
        point_names.append(f"P{i + 1}")
    pairs = tuple(tuple(rng.sample(frame_names, 2)) + (rng.choice(frame_names),)
                  for _ in range(rng.randint(2, 3)))      # (child, parent, basis)
    rotating = rng.choice(frame_names[1:])
    moving = (rng.choice(point_names[1:]), rng.choice(frame_names),
              rng.choice(point_names), rng.choice(frame_names))
    return ModelSpec(tuple(frames), tuple(points), pairs, rotating, moving,
                     rng.randrange(2 ** 32))


# ---- the independent construction with sympy.physics.vector ------------------------------
T_SYMPY = dynamicsymbols._t


class SympySystem:
    """The model of a :class:`ModelSpec`, built with sympy.physics.vector only."""

    def __init__(self, spec: ModelSpec):
        self.constants = {c: sp.Symbol(c, real=True) for c in CONSTANTS}
        self.coordinates = {q: dynamicsymbols(q) for q in COORDINATES}
        self.namespace = {"t": T_SYMPY, "sin": sp.sin, "cos": sp.cos, "sqrt": sp.sqrt,
                          **self.constants, **self.coordinates}
        self.frames = {"N": ReferenceFrame("N")}
        for f in spec.frames:
            frame = ReferenceFrame(f.name)
            parent = self.frames[f.parent]
            angles_ = [self.scalar(a) for a in f.angles]
            if f.kind == "axis":
                frame.orient_axis(parent, getattr(parent, f.axis), angles_[0])
            elif f.kind == "unit":
                a, b, c = f.axis
                axis = (a * parent.x + b * parent.y + c * parent.z) / sp.sqrt(a * a + b * b
                                                                              + c * c)
                frame.orient_axis(parent, axis, angles_[0])
            else:
                frame.orient_body_fixed(parent, angles_, f.axis)
            self.frames[f.name] = frame
        self.points = {"O": SpPoint("O")}
        for p in spec.points:
            point = SpPoint(p.name)
            offset = sum((self.scalar(coef) * getattr(self.frames[frame], axis)
                          for coef, frame, axis in p.terms), sp.S.Zero * self.frames["N"].x)
            point.set_pos(self.points[p.parent], offset)
            self.points[p.name] = point
        self._memo: dict = {}

    def scalar(self, text: str) -> sp.Expr:
        return sp.sympify(text.replace("^", "**"), locals=self.namespace)

    def pos(self, point: str):
        return self.points[point].pos_from(self.points["O"])

    def vel(self, point: str, frame: str):
        """``pos_from(O).dt(F)``: ``O`` is fixed in every frame (all rotations are about
        axes through it), so this is the velocity relative to ``F``."""
        key = ("vel", point, frame)
        if key not in self._memo:
            self._memo[key] = self.pos(point).dt(self.frames[frame])
        return self._memo[key]

    def acc(self, point: str, frame: str):
        """``pos_from(O).dt(F).dt(F)``."""
        key = ("acc", point, frame)
        if key not in self._memo:
            self._memo[key] = self.vel(point, frame).dt(self.frames[frame])
        return self._memo[key]

    def components(self, vector, basis: str) -> tuple:
        if vector == 0:
            return (sp.S.Zero,) * 3
        return tuple(vector.to_matrix(self.frames[basis]))


# ---- numbers -----------------------------------------------------------------------------
def random_states(seed: int) -> list[dict]:
    rng = random.Random(seed)
    states = []
    for _ in range(STATES):
        state = {"t": rng.uniform(0.0, 2.0)}
        for c in CONSTANTS:
            state[c] = rng.choice((-1, 1)) * rng.uniform(0.3, 2.0)
        for q in COORDINATES:
            state[q] = tuple(rng.uniform(-1.5, 1.5) for _ in range(3))  # q, q', q''
        states.append(state)
    return states


def substitution(state: dict, tsym, functions: dict, constants: dict) -> dict:
    """``{q'': .., q': .., q: .., c: .., t: ..}`` for one system's symbols. The evaluator
    looks a node up before descending into it, so a derivative is taken whole before the
    function inside it."""
    subs = {}
    for name, func in functions.items():
        value, rate, accel = state[name]
        subs[sp.Derivative(func, (tsym, 2))] = accel
        subs[sp.Derivative(func, tsym)] = rate
        subs[func] = value
    for name, sym in constants.items():
        subs[sym] = state[name]
    subs[tsym] = state["t"]
    return subs


_FUNCTIONS = {sp.sin: math.sin, sp.cos: math.cos, sp.tan: math.tan}


class Evaluator:
    """Floating-point value of an expression, memoized per node: the expressions share
    subtrees heavily (products of direction-cosine matrices), so walking the DAG once is
    much cheaper than ``xreplace`` + ``evalf`` of the tree."""

    def __init__(self, subs: dict):
        self.memo = dict(subs)

    def __call__(self, expr) -> float:
        expr = sp.sympify(expr)
        try:
            return self.memo[expr]
        except KeyError:
            pass
        if expr.is_Number or expr.is_NumberSymbol:
            value = float(expr)
        elif expr.is_Add:
            value = math.fsum(self(a) for a in expr.args)
        elif expr.is_Mul:
            value = math.prod(self(a) for a in expr.args)
        elif expr.is_Pow:
            base, exponent = self(expr.base), self(expr.exp)
            value = base ** exponent
            if isinstance(value, complex):
                raise AssertionError(f"complex value of {expr}")
        elif expr.func in _FUNCTIONS:
            value = _FUNCTIONS[expr.func](self(expr.args[0]))
        else:
            raise AssertionError(f"cannot evaluate {expr!r} (unsubstituted, or an "
                                 f"unexpected function)")
        self.memo[expr] = value
        return value


class Checker:
    """Compares tuples of components at one state; collects the disagreements."""

    def __init__(self, text: str, state: dict, dyn_subs: dict, sym_subs: dict):
        self.text, self.state = text, state
        self.dyn_value, self.sym_value = Evaluator(dyn_subs), Evaluator(sym_subs)
        self.failures: list[str] = []

    def compare(self, what: str, dyn_components, sym_components, sym_is_dynsym=False):
        a = [self.dyn_value(c) for c in dyn_components]
        other = self.dyn_value if sym_is_dynsym else self.sym_value
        b = [other(c) for c in sym_components]
        scale = max([1.0] + [abs(x) for x in a + b])
        if any(abs(x - y) > REL_TOL * scale for x, y in zip(a, b)):
            self.failures.append(f"{what}:\n    dynsym {a}\n    "
                                 f"{'dynsym' if sym_is_dynsym else 'sympy '} {b}")

    def report(self) -> str:
        return (f"{len(self.failures)} disagreement(s) for the model\n{self.text}\n"
                f"at the state {self.state}\n" + "\n".join(self.failures[:12]))


# ---- the property ------------------------------------------------------------------------
def check_model(spec: ModelSpec) -> None:
    text = dsl_text(spec)
    model = dynsym.parse(text)
    k = model.kinematics
    sym = SympySystem(spec)
    frames, points = spec.frame_names, spec.point_names

    dyn_functions = {q: model.time_function(q) for q in COORDINATES}
    dyn_constants = {c.name: c.symbol for c in model.constants}
    rng = random.Random(spec.seed + 1)
    basis_of = {name: rng.choice(frames) for name in frames + points}

    # symbolic quantities first (computed once, evaluated at every state)
    quantities = []   # (label, dynsym components, sympy components)
    for name in frames[1:]:
        basis = basis_of[name]
        quantities.append((f"dcm({name}, N)", list(k.dcm(name, "N")),
                           list(sym.frames[name].dcm(sym.frames["N"]))))
        quantities.append((f"angvel({name}, N) in {basis}",
                           k.express(k.angvel(name, "N"), basis),
                           sym.components(sym.frames[name].ang_vel_in(sym.frames["N"]),
                                          basis)))
        quantities.append((f"angacc({name}, N) in {basis}",
                           k.express(k.angacc(name, "N"), basis),
                           sym.components(sym.frames[name].ang_acc_in(sym.frames["N"]),
                                          basis)))
    for child, parent, basis in spec.pairs:
        c, p = sym.frames[child], sym.frames[parent]
        quantities.append((f"dcm({child}, {parent})", list(k.dcm(child, parent)),
                           list(c.dcm(p))))
        quantities.append((f"angvel({child}, {parent}) in {basis}",
                           k.express(k.angvel(child, parent), basis),
                           sym.components(c.ang_vel_in(p), basis)))
        quantities.append((f"angacc({child}, {parent}) in {basis}",
                           k.express(k.angacc(child, parent), basis),
                           sym.components(c.ang_acc_in(p), basis)))
    for name in points[1:]:
        basis = basis_of[name]
        quantities.append((f"pos({name}) in {basis}", k.express(k.pos(name), basis),
                           sym.components(sym.pos(name), basis)))
        for frame in ("N", spec.rotating):
            quantities.append((f"vel({name}, {frame}) in {basis}",
                               k.express(k.vel(name, frame), basis),
                               sym.components(sym.vel(name, frame), basis)))
            quantities.append((f"acc({name}, {frame}) in {basis}",
                               k.express(k.acc(name, frame), basis),
                               sym.components(sym.acc(name, frame), basis)))

    point, moving, origin, basis = spec.moving
    v_terms = moving_frame.velocity_terms(k, point, "N", moving, origin)
    a_terms = moving_frame.acceleration_terms(k, point, "N", moving, origin)
    assert [term.name for term in a_terms] == ["transport", "euler", "centripetal",
                                               "relative", "coriolis"]
    v_total = k.express(moving_frame.total(v_terms), basis)
    a_total = k.express(moving_frame.total(a_terms), basis)
    label = f"via {moving} from {origin}"
    internal = [(f"sum of velocity_terms({point}, N) {label} vs vel({point}, N) in {basis}",
                 v_total, k.express(k.vel(point, "N"), basis)),
                (f"sum of acceleration_terms({point}, N) {label} vs acc({point}, N) "
                 f"in {basis}", a_total, k.express(k.acc(point, "N"), basis))]
    quantities.append((f"sum of velocity_terms({point}, N) {label} in {basis} (sympy)",
                       v_total, sym.components(sym.vel(point, "N"), basis)))
    quantities.append((f"sum of acceleration_terms({point}, N) {label} in {basis} (sympy)",
                       a_total, sym.components(sym.acc(point, "N"), basis)))

    failures = []
    for state in random_states(spec.seed):
        checker = Checker(text, state,
                          substitution(state, T_DYNSYM, dyn_functions, dyn_constants),
                          substitution(state, T_SYMPY, sym.coordinates, sym.constants))
        for what, ours, theirs in quantities:
            checker.compare(what, ours, theirs)
        for what, ours, theirs in internal:
            checker.compare(what, ours, theirs, sym_is_dynsym=True)
        if checker.failures:
            failures.append(checker.report())
    assert not failures, "\n\n".join(failures)


@pytest.mark.parametrize("seed", range(MODELS))
def test_kinematics_agrees_with_sympy_physics_vector(seed):
    check_model(random_model(seed))


@pytest.mark.parametrize("sequence", EULER_SEQUENCES)
def test_every_euler_sequence_agrees_with_sympy_physics_vector(sequence):
    """Each of the 12 body-fixed sequences once, below an inclined frame, with angles that
    are coordinates and an explicit function of time and points on both frames."""
    spec = ModelSpec(
        frames=(FrameSpec("F1", "N", "unit", (1, 2, 2), ("q4",)),
                FrameSpec("F2", "F1", "euler", sequence, ("q1", "sin(t)", "q2"))),
        points=(PointSpec("P1", "O", (("c1", "F2", "x"), ("q5", "F1", "z"))),
                PointSpec("P2", "P1", (("c2*sin(q1)", "F2", "y"),))),
        pairs=(("F1", "F2", "N"), ("N", "F2", "F1")),
        rotating="F1",
        moving=("P2", "F2", "P1", "N"),
        seed=EULER_SEQUENCES.index(sequence) + 1,
    )
    check_model(spec)
