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

import sys
import types
from importlib import import_module

_LAZY = {"BACKENDS": ".backends", "METHODS": ".integrate", "Event": ".stepper",
         "Settings": ".stepper", "integrate": ".integrate", "Rhs": ".rhs", "make_rhs": ".rhs",
         "simulate": ".simulate", "OdeSystem": ".system", "Trajectory": ".trajectory"}

__all__ = sorted(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


class _Package(types.ModuleType):
    """The package, whose functions ``simulate`` and ``integrate`` keep their names when
    their modules (``simulate.py``, ``integrate.py``) are imported: importing a submodule
    sets the package's attribute of that name to the module, and here to the function."""

    def __setattr__(self, name, value):
        if isinstance(value, types.ModuleType) and hasattr(value, name) \
                and _LAZY.get(name) == "." + name:
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package
