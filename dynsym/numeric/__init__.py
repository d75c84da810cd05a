"""Numeric integration of the equations of motion: generated right-hand sides (C through
cffi, or numpy), a compiled Dormand-Prince stepper, trajectories, plots and animations.

    Model --eom--> EquationsOfMotion --OdeSystem--> Rhs (c | lambdify) --integrate--> Trajectory

Examples
--------
>>> sorted(BACKENDS), "dopri5" in METHODS
(['c', 'lambdify'], True)
"""

from .backends import BACKENDS
from .integrate import METHODS, Event, Settings, integrate
from .rhs import Rhs, make_rhs
from .simulate import simulate
from .system import OdeSystem
from .trajectory import Trajectory

__all__ = ["BACKENDS", "METHODS", "Event", "OdeSystem", "Rhs", "Settings", "Trajectory",
           "integrate", "make_rhs", "simulate"]
