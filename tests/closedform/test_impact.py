"""Impacts: momentum through every impact with e in [0, 1], kinetic energy lost unless
e = 1 (with the central-impact loss formula), tangential velocities unchanged in a
frictionless oblique impact, angular momentum about a hinge in a rigid-body impact, and
the refusals."""

from __future__ import annotations

import json
import random

import pytest
import sympy as sp

import dynsym
from dynsym.closedform.impact import Impact, after_impact
from dynsym.errors import ModelError
from dynsym.kinetics.momentum import angular_momentum, kinetic_energy, momentum
from dynsym.model.symbols import derivative
from dynsym.model.vector import Vector
from dynsym.output.formats import FORMATS

from ..acceptance.answers import PROBLEMS
from dynsym.expr.instant import at_instant

DISCS = """
coordinates x1, y1, x2, y2
frame N
point O
point P1 = O + x1*N.x + y1*N.y
point P2 = O + x2*N.x + y2*N.y
particle P1, mass {m1}
particle P2, mass {m2}
"""


def _state(model, values):
    coords = model.generalized_coordinates
    rates = [derivative(q, 1) for q in coords]
    return dict(zip(list(coords) + rates, [sp.nsimplify(v) for v in values]))


def _through(model, impact, before):
    after = {**before, **after_impact(model, impact, before).value}

    def value(expr):
        return at_instant(expr, after), at_instant(expr, before)
    return after, value


@pytest.mark.parametrize("seed", range(6))
def test_momentum_is_conserved_and_energy_lost_unless_elastic(seed):
    rng = random.Random(seed)
    m1, m2 = (sp.Rational(rng.randint(1, 40), 10) for _ in range(2))
    e = sp.Rational(rng.choice([0, 3, 7, 10]), 10)
    angle = rng.uniform(0, 6.28)
    n = Vector.from_components("N", [sp.nsimplify(round(sp.cos(angle), 3)),
                                     sp.nsimplify(round(sp.sin(angle), 3)), 0])
    n = n / sp.sqrt(sum(c**2 for c in n.parts[0][1]))
    model = dynsym.parse(DISCS.format(m1=m1, m2=m2))
    before = _state(model, [0, 0, 1, 0] + [round(rng.uniform(-3, 3), 2) for _ in range(4)])
    impact = Impact("after", "before", "P1", "P2", e, n)
    after, value = _through(model, impact, before)
    k = model.kinematics
    for axis in ("x", "y"):
        got, was = value(k.dot(momentum(model), Vector.unit("N", axis)))
        assert sp.simplify(got - was) == 0
    T_after, T_before = value(kinetic_energy(model))
    relative = k.vel("P1", "N") - k.vel("P2", "N")
    approach = at_instant(k.dot(relative, n), before)
    loss = -m1 * m2 * (1 - e**2) * approach**2 / (2 * (m1 + m2))      # (4.49), corrected
    assert sp.simplify(T_after - T_before - loss) == 0
    assert (sp.simplify(T_after - T_before) == 0) == (e == 1 or approach == 0)
    # separation: the normal relative velocity reverses, scaled by e
    assert sp.simplify(at_instant(k.dot(relative, n), after) + e * approach) == 0
    # frictionless: the tangential relative velocity is unchanged
    tangent = Vector.from_components("N", [-n.parts[0][1][1], n.parts[0][1][0], 0])
    tangential = value(k.dot(relative, tangent))
    assert sp.simplify(tangential[0] - tangential[1]) == 0


PENDULUM = """
coordinates theta, xb, yb
frame N
frame R = rotate(N, z, theta)
point O
point G = O - 2*R.y
point B = O + xb*N.x + yb*N.y
body rod: frame R, center G, mass 3, inertia rod(4, y)
particle B, mass 1
"""


@pytest.mark.parametrize("e", [0, sp.Rational(1, 2), 1])
def test_angular_momentum_about_the_hinge_through_a_rigid_body_impact(e):
    """The hinge's impulse has no moment about O; linear momentum is not conserved."""
    model = dynsym.parse(PENDULUM)
    before = _state(model, [0, 0, -2, 0, 5, -1])
    impact = Impact("after", "before", "B", "G", e, Vector.unit("N", "x"))
    after, value = _through(model, impact, before)
    k = model.kinematics
    H = value(k.dot(angular_momentum(model, "O"), Vector.unit("N", "z")))
    assert sp.simplify(H[0] - H[1]) == 0
    p = value(k.dot(momentum(model), Vector.unit("N", "x")))
    assert sp.simplify(p[0] - p[1]) != 0
    T = value(kinetic_energy(model))
    assert (sp.simplify(T[0] - T[1]) == 0) == (e == 1)
    assert sp.simplify(T[0] - T[1]) <= 0


def test_embedding_gives_a_common_velocity():
    model = dynsym.parse(DISCS.format(m1=2, m2=3))
    before = _state(model, [0, 0, 0, 0, 5, 1, 0, -4])
    impact = Impact("after", "before", "P1", "P2", 0)
    after = after_impact(model, impact, before).value
    x1, y1, x2, y2 = (derivative(q, 1) for q in model.generalized_coordinates)
    assert after[x1] == after[x2] == 2 and after[y1] == after[y2] == sp.Rational(-2)


def test_an_impact_without_restitution_is_plastic():
    """``impact S2 at S1: P1, P2`` (a body catching, trial5's block on a curb) is the
    impact with restitution 0: the discs leave with their common velocity, with or without
    a direction; in a file with units too."""
    text = DISCS.format(m1=2, m2=3) + ("instant before: x1 = 0, y1 = 0, x2 = 0, y2 = 0, "
                                       "x1' = 5, y1' = 1, x2' = 0, y2' = -4\n")
    results = dynsym.derive(dynsym.parse(text + "impact after at before: P1, P2\n"
                                         "impact along at before: P1, P2, along N.x\n"
                                         "find u = x2' at after\nfind w = y2' at after\n"
                                         "find ua = x2' at along\nfind wa = y2' at along\n"))
    assert [results[k].value for k in ("u", "w", "ua", "wa")] == [2, -2, 2, -4]
    units = """units SI
constants m1 [kg] > 0, m2 [kg] > 0, v [m/s]
coordinates x1 [m], x2 [m]
frame N
point O
point P1 = O + x1*N.x
point P2 = O + x2*N.x
particle P1, mass m1
particle P2, mass m2
instant before: x1 = 0 [m], x2 = 0 [m], x1' = v, x2' = 0 [m/s]
impact after at before: P1, P2
find u = x2' at after
"""
    found = dynsym.derive(dynsym.parse(units))["u"].value
    m1, m2, v = (next(s for s in found.free_symbols if s.name == n) for n in ("m1", "m2", "v"))
    assert sp.simplify(found - m1 * v / (m1 + m2)) == 0


def test_missing_rates_and_unrelated_points_are_refused():
    model = dynsym.parse(DISCS.format(m1=1, m2=1) + "point F = O + N.x\n")
    coords = model.generalized_coordinates
    with pytest.raises(ModelError) as info:
        after_impact(model, Impact("a", "b", "P1", "P2", 1), {q: 0 for q in coords})
    # the rates as a problem file writes them (it said Derivative(x1(t), t), ...; trial8)
    names = ", ".join(f"{q.func}'" for q in coords)
    assert info.value.diagnostics[0].message == f"the state before the impact lacks {names}"
    with pytest.raises(ModelError, match="outside"):
        after_impact(model, Impact("a", "b", "P1", "P2", 2), _state(model, [0] * 8))
    with pytest.raises(ModelError, match="do not approach"):
        after_impact(model, Impact("a", "b", "F", "O", 1), _state(model, [0] * 8))


def test_two_points_of_one_body_cannot_strike_each_other():
    """trial8: an impact between the rod's tip and its centre was solved without comment
    (an impulse pair inside one rigid body)."""
    model = dynsym.parse(PENDULUM + "point E = O - 4*R.y\n")
    before = _state(model, [0.3, 0, -2, 0.5, 5, -1])
    with pytest.raises(ModelError) as info:
        after_impact(model, Impact("after", "before", "E", "G", 1), before)
    assert info.value.diagnostics[0].message == ("E and G are points of one rigid body, rod: "
                                                 "they cannot strike each other")
    after_impact(model, Impact("after", "before", "B", "E", 1), before)   # two bodies


def test_the_impact_statement_reports_a_located_error():
    text = DISCS.format(m1=1, m2=1) + "impact hit at nowhere: P1, P2, restitution 1\n"
    with pytest.raises(ModelError) as info:
        dynsym.parse(text)
    d = info.value.diagnostics[0]
    assert "unknown instant 'nowhere'" in d.message and (d.span.line, d.span.column) == (9, 15)


def test_an_impact_result_keeps_its_steps():
    """derive() reports the impact as its own kind, with impulse-momentum, restitution and
    the impulse as steps (text, JSON)."""
    model = dynsym.load(PROBLEMS / "ch4" / "ex4_10_projectile_striking_pendulum.dyn")
    results = dynsym.derive(model)
    impact = results.solutions[0]
    assert impact.kind == "impact"
    assert [s.principle.split(":")[0] for s in impact.steps] == [
        "impulse-momentum", "restitution", "impulse and rates after the impact"]
    after = dict(impact.values)
    assert list(impact.steps[-1].result[0]) == [after[q.diff()]
                                                for q in model.generalized_coordinates]
    report = FORMATS["text"](results)
    assert "[impact] at after" in report
    assert "restitution: J u+ = -e J u-\n      coefficient of restitution (e)" in report
    data = json.loads(FORMATS["json"](results))["solutions"][0]
    assert data["kind"] == "impact" and len(data["steps"]) == 3
    assert data["steps"][1]["terms"][0] == {"label": "coefficient of restitution", "kind":
                                            "coefficient of restitution", "symbol": "e",
                                            "formula": "e", "value": "0"}


ROD_HIT = """constants m > 0, M > 0, L > 0, e, v
coordinates x, xr, yr, phi
frame N
frame R = rotate(N, z, phi)
point O
point P = O + x*N.x
point G = O + xr*N.x + yr*N.y
point E = G - L/2*R.y
particle P, mass m
body rod: frame R, center G, mass M, inertia rod(L, y)
instant before: x = 0, x' = v, xr = 0, yr = L/2, phi = 0, xr' = 0, yr' = 0, phi' = 0
impact after at before: P, E, restitution e, along N.x
"""


def test_a_puck_hitting_a_free_rods_end_in_textbook_form():
    """J = (1 + e) m v M / (M + 4 m): the rod's centre gets J/M and its spin 6 J/(M L).
    The impulse printed as M*m*v*(-e - 1)/(M + 4*m) (its sign inside the sum)."""
    results = dynsym.derive(dynsym.parse(ROD_HIT))
    m, M, L, e, v = sp.symbols("m M L e v", positive=True)
    impact = results.solutions[0]
    after = {str(k.expr.func): val for k, val in impact.values if isinstance(k, sp.Derivative)}
    J = (1 + e) * m * v * M / (M + 4 * m)
    byname = {s.name: s for s in sp.Tuple(*after.values()).free_symbols}
    mine = {k: val.xreplace({byname[n]: s for n, s in zip("m M L e v".split(), (m, M, L, e, v))
                             if n in byname}) for k, val in after.items()}
    assert sp.simplify(mine["xr"] - J / M) == 0 and sp.simplify(mine["phi"] - 6 * J / (M * L)) == 0
    assert sp.simplify(mine["x"] - (v - J / m)) == 0
    report = FORMATS["text"](results)
    assert "(-e - 1)" not in report and "[[-M*m*v*(e + 1)/(M + 4*m)]]" in report


CUE = """constants m > 0, r > 0, mc > 0, u > 0, h > 0
coordinates x, phi, xc
frame N
frame D = rotate(N, z, -phi)
point O
point G = O + x*N.x + r*N.y
point K = G + (h - r)*{axis}
point Cue = O + xc*N.x + h*N.y
body ball: frame D, center G, mass m, inertia sphere(r)
particle Cue, mass mc
instant before: x = 0, phi = 0, xc = 0, x' = 0, phi' = 0, xc' = u
impact after at before: Cue, K, restitution 1, along N.x
"""


def test_a_point_located_from_a_balls_centre_is_struck_as_the_balls_material_point():
    """trial9b: a cue striking a billiard ball at K = G + (h - r)*N.y left it without
    spin (K's own velocity is the centre's); the impulse is a force at K, which acts on
    the ball's material point there, as with K = G + (h - r)*D.y, fixed in the ball."""
    def after(axis):
        model = dynsym.parse(CUE.format(axis=axis))
        return dict(dynsym.derive(model).solutions[0].values)
    located, fixed = after("N.y"), after("D.y")
    assert located == fixed
    spin = next(v for k, v in located.items() if str(k) == "Derivative(phi(t), t)")
    m, r, mc, u, h = (sp.Symbol(n, positive=True) for n in "m r mc u h".split())
    meff = 2 * m * r**2 / (2 * r**2 + 5 * (h - r)**2)
    impulse = 2 * meff * mc * u / (meff + mc)
    byname = {s.name: s for s in spin.free_symbols}
    assert sp.simplify(spin.xreplace({byname[s.name]: s for s in (m, r, mc, u, h)})
                       - 5 * impulse * (h - r) / (2 * m * r**2)) == 0


def test_a_rate_after_an_impact_is_signed_as_a_find_of_it():
    """trial9b: the impact listed the ball's spin as -5*mc*u*(e + 1)*(r - h)/(...), the
    find of it as 5*mc*u*(e + 1)*(h - r)/(...)."""
    text = CUE.format(axis="N.y").replace("restitution 1", "restitution e")
    results = dynsym.derive(dynsym.parse(text.replace("h > 0", "h > 0, e")
                                         + "find w = phi' at after\n"))
    listed = next(v for k, v in results.solutions[0].values
                  if str(k) == "Derivative(phi(t), t)")
    assert listed == results["w"].value
    assert not sp.Mul.make_args(listed)[0].could_extract_minus_sign()


def test_a_balls_centre_cannot_strike_a_point_tied_to_the_ball():
    """trial9b: with the struck point K = G + (h - r)*N.y the ball's material point, an
    impact between G and K solved to a zero impulse; they are points of one body."""
    model = dynsym.parse(CUE.format(axis="N.y"))
    before = dict(model.instant("before").values)
    with pytest.raises(ModelError) as info:
        after_impact(model, Impact("after", "before", "G", "K", 1), before)
    assert info.value.diagnostics[0].message == ("G and K are points of one rigid body, "
                                                 "ball: they cannot strike each other")
