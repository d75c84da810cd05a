"""Shared helpers of the kinetics and equations-of-motion tests: numeric comparison of
expressions in coordinates, rates and constants."""

from __future__ import annotations

import random

import sympy as sp

from dynsym.model.symbols import freeze


def same(a, b, samples: int = 3, seed: int = 0, low: float = 0.3, high: float = 1.7,
         tolerance: float = 1e-9) -> bool:
    """``a == b`` at random values of every symbol, function of time and rate (each frozen
    to a symbol first, derivatives before functions)."""
    (x, y), _ = freeze(sp.Tuple(sp.sympify(a), sp.sympify(b)))
    if x == y:
        return True
    symbols = sorted(x.free_symbols | y.free_symbols, key=str)
    rng = random.Random(seed)
    for _ in range(samples):
        values = {s: sp.Float(rng.uniform(low, high), 30) for s in symbols}
        u, v = (complex(sp.N(e.xreplace(values), 30)) for e in (x, y))
        if abs(u - v) > tolerance * (1 + abs(v)):
            return False
    return True


def same_vector(model, u, v, frame: str | None = None) -> bool:
    """Two vectors of ``model`` agree component by component (in ``frame``, default the
    Newtonian frame); ``v`` may be a vector or three components."""
    k = model.kinematics
    frame = frame or model.newtonian.name
    left = k.express(u, frame)
    right = v if isinstance(v, (tuple, list)) else k.express(v, frame)
    return all(same(a, b) for a, b in zip(left, right))


def vanishes(model, vector, frame: str | None = None) -> bool:
    return same_vector(model, vector, (0, 0, 0), frame)
