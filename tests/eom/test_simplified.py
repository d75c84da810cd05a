"""The simplified equations of motion (``EquationsOfMotion.simplified``, the default of
``dynsym derive``) equal the derived ones at random signed states and constants: on every
problem file and on generated pendulums and ball-joint chains; and they stay short."""

from __future__ import annotations

import random
import time
from pathlib import Path

import pytest
import sympy as sp

import dynsym
from benchmarks.eom_derivation import chain_dsl, pendulum_dsl
from dynsym.eom import derive_eom
from dynsym.errors import DynsymError
from dynsym.model.symbols import freeze
from dynsym.expr.simplify import tidy

from ..models import HEAVY_TOP, SYMMETRIC_TOP

PROBLEMS = Path(__file__).resolve().parents[2] / "problems"
FILES = sorted(PROBLEMS.rglob("*.dyn"))
SLOW = {"benchmark_bicycle.dyn": "its nonlinear equations take minutes to derive "
                                 "(tests/acceptance/test_benchmark_bicycle.py checks its "
                                 "linearization)"}


def _values(exprs, rng) -> dict:
    """A random signed value, 0.3 to 1.7 in size, for every symbol and function of time."""
    symbols = set()
    for e in exprs:
        symbols |= e.free_symbols
    return {s: sp.Float(rng.choice((-1, 1)) * rng.uniform(0.3, 1.7))
            for s in sorted(symbols, key=str)}


def assert_same_equations(raw, simplified, states: int = 3) -> None:
    """Every entry of the mass matrix and forcing agrees to 1e-9 (relative) at
    ``states`` random states."""
    pairs = list(zip(list(raw.mass_matrix) + list(raw.forcing),
                     list(simplified.mass_matrix) + list(simplified.forcing)))
    frozen = [freeze(sp.Matrix([a for a, _ in pairs] + [b for _, b in pairs]))[0]]
    n = len(pairs)
    rng = random.Random(7)
    for _ in range(states):
        point = _values(frozen, rng)
        values = [complex(e.xreplace(point).evalf()) for e in frozen[0]]
        for i, ((a, b), x, y) in enumerate(zip(pairs, values[:n], values[n:])):
            assert abs(x - y) <= 1e-9 * max(1.0, abs(x)), (i, a, b, x, y)


def _equations(model):
    try:
        return derive_eom(model, model.eom_method or "kane")
    except DynsymError as exc:
        pytest.skip(f"no equations of motion: {exc}")


@pytest.mark.parametrize("path", FILES, ids=lambda p: str(p.relative_to(PROBLEMS)))
def test_problem_files(path):
    if path.name in SLOW:
        pytest.skip(SLOW[path.name])
    model = dynsym.load(path)
    if not model.generalized_coordinates:
        pytest.skip("no coordinates, no equations of motion")
    eom = _equations(model)
    assert_same_equations(eom, eom.simplified())


@pytest.mark.parametrize("dsl", [pendulum_dsl(2), pendulum_dsl(5), chain_dsl(2), chain_dsl(3)],
                         ids=["pendulum2", "pendulum5", "chain2", "chain3"])
def test_generated_models(dsl):
    eom = derive_eom(dynsym.parse(dsl), "kane")
    assert_same_equations(eom, eom.simplified())


def test_lagranges_equations_of_a_3d_chain_are_kanes_and_as_short():
    """Lagrange's equations of a ball-joint chain are built from its Lagrangian's collected
    pieces (``u^T M u / 2 + ...``): differentiated as the velocities give it, the forcing of
    5 bodies expanded past the budget and printed 479,293 operations against Kane's 4,600.
    Here (3 bodies) the derived forcing is shorter than Kane's as derived (it was 8 times
    longer), no entry is left as derived, the equations equal Kane's at random signed
    states, and they are no more than 10 % longer."""
    model = dynsym.parse(chain_dsl(3))
    derived = {m: derive_eom(model, m) for m in ("lagrange", "kane")}
    ops = lambda entries: sum(sp.count_ops(x) for x in entries)  # noqa: E731
    assert ops(derived["lagrange"].forcing) < ops(derived["kane"].forcing)
    lagrange, kane = (derived[m].simplified() for m in ("lagrange", "kane"))
    assert lagrange.as_derived == ()
    assert_same_equations(kane, lagrange)
    size = lambda e: ops(list(e.mass_matrix) + list(e.forcing))  # noqa: E731
    assert size(lagrange) <= 1.1 * size(kane)


def test_pendulum_in_textbook_form():
    """The double pendulum's entries, as the seed prints them: ``cos(q1 - q2)``, the masses
    and lengths pulled out; none longer than general simplification (``tidy``) makes it."""
    model = dynsym.parse(pendulum_dsl(2))
    raw = derive_eom(model, "kane")
    eom = raw.simplified()
    q1, q2 = eom.coordinates
    m1, m2, l1, l2 = (model.constant(name).symbol for name in ("m1", "m2", "l1", "l2"))
    assert eom.mass_matrix[0, 1] == l1 * l2 * m2 * sp.cos(q1 - q2)
    assert eom.mass_matrix[0, 0] == l1**2 * (m1 + m2)
    for derived, simplified in zip(list(raw.mass_matrix) + list(raw.forcing),
                                   list(eom.mass_matrix) + list(eom.forcing)):
        assert sp.count_ops(simplified) <= sp.count_ops(tidy(derived))


def test_the_heavy_tops_inertia_about_the_vertical_in_textbook_form():
    """The symmetric top on Euler angles (zxz): ``M[psi, psi] = (I1 + m h^2) sin(theta)^2
    + I3 cos(theta)^2`` as textbooks write it, the constant of its sum form absorbed into
    the squares (it printed ``I1/2 + h^2 m/2 + I3 cos^2 - (I1 + h^2 m) cos(2 theta)/2``)."""
    model = dynsym.parse(SYMMETRIC_TOP)
    eom = derive_eom(model, "kane").simplified()
    theta = eom.coordinates[1]
    m, h, i1, i3 = (model.constant(name).symbol for name in ("m", "h", "I1", "I3"))
    assert eom.mass_matrix[0, 0] == (i1 + h**2 * m) * sp.sin(theta)**2 + i3 * sp.cos(theta)**2


def test_simplification_is_bounded():
    """The 12-link pendulum simplifies in seconds (the expanded entries' trigsimp took
    minutes), to fewer operations than derived (already compact: its links' parts are
    joined by ``cos(qi - qj)`` and weighted by the masses beyond them)."""
    eom = derive_eom(dynsym.parse(pendulum_dsl(12)), "kane")
    start = time.process_time()
    simplified = eom.simplified()
    entries = list(simplified.mass_matrix) + list(simplified.forcing)
    assert time.process_time() - start < 10
    raw = sum(sp.count_ops(e) for e in list(eom.mass_matrix) + list(eom.forcing))
    assert sum(sp.count_ops(e) for e in entries) < raw


def test_entries_over_the_budget_stay_as_derived_and_the_output_says_so(monkeypatch):
    from dynsym.output.formats import FORMATS
    from dynsym.expr import budget
    from dynsym.queries.results import Results
    from dynsym.output.signs import textbook_signs

    monkeypatch.setattr(budget, "EXPANDED_TERMS", 2)     # the forcing's expand to 3 and 2
    raw = derive_eom(dynsym.parse(pendulum_dsl(2)), "kane")
    eom = raw.simplified()
    assert eom.as_derived == ("f[1]",)
    assert eom.forcing[0] == textbook_signs(raw.forcing[0])      # signed only: -(g*m1 + ...)
    assert eom.forcing[1] != textbook_signs(raw.forcing[1])    # l2*m2*(...) factored
    assert_same_equations(raw, eom)
    printed = FORMATS["text"](Results((), eom, None)).splitlines()
    assert printed[-1] == "    (not simplified, too large: f[1])"
    assert eom.to_dict()["as_derived"] == ["f[1]"]


def test_the_work_budget_leaves_the_largest_entries_as_derived(monkeypatch):
    """The 3-link pendulum's entries cost 4 units a term and 1 more for a cosine: with 14
    units, the mass matrix's entries of one term are collected (5 + 5 + 4: the smallest
    first) and those of two and three left as derived, named in the output, as is the
    forcing; the equations stay the same."""
    from dynsym.expr import budget

    full = derive_eom(dynsym.parse(pendulum_dsl(3)), "kane").simplified()
    monkeypatch.setattr(budget, "WORK", 14)
    raw = derive_eom(dynsym.parse(pendulum_dsl(3)), "kane")
    eom = raw.simplified()
    assert full.as_derived == ()
    assert eom.as_derived == ("M[1,1]", "M[1,2]", "M[2,1]", "M[2,2]", "f[1]", "f[2]", "f[3]")
    assert eom.mass_matrix[0, 2] == full.mass_matrix[0, 2]
    assert eom.mass_matrix[0, 1] == raw.mass_matrix[0, 1]
    assert_same_equations(raw, eom)
    assert eom.to_dict()["as_derived"][:2] == ["M[1,1]", "M[1,2]"]


#: Bodies in Euler angles with their angular velocities' components as the speeds, damped
#: by a torque written in the angles' rates: the kinematic equations bring 1/cos(b) (xyz)
#: or 1/sin(theta) (zxz) and tan or cot terms that cancel (the spin rate, w3).
DAMPED = {
    "xyz-tan": HEAVY_TOP + """
constants k
torque B: -k*(c' + tan(b)*cos(b)*a')*B.z
torque B: -k*a'*(1 - sin(b)^2)*B.x""",
    "zxz-cot": """constants A > 0, C > 0, m > 0, k
coordinates psi, theta, phi
frame N
frame B = euler(N, zxz, psi, theta, phi) speeds w1, w2, w3
point O
body top: frame B, center O, mass m, inertia A, A, C
torque B: -k*(phi' + cot(theta)*sin(theta)*psi')*B.z""",
}


def _trig_denominators(expr) -> bool:
    """True when a term of ``expr`` expanded divides by a sine or cosine or holds tan,
    cot, sec or csc."""
    frozen = sp.expand(freeze(expr)[0])
    for term in sp.Add.make_args(frozen):
        for factor in sp.Mul.make_args(term):
            base, exp = factor.as_base_exp()
            if isinstance(base, (sp.tan, sp.cot, sp.sec, sp.csc)) or (
                    isinstance(base, (sp.sin, sp.cos)) and exp.is_negative):
                return True
    return False


@pytest.mark.parametrize("name", DAMPED)
def test_removable_singularities_are_not_printed(name):
    """Issue 13 item 1: the derived forcing divides by the sine or cosine of an angle in
    terms that cancel; the simplified forcing does not, and equals it."""
    raw = derive_eom(dynsym.parse(DAMPED[name]), "kane")
    simplified = raw.simplified()
    assert any(_trig_denominators(e) for e in raw.forcing)
    assert not any(_trig_denominators(e) for e in list(simplified.mass_matrix)
                   + list(simplified.forcing)), simplified.forcing
    assert_same_equations(raw, simplified)
