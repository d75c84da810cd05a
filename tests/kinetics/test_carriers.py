"""Which mass a load at a point acts on: the mass whose point it is, the body it is fixed
in, or the body a contact point is located from; a pin of two bodies is refused."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

import dynsym
from dynsym.errors import ModelError
from dynsym.kinetics.carriers import acts_on, geometric_carrier
from dynsym.kinetics.newton_euler import applied_force, euler, newton
from dynsym.model.symbols import derivative

from ..eom.test_agreement import CONTACT_FORCE
from .test_newton_euler import components, vanish_along_the_motion

TWO_LINKS = """
constants m, g, l, F, mh, J
coordinates q1, q2
frame N
frame A = rotate(N, z, q1)
frame B = rotate(A, z, q2)
point O
point E = O + l*A.x
point G1 = O + l/2*A.x
point G2 = E + l/2*B.x
body upper: frame A, center G1, mass m, inertia rod(l)
body lower: frame B, center G2, mass m, inertia rod(l)
body hub: frame B, center E, mass mh, inertia 0, 0, J
gravity -g*N.y
"""


@pytest.fixture(scope="module")
def contact():
    return dynsym.parse(CONTACT_FORCE)


def test_a_contact_point_is_tied_to_the_body_it_is_located_from(contact):
    disc = contact.body("disc")
    assert geometric_carrier(contact, "K") == disc
    assert acts_on(contact, disc, "applied force", "K")
    assert not acts_on(contact, disc, "spring", "K")     # a spring acts at K as placed
    assert geometric_carrier(contact, "G") is None          # the disc's own point
    assert geometric_carrier(contact, "O") is None          # the ground's


def test_the_force_at_a_contact_point_is_the_disc_s(contact):
    """``F - m a`` and the moment about G have the contact force: ``Fn`` along N.z and,
    about G, ``r B.z x`` the force (K = G - r B.z at any tilt below a right angle)."""
    disc = contact.body("disc")
    Fn, Ft, Fa, r = sp.symbols("Fn Ft Fa r", real=True)
    force = components(contact, applied_force(contact, disc), "P")
    assert [sp.simplify(c) for c in force] == [Fa, Ft, Fn - sp.Symbol("g", real=True)
                                                * sp.Symbol("m", real=True)]
    moment = components(contact, euler(contact, "G", disc), "B")
    assert moment[1].has(Fn) and moment[0].has(Ft)


@pytest.mark.parametrize("method", ["kane", "lagrange", "newton"])
def test_the_contact_force_s_queries_project_on_the_equations(contact, method):
    """Jourdain: ``(F - m a_G) . v_r + (M_G - dH_G/dt) . w_r`` vanishes along the motion
    that each method's equations give, ``v_r``, ``w_r`` the partial velocities of the
    disc's centre and frame (the tangential components of the contact force turn the
    disc about its axle, which only its own point's velocity holds)."""
    disc = contact.body("disc")
    k = contact.kinematics
    residual = newton(contact, disc), euler(contact, "G", disc)
    motion = k.vel("G", "N"), k.angvel("D", "N")
    rows = []
    for q in contact.generalized_coordinates:
        rate = derivative(q, 1)
        rows.append(sum(sp.diff(v, rate) * f for vector, frame_vector in zip(residual, motion)
                        for v, f in zip(k.express(frame_vector, "B"),
                                        k.express(vector, "B"))))
    vanish_along_the_motion(contact, rows, method=method, samples=2)


def test_a_body_s_centre_fixed_in_another_body_loads_its_own_body():
    """The weight of the hub at E (its centre, fixed in both links) is the hub's, not
    the upper link's; a force there too."""
    model = dynsym.parse(TWO_LINKS + "force E: F*N.x\n")
    m, g, mh, F = sp.symbols("m g mh F", real=True)
    assert components(model, applied_force(model, model.body("upper"))) == [0, -g * m, 0]
    assert components(model, applied_force(model, model.body("hub"))) == [F, -g * mh, 0]


def test_a_load_at_a_pin_of_two_bodies_is_refused_for_one_of_them():
    text = TWO_LINKS.replace("body hub: frame B, center E, mass mh, inertia 0, 0, J\n", "") + "force E: F*N.x\nfind newton(upper)\n"
    with pytest.raises(ModelError) as caught:
        dynsym.derive(dynsym.parse(text))
    message = str(caught.value)
    assert "point E" in message and "upper, lower" in message
    assert message.startswith("<string>:15:1: error")


def test_the_whole_system_takes_a_load_at_a_pin():
    text = TWO_LINKS.replace("body hub: frame B, center E, mass mh, inertia 0, 0, J\n", "") + "force E: F*N.x\nfind force()\n"
    results = dynsym.derive(dynsym.parse(text))
    assert results.finds[0].components[0] == sp.Symbol("F", real=True)


@pytest.mark.parametrize("method", ["kane", "newton"])
def test_the_edge_mill_s_normal_force_by_hand(method):
    """Fn = m g + C Omega^2/r at the steady motion (the solve of trial5's edge mill), its
    equations by each projecting method."""
    path = Path(__file__).parents[1] / "acceptance" / "trial5" / "edge_mill.dyn"
    text = path.read_text().replace("eom kane", f"eom {method}")
    results = dynsym.derive(dynsym.parse(text))
    (_, found), = [v for solve in results.solutions for v in solve.values]
    m, g, C, Omega, r = (next(s for s in found.free_symbols if s.name == name)
                         for name in ("m", "g", "C", "Omega", "r"))
    assert sp.simplify(found - (m * g + C * Omega**2 / r)) == 0


def test_the_work_and_the_steps_take_the_contact_force_through_the_disc(contact):
    """The generalized forces of the work integrand (closedform.work) and of Kane's and
    Lagrange's derivation steps (trace.eom) are the equations' own (Projector)."""
    from dynsym.closedform.work import load_forces
    from dynsym.eom.generalized import Projector
    from dynsym.eom.state import State
    from dynsym.trace.eom import kane_steps, lagrange_steps

    from .helpers import same
    state = State.of(contact, False)
    speeds = tuple(derivative(q, 1) for q in contact.generalized_coordinates)
    expected = list(state.back_matrix(Projector(contact, state).active_forces()))
    assert all(same(a, b) for a, b in zip(load_forces(contact), expected))
    active = [s.result[0] for s in kane_steps(contact, speeds, lambda e: e)
              if s.principle.startswith("generalized active force")]
    assert len(active) == 3 and all(same(a, b) for a, b in zip(active, expected))
    applied = list(state.back_matrix(Projector(contact, state).active_forces(False)))
    generalized = [-t.value[0] for s in lagrange_steps(contact, speeds, lambda e: e)
                   for t in s.terms if t.kind == "generalized"]
    assert len(generalized) == 3 and all(same(a, b) for a, b in zip(generalized, applied))
