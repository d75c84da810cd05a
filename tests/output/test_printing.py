"""Printers: plain text with primes, LaTeX with dots."""

from __future__ import annotations

import re

import pytest
import sympy as sp

from dynsym.model.symbols import constant, coordinate, derivative, t
from dynsym.output import latex as latex_out
from dynsym.output import result_latex
from dynsym.output.printing import latex, text

th, x = coordinate("theta"), coordinate("x")
D = lambda f, n=1: derivative(f, n)  # noqa: E731
l = constant("l")


@pytest.mark.parametrize("expr, expected", [
    (th, "theta"),
    (D(th), "theta'"),
    (D(th, 2), "theta''"),
    (D(th, 3), "theta'''"),
    (sp.cos(th) * D(th) ** 2, "cos(theta)*theta'^2"),
    (l * D(x, 2) - x ** 3, "l*x'' - x^3"),
    (sp.sqrt(D(th) ** 2), "sqrt(theta'^2)"),            # printing does not simplify
    (sp.Integer(3) / 4, "3/4"),       # a decimal only when it is shorter
    (sp.Rational(161, 5), "32.2"),
    (sp.Rational(727, 5000000), "0.0001454"),
    (sp.Integer(1) / 3, "1/3"),
    # a decimal over a denominator (it printed 9.81*1/(l*(x + 1)))
    (sp.Rational(981, 100) / (l * (x + 1)), "9.81/(l*(x + 1))"),
    (-sp.Rational(981, 100) / l ** 2, "-9.81/l^2"),
    (sp.Function("f")(l), "f(l)"),                       # not a function of time
    (sp.Derivative(sp.Function("g")(l), l), "Derivative(g(l), l)"),
    # the imaginary unit as Python writes it (a problem may name an inertia I)
    (sp.I, "1j"), (-sp.Float(2.5) * sp.I, "-2.5j"), (sp.Rational(3, 10) * sp.I, "0.3j"),
    (1 - 2 * sp.I, "1 - 2j"), (sp.I * sp.sqrt(l) / 2, "1j*sqrt(l)/2"),
])
def test_text(expr, expected):
    assert text(expr) == expected


@pytest.mark.parametrize("expr, expected", [
    (th, r"\theta"),
    (D(th), r"\dot{\theta}"),
    (D(th, 2), r"\ddot{\theta}"),
    (D(th, 3), r"\dddot{\theta}"),
    (D(th, 4), r"\ddddot{\theta}"),
    (D(th, 5), r"\theta^{(5)}"),
    (sp.Rational(981, 100) / (l * x), r"\frac{9.81}{l x}"),
    (D(x) ** 2, r"\dot{x}^{2}"),
    (th ** 2, r"\theta^{2}"),
    (coordinate("q_A"), r"q_{A}"),
    # a coordinate named by a word: primes (a dot over a word reads as an accent)
    (D(coordinate("shoulder")), r"\mathrm{shoulder}'"),
    (D(coordinate("elbow_1"), 2) ** 2, r"\mathrm{elbow}_{1}''^{2}"),
])
def test_latex_dot_notation(expr, expected):
    assert latex(expr) == expected


def test_latex_of_a_product_with_rates():
    assert latex(sp.cos(th) * D(th, 2)) == r"\cos{\left(\theta \right)} \ddot{\theta}"
    assert r"\sin^{2}{\left(\theta \right)}" in latex(sp.sin(th) ** 2)


def test_latex_vector_omits_zero_terms_and_unit_coefficients():
    a = sp.Symbol("a")
    assert latex_out.vector((1, 0, -a), "A") == \
        r"\hat{\mathbf{x}}_{A} - a\,\hat{\mathbf{z}}_{A}"
    assert latex_out.vector((0, 0, 0), "N") == r"\vec{0}"
    assert latex_out.vector((-1, a + 1, 0), "N") == \
        r"-\hat{\mathbf{x}}_{N} + \left(a + 1\right)\,\hat{\mathbf{y}}_{N}"
    assert latex_out.vector((0, D(th), 0), "B") == r"\dot{\theta}\,\hat{\mathbf{y}}_{B}"


def test_latex_unit_and_query():
    assert latex_out.unit("z", "N") == r"\hat{\mathbf{z}}_{N}"
    assert latex_out.unit("x", "theta") == r"\hat{\mathbf{x}}_{\theta}"
    assert result_latex.query("vel(P, N)") == r"\operatorname{vel}\left(P, N\right)"
    assert result_latex.query("1 + 1") == "1 + 1"                   # as written
    assert result_latex.query("theta'' + N.x") == r"\ddot{\theta} + \hat{\mathbf{x}}_{N}"
    assert result_latex.query("solve(x = 1)") == r"\mathrm{solve(x = 1)}"   # not an expression


def test_steps_and_impulses_print_with_the_dsl_names():
    """Text output reads back: sympy's Heaviside and DiracDelta are the DSL's unit_step
    and unit_impulse."""
    assert text(sp.Heaviside(t - 2) + 3 * sp.DiracDelta(t)) == \
        "3*unit_impulse(t) + unit_step(t - 2)"


def test_matrices_print_on_one_line_as_nested_lists():
    assert text(sp.Matrix([[1, 2], [3, 4]])) == "[[1, 2], [3, 4]]"
    assert text(sp.ImmutableMatrix([[t], [2]])) == "[[t], [2]]"


def test_a_named_find_with_a_long_query_is_labelled_by_its_name():
    from dynsym.queries.results import FindResult
    long = "rayleigh(" + "a + " * 20 + "a, b, q)"
    rows = result_latex.find_rows(FindResult(1, long, name="w", value=sp.Integer(2)))
    assert rows == ["w &= 2"]
    short = result_latex.find_rows(FindResult(1, "mag(v)", name="w", value=sp.Integer(2)))
    assert short == [r"w = \operatorname{mag}\left(v\right) &= 2"]


def test_a_piecewise_value_prints_in_the_dsl_syntax_and_reads_back():
    import dynsym
    from dynsym.dsl.parser import parse_expression
    from dynsym.expr.evaluate import Evaluator
    from dynsym.queries.functions import FUNCTIONS
    k = constant("k")
    value = sp.Piecewise((D(th), k**2 < 4), (th**2, sp.Eq(k, 2) & (l > 1)),
                         (-th, sp.Ne(k, 3) | (k >= 5)), (1, True))
    written = text(value)
    assert written == ("cases(theta' if k^2 < 4, theta^2 if k == 2 and l > 1, "
                       "-theta if k >= 5 or k != 3, 1 otherwise)")
    model = dynsym.parse("constants k, l\ncoordinates theta")
    assert Evaluator(model, functions=FUNCTIONS).scalar(parse_expression(written)) == value


def test_conditions_print_negations_pushed_inwards():
    k = constant("k")
    assert text(sp.Not(sp.And(k < 1, l < 1))) == "k >= 1 or l >= 1"
    assert text(sp.And(k < 1, sp.Or(l > 2, k > 3))) == "k < 1 and (k > 3 or l > 2)"


def _random_sums(seed: int, count: int) -> list:
    """Sums of the kinds equations of motion hold: rational, irrational, float and complex
    coefficients, rates, sines of differences, powers, a number plus one term."""
    import random

    rng = random.Random(seed)
    q = [coordinate(f"q{i}") for i in range(3)]
    m, g = sp.symbols("m g", positive=True)
    atoms = [sp.sin(q[0]), sp.cos(q[1] - q[2]), D(q[0]), D(q[2]) ** 2, m, l, g, sp.sqrt(3),
             sp.pi, sp.Float(0.25), sp.I, sp.exp(q[2]), sp.sin(2 * q[1] + sp.pi / 3)]
    sums = []
    for _ in range(count):
        terms = [sp.Rational(rng.randint(-20, 20), rng.choice((1, 2, 3, 7, 1000)))
                 * sp.Mul(*rng.sample(atoms, rng.randint(0, 3))) ** rng.choice((1, 2, -1))
                 for _ in range(rng.randint(1, 6))]
        sums.append(sp.Add(*terms) * rng.choice((1, m, 1 / (m + l)))
                    + rng.choice((0, 1, sp.pi, g * sp.Add(*terms[:2]))))
    return sums


def test_sums_print_in_sympys_order():
    """The printers order a sum's terms as sympy's ``as_ordered_terms`` does (computed
    without evaluating each coefficient; the text and LaTeX printers then put the first
    positive term first) and remember subexpressions: the JSON's text is sympy's, but for
    the imaginary unit, ``1j`` where sympy writes ``I``."""
    from sympy.printing.printer import Printer

    from dynsym.output.printing import DotLatexPrinter, SympyText, TextPrinter, \
        positive_first, sympy_text

    def sympys_positive_first(self, expr, order=None):
        return positive_first(Printer._as_ordered_terms(self, expr, order))

    class SympyOrderText(TextPrinter):
        _as_ordered_terms = sympys_positive_first

    class SympyOrderLatex(DotLatexPrinter):
        _as_ordered_terms = sympys_positive_first

    shared = SympyText()
    for expr in _random_sums(5, 80):
        written = sympy_text(expr, shared)            # 1j, 2j where sympy writes I, 2*I
        written = re.sub(r"(\d)j\b", r"\1*I", re.sub(r"(?<![\w.])1j\b", "I", written))
        assert written == _sympy_str(expr)
        assert text(expr) == SympyOrderText().doprint(expr)
        assert latex(expr) == SympyOrderLatex().doprint(expr)


def _sympy_str(expr) -> str:
    """sympy's ``str`` of ``expr`` with its decimals as the printers write them: to ten
    digits, without trailing zeros (sympy's keeps them on a decimal alone)."""
    from dynsym.expr.decimals import printed_float
    rounded = expr.xreplace({f: printed_float(f) for f in expr.atoms(sp.Float)})
    return sp.StrPrinter({"full_prec": False}).doprint(rounded)


def test_a_float_alone_and_within_prints_alike():
    from dynsym.output.printing import SympyText, sympy_text

    printer, half = SympyText(), sp.Float("0.50")
    assert [sympy_text(e, printer) for e in (half * l, half, half * l)] == \
        ["0.5*l", "0.5", "0.5*l"]


def test_the_root_of_a_given_decimal_prints_as_one_root():
    """A pendulum's frequency with g = 9.81 is sqrt(981/100)/sqrt(l) = 3*sqrt(109)/(10*sqrt(l)):
    it printed 0.3*sqrt(109)/sqrt(l); it prints the root of the decimal, and reads back to
    the same value. A root whose coefficient is no decimal stays (sqrt(2)/2, 3*sqrt(805)/5)."""
    l = sp.Symbol("l", positive=True)
    frequency = sp.sqrt(sp.Rational(981, 100) / l)
    shown = text(frequency)
    assert shown == "sqrt(9.81)/sqrt(l)"
    assert text(-sp.Symbol("m") * frequency) == "-sqrt(9.81)*m/sqrt(l)"
    back = sp.sympify(shown, locals={"l": l})
    assert abs(float((back - frequency).subs(l, 1.7))) < 1e-12
    assert text(sp.sqrt(2) / 2) == "sqrt(2)/2"
    assert text(3 * sp.sqrt(805) / 5) == "3*sqrt(805)/5"


def test_the_root_of_a_given_decimal_is_one_root_in_latex_too():
    """A puck's orbital rate sqrt(9.81 m2/(m1 r0)) in a worked solution was set as
    0.3 sqrt{109} sqrt{...} where the text prints sqrt(9.81)*sqrt(...): the document
    sets the root of the decimal as the text does, and it reads back as an answer."""
    from dynsym.check.latex import parse_latex
    from dynsym.dsl.parser import parse_expression
    l, m = sp.Symbol("l", positive=True), sp.Symbol("m")
    frequency = sp.sqrt(sp.Rational(981, 100) / l)
    assert latex(frequency) == r"\frac{\sqrt{9.81}}{\sqrt{l}}"
    assert latex(-m * frequency) == r"- \sqrt{9.81} \frac{m}{\sqrt{l}}"
    assert latex(sp.Rational(-3, 10) * sp.sqrt(109)) == r"- \sqrt{9.81}"
    assert parse_latex(latex(-m * frequency)) == parse_expression("-sqrt(9.81)*(m/sqrt(l))")
    assert latex(3 * sp.sqrt(805) / 5) == r"\frac{3 \sqrt{805}}{5}"

def test_a_number_that_is_a_function_of_a_decimal_prints_as_one_number():
    """9.81*cos(0.513948941644) (a decimal coordinate at an instant) is one number, to the
    digits of its longest decimal (12), in text and LaTeX, reading back to the exact value
    within them; sin(0.1) alone to 6 digits; a symbolic expression keeps its exact factor
    (m*sin(0.1), as sqrt(2)); a function of exact numbers stays (asin(2/5)); the JSON's
    sympy text keeps the exact form."""
    from dynsym.output.printing import sympy_text
    m = sp.Symbol("m")
    expr = sp.Rational(981, 100) * sp.cos(sp.Rational(128487235411, 250000000000))
    shown = text(expr)
    assert re.fullmatch(r"8\.\d{11}", shown), shown
    assert abs(float(sp.sympify(shown) - expr)) < 1e-10
    assert latex(expr) == shown
    assert text(sp.sin(sp.Rational(1, 10))) == "0.0998334"
    assert text(m * sp.sin(sp.Rational(1, 10))) == "m*sin(0.1)"
    assert text(sp.asin(sp.Rational(2, 5))) == "asin(2/5)"
    assert "cos(" in sympy_text(expr)


def test_an_expression_holding_a_decimal_prints_its_other_numbers_alike():
    """A URDF's rpy and axis decimals come in as rationals: its closed form printed
    sin(1/2) next to sin(0.1) and 3/5 next to 0.48. In an expression that holds a decimal,
    a function's argument and a fraction as long as its decimal print as decimals; without
    one, fractions stay (2*m*r^2/5), but not a sine's or cosine's: an angle in radians
    (a URDF's equations printed cos(1/5) with no other decimal; sin(1/3) stays); halves as
    coefficients stay fractions."""
    q, m = coordinate("q"), sp.Symbol("m")
    r = sp.Rational
    expr = sp.sin(r(1, 2)) * sp.cos(q) + sp.sin(r(1, 10)) + r(3, 5) * sp.sin(q) \
        + r(12, 25) * m + m**2 / 2
    shown = text(expr)
    assert "sin(0.5)" in shown and "sin(0.1)" in shown and "0.6*sin(q)" in shown \
        and "0.48*m" in shown and "m^2/2" in shown and "1/2" not in shown, shown
    assert r"\sin{\left(0.5 \right)}" in latex(expr)
    back = sp.sympify(shown.replace("^", "**"), locals={"q": sp.Symbol("q"), "m": m})
    assert abs(float((back - expr.subs(q, sp.Symbol("q"))).subs({"q": -0.7, m: 1.3}))) < 1e-12
    assert text(2 * m * sp.Symbol("r")**2 / 5 + sp.sin(r(1, 2))) == "2*m*r^2/5 + sin(0.5)"
    assert text(m * sp.sin(r(1, 3)) + sp.asin(r(2, 5))) == "m*sin(1/3) + asin(2/5)"


def test_halves_and_quarters_print_as_fractions_in_every_equation():
    """The 3-D chain of 4 bodies (the benchmarks' model) printed ``6.5*l^2*m`` next to
    ``9*l^2*m/2``: a number whose denominator is a power of 2 is a fraction (a decimal
    is one with a 5 in its denominator: tenths, hundredths), so no decimal is printed in
    a model without any; its equations read back equal to the unprinted ones."""
    import dynsym
    from benchmarks.eom_derivation import DSL
    from dynsym.output.formats import FORMATS

    from . import printed
    model = dynsym.parse(DSL["chain"](4) + "\neom kane\n")
    results = dynsym.derive(model)
    rows = [equation for _, equation in printed.text_rows(FORMATS["text"](results))]
    assert not [r for r in rows if re.search(r"\d\.\d", r)]
    assert any("13*l^2*m/2" in r for r in rows) and any("9*l^2*m/2" in r for r in rows)
    raw, states = results.eom.rows(), printed.states(model, 1)
    for i, row in enumerate(printed.read_back(model, results, rows)):
        assert printed.agree(row, raw[i], states), f"eom_{i + 1}"
    assert text(sp.Rational(13, 2) * l) == "13*l/2" and text(sp.Rational(3, 10) * l) == "0.3*l"


def test_a_sum_prints_its_first_positive_term_first():
    """A factor that sympy's order of the names led with a minus, ``u*(-e*m2 + m1)``,
    prints as a textbook writes it, in the text and in LaTeX alike, the expression
    unchanged; a sum of negative terms keeps sympy's order."""
    u, e, m1, m2, th0 = sp.symbols("u e m1 m2 th0")
    factor = u * (m1 - e * m2)
    assert text(factor) == "u*(m1 - e*m2)"
    assert latex(factor) == r"u \left(m_{1} - e m_{2}\right)"
    wall = (3 * sp.cos(th) - 2 * sp.cos(th0)) * sp.sin(th)
    assert text(wall) == "(3*cos(theta) - 2*cos(th0))*sin(theta)"
    assert text(-u - e) == "-e - u"
    assert latex_out.sum_lines(m1 - e * m2) == ["m_{1} - e m_{2}"]


def test_the_elliptic_integral_prints_upright_apart_from_a_constant_named_k():
    """``elliptic_k(m)`` printed as sympy's italic ``K(m)`` read as a constant ``K`` times
    ``m`` (trial6/released_pendulum.dyn); the operator is upright, the constant italic."""
    K, m = sp.symbols("K m")
    assert latex(K * sp.elliptic_k(m)) == r"K \operatorname{K}\left(m\right)"
    assert latex(sp.elliptic_k(m) ** 2) == r"\operatorname{K}^{2}\left(m\right)"


@pytest.mark.parametrize("number, shown, tex", [
    (sp.Float(1.292456263443), "1.292456263", "1.292456263"),     # was 1.29245626344300
    (sp.Float(1.5), "1.5", "1.5"),
    (sp.Float(12.52166098206234) * sp.I, "12.52166098j", r"12.52166098 \mathrm{i}"),
    (sp.Float("0.732761", 6), "0.732761", "0.732761"),            # a given decimal's digits
    (sp.Float(-1.5e-20), "-1.5e-20", r"-1.5 \cdot 10^{-20}"),
])
def test_a_decimal_prints_to_ten_digits_without_trailing_zeros_in_every_format(number, shown,
                                                                                tex):
    """A solver's decimal (a natural frequency of six links) printed as sympy's ``str``
    does, with 15 digits and their trailing zeros (``1.29245626344300``); text, JSON and
    LaTeX print it alike, to ten digits (the checker's tolerance is 1e-6)."""
    from dynsym.output.printing import sympy_text
    assert text(number) == sympy_text(number) == shown
    assert latex(number) == tex
    assert text(sp.Matrix([[number]])) == f"[[{shown}]]"


def test_numbered_names_order_as_numbers_in_text_and_latex():
    """``cos(q1 - q10)`` printed before ``cos(q1 - q2)``, ``m10`` before ``m2`` (sympy
    orders names as strings); single digits keep sympy's order (the catalogue's forms)."""
    q = [coordinate(f"q{i}") for i in range(12)]
    m2, m10 = sp.symbols("m2 m10")
    expr = sp.cos(q[1] - q[10]) * D(q[10], 2) + sp.cos(q[1] - q[2]) * D(q[2], 2)
    assert text(expr) == "cos(q1 - q2)*q2'' + cos(q1 - q10)*q10''"
    assert latex(expr).index("q_{2}") < latex(expr).index("q_{10}")
    assert text(m10 + m2 + q[11]) == "m2 + m10 + q11"
    assert text(q[2] + q[1] + q[0]) == str(q[2] + q[1] + q[0]).replace("(t)", "")


def test_a_decimal_products_common_denominator_prints_as_its_steps_decimals():
    """trial6/pushed_crate.dyn's work printed -d*(20*P0 - ... + 981*m)/200 beside steps
    with 4.905*d*m: a decimal fraction that prints as a fraction (1/200) goes into its
    sum's terms where they then print as decimals (a half stays one); text and LaTeX."""
    d, m, P0 = sp.symbols("d m P0")
    work = -d * (20 * P0 - 100 * sp.sqrt(3) * P0 + sp.Rational(981, 5) * sp.sqrt(3) * m
                 + 981 * m) / 200
    assert text(work) == "-d*(0.1*P0 - sqrt(3)*P0/2 + 0.981*sqrt(3)*m + 4.905*m)"
    assert latex(work).startswith(r"- d \left(0.1 P_{0}")
    assert text(m * (d + P0) / 2) == "m*(P0 + d)/2"           # a half outside stays
    assert text(m * (3 * d + P0) / 7) == "m*(P0 + 3*d)/7"


def test_a_product_of_given_decimals_and_a_root_prints_as_the_product():
    """0.2*9.81*cos(pi/6) printed as sqrt(11.548332) (and a check's feedback named
    sqrt(2.887083)*d*m): the root of one decimal only where it is no longer than the
    product (sqrt(9.81), a given g's root, stays)."""
    d, m, l = sp.symbols("d m l", positive=True)
    assert text(sp.Rational(981, 1000) * sp.sqrt(3) * d * m) == "0.981*sqrt(3)*d*m"
    assert text(sp.Rational(1962, 1000) * sp.sqrt(3)) == "1.962*sqrt(3)"
    assert text(sp.Rational(3, 10) * sp.sqrt(109) / sp.sqrt(l)) == "sqrt(9.81)/sqrt(l)"


def test_a_root_of_a_reciprocal_joins_the_other_roots_and_powers_of_a_root():
    """Rayleigh's frequency of the vibrating beam (ex3_08) printed as five factors,
    sqrt(pi)*sqrt(X)*sqrt(1/Y)/(sqrt(M)*l^(3/2)): sqrt(1/Y), Y not known positive, has no
    other form, so the roots join (l^(3/2) as the root of l^3, pi's root too) into one,
    in text and LaTeX, reading back to the same value at signed b. Roots of positive bases
    alone keep their powers (sqrt(m)/k^(3/2) stays)."""
    M, EI, k, m, lp = sp.symbols("M EI k m l", positive=True)
    b = sp.Symbol("b", real=True)
    X, Y = sp.pi**4 * EI + 2 * b**2 * k * lp**3, 2 * sp.pi * b**2 + 8 * b + sp.pi
    w = sp.sqrt(sp.pi) * sp.sqrt(X) * sp.sqrt(1 / Y) / (sp.sqrt(M) * lp**sp.Rational(3, 2))
    assert text(w) == "sqrt(pi*(pi^4*EI + 2*b^2*k*l^3)/(M*l^3*(2*pi*b^2 + 8*b + pi)))"
    assert latex(w).startswith(r"\sqrt{\frac{\pi")
    back = sp.sympify(text(w).replace("^", "**"),
                      locals={"M": M, "EI": EI, "k": k, "l": lp, "b": b})
    for value in (-3.1, -0.4, 0.7, 2.2):
        point = {M: 1.3, EI: 0.8, k: 2.1, lp: 0.6, b: value}
        assert abs(complex(back.subs(point)) - complex(w.subs(point))) < 1e-12
    assert text(sp.sqrt(m) * sp.sin(lp) / k**sp.Rational(3, 2)) == "sqrt(m)*sin(l)/k^(3/2)"


def test_a_query_shows_integrals_and_derivatives_as_written_in_mathematics():
    """``find T = integrate(...)`` headed its LaTeX result with \\operatorname{integrate}
    and \\operatorname{diff}: the integral sign with its limits and the derivative's
    fraction instead; other calls stay upright names."""
    shown = result_latex.query("EI/2*integrate((a*diff(b + sin(pi*x/l), x, 2))^2, x, 0, l)")
    assert r"\int\limits_{0}^{l}" in shown and r"\, dx" in shown
    assert r"\frac{\partial^{2}}{\partial x^{2}}" in shown and "operatorname" not in shown
    assert r"\operatorname{rayleigh}" in result_latex.query("rayleigh(T, V, a)")
    assert r"\operatorname{diff}" in result_latex.query("diff(f, 2)")   # (not a variable)


def test_a_query_shows_a_limit_as_the_limit_from_above_it_takes():
    r"""``limit(f, x, a)`` was headed \operatorname{limit}; it is sympy's limit from above
    (``x \to 0^+``), as the value it computes is, and ``x \to \infty`` at ``oo``."""
    shown = result_latex.query("limit(frequency(radial)/sqrt(mu/R^3), l, 0)")
    assert r"\lim_{l \to 0^+}" in shown and r"\operatorname{limit}" not in shown
    assert r"\lim_{x \to \infty}" in result_latex.query("limit(exp(-x), x, oo)")
