"""The equations-of-motion collection: exact harmonics give the same forms as symengine,
removable singularities are removed, the budgets hold."""

import random

import pytest
import symengine as se

from dynsym.expr import budget, collection
from dynsym.expr.fourier import Fourier


def _entry(rng, angles, rates, constants, terms=12):
    total = se.Integer(0)
    for _ in range(terms):
        factor = rng.choice(constants) * rng.choice(rates) ** rng.randint(0, 2)
        for _ in range(rng.randint(0, 4)):
            a, b = rng.sample(angles, 2)
            arg = rng.choice((a, a - b, a + 2 * b, -a))
            factor *= rng.choice((se.sin, se.cos))(arg)
        total += rng.choice((1, -2, se.Rational(1, 2))) * factor
    return total


@pytest.mark.parametrize("seed", range(6))
def test_exact_harmonics_give_the_forms_symengine_gives(seed, monkeypatch):
    rng = random.Random(seed)
    angles = list(se.symbols("q1 q2 q3"))
    rates = list(se.symbols("u1 u2"))
    constants = list(se.symbols("m l k"))
    varying = frozenset(angles + rates)
    entries = [_entry(rng, angles, rates, constants) for _ in range(3)]
    fast, _ = collection.collected_entries(entries, varying)
    monkeypatch.setattr(Fourier, "exact", lambda self, items: None)
    slow, _ = collection.collected_entries(entries, varying)
    assert [str(e) for e in fast] == [str(e) for e in slow]
    for entry, result in zip(entries, fast):
        point = {s: rng.uniform(-3, 3) for s in varying | set(constants)}
        assert float(entry.subs(point)) == pytest.approx(float(result.subs(point)), abs=1e-9)


def test_an_argument_that_is_no_integer_combination_takes_symengines_path():
    q, u, c = se.symbols("q u c")
    fourier = Fourier()
    assert fourier.exact([(u, ((se.sin, q / 2),))]) is None
    assert fourier.exact([(u, ((se.sin, q + c * q),))]) is None
    assert collection.collected(u * se.sin(q + 1) ** 2 + u * se.cos(q + 1) ** 2, {q, u}) == u


def _divides_by_trig(expr) -> bool:
    """True when a factor of a term of ``expr`` expanded is a negative power of a sine or
    cosine, or a tangent, cotangent, secant or cosecant."""
    for term in se.Add.make_args(se.expand(expr)):
        for factor in (term.args if term.is_Mul else (term,)):
            base, exp = factor.as_base_exp() if factor.is_Pow else (factor, 1)
            if isinstance(base, (se.tan, se.cot, se.sec, se.csc)) or (
                    isinstance(base, (se.sin, se.cos)) and exp < 0):
                return True
    return False


_Q, _P, _U, _W, _K = se.symbols("q p u w k")
REMOVABLE = [
    _U * se.sin(_Q) * se.tan(_Q) - _U / se.cos(_Q),                       # -u cos(q)
    _W - _U / se.sin(_Q) + _U * se.cos(_Q) * se.cot(_Q),                  # w - u sin(q)
    _K * _U * (se.cos(_Q) ** 2 - 1) / se.sin(_Q) ** 2 + _U * se.csc(_Q) * se.sin(_Q),
    (_U * se.sin(_Q) ** 2 - _U) * se.cos(_P) / se.cos(_Q) + _W * se.sec(_P) * se.cos(_P) ** 2,
    _U * (se.sin(_Q) ** 3 - se.sin(_Q)) * se.sin(_P) / se.cos(_Q) ** 2
    + _W * se.cot(_P) * se.tan(_P),
]


@pytest.mark.parametrize("expr", REMOVABLE, ids=str)
def test_removable_singularities_are_removed(expr):
    """Terms dividing by sines and cosines whose sum is regular are printed without the
    division, and equal the entry at random signed states."""
    varying = {_Q, _P, _U, _W}
    result = collection.collected(expr, varying)
    assert _divides_by_trig(expr) and not _divides_by_trig(result), result
    rng = random.Random(5)
    for _ in range(4):
        point = {s: rng.choice((-1, 1)) * rng.uniform(0.2, 1.4) for s in varying | {_K}}
        assert float(result.subs(point)) == pytest.approx(float(expr.subs(point)), rel=1e-12)


def test_terms_over_a_common_denominator_that_does_not_cancel_are_combined():
    """sin(q)**2/cos(q) + cos(q) = 1/cos(q) (the Chaplygin sleigh's Kane forcing)."""
    expr = _U * se.sin(_Q) ** 2 / se.cos(_Q) + _U * se.cos(_Q)
    assert collection.collected(expr, {_Q, _U}) == _U / se.cos(_Q)


def test_a_singularity_that_is_not_removable_stays():
    expr = _U * se.tan(_Q) + _U / se.cos(_Q)
    result = collection.collected(expr, {_Q, _U})
    assert _divides_by_trig(result)
    point = {_Q: -0.7, _U: 1.3}
    assert float(result.subs(point)) == pytest.approx(float(expr.subs(point)))


def test_a_group_over_the_harmonic_budget_is_left_as_it_is(monkeypatch):
    """Panda's closed form spent minutes writing products of 9 to 13 sines and cosines as
    sums of harmonics (2**(k-1) each): over HARMONIC_TERMS a group keeps its products."""
    q1, q2, u = se.symbols("q1 q2 u")
    e = u ** 2 * (se.sin(q1) ** 2 * se.cos(q2) + se.cos(q1) ** 2 * se.cos(q2))
    assert collection.collected(e, {q1, q2, u}) == u ** 2 * se.cos(q2)
    monkeypatch.setattr(budget, "HARMONIC_TERMS", 3)
    kept = collection.collected(e, {q1, q2, u})
    assert se.expand(kept - e) == 0 and kept.has(se.sin(q1))


def test_a_chain_entry_is_a_harmonic_of_two_angles_times_products_of_the_others():
    """A 3-D chain's relative rotation gives cos(b1) cos(b2) cos(a1 - a2): the products of
    single angles (sin a1 sin a2 + cos a1 cos a2) cos b1 cos b2 read backwards by the
    addition formulas, not the sum of four harmonics of all four angles."""
    a1, a2, b1, b2, u, m = se.symbols("a1 a2 b1 b2 u m")
    entry = m * u ** 2 * se.expand(se.cos(a1 - a2) * se.cos(b1) * se.cos(b2)
                                   + 3 * se.sin(a1 - a2) * se.sin(b2))
    found = collection.collected(entry, {a1, a2, b1, b2, u})
    assert found == m * u ** 2 * (se.cos(a1 - a2) * se.cos(b1) * se.cos(b2)
                                  + 3 * se.sin(a1 - a2) * se.sin(b2))


def _products_of_many_angles(k: int):
    """A sum of products of the sines and cosines of k angles, the relative rotations of a
    3-D chain's kind: no sum of harmonics is shorter."""
    angles = se.symbols(f"q1:{k + 1}")
    u = se.Symbol("u")
    total = se.Integer(0)
    for flip in range(4):
        term = u
        for i, a in enumerate(angles):
            term *= se.sin(a) if (i + flip) % 3 == 0 else se.cos(a)
        total += (flip + 1) * term
    return total, frozenset(angles) | {u}


def test_the_sum_form_of_products_of_many_angles_is_not_computed(monkeypatch):
    """A 5-link 3-D chain in relative Euler angles took over 5 minutes to simplify (its
    sums of harmonics: 2**(k-1) a product of k angles, 49920 for one group of a 4-link
    chain's) and printed longer equations than derived; the sum form is now left out over
    SUM_FORM_RATIO harmonics a monomial."""
    expr, varying = _products_of_many_angles(10)
    harmonic = []
    original = Fourier.harmonics_of
    monkeypatch.setattr(Fourier, "harmonics_of",
                        lambda self, m: harmonic.append(m) or original(self, m))
    result = collection.collected(expr, varying)
    assert not harmonic                                   # no harmonic was computed
    point = {s: random.Random(3).uniform(-2, 2) for s in varying}
    assert float(result.subs(point)) == pytest.approx(float(expr.subs(point)), abs=1e-12)
    small, varying = _products_of_many_angles(2)          # cos(q1 - q2) and its like
    collection.collected(small, varying)
    assert harmonic


def test_a_collected_entry_longer_than_derived_is_left_as_derived():
    """A product of sums expands into a sum of all the products: kept as derived where
    the textbook form would be over LONGER times as long."""
    q = se.symbols("q1:7")
    u = se.Symbol("u")
    expr = u * (se.sin(q[0]) + se.cos(q[1]) + 2) * (se.sin(q[2]) + se.cos(q[3]) + 3) \
        * (se.sin(q[4]) + se.cos(q[5]) + 5)
    assert collection.collected(expr, frozenset(q) | {u}) == expr
    squares = u * (se.sin(q[0]) ** 2 + se.cos(q[0]) ** 2) * (se.sin(q[1]) + 2)
    assert collection.collected(squares, frozenset(q) | {u}) == u * (se.sin(q[1]) + 2)


def test_sines_and_cosines_of_time_are_angles_too():
    """A table turning at Omega*t: sin(Omega t)^2 + cos(Omega t)^2 printed as it is, and a
    product against the double angle uncancelled (the angles were the state's alone)."""
    w, t, u, q = se.symbols("Omega t u q")
    varying = {u, q}
    assert collection.collected(u * (se.sin(w * t) ** 2 + se.cos(w * t) ** 2), varying) == u
    assert collection.collected(u * (2 * se.sin(w * t) * se.cos(w * t) - se.sin(2 * w * t)),
                              varying) == 0
    mixed = u * se.sin(q + w * t) * se.cos(w * t)      # holds a state symbol: as before
    point = {w: 0.7, t: -1.3, u: 0.4, q: 2.1}
    assert float(collection.collected(mixed, varying).subs(point)) == pytest.approx(
        float(mixed.subs(point)))


def test_the_radicand_of_a_root_is_collected_too():
    """A spring's length between two pendulums' bobs, under its square root in the
    force: its squares of sines and cosines add up to 1 (it printed with all nine terms);
    the root's base inside another root's too."""
    q1, q2, d, l, k = se.symbols("q1 q2 d l k")
    s, c = se.sin, se.cos
    length2 = (d**2 * s(q1)**2 + d**2 * c(q1)**2 - 2*d*l*s(q1 - q2)*c(q1)
               + 2*d*l*s(q1)*c(q1 - q2) - 2*d*l*s(q1) + l**2*s(q1 - q2)**2
               + l**2*c(q1 - q2)**2 - 2*l**2*c(q1 - q2) + l**2)
    short = d**2 - 2*d*l*s(q1) + 2*d*l*s(q2) - 2*l**2*c(q1 - q2) + 2*l**2
    varying = {q1, q2}
    assert collection.collected(k * d * c(q1) / se.sqrt(length2), varying) == \
        k * d * c(q1) / se.sqrt(short)
    nested = se.sqrt(1 + se.sqrt(length2) * (s(q1)**2 + c(q1)**2))
    assert collection.collected(nested, varying) == se.sqrt(1 + se.sqrt(short))


def test_the_terms_of_a_springs_force_share_its_length_once():
    """A spring between a bob at (x, y, z) and an anchor turning at W: the force's terms
    over the spring's length were written each over its own root (it printed twice in
    each equation, and ran off the page of a free body's document)."""
    x, y, z, b, k, L0, W, t = se.symbols("x y z b k L0 W t")
    length = se.sqrt((x - b*se.cos(W*t))**2 + (y - b*se.sin(W*t))**2 + z**2)
    force = k * (L0 / length - 1) * (x - b*se.cos(W*t))
    found = collection.collected(force, {x, y, z})
    assert str(found).count("sqrt") == 1
    assert "L0*(x - b*cos(W*t))/sqrt(" in str(found)
    values = {x: 0.7, y: -1.1, z: 0.4, b: -0.6, k: 2.0, L0: 1.3, W: -0.8, t: 1.7}
    assert abs(float(found.subs(values)) - float(force.subs(values))) < 1e-12


def test_sines_and_cosines_of_a_constant_angle_are_angles_too():
    """A Foucault pendulum's latitude: sin(lat)^2 + cos(lat)^2 - 1 is 0 (its Kane terms
    printed a dozen of them)."""
    lat, a, u, l = se.symbols("lat a u l")
    varying = {a, u}
    expr = u * l * (se.sin(lat) ** 2 + se.cos(lat) ** 2 - 1) * se.sin(a) + u * se.cos(a)
    assert collection.collected(expr, varying) == u * se.cos(a)


def test_a_coefficient_that_is_a_square_stays_factored():
    """A disc rolling inside a cylinder: the coefficient m (R - r)^2 of theta'' came out of
    the expansion as m*(R**2 - 2*R*r + r**2); factored where shorter (small polynomials in
    the constants), and a sum with no factors stays as it is."""
    R, r, m, g, q, u = se.symbols("R r m g q u")
    entry = collection.collected(m * (R - r)**2 * u + g * m * (R - r) * se.sin(q), {q, u})
    assert se.expand(entry - m * (R - r)**2 * u - g * m * (R - r) * se.sin(q)) == 0
    assert "R**2" not in str(entry) and "(-R + r)**2" in str(entry)
    kept = collection.collected(m * (R**2 + r**2 + g) * u, {q, u})
    assert kept == m * (R**2 + r**2 + g) * u


def test_the_squares_of_a_numbers_sine_and_cosine_add_up_to_one():
    """A URDF's fixed rotation by 1/5 rad left -c*sin(1/5)^2 - c*cos(1/5)^2 in its
    equations (the collection takes sin(1/5) for a constant): the last pass writes one
    square in the other where shorter, the value the same."""
    c, x, q = se.symbols("c x q")
    a = se.Rational(1, 5)
    expr = x * (-c * se.sin(a)**2 - c * se.cos(a)**2 + se.sin(a)) * se.cos(q) \
        + c * se.cos(a)**2 * se.sin(q)
    written = collection.unit_circle(expr)
    assert written == x * (-c + se.sin(a)) * se.cos(q) + c * se.cos(a)**2 * se.sin(q)
    rng = random.Random(5)
    for _ in range(3):
        point = {s: rng.uniform(-2, 2) for s in (c, x, q)}
        assert abs(float((written - expr).subs(point))) < 1e-12
    assert "sin(1/5)**2" not in str(collection.collected(expr, {q}))      # the last pass


def test_a_matrix_writes_an_angle_at_one_multiple():
    """A conical pendulum's equations printed -l^2*m*sin(2*theta)*psi'*theta' next to
    l*m*(...)*sin(theta) in the next one: one matrix's sines of 2*theta are written in
    theta where its entries hold theta's sine or cosine; alone they stay."""
    q, p, u, v = se.symbols("q p u v")
    entries, kept = collection.collected_entries(
        [-se.sin(2 * q) * u * v, (se.cos(q) * v**2 - 1) * se.sin(q)], {q, p, u, v})
    assert kept == () and entries[0] == -2 * se.sin(q) * se.cos(q) * u * v
    assert collection.collected_entries([se.sin(2 * q) * u, se.sin(p)], {q, p, u})[0][0] == \
        se.sin(2 * q) * u


def test_textbook_renames_in_symengine_as_the_frozen_collection_does():
    import sympy as sp
    from dynsym.model.symbols import coordinate, derivative, freeze, t
    r, a = coordinate("r", "positive"), coordinate("a")
    m, W = sp.Symbol("m", positive=True), sp.Symbol("W")
    expr = (m * r * (sp.sin(a) * sp.cos(W * t) - sp.cos(a) * sp.sin(W * t))
            * derivative(a, 1)**2 + m * derivative(r, 2) * (sp.sin(a)**2 + sp.cos(a)**2)
            + m * t * derivative(a, 2))
    frozen, back = freeze(expr)
    assert collection.textbook(expr) == collection.collected_frozen(frozen, back).xreplace(back)
    assert collection.textbook(expr).free_symbols == expr.free_symbols   # m, W positive as given
