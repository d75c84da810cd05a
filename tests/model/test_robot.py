"""A robot's bodies and joints: invariants at construction, and the union of bodies by
the parallel-axis theorem."""

import numpy as np
import pytest

from dynsym.model.robot import NO_BODY, Body, Joint, Robot


def test_the_union_of_two_point_masses_is_a_dumbbell():
    zero = ((0.0,) * 3,) * 3
    both = Body(1.0, (1.0, 0.0, 0.0), zero).plus(Body(1.0, (-1.0, 0.0, 0.0), zero))
    assert both.mass == 2 and both.centre == (0.0, 0.0, 0.0)
    assert np.allclose(both.inertia, np.diag([0.0, 2.0, 2.0]))


def test_a_body_moved_into_another_frame_turns_its_tensor():
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])   # 90 deg about z
    body = Body(2.0, (1.0, 0.0, 0.0), tuple(map(tuple, np.diag([1.0, 2.0, 3.0]))))
    moved = body.moved(turn, np.array([0.0, 0.0, 5.0]))
    assert np.allclose(moved.centre, (0.0, 1.0, 5.0))
    assert np.allclose(moved.inertia, np.diag([2.0, 1.0, 3.0]))


def test_invariants_are_checked_at_construction():
    with pytest.raises(ValueError, match="symmetric"):
        Body(1.0, (0, 0, 0), ((1, 2, 0), (0, 1, 0), (0, 0, 1)))
    with pytest.raises(ValueError, match="not a unit vector"):
        Joint("j", "revolute", -1, "l", (0, 0, 2), NO_BODY)
    with pytest.raises(ValueError, match="orthonormal"):
        Joint("j", "revolute", -1, "l", (0, 0, 1), NO_BODY, rotation=((2, 0, 0),) * 3)
    joint = Joint("j", "revolute", 0, "l", (0, 0, 1), NO_BODY)
    with pytest.raises(ValueError, match="parent comes after"):
        Robot("r", "base", (joint,))
