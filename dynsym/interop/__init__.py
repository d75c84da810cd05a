"""sympy.physics.mechanics interop, both ways: :func:`to_sympy` gives a dynsym model as a
sympy ``System``; :func:`from_sympy` builds a dynsym model from a ``System`` (or a
``KanesMethod``), so that every dynsym command works on it.

dynsym's time is sympy's ``dynamicsymbols._t`` and a coordinate ``q`` is
``dynamicsymbols('q')`` (one declared with a sign, ``coordinates r > 0``, is
``dynamicsymbols('r', positive=True)``): expressions pass between the two unchanged.
"""

from .from_sympy import from_sympy
from .to_sympy import to_sympy

__all__ = ["from_sympy", "to_sympy"]
