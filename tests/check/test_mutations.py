"""The checker's verdicts, tested by mutation.

The right answers of a few problem files (equations of motion, vectors and scalars found
through a ``solve``, an energy, eigenvalues, a vector in a rotating frame) are changed
mechanically:

- into equivalent forms, which must be accepted: the equation times -1, its sides swapped,
  terms moved across the equals sign, expanded, factored, a trigonometric identity
  (``sin(2x)`` as ``2 sin x cos x``, ``cos(q1 - q2)`` expanded), scaled by a constant, the
  vector in another frame's unit vectors, decimals for fractions (exact ones, or 17
  digits), eigenvalues in another order, the answer in LaTeX as dynsym prints it;
- into wrong forms, which must be rejected: one term's sign flipped (each term in turn, and
  each term of a sum inside a root, a fraction or a function),
  a factor 2 or 1/2 on one term, sin for cos (or cos for sin) in one term, one
  coordinate for another (``q1`` for ``q2``) in one term, a term dropped, a term added, a
  rate of
  another order (``theta'`` for ``theta''``) in one term, one constant for another
  (``m1`` for ``m2``) in one term.

Every mutant goes through the checker's public entry (:func:`dynsym.check.checker.check`,
as ``dynsym check`` and ``grade`` call it, here without the child process) and its verdict
must be the truth, decided independently here: a mutant is right when it equals the
answer (an equation: up to a factor free of the state) at random points of this module's
own, every coordinate, rate and unsigned constant drawn with both signs. A rejected
mutant's feedback must name its kind of error where the checker diagnoses it: a sign, a
factor, a missing term. ``python -m tests.check.test_mutations`` checks every mutant (the
tests check a seeded subset of the wrong ones) and prints the table.
"""

from __future__ import annotations

import functools
import random
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest
import sympy as sp
from sympy.core.function import AppliedUndef

import dynsym
from dynsym.check.answers import parse_answers
from dynsym.check.checker import check
from dynsym.check.equivalence import Tolerance, points
from dynsym.check.evaluation import given
from dynsym.check.reading import read
from dynsym.check.reference import reference
from dynsym.check.settings import Settings
from dynsym.model.symbols import coordinate, freeze, order_of, t
from dynsym.output.latex import vector as latex_vector
from dynsym.output.printing import latex, text

from tests.acceptance.answers import written

from .models import PENDULUM

ROOT = Path(__file__).resolve().parents[2]

#: The problems and the results whose right answers are mutated.
SUBJECTS = {
    "tests/acceptance/trial/double_pendulum_bodies.dyn": ("eom_1", "eom_2"),
    "problems/ch1/ex1_06_slotted_guide.dyn": ("v", "a", "sdot", "a_n"),
    "problems/ch2/ex2_05_mass_on_spring_in_rotating_viscous_slot.dyn": ("v", "acc", "EOM",
                                                                         "N"),
    "problems/ch3/ex3_08_vibrating_beam.dyn": ("T", "V_beam", "w"),
    "problems/ch5/eq5_50_symmetric_body_in_euler_angles.dyn": ("w_axes",),     # frame Nu
    "tests/acceptance/trial/pendulum_rotating_support.dyn": ("EOM", "T"),
    "tests/acceptance/trial3/damped_compound_pendulum.dyn": ("lam",),
    "tests/check/models.py:PENDULUM": ("v_P", "omega"),
}

#: Wrong mutants checked per answer by the tests (a seeded choice; all of them when run
#: as a script).
WRONG_PER_ANSWER = 4
SEED = 20261224


@functools.cache
def subject(path: str):
    """The reference of a subject (derived once per worker)."""
    if path.endswith(":PENDULUM"):
        return reference(dynsym.parse(PENDULUM, "pendulum.dyn"))
    return reference(dynsym.load(ROOT / path))


@dataclass(frozen=True)
class Mutant:
    """An answer's text, what was done to the right one, and whether it must be right."""

    how: str
    text: str
    right: bool
    words: tuple = ()            # one of them must be in a wrong mutant's feedback


# ---- writing answers ----------------------------------------------------------------------

def _written(values, target) -> str:
    return written(values, target) + (" = 0" if target.kind == "equation" else "")


def _rates(expr) -> list:
    return sorted(expr.atoms(sp.Derivative), key=lambda d: (-order_of(d), str(d)))


def _sides(expr) -> tuple:
    """The terms holding the highest derivative, and the others."""
    top = _rates(expr)[:1]
    terms = sp.Add.make_args(expr)
    left = [u for u in terms if top and u.has(top[0])] or list(terms[:1])
    return sp.Add(*left), sp.Add(*[u for u in terms if u not in left])


def _decimal(expr):
    """Exact fractions (``1/2``, ``981/100``) as decimals and the other numbers' floats
    as fractions; ``None`` if nothing changes."""
    def swap(number):
        if isinstance(number, sp.Float):
            return sp.nsimplify(number, rational=True)
        q = sp.Rational(number)
        two_five = sp.factorint(q.q).keys() <= {2, 5}
        return sp.Float(q, 30) if q.q != 1 and two_five else number
    changed = expr.xreplace({n: swap(n) for n in expr.atoms(sp.Number)})
    return None if changed == expr else changed


def _pythagoras(expr):
    """Every ``sin(x)^2`` written ``1 - cos(x)^2``."""
    return expr.replace(lambda e: e.is_Pow and isinstance(e.base, sp.sin) and e.exp == 2,
                        lambda e: 1 - sp.cos(e.base.args[0]) ** 2)


def _digits(value) -> str | None:
    """A number that is not a fraction written with 17 significant digits."""
    if not value.is_number or value.is_Rational or not value.is_real:
        return None
    return str(sp.N(value, 17))


def _other_frame(values, target, model) -> list:
    """The vector written with the unit vectors of each other frame of the model whose
    orientation an answer can write."""
    forms = []
    for frame in model.frames:
        name = frame.name
        if name == target.frame:
            continue
        dcm = model.kinematics.dcm(name, target.frame)
        names = {s.name for s in dcm.free_symbols - {t}} | \
            {f.func.__name__ for f in dcm.atoms(AppliedUndef)}
        if any(model.kind_of(n) is None for n in names):
            continue            # an orientation an answer cannot write (a frame's DCM)
        components = dcm * sp.Matrix(values)
        forms.append(" + ".join(f"({text(sp.simplify(c))})*{name}.{axis}"
                                for c, axis in zip(components, "xyz") if c != 0) or "0")
    return forms


def equivalents(target, model) -> list[Mutant]:
    """Forms of the right answer that must be accepted."""
    values = list(target.values)
    forms = {"as printed": _written(values, target)}
    if target.kind == "equation":
        e = values[0]
        left, right = _sides(e)
        forms.update({
            "times -1": f"{text(-e)} = 0", "sides swapped": f"0 = {text(e)}",
            "terms moved across": f"{text(left)} = {text(-right)}",
            "moved, times -1": f"{text(-left)} = {text(right)}",
            "moved, sides swapped": f"{text(-right)} = {text(left)}",
            "times a constant": f"{text(sp.Rational(3, 2) * e)} = 0"})
        divisor = next((c for c in sorted(e.free_symbols, key=str) if c.is_positive), None)
        if divisor is not None:
            forms["over a constant"] = f"{text(sp.expand(e / divisor))} = 0"
    for how, change in (("expanded", sp.expand), ("factored", sp.factor_terms),
                        ("over a common denominator", sp.together),
                        ("trig expanded", sp.expand_trig), ("trig combined", sp.trigsimp),
                        ("sin^2 as 1 - cos^2", _pythagoras),
                        ("decimals <-> fractions", _decimal)):
        changed = [change(v) for v in values]
        if None not in changed and changed != values:
            forms[how] = _written(changed, target)
    digits = [_digits(v) for v in values]
    if target.kind in ("scalar", "vector") and any(digits):
        shown = [d or text(v) for d, v in zip(digits, values)]
        forms["17 digits"] = shown[0] if target.kind == "scalar" else \
            "[" + ", ".join(shown) + "]"
    if target.kind == "vector":
        for i, form in enumerate(_other_frame(values, target, model)):
            forms[f"in frame {i + 1}"] = form
    if target.unordered:
        forms["in reverse order"] = _written(values[::-1], target)
        imaginary = [v.replace(lambda e: e.is_Pow and e.exp == sp.S.Half,
                               lambda e: sp.I * sp.sqrt(-e.base)) for v in values]
        if imaginary != values:             # the same set of values for either sign
            forms["roots as 1j*sqrt(-x)"] = _written(imaginary, target)
    if target.kind in ("scalar", "equation"):
        forms["in LaTeX"] = latex(values[0]) + (" = 0" if target.kind == "equation" else "")
    elif target.kind == "vector":
        forms["in LaTeX"] = latex_vector(values, target.frame)
    seen, out = set(), []
    for how, answer in forms.items():
        if answer not in seen:
            seen.add(answer)
            out.append(Mutant(how, answer, True))
    return out


# ---- wrong forms ------------------------------------------------------------------------

def _places(values) -> list[tuple[int, int, sp.Expr]]:
    """Every (entry, term, term) of the answer's expanded entries."""
    return [(i, j, u) for i, v in enumerate(values)
            for j, u in enumerate(sp.Add.make_args(sp.expand(v))) if u != 0]


def _replaced(values, i, j, new) -> list:
    out = list(values)
    terms = list(sp.Add.make_args(sp.expand(values[i])))
    terms[j] = new
    out[i] = sp.Add(*terms)
    return out


def _trig_swapped(u):
    found = sorted(u.atoms(sp.sin, sp.cos), key=str)
    if not found:
        return None
    f = found[0]
    return u.xreplace({f: (sp.cos if isinstance(f, sp.sin) else sp.sin)(*f.args)})


def _coordinates(values) -> list:
    return sorted({f for v in values for f in v.atoms(AppliedUndef)}, key=str)


def _index_swapped(u, coordinates):
    mine = [q for q in coordinates if u.has(q)]
    if not mine or len(coordinates) < 2:
        return None
    q = mine[0]
    other = next(p for p in coordinates if p != q)
    return u.xreplace({q: other, other: q})


def _rate_changed(u):
    rates = _rates(u)
    if not rates:
        return None
    d = rates[0]
    return u.xreplace({d: sp.Derivative(d.args[0], (t, 1 if order_of(d) == 2 else 2))})


def _constant_swapped(u, constants):
    """``u`` with its first constant replaced by another one the term lacks, one of the
    same letter first (``m2`` for ``m1``)."""
    mine = [c for c in constants if u.has(c)]
    others = [k for k in constants if not u.has(k)]
    if not mine or not others:
        return None
    c = mine[0]
    alike = [k for k in others if k.name.rstrip("0123456789") == c.name.rstrip("0123456789")]
    return u.xreplace({c: (alike or others)[0]})


#: Words of the feedback on each kind of error (an added term may have another dimension).
SIGN, FACTOR, MISSING = ("sign",), ("factor", "twice"), ("missing", "has no")
EXTRA = ("extra", "has the dimension of")


def wrongs(target) -> list[Mutant]:
    """Wrong forms of the right answer, each changed in one place."""
    values = list(target.values)
    places = _places(values)
    coordinates = _coordinates(values)
    constants = sorted({s for v in values for s in v.free_symbols if s.name != "t"}, key=str)
    out = []

    def add(how, changed, words=()):
        if changed is not None:
            out.append(Mutant(how, _written(changed, target), False, words))

    state = coordinates + sorted({d for v in values for d in v.atoms(sp.Derivative)}, key=str)
    if constants and state:                      # a term the answer does not have
        extra = constants[-1] * state[0] ** 3
        i = next(i for i, v in enumerate(values) if v != 0)
        changed = list(values)
        changed[i] = values[i] + extra
        add(f"extra term {text(extra)}", changed, EXTRA)
    for i, v in enumerate(values):               # inside a root, a fraction, a function
        for node in sorted({n for n in sp.preorder_traversal(v) if n.is_Add and n != v},
                           key=str):
            for u in node.args:
                changed = list(values)
                changed[i] = v.xreplace({node: node - 2 * u})
                add(f"sign of {text(u)} inside {text(node)}", changed)
    for i, j, u in places:
        where = f"term {text(u)}" + (f" of entry {i + 1}" if len(values) > 1 else "")
        add(f"sign of {where}", _replaced(values, i, j, -u), SIGN)
        add(f"2 times {where}", _replaced(values, i, j, 2 * u), FACTOR)
        add(f"1/2 times {where}", _replaced(values, i, j, u / 2), FACTOR)
        add(f"dropped {where}", _replaced(values, i, j, 0), MISSING)
        for how, new in (("sin <-> cos", _trig_swapped(u)),
                         ("coordinate swapped", _index_swapped(u, coordinates)),
                         ("rate order", _rate_changed(u)),
                         ("constant swapped", _constant_swapped(u, constants))):
            if new is not None and new != u:
                add(f"{how} in {where}", _replaced(values, i, j, new))
    return out


# ---- the truth, decided here ------------------------------------------------------------

def _sample(symbols, rng, fixed=None):
    values = {}
    for s in sorted(symbols, key=str):
        size = rng.uniform(0.2, 3.0)
        values[s] = size if s.is_positive or s.is_nonnegative or s.name == "t" \
            else rng.choice((-1, 1)) * size
    values.update(fixed or {})
    return values


def _at(expr, point):
    try:
        value = complex(expr.evalf(30, subs=point))
    except (TypeError, ValueError, ZeroDivisionError):
        return None
    return value if value == value and abs(value) != float("inf") else None


def _close(x, y, rtol=1e-7) -> bool:
    return abs(x - y) <= rtol * max(abs(x), abs(y), 1e-9)


def truly_right(given, target) -> bool:
    """Whether ``given`` (the mutant read by the checker) is the target's value, at this
    module's own random points (an equation up to a factor free of the state; an
    unordered result as a set at each point)."""
    bundle, back = freeze(sp.Tuple(*given, *target.values))
    a, b = bundle[:len(given)], bundle[len(given):]
    if len(a) != len(b):
        return False
    symbols = set().union(*(e.free_symbols for e in bundle))
    state = set(back) | {s for s in symbols if s.name == "t"}
    rng = random.Random(4711)
    for _ in range(2):                                   # two sets of constants
        constants = _sample(symbols - state, rng)
        ratio = None
        for _ in range(8):
            point = _sample(symbols & state, rng, constants)
            x, y = [_at(e, point) for e in a], [_at(e, point) for e in b]
            if None in y:
                continue
            if None in x:
                return False
            if target.kind == "equation":
                if abs(y[0]) < 1e-12:
                    continue
                r = x[0] / y[0]
                if abs(r) < 1e-12 or (ratio is not None and not _close(r, ratio)):
                    return False
                ratio = r
            elif target.unordered:
                if not all(any(_close(u, w) for w in y) for u in x) or \
                        not all(any(_close(u, w) for u in x) for w in y):
                    return False
            elif not all(_close(u, w) or abs(u - w) < 1e-12 for u, w in zip(x, y)):
                return False
    return True


def _read(ref, name: str, written: str) -> tuple:
    """The mutant as the checker reads it (the model's names and assumptions)."""
    return given(read(written), ref[name], ref.model)


def verdict(path, name, mutant: Mutant):
    """The checker's verdict on the mutant, through its public entry."""
    ref = subject(path)
    quoted = f"'{mutant.text}'" if "\\" in mutant.text else f'"{mutant.text}"'
    sheet = parse_answers(f"[answers]\n{name} = {quoted}\n", "mutant.toml")
    (result,) = check(ref, sheet, Settings(required=(name,)), strict=False,
                      isolate=False).results
    return result


def problems(path, name, mutant: Mutant) -> list[str]:
    """What is wrong with the checker's verdict on ``mutant`` (nothing: ``[]``)."""
    ref = subject(path)
    truth = truly_right(_read(ref, name, mutant.text), ref[name])
    if truth != mutant.right and not mutant.right:
        return []                                   # a "wrong" change that changes nothing
    if truth != mutant.right:
        return [f"{mutant.how}: the equivalent form {mutant.text!r} is not equal here"]
    result = verdict(path, name, mutant)
    if result.correct != truth:
        return [f"{mutant.how}: {mutant.text!r} {'rejected' if truth else 'accepted'}: "
                f"{result.feedback}"]
    if not truth and mutant.words and not any(w in result.feedback for w in mutant.words):
        return [f"{mutant.how}: {mutant.text!r}: feedback names no {'/'.join(mutant.words)}:"
                f" {result.feedback}"]
    return []


def chosen(mutants: list[Mutant], count: int | None) -> list[Mutant]:
    """A seeded choice of ``count`` mutants (all of them for ``None``), in their order."""
    if count is None or len(mutants) <= count:
        return mutants
    keep = set(random.Random(SEED).sample(range(len(mutants)), count))
    return [m for i, m in enumerate(mutants) if i in keep]


CASES = [pytest.param(path, name, marks=pytest.mark.xdist_group(path),
                      id=f"{Path(path.split(':')[0]).stem[:12]}-{name}")
         for path, names in SUBJECTS.items() for name in names]


@pytest.mark.parametrize("path, name", CASES)
def test_equivalent_forms_are_accepted(path, name):
    ref = subject(path)
    found = [p for m in equivalents(ref[name], ref.model) for p in problems(path, name, m)]
    assert not found, "\n".join(found)


@pytest.mark.parametrize("path, name", CASES)
def test_wrong_forms_are_rejected_with_their_kind_of_error(path, name):
    mutants = chosen(wrongs(subject(path)[name]), WRONG_PER_ANSWER)
    found = [p for m in mutants for p in problems(path, name, m)]
    assert not found, "\n".join(found)


def test_the_checker_samples_both_signs_of_coordinates_rates_and_constants():
    """The checker's own points: every coordinate, rate and unsigned constant takes both
    signs; a constant declared positive and the time stay positive."""
    theta = coordinate("theta")
    frozen, _ = freeze(sp.Tuple(theta, sp.Derivative(theta, t)))
    x = sp.Symbol("x", real=True)
    l = sp.Symbol("l", positive=True)
    draws = list(points({*frozen, x, l, t}, Tolerance()))
    for s in (*frozen, x):
        assert min(p[s] for p in draws) < 0 < max(p[s] for p in draws), s
    assert all(p[l] > 0 and p[t] >= 0 for p in draws)


def table(count: int | None = None) -> list[tuple]:
    """``(problem, answer, equivalents, accepted, wrong, rejected, problems)`` rows."""
    rows = []
    for path, names in SUBJECTS.items():
        ref = subject(path)
        for name in names:
            right = equivalents(ref[name], ref.model)
            wrong = chosen(wrongs(ref[name]), count)
            found_right = [p for m in right for p in problems(path, name, m)]
            found_wrong = [p for m in wrong for p in problems(path, name, m)]
            rows.append((path, name, len(right), len(right) - len(found_right), len(wrong),
                         len(wrong) - len(found_wrong), found_right + found_wrong))
    return rows


if __name__ == "__main__":          # python -m tests.check.test_mutations: every mutant
    print("| problem | answer | equivalent | accepted | wrong | rejected (right kind) |")
    print("|---|---|---|---|---|---|")
    for path, name, n_right, ok_right, n_wrong, ok_wrong, found in table():
        print(f"| {path} | {name} | {n_right} | {ok_right} | {n_wrong} | {ok_wrong} |")
        for problem in found:
            print(f"    {problem}", file=sys.stderr)
