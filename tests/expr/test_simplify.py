"""The general simplifier of find results (tidy)."""

import sympy as sp

from dynsym.expr import simplify


def test_a_perfect_square_is_factored_as_in_the_textbook():
    """The weather vane's force ``2 m r (w1 + w2)^2`` (seed Example 2.6), and an impact's
    lost energy ``m1 m2 (e^2 - 1)(v1 - v2)^2 / (2 (m1 + m2))``: simplify leaves both
    expanded; the factored form is one of the candidates and the shortest."""
    m, r, w1, w2, e, v1, v2, m1, m2 = sp.symbols("m r w1 w2 e v1 v2 m1 m2")
    force = simplify.tidy(-2*m*r*(w1**2 + 2*w1*w2 + w2**2))
    assert force == -2*m*r*(w1 + w2)**2
    lost = simplify.tidy(m1*m2*(e**2*v1**2 - 2*e**2*v1*v2 + e**2*v2**2 - v1**2 + 2*v1*v2 - v2**2)
                / (2*(m1 + m2)))
    assert sp.count_ops(lost) < 15 and sp.expand(lost - m1*m2*(e**2 - 1)*(v1 - v2)**2
                                                 / (2*(m1 + m2))) == 0
