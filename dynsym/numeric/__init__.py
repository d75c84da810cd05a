"""Numeric integration of the equations of motion: generated right-hand sides (C through
cffi, or numpy), a compiled Dormand-Prince stepper, trajectories, plots and animations.

    Model --eom--> EquationsOfMotion --OdeSystem--> Rhs (c | lambdify) --integrate--> Trajectory

The names below are imported on first use: the ``dynsym simulate`` of a cached model
(:mod:`dynsym.numeric.prepared`) needs neither sympy nor numpy.

Examples
--------
>>> from dynsym.numeric import BACKENDS, METHODS
>>> sorted(BACKENDS), "dopri5" in METHODS
(['c', 'lambdify'], True)
"""

from importlib import import_module

_LAZY = {"BACKENDS": ".backends", "METHODS": ".integration", "Event": ".stepper",
         "Settings": ".stepper", "integrate": ".integration", "Rhs": ".rhs", "make_rhs": ".rhs",
         "simulate": ".simulation", "OdeSystem": ".system", "Trajectory": ".trajectory"}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
