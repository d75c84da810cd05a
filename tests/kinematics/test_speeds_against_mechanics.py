"""Frames with declared speeds against sympy.physics.mechanics.

Random trees of frames (seeded), each rotated from an earlier frame about one axis or by a
body-fixed Euler sequence, some with generalized speeds (``speeds u`` on one axis: the
component of the frame's angular velocity relative to ``N`` along that axis; three speeds
on an Euler frame: the components of that angular velocity in the frame's own basis; the
README's "Generalized speeds"). The same frames are built with ``orient_axis`` /
``orient_body_fixed``; the speeds' definitions, written with ``ang_vel_in(N)``, are solved
numerically for the governed angles' rates at random signed states; then, for every pair
of frames ``(F, G)`` in a random basis, dynsym's ``angvel(F, G)`` (in the speeds) and
sympy's ``F.ang_vel_in(G)`` (in the rates) agree, as do dynsym's kinematic equations and
the solved rates.
"""

from __future__ import annotations

import itertools
import random

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import ReferenceFrame, dynamicsymbols

import dynsym
from dynsym.model.symbols import coordinate
from dynsym.model.symbols import t as T_DYNSYM

SEQUENCES = ("xyz", "zxz", "yzx", "zyx", "xyx")
AXES = ("x", "y", "z")
STATES = 3
REL_TOL = 1e-9


def random_tree(seed: int) -> list[tuple]:
    """``(name, parent, sequence or axis, angles, speeds)`` per frame: 3-4 frames below
    ``N``, at most one Euler frame, at least two frames with speeds."""
    rng = random.Random(seed)
    frames, angles = [], (f"q{i}" for i in itertools.count(1))
    while sum(bool(f[4]) for f in frames) < 2:
        frames, names, euler = [], ["N"], False
        for i in range(rng.randint(3, 4)):
            name, parent = f"F{i + 1}", rng.choice(names[-2:])
            with_speeds = rng.random() < 0.6
            if not euler and rng.random() < 0.4:
                euler = True
                qs = tuple(next(angles) for _ in range(3))
                speeds = tuple(f"u{i + 1}{k}" for k in "abc") if with_speeds else ()
                frames.append((name, parent, rng.choice(SEQUENCES), qs, speeds))
            else:
                speeds = (f"u{i + 1}",) if with_speeds else ()
                frames.append((name, parent, rng.choice(AXES), (next(angles),), speeds))
            names.append(name)
    return frames


def dsl_text(frames) -> str:
    coordinates = [q for f in frames for q in f[3]]
    lines = ["coordinates " + ", ".join(coordinates), "frame N"]
    for name, parent, how, qs, speeds in frames:
        made = (f"euler({parent}, {how}, {', '.join(qs)})" if len(qs) == 3
                else f"rotate({parent}, {how}, {qs[0]})")
        lines.append(f"frame {name} = {made}" + (f" speeds {', '.join(speeds)}"
                                                  if speeds else ""))
    return "\n".join(lines) + "\n"


class Mechanics:
    """The frames built with sympy.physics.mechanics, and the speeds' definitions."""

    def __init__(self, frames):
        self.q = {q: dynamicsymbols(q) for f in frames for q in f[3]}
        self.frames = {"N": ReferenceFrame("N")}
        definitions = []            # (speed name, its expression in q and q')
        for name, parent, how, qs, speeds in frames:
            frame, above = ReferenceFrame(name), self.frames[parent]
            if len(qs) == 3:
                frame.orient_body_fixed(above, [self.q[q] for q in qs], how)
                axes = (frame.x, frame.y, frame.z)
            else:
                frame.orient_axis(above, getattr(above, how), self.q[qs[0]])
                axes = (getattr(above, how),)
            self.frames[name] = frame
            omega = frame.ang_vel_in(self.frames["N"])
            definitions += [(u, omega.dot(axis)) for u, axis in zip(speeds, axes)]
        self.definitions = definitions
        self.governed = [dynamicsymbols(q, 1) for f in frames if f[4] for q in f[3]]

    def rates(self, values: dict, free_rates: dict, speeds: dict) -> dict:
        """The governed angles' rates that give the speeds ``speeds``, at ``values``."""
        rates = sp.symbols(f"r:{len(self.governed)}")     # the rates first, whole
        known = {**free_rates, **dict(zip(self.governed, rates))}
        angles = {self.q[q]: v for q, v in values.items()}
        rows = [sp.expand(expr.xreplace(known).xreplace(angles))
                for _, expr in self.definitions]
        a = np.array([[float(row.coeff(r)) for r in rates] for row in rows])
        b = np.array([speeds[u] - float(row.xreplace({r: 0 for r in rates}))
                      for (u, _), row in zip(self.definitions, rows)])
        return dict(zip(self.governed, np.linalg.solve(a, b)))


def _close(a, b) -> bool:
    scale = max([1.0] + [abs(x) for x in (*a, *b)])
    return all(abs(x - y) <= REL_TOL * scale for x, y in zip(a, b))


@pytest.mark.parametrize("seed", range(6))
def test_angular_velocities_with_speeds_match_sympy_mechanics(seed):
    frames = random_tree(seed)
    text = dsl_text(frames)
    model, oracle = dynsym.parse(text), Mechanics(frames)
    k, rng = model.kinematics, random.Random(1000 + seed)
    names = ["N"] + [f[0] for f in frames]
    for _ in range(STATES):
        values = {q: rng.uniform(-1.5, 1.5) for q in oracle.q}
        speeds = {u: rng.uniform(-2.0, 2.0) for f in frames for u in f[4]}
        free = {dynamicsymbols(q, 1): rng.uniform(-2.0, 2.0) for f in frames if not f[4]
                for q in f[3]}
        solved = oracle.rates(values, free, speeds)
        # dynsym's symbols: q(t), q'(t) and the speeds u(t), all functions of its own t
        dyn = {sp.Derivative(coordinate(str(r.args[0].func)), T_DYNSYM): v
               for r, v in {**free, **solved}.items()}
        dyn |= {coordinate(q): v for q, v in values.items()}
        dyn |= {coordinate(u): v for u, v in speeds.items()}
        sym = {**{oracle.q[q]: v for q, v in values.items()}, **free, **solved}
        for rate, expr in model.kinematic_equations.items():     # q' = W(q) u
            expected = solved[dynamicsymbols(str(rate.args[0].func), 1)]
            assert _close([float(expr.xreplace(dyn))], [expected]), (text, rate)
        for frame, other in itertools.permutations(names, 2):
            basis = rng.choice(names)
            ours = [float(sp.sympify(c).xreplace(dyn))
                    for c in k.express(k.angvel(frame, other), basis)]
            theirs = [float(c.xreplace(sym)) for c in oracle.frames[frame].ang_vel_in(
                oracle.frames[other]).to_matrix(oracle.frames[basis])]
            assert _close(ours, theirs), (text, frame, other, basis, ours, theirs)
