"""A seeded fuzz of the checker's verdicts: answers written many ways, right and wrong.

For a result of a bundled problem file, each answer is made from the result's own value:
*right* ones rearranged (expanded, factored, its terms reordered in the text, moved across
the ``=``, a trig identity applied, a common factor divided through an equation or one
declared positive multiplied in, a vector along its unit vectors, LaTeX, an ``abs``,
``sign`` or ``unit_step`` written with ``cases``, the conditions of ``cases`` turned round)
must be accepted; *wrong* ones (one term's sign flipped, a factor 2 or 1/2 on one term,
``sin`` for ``cos`` or the reverse in one term, one term dropped, a coordinate swapped for
another or a rate for a coordinate in one term, an equation times a constant that may be
zero, an ``abs`` or ``sign`` dropped, a branch of ``cases`` negated or its condition) must
be rejected with feedback. Whether a wrong answer really differs is decided here,
independently of the checker (:func:`really_differs`: at other random signed points, by
the acceptance helpers' own evaluation; an equation of a constrained model on the
constraint manifold, :func:`on_manifold`); one that does not (``sin`` for ``cos`` where
only ``sin^2 + cos^2`` occurs) is left out.

``python -m tests.acceptance.fuzz_answers [SEEDS] [problems | trials | FILE ...]`` runs the
fuzz over the bundled problems and the trial folders' files (or only one of them, or the
files given, relative to ``problems/``) and prints a table of the verdicts and every defect
(a right answer rejected, a wrong one accepted or rejected without feedback).
"""

from __future__ import annotations

import functools
import random
import re
import sys
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

import dynsym
from dynsym.check.answers import Answer
from dynsym.check.checker import judge
from dynsym.check.reference import reference as reference_of
from dynsym.check.sampling import draw
from dynsym.check.settings import Settings
from dynsym.errors import DynsymError
from dynsym.model.symbols import base_of, derivative, freeze, t, time_functions
from dynsym.output.printing import latex, text

#: Above this many operations an entry is not factored or expanded (sympy takes long).
MAX_OPS = 200


@dataclass(frozen=True)
class Case:
    """One answer made by the fuzz: the result it answers, its text, whether it is right,
    and the change that made it."""

    path: str
    name: str
    text: str
    right: bool
    change: str


@dataclass(frozen=True)
class Outcome:
    """A case and the checker's verdict on it (``feedback``; ``error`` when the answer was
    refused as unusable)."""

    case: Case
    accepted: bool
    feedback: str
    seconds: float = 0.0     # the CPU time the verdict took (the checker's limit: 10 s)

    @property
    def defect(self) -> bool:
        """A right answer rejected, or a wrong one accepted or rejected without a word."""
        return self.accepted != self.case.right or not (self.accepted or self.feedback)


def _terms(value) -> list:
    return list(sp.Add.make_args(value)) if value != 0 else []


def _in_one_term(value, rng, change):
    """``value`` with ``change`` applied to one of its terms (picked at random among those
    it changes), else ``None``."""
    terms = _terms(value)
    order = list(range(len(terms)))
    rng.shuffle(order)
    for i in order:
        new = change(terms[i], rng)
        if new is not None and new != terms[i]:
            return sp.Add(*terms[:i], new, *terms[i + 1:])
    return None


def _sum_text(terms) -> str:
    return " + ".join(f"({text(term)})" for term in terms)


# --- right rearrangements: entry value -> entry text, or None where they do not apply ---

def _expanded(value, rng, ctx):
    if sp.count_ops(value) > MAX_OPS:
        return None
    new = sp.expand(value)
    return text(new) if new != value else None


def _factored(value, rng, ctx):
    if sp.count_ops(value) > MAX_OPS:
        return None
    frozen, back = freeze(value)
    new = sp.factor(frozen).xreplace(back)
    return text(new) if new != value else None


def _reordered(value, rng, ctx):
    """The terms in another order (not of a pure number: each term printed to 6 digits,
    a sum of 3.93672 and 0.0632776 is not 4.0 to the checker's 1e-8)."""
    terms = _terms(value)
    if len(terms) < 2 or not value.free_symbols:
        return None
    shuffled = terms[:]
    while shuffled == terms:
        rng.shuffle(shuffled)
    return _sum_text(shuffled)


def _even_powers(value, kind) -> list:
    return sorted({p for p in value.atoms(sp.Pow) if isinstance(p.base, kind)
                   and p.exp.is_integer and p.exp.is_even and p.exp > 0}, key=str)


def _trig_identity(value, rng, ctx):
    """One trig identity applied for one argument ``x`` (picked at random among those
    that apply): ``cos(x)^2 = 1 - sin(x)^2``, ``sin(x)^2 = 1 - cos(x)^2``,
    ``sin(x) cos(x) = sin(2x)/2``, ``sin(x) = 2 sin(x/2) cos(x/2)``."""
    def squares(kind, other):
        return [{p: (1 - other(p.base.args[0]) ** 2) ** (p.exp / 2)}
                for p in _even_powers(value, kind)]
    doubled = [{sp.sin(x) * sp.cos(x): sp.sin(2 * x) / 2}
               for x in sorted({f.args[0] for f in value.atoms(sp.sin)}, key=str)
               if sp.cos(x) in value.atoms(sp.cos)]
    halved = [{f: 2 * sp.sin(f.args[0] / 2) * sp.cos(f.args[0] / 2)}
              for f in sorted(value.atoms(sp.sin), key=str)]
    choices = squares(sp.cos, sp.sin) + squares(sp.sin, sp.cos) + doubled + halved
    if not choices:
        return None
    new = value.subs(rng.choice(choices))
    return text(new) if new != value else None


def _common_denominator(value, rng, ctx):
    if sp.count_ops(value) > MAX_OPS:
        return None
    new = sp.together(value)
    return text(new) if new != value and sp.denom(new) != 1 else None


def _rates_as_dt(value, rng, ctx):
    """Every rate written as a time derivative: ``theta'`` as ``dt(theta)``, ``theta''`` as
    ``dt(dt(theta))``."""
    written = text(value)
    new = re.sub(r"(?<![\w'])([A-Za-z_]\w*)('+)",
                 lambda m: "dt(" * len(m.group(2)) + m.group(1) + ")" * len(m.group(2)),
                 written)
    return new if new != written else None


def _as_latex(value, rng, ctx):
    """The entry in LaTeX, as dynsym prints it (a scalar, piecewise or not, or an equation
    only: the answer is read by the LaTeX grammar when it holds a backslash or a brace)."""
    written = latex(value)
    if ctx["kind"] not in ("scalar", "piecewise", "equation") \
            or not re.search(r"[\\{]", written):
        return None             # (without either, "4 g m" is read as the DSL's syntax)
    return written + (" = 0" if ctx["kind"] == "equation" else "")


def _state_free(expr) -> bool:
    return t not in expr.free_symbols and not time_functions(expr)


def _divided_through(value, rng, ctx):
    """An equation divided by the common factor of its terms that is free of the state
    (a constant, a number), else multiplied by a nonzero number."""
    common = sp.factor_terms(value)
    factors = [f for f in sp.Mul.make_args(common) if _state_free(f) and f != 1] \
        if isinstance(common, sp.Mul) else []
    divisor = sp.Mul(*factors) if factors else rng.choice([sp.Rational(-2), sp.Rational(2, 3),
                                                           sp.Rational(-1, 5)])
    return text(sp.expand(value / divisor) if sp.count_ops(value) <= MAX_OPS
                else value / divisor)


def _moved_across(value, rng, ctx):
    """``value = 0`` written ``some terms = minus the others`` (terms picked at random)."""
    terms = _terms(value)
    if len(terms) < 2:
        return None
    moved = rng.sample(range(len(terms)), rng.randint(1, len(terms) - 1))
    left = [t for i, t in enumerate(terms) if i not in moved]
    right = [-terms[i] for i in moved]
    return f"{_sum_text(left)} = {_sum_text(right)}"


def _constants_of(value, keep=lambda s: True) -> list:
    """The constants of ``value`` that ``keep`` keeps, by name."""
    return sorted((s for s in sp.sympify(value).free_symbols - {t} if keep(s)), key=str)


def _times_positive_constant(value, rng, ctx):
    """An equation multiplied by a constant declared positive (``m`` of ``m > 0``)."""
    positive = _constants_of(value, lambda s: s.is_positive)
    return f"{text(rng.choice(positive))}*({text(value)})" if positive else None


# --- wrong changes: entry value -> wrong entry value, or None where they do not apply ---

def _term_sign(value, rng, ctx):
    terms = _terms(value)
    if len(terms) < (2 if ctx["equation"] else 1):
        return None
    return _in_one_term(value, rng, lambda term, rng: -term)


def _term_factor(value, rng, ctx):
    terms = _terms(value)
    if len(terms) < (2 if ctx["equation"] else 1):
        return None
    factor = rng.choice([sp.Integer(2), sp.Rational(1, 2)])
    return _in_one_term(value, rng, lambda term, rng: factor * term)


def _sin_cos(value, rng, ctx):
    def swap(term, rng):
        found = sorted(term.atoms(sp.sin, sp.cos), key=str)
        if not found:
            return None
        f = rng.choice(found)
        other = sp.cos if isinstance(f, sp.sin) else sp.sin
        return term.xreplace({f: other(*f.args)})
    return _in_one_term(value, rng, swap)


def _term_dropped(value, rng, ctx):
    terms = _terms(value)
    if len(terms) < (2 if ctx["equation"] else 1):
        return None
    gone = rng.randrange(len(terms))
    return sp.Add(*terms[:gone], *terms[gone + 1:])


def _functions_of(term) -> list:
    return sorted({base_of(f) for f in time_functions(term)}, key=str)


def _times_vanishing_factor(value, rng, ctx):
    """An equation multiplied by a constant that may be zero: one not declared positive,
    or the difference of two constants (``k - c``)."""
    if not ctx["equation"]:
        return None
    signed = _constants_of(value, lambda s: not s.is_positive)
    every = _constants_of(value)
    pairs = [sp.Add(a, -b) for a, b in zip(every, every[1:])]
    choices = signed + pairs
    return sp.Mul(rng.choice(choices), value, evaluate=False) if choices else None


def _coordinate_swapped(value, rng, ctx):
    coordinates = ctx["coordinates"]
    if len(coordinates) < 2:
        return None

    def swap(term, rng):
        here = _functions_of(term)
        if not here:
            return None
        q = rng.choice(here)
        other = rng.choice([c for c in coordinates if c != q])
        return term.subs(q, other)
    return _in_one_term(value, rng, swap)


def _rate_for_coordinate(value, rng, ctx):
    def swap(term, rng):
        frozen, back = freeze(term)
        plain = sorted((s for s, f in back.items() if not isinstance(f, sp.Derivative)),
                       key=str)
        if not plain:
            return None
        s = rng.choice(plain)
        return frozen.xreplace({s: derivative(back[s], 1)}).xreplace(back)
    return _in_one_term(value, rng, swap)


# --- piecewise values: abs, sign, unit_step and cases(...) written one for the other ---

def _as_cases(f):
    """``abs``, ``sign`` or ``unit_step`` of ``u`` written with cases: equal but where
    ``u = 0`` (no sample point)."""
    u = f.args[0]
    if isinstance(f, sp.Abs):
        return sp.Piecewise((u, u >= 0), (-u, True))
    if isinstance(f, sp.sign):
        return sp.Piecewise((1, u > 0), (-1, u < 0), (0, True))
    return sp.Piecewise((1, u > 0), (0, True))


def _one_of(value, rng, kinds):
    found = sorted(value.atoms(*kinds), key=str)
    return rng.choice(found) if found else None


def _cases_for_functions(value, rng, ctx):
    """One ``abs(u)``, ``sign(u)`` or ``unit_step(u)`` written as ``cases(...)``."""
    f = _one_of(value, rng, (sp.Abs, sp.sign, sp.Heaviside))
    return None if f is None else text(value.xreplace({f: _as_cases(f)}))


def _conditions_written(value, relation) -> str | None:
    """``value`` with each condition of each ``cases`` written by ``relation`` (a
    comparison's text from its left side, operator and right side), else ``None``."""
    pieces = value.atoms(sp.Piecewise)
    if not pieces:
        return None

    def condition(c) -> str:
        if isinstance(c, sp.core.relational.Relational):
            return relation(c.lhs, c.rel_op, c.rhs)
        joint = " and " if isinstance(c, sp.And) else " or "
        return joint.join(f"({condition(part)})" for part in c.args)

    def written(piece) -> str:
        return "cases(" + ", ".join(
            f"{text(v)} otherwise" if c == sp.true else f"{text(v)} if {condition(c)}"
            for v, c in piece.args) + ")"
    placeholders = {p: sp.Symbol(f"PIECE{i}") for i, p in enumerate(sorted(pieces, key=str))}
    result = text(value.xreplace(placeholders))
    for p, name in placeholders.items():
        result = re.sub(rf"\b{name}\b", lambda m, p=p: f"({written(p)})", result)
    return result


#: A comparison's operator read from its other side.
FLIPPED = {">": "<", "<": ">", ">=": "<=", "<=": ">=", "==": "==", "!=": "!="}


def _reversed_conditions(value, rng, ctx):
    """Each condition of each ``cases`` written the other way round (``x > 0`` as
    ``0 < x``, ``x <= 1`` as ``1 >= x``)."""
    return _conditions_written(
        value, lambda lhs, op, rhs: f"{text(rhs)} {FLIPPED[op]} {text(lhs)}")


def _rearranged_conditions(value, rng, ctx):
    """Each condition of each ``cases`` as its terms with a plus sign compared with those
    with a minus (``c^2 - 4*k*m < 0`` as ``c^2 < 4*k*m``)."""
    def relation(lhs, op, rhs):
        terms = _terms(sp.expand(lhs - rhs))
        minus = [-term for term in terms if term.could_extract_minus_sign()]
        plus = [term for term in terms if not term.could_extract_minus_sign()]
        return f"{text(sp.Add(*plus))} {op} {text(sp.Add(*minus))}"
    return _conditions_written(value, relation)


def _function_dropped(value, rng, ctx):
    """One ``abs(u)`` written ``u``, or one ``sign(u)`` or ``unit_step(u)`` written 1 (of a
    ``u`` not known nonnegative: ``unit_step(t)`` is 1)."""
    found = sorted((f for f in value.atoms(sp.Abs, sp.sign, sp.Heaviside)
                    if not (f.args[0].is_nonnegative or f.args[0] == t)), key=str)
    if not found:
        return None
    f = rng.choice(found)
    return value.xreplace({f: f.args[0] if isinstance(f, sp.Abs) else sp.S.One})


def _branch_changed(value, rng, ctx):
    """One branch of one ``cases`` negated (a zero branch made 1), or the condition of its
    first branch negated (the branches swapped where there are two)."""
    piece = _one_of(value, rng, (sp.Piecewise,))
    if piece is None:
        return None
    args = list(piece.args)
    i = rng.randrange(len(args))
    v, c = args[i]
    if rng.random() < 0.5 and c != sp.true:
        args[i] = (v, sp.Not(c))
    else:
        args[i] = (-v if v != 0 else sp.S.One, c)
    return value.xreplace({piece: sp.Piecewise(*args, evaluate=False)})


#: Right rewrites and wrong changes of piecewise values (of any target holding them).
PIECEWISE_REWRITES = {"abs/sign as cases": _cases_for_functions,
                      "conditions reversed": _reversed_conditions,
                      "conditions rearranged": _rearranged_conditions}
PIECEWISE_MISTAKES = {"abs/sign dropped": _function_dropped, "branch changed": _branch_changed}


#: Right rearrangements of an entry (each must be accepted), for every kind of target;
#: those only an equation allows are in EQUATION_REWRITES.
REWRITES = {"expanded": _expanded, "factored": _factored, "terms reordered": _reordered,
            "trig identity": _trig_identity, "common denominator": _common_denominator,
            "rates as dt()": _rates_as_dt, "as LaTeX": _as_latex, **PIECEWISE_REWRITES}
EQUATION_REWRITES = {"moved across =": _moved_across, "divided through": _divided_through,
                     "times a positive constant": _times_positive_constant}

#: Wrong changes of one entry (each must be rejected).
MISTAKES = {"term sign": _term_sign, "term factor": _term_factor, "sin<->cos": _sin_cos,
            "term dropped": _term_dropped, "coordinate swapped": _coordinate_swapped,
            "rate for coordinate": _rate_for_coordinate,
            "times a vanishing factor": _times_vanishing_factor, **PIECEWISE_MISTAKES}

#: What a piecewise target (a ``Piecewise`` value) is answered with: the rewrites and
#: changes that keep its branches whole.
PIECEWISE_TARGET = {"as LaTeX", "rates as dt()", *PIECEWISE_REWRITES, "term sign",
                    *PIECEWISE_MISTAKES}


def _unit_vectors(values, frame: str) -> str:
    """A vector written as a sum along its frame's unit vectors, ``(a)*N.x + (b)*N.z``."""
    return " + ".join(f"({text(v)})*{frame}.{axis}" for v, axis in zip(values, "xyz")
                      if v != 0)


def _assembled(entries: list[str], target) -> str:
    """The answer text of a target's entries' texts (as ``written`` lays them out)."""
    if target.kind == "vector":
        return "[" + ", ".join(entries) + "]"
    if target.kind == "matrix":
        columns = target.shape[1]
        rows = [entries[i:i + columns] for i in range(0, len(entries), columns)]
        return "[" + ", ".join("[" + ", ".join(r) + "]" for r in rows) + "]"
    return entries[0]


def on_manifold(expr, target):
    """``expr`` on the constraint manifold of an equation ``target``: the dependent
    accelerations its constraint rows fix solved for here (by sympy's ``linsolve``, not
    the checker's elimination) and put in; ``expr`` itself for a target without constraints,
    or for a constraint row (zero on the manifold: its answers are compared as written)."""
    solution = _dependent_solved(target) if target.dependent else None
    if not solution:
        return sp.sympify(expr)
    return sp.sympify(expr).xreplace(solution)


@functools.cache
def _dependent_solved(target) -> dict | None:
    """The dependent accelerations of ``target`` by sympy's ``linsolve`` of its
    constraint rows, unless there is no single solution or the target is zero with them
    (a constraint row)."""
    unknowns = [sp.Dummy() for _ in target.dependent]
    rows = [sp.sympify(r).xreplace(dict(zip(target.dependent, unknowns)))
            for r in target.constraints]
    solutions = list(sp.linsolve(rows, unknowns))
    if len(solutions) != 1 or any(v.free_symbols & set(unknowns) for v in solutions[0]):
        return None
    solution = dict(zip(target.dependent, solutions[0]))
    return None if sp.expand(target.values[0].xreplace(solution)) == 0 else solution


def really_differs(got, expected, equation: bool, samples: int = 8, seed: int = 1009) -> bool:
    """Whether ``got`` differs from ``expected`` (an equation's ``got = 0`` from
    ``expected = 0``: not a multiple of it by a factor free of the state that is not zero
    for any values of the constants, :func:`_may_vanish`) at seeded random signed points
    -- evaluated here by sympy's ``evalf`` with other points than the checker's, each
    constant and state symbol drawn by name."""
    (a, b), back = freeze(sp.Tuple(sp.sympify(got), sp.sympify(expected)))
    symbols = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    state = set(back) | {t}
    rng = random.Random(seed)
    constants = {s: draw(s, rng) for s in symbols if s not in state}
    ratios = []
    for _ in range(samples * 4):
        point = {**constants, **{s: draw(s, rng) for s in symbols if s in state}}
        try:
            x, y = (complex(e.evalf(30, subs=point)) for e in (a, b))
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        if not all(abs(v) < float("inf") and v == v for v in (x, y)):
            continue
        if not equation:
            if abs(x - y) > 1e-6 * (1 + abs(y)):
                return True
        elif y != 0:
            ratios.append(x / y)
            if abs(ratios[-1] - ratios[0]) > 1e-6 * (1 + abs(ratios[0])) or x == 0:
                return True
        if len(ratios) >= samples:
            break
    return equation and bool(ratios) and _may_vanish(a, b, state, rng)


def _may_vanish(a, b, state, rng: random.Random, draws: int = 6) -> bool:
    """Whether the factor ``a / b`` (free of the state) is zero for some values of the
    constants their declared signs allow: not where it is one number at ``draws`` other
    random values of the constants (a trig identity of the constants, ``0.8 - sin(a)^2``
    for ``cos(a)^2 - 0.2``), else where its numerator, by sympy's ``cancel`` and
    ``factor``, is not known to be nonzero."""
    symbols = sorted(a.free_symbols | b.free_symbols, key=lambda s: s.name)
    found = []
    for _ in range(draws * 4):
        point = {s: draw(s, rng) for s in symbols}
        try:
            x, y = (complex(e.evalf(30, subs=point)) for e in (a, b))
            found.append(x / y)
        except (TypeError, ValueError, ZeroDivisionError):
            continue
        if len(found) == draws:
            break
    if found and all(abs(r - found[0]) <= 1e-6 * abs(found[0]) for r in found):
        return False
    if sp.count_ops(a) + sp.count_ops(b) > MAX_OPS:
        return False                                 # (not decided: sympy takes long)
    numerator, _ = sp.fraction(sp.factor(sp.cancel(a / b)))
    return not (numerator.free_symbols & state) and numerator.is_zero is not False


def _context(reference) -> dict:
    values = [v for target in reference.targets for v in target.values]
    coordinates = sorted({base_of(f) for v in values for f in time_functions(v)}, key=str)
    return {"coordinates": coordinates}


def cases(path: str, reference, rng: random.Random, names=None) -> list[Case]:
    """The fuzz's answers to the results ``names`` (default: every scalar, vector, matrix
    and equation result) of the problem ``path``: one of each right rearrangement (every
    entry rearranged) and of each wrong change (one entry changed, picked at random) that
    applies, the wrong ones only where they really differ."""
    context = _context(reference)
    made = []
    for target in reference.targets:
        if names is not None and target.name not in names:
            continue
        equation = target.kind == "equation"
        ctx = {**context, "equation": equation, "kind": target.kind}
        values = list(target.values)
        rewrites = {**REWRITES, **(EQUATION_REWRITES if equation else {})}
        mistakes = MISTAKES
        if target.kind == "piecewise":
            rewrites = {k: f for k, f in rewrites.items() if k in PIECEWISE_TARGET}
            mistakes = {k: f for k, f in MISTAKES.items() if k in PIECEWISE_TARGET}
        for change, rewrite in rewrites.items():
            entries = [rewrite(v, rng, ctx) for v in values]
            if any(e is not None for e in entries):
                entries = [e if e is not None else text(v) for e, v in zip(entries, values)]
                made.append(Case(path, target.name, _assembled(entries, target), True, change))
        if target.kind == "vector" and target.frame and any(v != 0 for v in values):
            made.append(Case(path, target.name, _unit_vectors(values, target.frame), True,
                             "unit vectors"))
        for change, mistake in mistakes.items():
            order = [i for i, v in enumerate(values) if v != 0] or list(range(len(values)))
            rng.shuffle(order)
            for i in order:
                wrong = mistake(values[i], rng, ctx)
                if wrong is not None and really_differs(on_manifold(wrong, target),
                                                        on_manifold(values[i], target),
                                                        equation):
                    entries = [text(v) for v in values]
                    entries[i] = text(wrong)
                    made.append(Case(path, target.name, _assembled(entries, target), False,
                                     change))
                    break
    return made


def outcome(case: Case, reference) -> Outcome:
    """The checker's verdict on ``case`` (in this process, the default settings but the
    problem's tolerance)."""
    settings = Settings()
    rtol = settings.tolerance_for(reference.model.check_rtol)
    start = time.process_time()
    try:
        verdict = judge(reference, Answer(case.name, case.text), settings, rtol)
    except DynsymError as exc:
        return Outcome(case, False, "unusable: " + exc.diagnostics[0].message)
    except Exception as exc:        # a crash of the checker: always a defect
        return Outcome(case, not case.right, f"crashed: {type(exc).__name__}: {exc}")
    return Outcome(case, verdict.correct, verdict.feedback, time.process_time() - start)


def table(outcomes: list[Outcome]) -> str:
    """Right and wrong answers by change: how many, how many the checker got wrong."""
    counts = Counter((o.case.right, o.case.change) for o in outcomes)
    defects = Counter((o.case.right, o.case.change) for o in outcomes if o.defect)
    lines = [f"{'answer':6} {'change':26} {'made':>5} {'defects':>8}"]
    for (right, change), made in sorted(counts.items(), key=lambda kv: (not kv[0][0], kv[0][1])):
        lines.append(f"{'right' if right else 'wrong':6} {change:26} {made:5} "
                     f"{defects[(right, change)]:8}")
    lines.append(f"{'all':6} {'':26} {len(outcomes):5} {sum(defects.values()):8}")
    slowest = max(outcomes, key=lambda o: o.seconds, default=None)
    if slowest is not None:
        lines.append(f"slowest verdict: {slowest.seconds:.2f} CPU s ({slowest.case.path} "
                     f"{slowest.case.name}, {slowest.case.change})")
    return "\n".join(lines)


def _trial_files() -> list[str]:
    """The trial folders' problem files (absolute paths)."""
    return sorted(str(p) for p in Path(__file__).parent.glob("trial*/*.dyn"))


def _report(o: Outcome) -> None:
    kind = "right answer rejected" if o.case.right else "wrong answer accepted"
    print(f"{kind}: {o.case.path} {o.case.name} ({o.case.change})\n  answer: {o.case.text}\n"
          f"  verdict: {o.feedback}\n", flush=True)


def main(argv=None) -> int:
    from .answers import PROBLEMS
    from .test_check import FILES
    argv = sys.argv[1:] if argv is None else argv
    seeds = int(argv[0]) if argv else 3
    files = {"problems": FILES, "trials": _trial_files()}.get(
        argv[1] if len(argv) == 2 else "", argv[1:] or FILES + _trial_files())
    outcomes = []
    for path in files:
        try:
            reference = reference_of(dynsym.load(PROBLEMS / path))
        except DynsymError as exc:             # a trial file that asks nothing checkable
            print(f"{path}: skipped: {exc.diagnostics[0].message}", file=sys.stderr)
            continue
        for seed in range(seeds):
            for case in cases(path, reference, random.Random(f"{path}:{seed}")):
                outcomes.append(outcome(case, reference))
                if outcomes[-1].defect:             # said at once: a run may be long
                    _report(outcomes[-1])
        print(f"{path}: {len(outcomes)} answers so far", file=sys.stderr, flush=True)
    print(table(outcomes))
    return 0


if __name__ == "__main__":
    sys.exit(main())
