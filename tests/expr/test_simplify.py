"""The general simplifier of find results (tidy)."""

import random

import pytest
import sympy as sp

from dynsym.expr import simplify
from dynsym.model.symbols import coordinate, derivative, freeze
from dynsym.output.printing import text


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


def test_a_decimal_times_a_root_goes_under_it():
    """A bead on a turning parabola's eigenvalues printed 0.1*sqrt(100*Omega^2 - 1962*a)
    (g = 9.81 at the instant): the number, a decimal, goes under the root where every
    number there stays a decimal, sqrt(Omega^2 - 19.62*a); a fraction stays outside, so
    the damping regimes keep sqrt(4*k*m - c^2)/(2*m) (made monic, they read worse)."""
    W, a = sp.symbols("Omega a")
    c, k, m = sp.symbols("c k m", positive=True)
    assert simplify.tidy(sp.sqrt(100*W**2 - 1962*a)/10) == sp.sqrt(W**2 - sp.Rational(981, 50)*a)
    assert simplify.tidy(-sp.sqrt(100*W**2 - 1962*a)/10) == -sp.sqrt(W**2 - sp.Rational(981, 50)*a)
    damped = sp.sqrt(4*k*m - c**2)/(2*m)
    assert simplify.tidy(damped) == damped
    assert simplify.tidy(sp.sqrt(3*W**2 - a)/10) == sp.sqrt(3*W**2 - a)/10   # 0.03, 0.01: longer


def test_no_fraction_is_left_inside_a_denominator():
    """A cart-pendulum's state matrix printed 9.81/(l*(-m/(M + m) + 4/3)), which has one
    operation less than 3*g*(M + m)/(l*(4*M + m)): a fraction in a denominator counts."""
    g, l, m, M = sp.symbols("g l m M", positive=True)
    nested = g/(l*(sp.Rational(4, 3) - m/(M + m)))
    assert simplify.tidy(nested) == 3*g*(M + m)/(l*(4*M + m))
    assert sp.simplify(simplify.tidy(nested) - nested) == 0


def _equal_at_signed_points(a, b, symbols, samples=5):
    rng = random.Random(7)
    for _ in range(samples):
        point = {s: rng.uniform(-2, 2) for s in symbols}
        assert abs(complex((a - b).xreplace(point).evalf())) < 1e-9


def test_the_collected_form_is_a_candidate():
    """A pendulum on a cart's angular momentum term (seed Example 4.6):
    ``(2 b' th' l^2 m cos th + b'' l^2 m sin th) cos th``. The expanded forms, trig-simplified,
    are ``l^2 m (b' th' cos 2th + b' th' + b'' sin 2th / 2)`` (14 operations); the
    collection's, by rates, keeps the product of the angle's functions (12)."""
    th, b = coordinate("theta"), coordinate("beta")
    l, m = sp.symbols("l m")
    given = (2*derivative(b, 1)*derivative(th, 1)*l**2*m*sp.cos(th)
             + derivative(b, 2)*l**2*m*sp.sin(th))*sp.cos(th)
    tidied = simplify.tidy(given)
    assert sp.count_ops(freeze(tidied)[0]) <= 12
    frozen, back = freeze(given - tidied)
    _equal_at_signed_points(frozen, 0, frozen.free_symbols)


def test_simplify_is_tried_only_where_the_rules_for_mechanics_fall_short():
    """``sympy.simplify`` (most of a find's time) is skipped for polynomials in sines,
    cosines and symbols, and still used for roots, inverse functions and denominators:
    the crank's velocity at a fixed angle is 0 only through it."""
    x, m = sp.symbols("x m")
    assert simplify._polynomial(m*sp.sin(x)**2/2 + sp.cos(x))
    assert not simplify._polynomial(sp.sqrt(x)) and not simplify._polynomial(1/(1 + x))
    assert not simplify._polynomial(sp.cos(x)/m)
    assert not simplify._polynomial(sp.atan(x))
    phi = sp.Symbol("phi")
    crank = (-6*phi*sp.cos(-sp.atan(sp.Rational(4, 3)) + sp.asin(sp.Rational(2, 5)))
             + 8*phi*sp.sin(-sp.atan(sp.Rational(4, 3)) + sp.asin(sp.Rational(2, 5))))
    assert sp.count_ops(simplify.tidy(crank)) <= sp.count_ops(sp.simplify(crank))


def test_a_polynomial_in_sines_and_cosines_is_factored_after_collection():
    """A particle on a turning platform (seed Example 1.9): the radial acceleration
    ``-rho (phi' + theta') (phi' + (sin^2 phi + cos^2 phi) theta')`` is ``-rho (phi' + theta')^2``
    once ``sin^2 + cos^2`` is gone, which only the collected form's factoring sees."""
    phi, theta = coordinate("phi"), coordinate("theta")
    rho = sp.Symbol("rho")
    p1, t1 = derivative(phi, 1), derivative(theta, 1)
    given = (-p1*rho*(p1 + t1) - t1*rho*(p1 + t1)*sp.sin(phi)**2
             - t1*rho*(p1 + t1)*sp.cos(phi)**2)
    assert simplify.tidy(given) == -rho*(p1 + t1)**2


def test_an_angle_is_written_in_one_function_where_its_square_can_be():
    """The rod striking the ground printed 3*v*(e + 1)*cos(a)/(l*(3*sin(a)^2 - 4)) (one
    operation less) next to its impulse's 3*cos(a)^2 + 1: the square is written in the
    function the expression holds already."""
    a, v, e, l = sp.symbols("a v e l")
    value = 3*v*(e + 1)*sp.cos(a)/(l*(3*sp.sin(a)**2 - 4))
    tidied = simplify.tidy(value)
    assert tidied == -3*v*(e + 1)*sp.cos(a)/(l*(3*sp.cos(a)**2 + 1))
    rng = random.Random(3)
    for _ in range(5):
        point = {s: rng.uniform(-2, 2) for s in (a, v, e, l)}
        assert abs(float((tidied - value).subs(point))) < 1e-12
    assert simplify.tidy(sp.sin(a)**2 + v) == sp.sin(a)**2 + v     # no cosine: stays


def test_is_zero_decides_in_double_precision_and_leaves_doubt_to_evalf():
    """An identity expansion does not prove (sin^2 + cos^2 = 1, inside a product that a
    solve's residual holds) vanishes; a small real difference does not; a value within
    the doubtful band (1e-10 against terms of size 1) is decided by evalf, to 1e-9."""
    x, y = sp.symbols("x y")
    identity = (sp.sin(x)**2 + sp.cos(x)**2 - 1) * (x + y)**3 + sp.sin(2*x) - 2*sp.sin(x)*sp.cos(x)
    assert simplify.is_zero(identity)
    assert not simplify.is_zero(identity + sp.Rational(1, 1000)*x)
    assert simplify.is_zero(identity + sp.Float(1e-10)*x)
    assert not simplify.is_zero(identity + sp.Float(1e-8)*x)


def test_a_square_of_one_function_is_written_in_the_other_where_the_signs_agree():
    """The rod striking the ground's energy change printed m*v^2*(1 - e^2)/(2*(3*sin(a)^2
    - 4)), no cosine of a next to it: 3 sin^2 - 4 is -(3 cos^2 + 1), its impulse's
    denominator, of one sign; 2 - 3 sin^2 (both ways of mixed signs) stays."""
    a, v, e, m = sp.symbols("a v e m")
    value = m*v**2*(1 - e**2)/(2*(3*sp.sin(a)**2 - 4))
    tidied = simplify.tidy(value)
    assert text(tidied) == "-m*v^2*(1 - e^2)/(2*(3*cos(a)^2 + 1))"
    rng = random.Random(4)
    for _ in range(5):
        point = {s: rng.uniform(-2, 2) for s in (a, v, e, m)}
        assert abs(float((tidied - value).subs(point))) < 1e-12
    assert text(simplify.tidy(m/(2 - 3*sp.sin(a)**2))) == "m/(2 - 3*sin(a)^2)"


def test_a_difference_of_squares_is_joined():
    """Two carts' energy lost printed -m1*m2*(e - 1)*(e + 1)*(u1 - u2)^2/(2*(m1 + m2)),
    sympy's factored form: (e - 1)(e + 1) is e^2 - 1 (the signs make it 1 - e^2)."""
    e, m1, m2, u1, u2 = sp.symbols("e m1 m2 u1 u2")
    value = sp.expand(m1*m2*(1 - e**2)*(u1 - u2)**2)/(2*(m1 + m2))
    tidied = simplify.tidy(value)
    assert text(tidied) == "-m1*m2*(e^2 - 1)*(u1 - u2)^2/(2*(m1 + m2))"
    assert sp.expand(tidied - value) == 0


def test_a_large_polynomial_is_collected_and_not_factored(monkeypatch):
    """The kinetic energy of an n-link pendulum, expanded, a polynomial in sines, cosines
    and rates far over FULL_SIMPLIFY_OPS, is collected (``cos(q1 - q2)``, sums of
    masses) as a small one is, with sympy's ``factor`` (whose time grows steeply with the terms) only ever
    given a polynomial of at most FACTOR_TERMS terms; where it went to ``trigsimp`` of its
    expansion the 20-link pendulum's took minutes."""
    n = 5
    q = [coordinate(f"q{i}") for i in range(1, n + 1)]
    m = sp.symbols(f"m1:{n + 1}")
    l = sp.symbols(f"l1:{n + 1}")
    x = y = 0
    energy = 0
    for i in range(n):
        x += l[i]*sp.cos(q[i])
        y += l[i]*sp.sin(q[i])
        energy += m[i]*(sp.diff(x, sp.Symbol("t"))**2 + sp.diff(y, sp.Symbol("t"))**2)/2
    energy = sp.expand(energy)
    assert sp.count_ops(freeze(energy)[0]) > simplify.FULL_SIMPLIFY_OPS
    factored = []
    factor = sp.factor
    monkeypatch.setattr(simplify.sp, "factor", lambda e: factored.append(e) or factor(e))
    monkeypatch.setattr(simplify.sp, "trigsimp", lambda e: pytest.fail("trigsimp called"))
    tidied = simplify.tidy(energy)
    assert all(len(sp.Add.make_args(sp.expand(e))) <= simplify.FACTOR_TERMS
               for e in factored)
    assert tidied.has(sp.cos(q[0] - q[1])) and not tidied.has(sp.sin(q[0]))
    frozen, _ = freeze(energy - tidied)
    _equal_at_signed_points(frozen, 0, frozen.free_symbols)


def test_a_find_writes_an_angle_at_one_multiple_however_long():
    """Ex 4.8's eom(theta) printed ... + g*m*sin(theta) - l*(K - m*omega^2/3)*sin(2*theta),
    shorter by 7 operations than with sin(theta)*cos(theta), where its row_i, the same
    value, printed sin(theta)*cos(theta)."""
    th = coordinate("theta")
    a, g, m, l, K, w = sp.symbols("a g m l K omega")
    value = l**2 * m * derivative(th, 2) / 3 - l * (
        a * m * w**2 * sp.cos(th) + g * m * sp.sin(th) - l * (K - m * w**2 / 3) * sp.sin(2 * th)) / 2
    tidied = simplify.tidy(value)
    assert not tidied.has(sp.sin(2 * th)) and tidied.has(sp.sin(th) * sp.cos(th))
    assert sp.expand(sp.expand_trig(tidied - value)) == 0


def test_a_polynomial_whose_expansion_is_large_is_not_taken_expanded(monkeypatch):
    """``(a1 + ... + a15)^3 * sin(x)``, 680 terms expanded: the candidates are the form as
    written and the collection's, not sympy's expansion (the 20-link pendulum's angular
    momentum expanded to 51000 operations and took 9 of its find's 16 CPU s)."""
    a = sp.symbols("a1:16")
    x = sp.Symbol("x")
    given = sum(a)**3 * sp.sin(x)
    assert simplify._expanded_terms(given) > simplify.EXPANDED_FORM_TERMS
    expand = sp.expand

    def counted(expr, *args, **kwargs):
        found = expand(expr, *args, **kwargs)
        assert len(sp.Add.make_args(found)) <= simplify.EXPANDED_FORM_TERMS
        return found
    monkeypatch.setattr(simplify.sp, "expand", counted)
    assert simplify.tidy(given) == given


def test_a_polynomial_of_many_nodes_is_not_given_to_factor_terms(monkeypatch):
    """``sum(c_i sin(x_i) cos(x_(i+1)))`` over 1100 angles, over 6000 nodes: its forms
    (here the collection's kept as given) are candidates, but sympy's ``factor_terms``
    (0.9 CPU s a form on the 20-link pendulum's angular momentum, for 8 operations fewer)
    is given none of them, a smaller sum still is."""
    def nodes(expr):
        return sum(1 for _ in sp.preorder_traversal(expr))

    def candidates(count):
        c, x = sp.symbols(f"c1:{count + 1}"), sp.symbols(f"x1:{count + 2}")
        given = sp.Add(*(ci * sp.sin(x[i]) * sp.cos(x[i + 1]) for i, ci in enumerate(c)))
        given_to = []
        monkeypatch.setattr(simplify.sp, "factor_terms", lambda e: given_to.append(e) or e)
        monkeypatch.setattr(simplify, "collected_frozen", lambda form, state: form)
        forms = list(simplify._candidates(given, {}))
        assert all(form == given for form in forms)
        return nodes(given), given_to
    size, given_to = candidates(1100)
    assert size > 6000 and given_to == []
    size, given_to = candidates(20)
    assert size < 6000 and given_to


def test_a_polynomial_linear_in_a_name_of_one_term_is_not_given_to_factor(monkeypatch):
    """The acceleration of the 8-link pendulum's end, 16 terms in 32 names, each
    ``q_i''`` in one term: irreducible but for its common factors, which the candidates
    already take out; sympy's ``factor`` of each component took 4 CPU s. The result is
    the collected form, equal to the given one."""
    n = 8
    q = [coordinate(f"q{i}") for i in range(1, n + 1)]
    given = sum(-sp.sin(qi) * derivative(qi, 2) - sp.cos(qi) * derivative(qi, 1)**2
                for qi in q)
    monkeypatch.setattr(simplify.sp, "factor", lambda e: pytest.fail("factor called"))
    tidied = simplify.tidy(given)
    frozen, _ = freeze(tidied - given)
    assert sp.expand(frozen) == 0


def test_roots_of_large_polynomials_are_tidied_through_their_bases(monkeypatch):
    """The speed of the 8-link pendulum's end, the root of 64 terms expanded, and its
    tangential acceleration, ``a . v/|v|`` by components: each root's base and the
    polynomial in the roots go through the polynomial's rules, never sympy's ``simplify``
    or ``trigsimp`` (which took 23 CPU s for the speed at 8 links, over 90 at 20, and over
    100 for the acceleration), and they are equal to the given ones."""
    n = 8
    q = [coordinate(f"q{i}") for i in range(1, n + 1)]
    vx = sum(-sp.sin(qi) * derivative(qi, 1) for qi in q)
    vy = sum(sp.cos(qi) * derivative(qi, 1) for qi in q)
    ax, ay = (sp.diff(v, sp.Symbol("t")) for v in (vx, vy))
    speed = sp.sqrt(vx**2 + vy**2)
    along = ax * (vx / speed) + ay * (vy / speed)
    assert simplify._expanded_terms(freeze(vx**2 + vy**2)[0]) > simplify.ROOT_BASE_TERMS
    for name in ("simplify", "trigsimp"):
        monkeypatch.setattr(simplify.sp, name, lambda e, name=name: pytest.fail(name))
    tidied = simplify.tidy(speed)
    assert tidied.is_Pow and tidied.exp == sp.S.Half
    for given, found in ((speed, tidied), (along, simplify.tidy(along))):
        frozen, _ = freeze(found - given)
        _equal_at_signed_points(frozen, 0, frozen.free_symbols)


def test_a_group_of_values_is_written_at_its_single_angles():
    """A block on a wedge's solve: its acceleration printed in sin(2 alpha), cos(2 alpha)
    between two values in sin(alpha), cos(alpha). Written at alpha too, equal at signed
    points; a group at no single angle is left in its multiples; a coordinate's angle
    (frozen) works the same."""
    M, m, mu, g, a = sp.symbols("M m mu g alpha", real=True)
    accel = g*m*(mu*sp.cos(2*a) + mu - sp.sin(2*a))/(2*M - m*mu*sp.sin(2*a) - m*sp.cos(2*a) + m)
    normal = g*M*m*sp.cos(a)/(M - m*mu*sp.sin(a)*sp.cos(a) - m*sp.cos(a)**2 + m)
    kept, written = simplify.single_angle_forms([normal, accel])
    assert kept == normal
    assert not written.has(sp.sin(2*a), sp.cos(2*a))
    assert text(written) == "g*m*(mu*cos(alpha) - sin(alpha))*cos(alpha)/(M - m*mu*sin(alpha)*" \
        "cos(alpha) - m*cos(alpha)^2 + m)"
    _equal_at_signed_points(written, accel, {M, m, mu, g, a})
    assert simplify.single_angle_forms([accel, g]) == (accel, g)
    th = coordinate("theta")
    (double, single) = simplify.single_angle_forms([sp.sin(2*th)*g, sp.cos(th)])
    assert double == 2*g*sp.sin(th)*sp.cos(th) and single == sp.cos(th)


def test_a_large_sum_over_powers_of_a_cosine_is_collected_not_trig_simplified(monkeypatch):
    """An engine's crank torque for a constant speed: over 400 operations of sines and
    cosines of two angles over powers of cos(beta) took 10 CPU s of trigsimp (and 22 s the
    solve) to print 550 operations; the collection writes it over the common denominator,
    without trigsimp or simplify, shorter and equal."""
    th, be = coordinate("theta"), coordinate("beta")
    w = derivative(th, 1)
    r, L, m, a, F = sp.symbols("r L m a F")
    lean = r * sp.cos(th) * w / (L * sp.cos(be))
    given = sum(c * sp.sin(be)**i * sp.cos(th + j * be) * lean**k / sp.cos(be)**j
                for i, (c, j, k) in enumerate([(m * r, 1, 2), (a * m, 2, 1), (F, 1, 0),
                                               (m * L, 3, 2), (r * F, 2, 1), (a * r, 1, 3),
                                               (m * a * r, 4, 2), (L * F, 3, 1)]))
    given = sp.expand(sp.expand_trig(given) * (sp.sin(be)**2 + sp.cos(be)**2))
    frozen, _ = freeze(given)
    assert sp.count_ops(frozen) > simplify.FULL_SIMPLIFY_OPS
    for name in ("simplify", "trigsimp"):
        monkeypatch.setattr(simplify.sp, name, lambda e, name=name: pytest.fail(name))
    found = simplify.tidy(given)
    assert sp.count_ops(found) < sp.count_ops(given)
    difference, _ = freeze(found - given)
    _equal_at_signed_points(difference, 0, difference.free_symbols)
