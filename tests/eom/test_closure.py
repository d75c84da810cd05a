"""Coordinates solved from configuration constraints: one root taken, several listed to
choose from, none or an unfixed one refused, whole turns of an angle one root."""

from __future__ import annotations

import numpy as np
import pytest

from dynsym.eom.closure import closure_roots, solve_closure
from dynsym.errors import ModelError
from tests.imports import derive_imports


def _init(pairs):
    return " ".join(f"--init {n}={v:.12g}" for n, v in pairs)


def _solve(g, n, names):
    return solve_closure(g, np.zeros(n), names, "the state lacks", _init)


def test_a_linear_closure_has_its_one_root():
    # x + 2 y = 1 and x - y = -2 at once: x = -1, y = 1
    root = _solve(lambda v: np.array([v[0] + 2 * v[1] - 1, v[0] - v[1] + 2]), 2, ["x", "y"])
    assert root == pytest.approx([-1, 1], abs=1e-12)


def test_whole_turns_of_an_angle_are_one_root():
    """cos(q) = 1/2 has the roots +-pi/3 and their copies 2 pi apart: two configurations,
    each once, the copy nearest the start kept."""
    roots = closure_roots(lambda v: np.array([np.cos(v[0]) - 0.5]), [0.0], 3.0)
    assert sorted(float(r[0]) for r in roots) == pytest.approx([-np.pi / 3, np.pi / 3])


def test_several_roots_are_listed_with_a_choice_to_copy():
    """A bead at x = 0.6 on the unit circle: y = -0.8 or 0.8; the hint's values, given,
    satisfy the constraint to 1e-12, each of them (the message's 6 digits did not, and
    the hint held the first root only)."""
    circle = lambda v: np.array([0.36 + v[0] ** 2 - 1])      # noqa: E731
    with pytest.raises(ModelError) as info:
        _solve(circle, 1, ["y"])
    problem, = info.value.diagnostics
    assert problem.message == ("the state lacks y: the configuration constraints allow "
                               "y = -0.8 or y = 0.8")
    assert problem.hint.startswith("choose one: --init y=")
    values = [float(v.split(";")[0]) for v in problem.hint.split("--init y=")[1:]]
    assert len(values) == 2 and all(abs(circle([v])) < 1e-12 for v in values)


def test_no_root_is_refused():
    with pytest.raises(ModelError, match="lacks y, and no value satisfies"):
        _solve(lambda v: np.array([v[0] ** 2 + 1]), 1, ["y"])


def test_a_root_the_constraints_do_not_fix_is_refused():
    """(x - y)^2 = 0 holds on a line: no one x and y."""
    with pytest.raises(ModelError) as info:
        _solve(lambda v: np.array([(v[0] - v[1]) ** 2, 0.0]), 2, ["x", "y"])
    hint = info.value.diagnostics[0].hint
    assert "do not fix them: give them, e.g. --init x=0 --init y=0" in hint


def test_a_derivation_never_imports_scipy(tmp_path):
    """scipy.optimize (0.3 s of every start) is imported where a root is searched:
    ``dynsym derive`` imports this module (the DSL's ``linearize``) and searches none."""
    path = tmp_path / "pendulum.dyn"
    path.write_text("constants m, l, g\ncoordinates q\nframe N\nframe A = rotate(N, z, q)\n"
                    "point O\npoint P = O + l*A.x\nparticle P, mass m\ngravity -g*N.y\n"
                    "eom kane\n", encoding="utf-8")
    assert not derive_imports(path, "scipy")
    roots = closure_roots(lambda v: np.array([v[0] ** 2 - 4]), [1.0], 1.0)
    assert sorted(round(float(r[0]), 9) for r in roots) == [-2, 2]
