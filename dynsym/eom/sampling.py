"""Whether a function of a point changes with one of the point's entries, by samples.

The equations as derived may hold a coordinate in a form that cancels (a symmetric rotor's
spin angle as ``sin(psi)^2 + cos(psi)^2``), so that their symbols alone would say they
depend on it. Evaluated at random points, and again with that entry moved, they show that
they do not: a linearization then needs no value for it, and the coordinate is ignorable.

Examples
--------
>>> import numpy as np
>>> f = lambda x: np.array([np.sin(x[0])**2 + np.cos(x[0])**2, x[1]])
>>> draw = lambda rng: rng.uniform(-2, 2, 2)
>>> changes_with(f, draw, 0), changes_with(f, draw, 1)
(False, True)
"""

from __future__ import annotations

import numpy as np


def changes_with(evaluate, draw, index: int, samples: int = 2, seed: int = 0) -> bool:
    """Whether ``evaluate(x)`` (an array) changes when ``x[index]`` moves by 0.5 to 2,
    at ``samples`` points ``x = draw(rng)`` (``rng`` a numpy generator seeded by
    ``seed``). A value that is not a finite number, or that cannot be evaluated
    (``TypeError``, ``ValueError``), counts as a change."""
    rng = np.random.default_rng(seed)
    for _ in range(samples):
        point = np.asarray(draw(rng), dtype=float)
        moved = point.copy()
        moved[index] += rng.uniform(0.5, 2)
        try:
            with np.errstate(all="ignore"):
                before, after = (np.asarray(evaluate(x)) for x in (point, moved))
        except (TypeError, ValueError):
            return True
        scale = np.abs(before).max(initial=0) if before.size else 0
        if not (np.all(np.isfinite(before)) and np.allclose(
                before, after, rtol=1e-9, atol=1e-9 * (1 + scale))):
            return True
    return False
