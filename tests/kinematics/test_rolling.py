"""Rolling contacts: the wheel's material point at the contact, whatever its frame's origin,
and constraints that repeat others refused at their line before any algebra."""

from __future__ import annotations

from pathlib import Path

import pytest

import dynsym
from dynsym.errors import ModelError
from dynsym.kinematics.independence import redundant_constraints

from ..kinetics.helpers import same
from ..models import ROLLING_OFF_A_CIRCLE

DISC = (Path(__file__).parents[2] / "problems" / "rolling_disc.dyn").read_text()
NO_ORIGIN = DISC.replace("rotate(B, y, theta) origin G", "rotate(B, y, theta)")


def _signed_same(a, b):
    return same(a, b, samples=4, low=-1.7, high=1.7)


@pytest.mark.parametrize("wheel", ["disc", "D"])
def test_rolling_uses_the_body_centre_whatever_the_frame_origin(wheel):
    """``rolls D on N at C`` with D a body's frame and no ``origin G``: the contact's
    velocity is v_G + w x r_GC, as in the textbook file (before: about the fixed O)."""
    textbook = dynsym.parse(DISC)
    model = dynsym.parse(NO_ORIGIN.replace("rolls disc on", f"rolls {wheel} on"))
    assert len(model.constraints) == 2
    for mine, theirs in zip(model.constraints, textbook.constraints):
        assert _signed_same(mine.residual, theirs.residual)


def test_vel_of_a_body_frame_point_uses_the_body_centre():
    model = dynsym.parse(NO_ORIGIN + "vector w = vel(C, N, D) - vel(C, N, disc)\n")
    k = model.kinematics
    assert all(_signed_same(c, 0) for c in k.express(model.vector("w").value, "N"))


def test_a_rolling_frame_about_a_fixed_origin_is_refused_with_a_hint():
    """B carries no body and its origin is the fixed O: its point at C only spins, the two
    no-slip rows are proportional, and the file is refused at the rolls line."""
    text = NO_ORIGIN.replace("rolls disc on", "rolls B on")
    line = next(i for i, s in enumerate(text.splitlines(), 1) if s.startswith("rolls"))
    with pytest.raises(ModelError) as info:
        dynsym.parse(text)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.span.line == line
    assert "not independent" in diagnostic.message
    assert "B's origin O" in diagnostic.hint and "origin CENTRE" in diagnostic.hint
    assert "error: the no-slip constraints along N.x and N.y are not independent" \
        in str(info.value)


CONE = """constants h > 0, alpha > 0
coordinates phi, psi
frame N
frame A = rotate(N, z, phi)
frame D = rotate(A, y, -alpha)
frame E = rotate(D, x, psi)
point O
point C = O + h*A.x
body cone: frame E, center O, mass 1, inertia 1, 2, 2
rolls cone on N at C
"""


def test_a_cone_rolling_about_its_fixed_apex_is_told_to_write_its_one_constraint():
    """The contact's velocity is along A.y for every state: its N.x and N.y components are
    one constraint. The rolls line said it was not independent of 'the constraints before
    it (line 10)', itself."""
    with pytest.raises(ModelError) as info:
        dynsym.parse(CONE)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.span.line == 10 and "one direction for every state" in diagnostic.message
    assert "(line 10)" not in diagnostic.message
    assert "constraint dot(vel(C, N, cone), U) = 0" in diagnostic.hint
    written = dynsym.parse(CONE.replace("rolls cone on N at C",
                                        "constraint dot(vel(C, N, cone), A.y) = 0"))
    assert len(written.constraints) == 1


def test_a_wheel_rolling_on_a_cylinder_in_the_plane_is_told_its_normal_is_in_the_plane():
    """A disc rolling on a fixed circle in the N.x-N.y plane: the contact's velocity is
    along A.x, in the plane, and has no N.z part. The message said 'a cone rolling about
    its fixed apex', which a planar problem has nothing to do with."""
    text = ROLLING_OFF_A_CIRCLE.replace("constraint dot(vel(C, N, wheel), A.x) = 0",
                                        "rolls wheel on N at C")
    with pytest.raises(ModelError) as info:
        dynsym.parse(text)
    (diagnostic,) = info.value.diagnostics
    assert "one direction for every state" in diagnostic.message
    assert "cone" not in diagnostic.message
    assert "the contact's normal lies in it" in diagnostic.message
    assert "constraint dot(vel(C, N, wheel), U) = 0" in diagnostic.hint
    with pytest.raises(ModelError, match="a cone rolling about its fixed apex"):
        dynsym.parse(CONE)


def test_independent_constraints_pass_and_repeated_ones_are_named():
    assert redundant_constraints(dynsym.parse(DISC)) == ()
    text = DISC + "constraint dot(vel(C, N, disc), N.x) + dot(vel(C, N, disc), N.y) = 0\n"
    with pytest.raises(ModelError, match=r":22:12: error: this constraint is not "
                                         r"independent .*\(line 19\)"):
        dynsym.parse(text)


def test_a_vector_constraint_whose_components_repeat_each_other_is_refused_once():
    """The cone's contact velocity as one vector constraint: its N.x and N.y components
    are one constraint. Two errors at the same place said the line was not independent of
    'the constraints before it (line 10)', its own line."""
    text = CONE.replace("rolls cone on N at C", "constraint vel(C, N, cone) = 0")
    with pytest.raises(ModelError) as info:
        dynsym.parse(text)
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.span.line == 10
    assert diagnostic.message.startswith("this constraint's components are not independent "
                                         "of each other:")
    assert "constraint dot(..., U) = 0" in diagnostic.hint
