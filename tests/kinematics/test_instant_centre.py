"""The instantaneous centre of zero velocity of a body in plane motion."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.errors import DynsymError, KinematicsError
from dynsym.kinematics.instant_centre import NoInstantCentre, instant_centre
from dynsym.model.symbols import constant, coordinate

WHEEL = """
constants r > 0
coordinates x
frame N
frame B = rotate(N, z, -x/r)
point O
point D = O + x*N.x + r*N.y
point E = D + r*B.x
"""


def test_rolling_wheel_instant_centre_is_the_contact_point():
    m = dynsym.parse(WHEEL)
    k = m.kinematics
    c = instant_centre(k, "B", "N", "D")
    assert [sp.simplify(x) for x in k.express(c, "N")] == [coordinate("x"), 0, 0]


def test_instant_centre_does_not_depend_on_the_body_point_used():
    m = dynsym.parse(WHEEL)
    k = m.kinematics
    from_d = k.express(instant_centre(k, "B", "N", "D"), "N")
    from_e = k.express(instant_centre(k, "B", "N", "E"), "N")
    assert [sp.simplify(a - b) for a, b in zip(from_d, from_e)] == [0, 0, 0]


def test_the_instant_centre_has_zero_velocity():
    m = dynsym.parse(WHEEL)
    k = m.kinematics
    c = instant_centre(k, "B", "N", "D")
    # v_C = v_D + w x (C - D) must vanish
    v_c = k.vel("D", "N") + k.cross(k.angvel("B", "N"), c - k.pos("D"))
    assert [sp.simplify(x) for x in k.express(v_c, "N")] == [0, 0, 0]


def test_instant_centre_from_the_dsl_at_an_instant():
    results = dynsym.derive(dynsym.parse(WHEEL + "find ic(B, N, E) in N at x = 2, x' = 3"))
    assert results.finds[0].components == (2, 0, 0)


def test_planet_gear_of_example_1_16():
    results = dynsym.derive(dynsym.parse("""
constants r > 0
coordinates q_A, q_B, q_arm
frame N
frame R = rotate(N, z, q_arm)
frame B = rotate(N, z, q_B)
point O
point D = O + 2*r*R.x
instant fixed_ring: q_B = 0, q_arm = 0, q_arm' = 60, q_B' = -120
instant turning_ring: q_B = 0, q_arm = 0, q_arm' = 60, q_B' = -240
find ic(B, N, D) in N at fixed_ring
find ic(B, N, D) in N at turning_ring
"""))
    r = constant("r", "positive")
    assert results.finds[0].components == (3 * r, 0, 0)
    assert results.finds[1].components == (5 * r / 2, 0, 0)


def test_translation_at_the_instant_is_an_error_at_derive_time():
    model = dynsym.parse("""
coordinates x, theta
frame N
frame B = rotate(N, z, theta)
point O
point Q = O + x*N.x + 2*B.x
find ic(B, N, Q) in N at theta' = 0, x' = 1
""")
    with pytest.raises(DynsymError, match="undefined at this instant"):
        dynsym.derive(model)


def test_a_body_that_only_translates_has_no_instant_centre():
    model = dynsym.parse("""
constants c
coordinates x
frame N
frame B = rotate(N, z, c)
point O
point Q = O + x*N.x
find ic(B, N, Q) in N at x' = 1
""")
    with pytest.raises(DynsymError):
        dynsym.derive(model)


def test_non_plane_motion_is_an_error():
    model = dynsym.parse("""
coordinates x, theta, z
frame N
frame B = rotate(N, z, theta)
point O
point Q = O + x*N.x + z*N.z
find ic(B, N, Q) in N
""")
    with pytest.raises(DynsymError, match="is not plane") as info:
        dynsym.derive(model)
    assert info.value.diagnostics[0].span.line == 7
    with pytest.raises(NoInstantCentre):
        instant_centre(model.kinematics, "B", "N", "Q")


def test_non_plane_motion_is_a_kinematics_error():
    model = dynsym.parse("""
coordinates x, theta, z
frame N
frame B = rotate(N, z, theta)
point O
point Q = O + x*N.x + z*N.z
find ic(B, N, Q) in N
""")
    with pytest.raises(KinematicsError):
        dynsym.derive(model)


def test_instant_centre_is_measured_from_the_origin_of_the_reference_frame():
    m = dynsym.parse("""
coordinates q
frame N
frame B = rotate(N, z, q)
point O
point Q = O + 5*N.x
frame M = rotate(N, z, 0) origin Q
point P = Q + 2*B.x
""")
    k = m.kinematics
    # B turns about Q: relative to N its centre is Q; measured from M's origin (Q) it is 0
    assert [sp.simplify(c) for c in k.express(instant_centre(k, "B", "N", "P"), "N")] == \
        [5, 0, 0]
    assert [sp.simplify(c) for c in k.express(instant_centre(k, "B", "M", "P"), "N")] == \
        [0, 0, 0]
