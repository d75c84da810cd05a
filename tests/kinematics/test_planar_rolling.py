"""``rolls`` in planar problems: the component of the contact velocity along an axis of the
ground that is the plane's normal is zero for every state and is no constraint (it used to
be refused as dependent); a tangent component that vanishes while the ground's z component
does not means z is not the normal, and is refused with the constraints to write instead."""

from __future__ import annotations

import pytest
import sympy as sp

import dynsym
from dynsym.errors import ModelError
from dynsym.model.symbols import t

# A disc rolling down an incline in the x-y plane, y up: the incline's frame S has the
# ground's normal along S.y, so S.y of the contact velocity vanishes identically.
INCLINE = """
constants m > 0, r > 0, g, alpha, I
coordinates x, phi
frame N
frame S = rotate(N, z, -alpha)
frame D = rotate(S, z, -phi)
point O
point G = O + x*S.x + r*S.y
point C = G - r*S.y
body disc: frame D, center G, mass m, inertia 0, 0, I
gravity -g*N.y
rolls D on S at C
eom kane
"""


def test_a_disc_rolling_in_the_x_y_plane_gets_one_constraint_and_the_textbook_equations():
    model = dynsym.parse(INCLINE)
    assert len(model.constraints) == 1
    eom = dynsym.derive(model).eom.simplified()
    x, phi = (c.function for c in model.coordinates)
    unknowns = [x.diff(t, 2), phi.diff(t, 2)]
    found = sp.solve(eom.mass_matrix * sp.Matrix(unknowns) - eom.forcing, unknowns)
    m, r, g, alpha, inertia = (model.constant(n).symbol for n in ("m", "r", "g", "alpha", "I"))
    assert sp.simplify(found[unknowns[0]] - m * g * sp.sin(alpha) / (m + inertia / r**2)) == 0
    assert sp.simplify(found[unknowns[0]] - r * found[unknowns[1]]) == 0
    # the projected mass matrix holds no unreduced sin(phi)**2 + cos(phi)**2
    assert not any(entry.has(sp.sin, sp.cos) for entry in eom.mass_matrix)


def test_a_vanishing_tangent_component_with_a_moving_normal_one_is_refused():
    # a ball-like disc in 3-D whose ground normal is N.y: rolls takes N.z as the normal
    text = """
constants r > 0
coordinates x, z, phi
frame N
frame D = rotate(N, z, phi)
point O
point G = O + x*N.x + z*N.z + r*N.y
point C = G - r*N.y
body disc: frame D, center G, mass 1, inertia 1, 1, 1
rolls D on N at C
"""
    with pytest.raises(ModelError) as caught:
        dynsym.parse(text)
    message = str(caught.value)
    assert "along N.y is zero for every state" in message
    assert "constraint dot(vel(C, N, D), N.x) = 0" in message
