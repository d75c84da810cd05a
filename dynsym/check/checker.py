"""Check one answers file against a problem's reference.

Each answer is read, evaluated, compared and explained in a child process under the
settings' time and memory budget (:mod:`.sandbox`); :func:`check_in_child` checks a whole
answers file in one child instead, each answer under its own time limit (grading). An
answer that names no result, does not parse or uses undeclared names is unusable input:
:func:`check` collects those errors (each located in the answers file) and raises them
together, or, with ``strict=False`` (``dynsym check``, grading), turns each into a wrong
answer whose feedback is the error with its place (:func:`unusable`), the other answers
checked.

Examples
--------
>>> import dynsym
>>> from dynsym.check.answers import parse_answers
>>> from dynsym.check.reference import reference
>>> ref = reference(dynsym.parse('''
... constants l
... coordinates theta
... frame N
... point O
... point P = O + l*sin(theta)*N.x
... find v = vel(P, N) in N
... find x = dot(P - O, N.x)
... '''))
>>> sheet = parse_answers('[answers]\\nv = "l*cos(theta)*theta\\'*N.x"\\nx = "-l*sin(theta)"')
>>> print(check(ref, sheet).text())    # doctest: +ELLIPSIS
v: correct (symbolic)
x: wrong (score 0): sign error: this is the negative of the expected result (decided ...
score: 0.5 (1 of 2 correct)
>>> print(check(ref, parse_answers('[answers]\\nx = "l*sin(theta)"')).text())
x: correct (symbolic)
v: wrong (score 0): no answer given (a missing answer scores 0)
score: 0.5 (1 of 2 correct, 1 not answered)
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy as sp

from ..build.source import load
from ..errors import Diagnostic, DynsymError, ErrorCollector
from .answers import Answer, AnswersError, AnswerSheet
from .dimensions import dimension_feedback
from .equivalence import Decision, Tolerance, same, same_equation, same_set, vanishing_factor
from .evaluation import WrongShape, given
from .feedback import equation_feedback, scalar_feedback, vector_feedback, zero_factor_feedback
from .piecewise import piecewise_feedback, same_piecewise, wrong_branches
from .reading import read, relocated
from .reference import Reference, Target, reference
from .sandbox import BudgetExceeded, run_limited, run_timed
from .settings import Settings, load_settings
from .verdict import Report, Verdict


@dataclass(frozen=True)
class Comparison:
    """The decision for a whole answer and the positions of its wrong entries."""

    decision: Decision
    wrong: tuple[int, ...] = ()


def _entrywise(values: tuple, target: Target, tolerance: Tolerance) -> Comparison:
    """Entry by entry as written, else (in a constrained model) with the dependent speeds
    the constraints fix put in both (:meth:`Target.eliminated`: ``-x'/R`` for a rolling
    wheel's ``phi'``)."""
    comparison = _by_entries(values, target.values, tolerance)
    if comparison.decision.equal or not target.rates:
        return comparison
    on = _by_entries(tuple(target.eliminated(v) for v in values),
                     tuple(target.eliminated(e) for e in target.values), tolerance)
    return on if on.decision.equal else comparison


def _by_entries(values: tuple, expected: tuple, tolerance: Tolerance) -> Comparison:
    decisions = [same(a, e, tolerance) for a, e in zip(values, expected)]
    wrong = tuple(i for i, d in enumerate(decisions) if not d.equal)
    if wrong and all(decisions[i].method == "undecided" for i in wrong):
        return Comparison(Decision(False, "undecided"), wrong)
    symbolic = all(d.method == "symbolic" for d in decisions)
    return Comparison(Decision(not wrong, "symbolic" if symbolic else "numeric"), wrong)


def _on_manifold(values: tuple, target: Target) -> list[tuple]:
    """The pairs (answer, expected) an equation is compared as: as written, then (in a
    constrained model) with the dependent accelerations and speeds the constraints fix
    put in both (:attr:`Target.manifold_row`), unless that makes the expected row zero (a
    constraint row itself: any answer that is a combination of the constraints would pass)."""
    pairs = [(values[0], target.values[0])]
    if target.manifold_row is not None:
        pairs.append((target.eliminated(values[0]), target.manifold_row))
    return pairs


def _in_answers_speeds(values: tuple, target: Target) -> tuple:
    """``(values, target)`` as the feedback compares them: with the dependent speeds the
    constraints fix put in both where the answer leaves out one the result holds (a
    wheel's momentum written with ``x'`` alone, the result with its spin ``phi'``: the
    terms named are then those that differ, not each term of ``phi'``); equations as
    they are (:func:`_equation_feedback` compares them on the manifold itself)."""
    def holds(exprs, speed):
        return any(sp.sympify(e).has(speed) for e in exprs)
    if target.kind == "equation" or not any(
            holds(target.values, u) and not holds(values, u) for u, _ in target.rates):
        return values, target
    return (tuple(target.eliminated(v) for v in values),
            replace(target, values=tuple(target.eliminated(e) for e in target.values)))


def _equation(values: tuple, target: Target, tolerance: Tolerance) -> Comparison:
    """As written, else on the constraint manifold (:func:`_on_manifold`)."""
    decisions = [same_equation(a, b, tolerance) for a, b in _on_manifold(values, target)]
    decision = next((d for d in decisions if d.equal), decisions[-1])
    return Comparison(decision, () if decision.equal else (0,))


def _equation_feedback(values, target, tolerance, wrong) -> str:
    """An equation multiplied by a factor that may be zero says so; else what differs."""
    for answer, expected in _on_manifold(values, target):
        factor = vanishing_factor(answer, expected, tolerance)
        if factor is not None:
            return zero_factor_feedback(factor)
    return equation_feedback(values[0], target.values[0], tolerance, target.terms)


def _piecewise(values: tuple, target: Target, tolerance: Tolerance) -> Comparison:
    return Comparison(same_piecewise(values[0], target.values[0], tolerance),
                      wrong_branches(values[0], target.values[0], tolerance))


#: How an answer is compared with a target of each kind.
COMPARATORS = {"scalar": _entrywise, "vector": _entrywise, "matrix": _entrywise,
               "equation": _equation, "piecewise": _piecewise}


def in_target_order(values: tuple, target: Target, tolerance: Tolerance) -> tuple:
    """An answer to an unordered target (eigenvalues) with each value moved to the place
    of an expected value it equals (that place tried first, then the free ones in order);
    the values that equal none fill the places left, in their order.

    Examples
    --------
    >>> import sympy as sp
    >>> k = sp.Symbol("k", positive=True)
    >>> target = Target("lam", "matrix", (-sp.I * sp.sqrt(k), sp.I * sp.sqrt(k)), shape=(2, 1),
    ...                 unordered=True)
    >>> in_target_order((sp.sqrt(-k), -sp.sqrt(-k)), target, Tolerance())
    (-I*sqrt(k), I*sqrt(k))
    """
    free, placed, unmatched = list(range(len(target.values))), {}, []
    for i, value in enumerate(values):
        order = ([i] if i in free else []) + [j for j in free if j != i]
        j = next((j for j in order if same(value, target.values[j], tolerance).equal), None)
        if j is None:
            unmatched.append(value)
        else:
            free.remove(j)
            placed[j] = value
    placed.update(zip(free, unmatched))
    return tuple(placed[j] for j in range(len(values)))


def _unordered(values: tuple, target: Target, tolerance: Tolerance) -> Comparison:
    """Entry by entry (``values`` in the target's order), else as sets at each point."""
    comparison = _entrywise(values, target, tolerance)
    if comparison.decision.equal:
        return comparison
    as_set = same_set(values, target.values, tolerance)
    return Comparison(as_set, () if as_set.equal else comparison.wrong)


def _compared(values: tuple, target: Target, tolerance: Tolerance) -> tuple:
    """``values`` in the target's order and their comparison with it."""
    if not target.unordered:
        return values, COMPARATORS[target.kind](values, target, tolerance)
    values = in_target_order(values, target, tolerance)
    return values, _unordered(values, target, tolerance)


def _matrix_feedback(values, target, tolerance, wrong) -> str:
    columns = target.shape[1]
    entries = "; ".join(f"entry ({i // columns + 1}, {i % columns + 1}) is wrong: "
                        + scalar_feedback(values[i], target.values[i], tolerance)
                        for i in wrong)
    return ("compared in any order, " + entries) if target.unordered else entries


#: What is said about a wrong answer to a target of each kind.
FEEDBACK = {
    "scalar": lambda values, target, tol, wrong: scalar_feedback(values[0], target.values[0],
                                                                 tol),
    "vector": lambda values, target, tol, wrong: vector_feedback(values, target.values,
                                                                 target, tol, list(wrong)),
    "matrix": _matrix_feedback,
    "equation": _equation_feedback,
    "piecewise": lambda values, target, tol, wrong: piecewise_feedback(
        values[0], target.values[0], tol),
}


def _described(decision: Decision, tolerance: Tolerance) -> str:
    """Which method decided, in words."""
    if decision.equal:
        return "symbolic" if decision.method == "symbolic" else \
            f"numeric: equal at {tolerance.samples} random points, rtol {tolerance.rtol:.2g}"
    return "decided symbolically" if decision.method == "symbolic" else \
        "decided numerically, at random points"


#: What is said about a result that counts and has no answer.
NO_ANSWER = "no answer given (a missing answer scores 0)"

#: What is said when the reference is undefined at too many sample points to decide.
UNDECIDED = ("not decided: the expected result is undefined at most random points, so "
             "the answer could not be compared (ask the instructor)")


def target_of(reference: Reference, answer: Answer) -> Target:
    """The result an answer names.

    Raises
    ------
    AnswersError
        No result has that name (located at the answer).
    """
    if answer.name not in reference:
        raise AnswersError(Diagnostic(
            f"there is no result named '{answer.name}'", answer.key_span(),
            expected="one of " + ", ".join(reference.names),
            hint="unnamed finds are answered by their position: 1, 2, ..."))
    return reference[answer.name]


def judge(reference: Reference, answer: Answer, settings: Settings, rtol: float) -> Verdict:
    """The verdict on one answer (computed in the calling process).

    Raises
    ------
    DynsymError
        The answer is unusable (no such result, bad syntax, undeclared names).
    """
    target = target_of(reference, answer)
    reading = read(answer, settings.limits)
    tolerance = Tolerance(rtol=rtol)
    try:
        values = given(reading, target, reference.model)
    except WrongShape as exc:
        return Verdict(answer.name, False, 0.0, str(exc))
    except DynsymError as exc:
        raise relocated(exc, answer) from None
    values, comparison = _compared(values, target, tolerance)
    if comparison.decision.method == "undecided":
        return Verdict(answer.name, False, 0.0, UNDECIDED, "undecided")
    how = _described(comparison.decision, tolerance)
    if comparison.decision.equal:
        return Verdict(answer.name, True, 1.0, f"correct ({how})", comparison.decision.method)
    for mistake in settings.mistakes_for(answer.name):
        anticipated = given(read(mistake.answer, settings.limits), target, reference.model)
        if _compared(values, replace(target, values=anticipated), tolerance)[1].decision.equal:
            return Verdict(answer.name, False, mistake.score, mistake.message, "mistake")
    mismatch = dimension_feedback(reading, target, reference.model)
    if mismatch is not None:
        return Verdict(answer.name, False, 0.0, mismatch, "dimension")
    message = FEEDBACK[target.kind](*_in_answers_speeds(values, target), tolerance,
                                    comparison.wrong)
    return Verdict(answer.name, False, 0.0, f"{message} ({how})",
                   comparison.decision.method)


def _within_budget(run, reference: Reference, answer: Answer, settings: Settings,
                   rtol: float) -> Verdict:
    """:func:`judge` run by ``run`` under the settings' budget; running out of time or
    memory is a wrong answer that says so."""
    try:
        return run(judge, (reference, answer, settings, rtol), settings.budget)
    except BudgetExceeded as exc:
        return Verdict(answer.name, False, 0.0,
                       f"not checked: the answer {exc.diagnostics[0].message}")


def judge_limited(reference: Reference, answer: Answer, settings: Settings,
                  rtol: float) -> Verdict:
    """:func:`judge` in a child process of its own under the settings' budget."""
    return _within_budget(run_limited, reference, answer, settings, rtol)


def judge_timed(reference: Reference, answer: Answer, settings: Settings,
                rtol: float) -> Verdict:
    """:func:`judge` in this process under the settings' time limit (in a child that
    checks a whole answers file, :func:`check_in_child`)."""
    return _within_budget(run_timed, reference, answer, settings, rtol)


def _said(diagnostic: Diagnostic) -> str:
    """One error on one line: its place, what is wrong and what was expected."""
    place = f"{diagnostic.span.location}: " if diagnostic.span is not None else ""
    expected = f"; expected {diagnostic.expected}" if diagnostic.expected else ""
    return place + diagnostic.message + expected


def unusable(answer: Answer, error: DynsymError) -> Verdict:
    """A wrong answer (score 0) that could not be read: its feedback says where (the
    answers file's line and column) and what was expected; ``errors`` keeps each error
    rendered with its caret.

    Examples
    --------
    >>> from dynsym.check.answers import parse_answers
    >>> from dynsym.errors import DslSyntaxError
    >>> answer = parse_answers("[answers]\\nv = 'a +'", "hw.toml").answers[0]
    >>> error = DslSyntaxError(Diagnostic("unexpected end", answer.span(1, 4), expected="a term"))
    >>> print(unusable(answer, error).line())
    v: wrong (score 0): unusable answer: hw.toml:2:9: unexpected end; expected a term
    """
    return Verdict(answer.name, False, 0.0,
                   "unusable answer: " + "; ".join(map(_said, error.diagnostics)),
                   "unusable", tuple(d.render() for d in error.diagnostics))


def check(reference: Reference, sheet: AnswerSheet, settings: Settings = Settings(),
          strict: bool = True, isolate: bool = True, memo: dict | None = None) -> Report:
    """Check every answer of ``sheet``; a result that counts (every result, or the
    instructor's ``required`` ones) and has no answer scores 0.

    Parameters
    ----------
    reference : Reference
    sheet : AnswerSheet
    settings : Settings
        The instructor's tolerance, budget, required answers and mistakes.
    strict : bool
        Raise unusable answers (all at once) instead of scoring them 0.
    isolate : bool
        Check each answer in a limited child process (default).
    memo : dict, optional
        Verdicts by (name, text, tolerance), shared between answers files (grading): an
        answer written the same way is checked once.

    Raises
    ------
    AnswersError, DslSyntaxError, ModelError, LimitError
        Unusable answers, when ``strict``.
    """
    return _checked(reference, sheet, settings, strict, judge_limited if isolate else judge,
                    memo)


def _checked(reference: Reference, sheet: AnswerSheet, settings: Settings, strict: bool,
             run, memo: dict | None) -> Report:
    """:func:`check` with each answer's verdict given by ``run``."""
    rtol = settings.tolerance_for(reference.model.check_rtol)
    errors = ErrorCollector()
    verdicts = []
    memo = {} if memo is None else memo
    for answer in sheet.answers:
        key = (answer.name, answer.text, rtol)
        try:
            if key not in memo:
                target_of(reference, answer)      # before a child is started for it
                memo[key] = run(reference, answer, settings, rtol)
            verdicts.append(memo[key])
        except DynsymError as exc:
            if strict:
                errors.extend(exc)
            verdicts.append(unusable(answer, exc))
    errors.raise_if_any(AnswersError)
    given_names = {a.name for a in sheet.answers}
    counted = settings.counted(reference.counted)
    verdicts = [v if v.name in counted else replace(v, counts=False) for v in verdicts]
    verdicts += [Verdict(name, False, 0.0, NO_ANSWER, "missing")
                 for name in counted if name not in given_names]
    return Report(tuple(verdicts))


#: Seconds a child checking a whole answers file gets beyond its answers' time limits.
SHEET_SECONDS = 5.0


def check_timed(reference: Reference, sheet: AnswerSheet, settings: Settings = Settings(),
                memo: dict | None = None) -> Report:
    """:func:`check` (not strict) of a whole answers file in this process, each answer
    under the settings' CPU time limit (:func:`~.sandbox.run_timed`): for a
    limited child that checks nothing else, such as a student's child in grading. Nothing
    bounds this process's memory but its own limits. ``memo`` is as for :func:`check`.

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.check.answers import parse_answers
    >>> ref = reference(dynsym.parse("frame N\\nframe A = rotate(N, z, 3*t)\\n"
    ...                              "find w = angvel(A, N) in N"))
    >>> print(check_timed(ref, parse_answers("[answers]\\nw = '-3*N.z'")).text())
    ... # doctest: +ELLIPSIS
    w: wrong (score 0): component N.z is wrong: sign error: this is the negative of ...
    score: 0 (0 of 1 correct)
    """
    return _checked(reference, sheet, settings, False, judge_timed, memo)


def _check_here(reference: Reference, sheet: AnswerSheet, settings: Settings,
                memo: dict) -> tuple[Report, dict]:
    """The report of ``sheet`` (:func:`check_timed`) and the verdicts it added to (a copy
    of) ``memo``."""
    known = dict(memo)
    report = check_timed(reference, sheet, settings, known)
    return report, {key: v for key, v in known.items() if key not in memo}


def check_in_child(reference: Reference, sheet: AnswerSheet, settings: Settings = Settings(),
                   memo: dict | None = None) -> Report:
    """:func:`check` (not strict) of a whole answers file in one limited child process:
    each answer under the settings' time limit, all of them under the memory limit. If
    the child dies (a crash, or memory running out between answers) the file is checked
    again answer by answer, each in a child of its own; either way nothing an answer does
    reaches this process. ``memo`` is as for :func:`check`.

    Examples
    --------
    >>> import dynsym
    >>> from dynsym.check.answers import parse_answers
    >>> ref = reference(dynsym.parse("frame N\\nframe A = rotate(N, z, 3*t)\\n"
    ...                              "find w = angvel(A, N) in N"))
    >>> print(check_in_child(ref, parse_answers("[answers]\\nw = '3*N.z'\\nv = '1'")).text())
    w: correct (symbolic)
    v: wrong, unusable answer: <answers>:3:1: there is no result named 'v'; expected one of w (not counted)
    score: 1 (1 of 1 correct; 1 more answered, not counted: v (unreadable))
    """
    memo = {} if memo is None else memo
    rtol = settings.tolerance_for(reference.model.check_rtol)
    if all((a.name, a.text, rtol) in memo for a in sheet.answers if a.name in reference):
        return check(reference, sheet, settings, strict=False, memo=memo)  # nothing to run
    seconds = settings.budget.seconds * max(len(sheet.answers), 1) + SHEET_SECONDS
    try:
        report, verdicts = run_limited(_check_here, (reference, sheet, settings, memo),
                                       replace(settings.budget, seconds=seconds))
    except BudgetExceeded:
        return check(reference, sheet, settings, strict=False, memo=memo)
    memo.update(verdicts)
    return report


def _validated(reference: Reference, settings: Settings) -> Settings:
    """Refuse settings that name no result, or mistakes that cannot be evaluated (each
    error at its place in the settings file)."""
    errors = ErrorCollector()
    for name in settings.required:
        if name not in reference:
            errors.add(Diagnostic(f"[check] required names no result '{name}'",
                                  expected="one of " + ", ".join(reference.names)))
    for mistake in settings.mistakes:
        answer = mistake.answer
        if answer.name not in reference:
            errors.add(Diagnostic(f"a mistake names no result '{answer.name}'", answer.span(),
                                  expected="one of " + ", ".join(reference.names)))
            continue
        try:
            given(read(answer, settings.limits), reference[answer.name], reference.model)
        except WrongShape as exc:
            errors.add(Diagnostic(f"mistake for '{answer.name}': {exc}", answer.span()))
        except DynsymError as exc:
            errors.extend(relocated(exc, answer))
    errors.raise_if_any(AnswersError)
    return settings


def prepare(problem, settings=None, data: bytes | None = None) -> tuple[Reference, Settings]:
    """A problem file's reference (derived now) and its instructor settings (``settings``,
    else ``PROBLEM.check.toml`` next to it, else the defaults), checked against it;
    ``data`` are the problem file's bytes when the caller has read them (standard input)."""
    settings = load_settings(settings, problem)
    ref = reference(load(problem, settings.limits, data))
    return ref, _validated(ref, settings)
