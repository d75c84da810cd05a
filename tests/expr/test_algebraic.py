"""Rational expressions in sines, cosines and square roots reduced by sin^2 + cos^2 = 1
and sqrt(B)^2 = B (the slotted lever's accelerations)."""

import random
import time

import sympy as sp

import dynsym
from dynsym.expr.algebraic import reduced
from dynsym.model.symbols import freeze, t

LEVER = """constants r > 0, d > 0
coordinates theta
frame N
point O
point O2 = O + d*N.y
point P = O2 + r*cos(theta)*N.x + r*sin(theta)*N.y
frame L = rotate(N, z, atan2(d + r*sin(theta), r*cos(theta)))
"""


def _lever_terms():
    from dynsym.kinematics.moving_frame import acceleration_terms
    model = dynsym.parse(LEVER)
    k = model.kinematics
    return k, acceleration_terms(k, "P", "N", "L", "O")


def test_a_reduced_form_equals_the_given_one_at_signed_points():
    k, terms = _lever_terms()
    rng = random.Random(3)
    for term in terms:
        for given in k.express(term.value, "L"):
            frozen, _ = freeze(given)
            found = reduced(frozen)
            if found is None:
                assert not frozen.has(sp.Pow)
                continue
            for _ in range(3):
                point = {s: rng.uniform(0.3, 2) if s.name in "rd" else rng.uniform(-3, 3)
                         for s in frozen.free_symbols}
                assert abs(complex((found - frozen).evalf(subs=point))) < 1e-9


def test_the_slotted_levers_coriolis_term_across_the_slot_is_zero_at_once():
    """The lever's 2 w x rho'_r along the slot: 182 operations that vanish by the two
    identities (sympy's trigsimp took 9 CPU s to find it)."""
    k, terms = _lever_terms()
    (coriolis,) = [term for term in terms if term.name == "coriolis"]
    along, _, _ = k.express(coriolis.value, "L")
    frozen, _ = freeze(along)
    assert sp.count_ops(frozen) > 100
    started = time.process_time()
    assert reduced(frozen) == 0
    assert time.process_time() - started < 1


def test_the_slotted_levers_acceleration_via_the_lever_reads_as_by_hand():
    """acc(P, N) via L across the slot, r (d cos(theta) theta'^2 + (d sin(theta) + r)
    theta'')/s with s^2 = d^2 + 2 d r sin(theta) + r^2: the sum of the five terms printed
    over 400 operations (to the power 5/2) and took 53 CPU s to derive."""
    model = dynsym.parse(LEVER + "find aP = acc(P, N) via L from O in L\n")
    started = time.process_time()
    (result,) = dynsym.derive(model).finds
    assert time.process_time() - started < 20
    across = result.components[1]
    theta = model.coordinates[0].function
    r, d = (model.constant(n).symbol for n in "rd")
    s = sp.sqrt(d**2 + 2*d*r*sp.sin(theta) + r**2)
    hand = r * (d * sp.cos(theta) * theta.diff()**2
                + (d * sp.sin(theta) + r) * theta.diff(t, 2)) / s
    assert sp.count_ops(across) < 40
    assert sp.simplify(across - hand) == 0


def test_other_functions_and_powers_are_left():
    x, y = sp.symbols("x y")
    assert reduced(sp.cos(x)**2 + sp.sin(x)**2) is None         # no root: the polynomial rules'
    assert reduced(sp.exp(x) / sp.sqrt(y)) is None
    assert reduced(y**sp.Rational(1, 3) + sp.sqrt(x)) is None
