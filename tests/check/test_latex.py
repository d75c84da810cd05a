import pytest

from dynsym.check.latex import parse_latex
from dynsym.dsl.parser import parse_expression
from dynsym.errors import DslSyntaxError, LimitError


@pytest.mark.parametrize("latex, dsl", [
    (r"\dot{\theta}", "theta'"),
    (r"\ddot{x} + \dot x", "x'' + x'"),
    (r"\frac{m g}{k}", "m*g/k"),
    (r"\sin{\left(\theta \right)}", "sin(theta)"),
    (r"\sin\theta \cos\theta", "sin(theta)*cos(theta)"),
    (r"\sin^{2}{\left(\theta \right)}", "sin(theta)^2"),
    (r"a \cdot b \times c", "a*b*c"),
    (r"x^{2} y^3", "x^2*y^3"),
    (r"\left( a + b \right) c", "(a + b)*c"),
    (r"\sqrt{2} + \sqrt[3]{x}", "sqrt(2) + x^(1/3)"),
    (r"\omega_{0} + \theta_I + \mathrm{Nx}", "omega_0 + theta_I + Nx"),
    (r"- \hat{\mathbf{x}}_{A} + 2 \hat{y}_{B}", "-A.x + 2*B.y"),
    (r"\left[ 1, \pi, \dot{\phi} \right]", "[1, pi, phi']"),
    (r"\ln{x} + \arctan{y}", "log(x) + atan(y)"),
    (r"\operatorname{atan}{\left(\frac{5}{12} \right)} + \operatorname{asin}^{2}{\left(x "
     r"\right)}", "atan(5/12) + asin(x)^2"),       # sympy's (and dynsym's) LaTeX of atan
    (r"\operatorname{acos}{\left(y\right)} \operatorname{sign}{\left(x \right)}",
     "acos(y)*sign(x)"),
    (r"\operatorname{K}\left(\sin^{2}{\left(\frac{\theta_{0}}{2} \right)}\right)",
     "elliptic_k(sin(theta_0/2)^2)"),
    (r"- 7.27e-5 m \left(7.27E-5 x - 2 \dot{z}\right)", "-7.27e-5*m*(7.27E-5*x - 2*z')"),
    (r"2e^{x} + 3e", "2*e^x + 3*e"),                # e-notation needs digits after e
    (r"F_{0} \operatorname{H}\left(t - T\right)", "F_0*unit_step(t - T)"),   # as printed
    (r"\frac{k s_{0} s}{\left|{s}\right|} + \left|{A - C}\right| \left|{\cos{\left(x "
     r"\right)}}\right|", "k*s_0*s/abs(s) + abs(A - C)*abs(cos(x))"),   # as sympy prints abs
    (r"\dot{\theta}^{2}", "theta'^2"),
    (r"\frac{\left|{\Omega \sqrt{m} - \sqrt{k}}\right|}{\sqrt{m}}",
     "abs(Omega*sqrt(m) - sqrt(k))/sqrt(m)"),
    (r"\left[\begin{matrix}a & b\\c & \frac{d}{2}\end{matrix}\right]", "[[a, b], [c, d/2]]"),
    (r"\begin{bmatrix} x \\ \dot{x} \\ \end{bmatrix}", "[[x], [x']]"),
    (r"\begin{cases} a & x < 0 \\ b & x = 0 \\ c & \text{otherwise} \end{cases}",
     "cases(a if x < 0, b if x == 0, c otherwise)"),
    (r"\begin{cases} a & \text{for}\: x \leq 1 \wedge y \neq 2 \\ b & \text{if } x \geq 3 "
     r"\vee y > 1 \end{cases}", "cases(a if x <= 1 and y != 2, b if x >= 3 or y > 1)"),
    (r"\begin{cases} 1 & \left(x < 1 \text{ or } y < 1\right) \text{ and } z < 1 \\"
     r"\end{cases}", "cases(1 if (x < 1 or y < 1) and z < 1)"),
])
def test_latex_gives_the_nodes_of_the_dsl_syntax(latex, dsl):
    assert parse_latex(latex) == parse_expression(dsl)


def test_dynsyms_own_latex_reads_back_to_the_same_values():
    from dynsym.check.equivalence import same
    from dynsym.check.evaluation import given
    from dynsym.check.reading import read
    from dynsym.output.latex import vector
    from dynsym.output.printing import latex
    from .models import pendulum
    ref = pendulum()
    for target in ref.targets:
        written = vector(target.values, target.frame) if target.kind == "vector" \
            else latex(target.values[0])
        reading = read(written)
        assert reading.syntax == "latex"
        got = given(reading, target, ref.model)
        assert all(same(a, b).equal for a, b in zip(got, target.values)), written


def test_dynsyms_latex_of_a_unit_step_reads_back_as_one():
    """It printed sympy's theta(t - T), read back as the angle theta times (t - T)."""
    import sympy as sp
    from dynsym.output.printing import latex
    t, T, F0 = sp.symbols("t T F_0")
    assert parse_latex(latex(F0 * sp.Heaviside(t - T))) == parse_expression(
        "F_0*unit_step(t - T)")


@pytest.mark.parametrize("latex, dsl", [
    (r"\operatorname{atan}_{2}{\left(y,x \right)}", "atan2(y, x)"),   # as sympy prints atan2
    (r"\operatorname{atan}_2\left(\dot{y}, x\right)", "atan2(y', x)"),
    (r"\operatorname{atan2}(y, x) + \operatorname{atan}(x)", "atan2(y, x) + atan(x)"),
    (r"\sin^{-1}{x} + \cos^{-1}(y) + \tan^{-1}\frac{y}{x}", "asin(x) + acos(y) + atan(y/x)"),
    (r"\sin^{2}x", "sin(x)^2"),
    (r"\max\left(a, b\right)", "(a + b + abs(a - b))/2"),
    (r"\min{\left(a,b \right)}", "(a + b - abs(a - b))/2"),
    (r"\max(a, b, c)", "((a + b + abs(a - b))/2 + c + abs((a + b + abs(a - b))/2 - c))/2"),
    (r"\lvert x \rvert + \left\lvert y \right\rvert + \left\vert z \right\vert",
     "abs(x) + abs(y) + abs(z)"),
    (r"\dfrac{a}{b} + \tfrac{1}{2}", "a/b + 1/2"),
    (r"\operatorname{sgn}(x) \operatorname{abs}(y) \operatorname{arctan}(z)",
     "sign(x)*abs(y)*atan(z)"),
    (r"\operatorname{Heaviside}(t - T)", "unit_step(t - T)"),
])
def test_latex_a_student_writes_for_our_functions_is_read(latex, dsl):
    """Each was refused (``unexpected '_'``, ``','``) or misread: ``\\sin^{-1} x`` as
    ``1/sin(x)``, ``\\dfrac{a}{b}`` as the names ``dfrac*a*b``, ``\\lvert x \\rvert`` as
    ``lvert*x*rvert``, ``\\operatorname{sgn}(x)`` as ``sgn*x``."""
    assert parse_latex(latex) == parse_expression(dsl)


def test_sympys_latex_of_atan2_max_and_min_is_a_right_answer():
    import sympy as sp
    import dynsym
    from dynsym.check.answers import Answer
    from dynsym.check.checker import judge
    from dynsym.check.reference import reference
    from dynsym.check.settings import Settings
    from dynsym.output.printing import latex
    ref = reference(dynsym.parse("constants x, y\nfind u = atan2(y, x)\n"
                                 "find v = (x + y + abs(x - y))/2 - (x + y - abs(x - y))"))
    x, y = sp.symbols("x y", real=True)
    answers = {"u": latex(sp.atan2(y, x)), "v": latex(sp.Max(x, y) - 2 * sp.Min(x, y))}
    assert r"\max\left(" in answers["v"]
    for name, written in answers.items():
        verdict = judge(ref, Answer(name, written), Settings(), 1e-8)
        assert verdict.correct, (written, verdict.feedback)
        wrong = written.replace("y,x", "x,y").replace("max", "min")
        assert not judge(ref, Answer(name, wrong), Settings(), 1e-8).correct, wrong


@pytest.mark.parametrize("latex, message", [
    (r"1 + \sec^{-1}(x)", "inverse function"),
    (r"1 + \operatorname{atan2}(y, x, z)", "atan2 takes 2 arguments (y, x), not 3")])
def test_a_function_the_answers_lack_is_a_located_error(latex, message):
    with pytest.raises(DslSyntaxError) as info:
        parse_latex(latex)
    assert info.value.diagnostics[0].span.column == 5
    assert message in info.value.diagnostics[0].message


@pytest.mark.parametrize("latex, column", [(r"\frac{1}{", 10), (r"a + \foo{", 10),
                                           (r"\dot{2}", 1), ("a $ b", 3)])
def test_bad_latex_is_a_located_syntax_error(latex, column):
    with pytest.raises(DslSyntaxError) as info:
        parse_latex(latex)
    assert info.value.diagnostics[0].span.column == column


def test_latex_numbers_follow_the_dsl_limits():
    with pytest.raises(LimitError):
        parse_latex("1" * 200)


def test_sympys_latex_of_a_piecewise_value_reads_back():
    import sympy as sp
    from dynsym.output.printing import latex
    x, y = sp.symbols("x y")
    value = sp.Piecewise((x, sp.And(x < 1, sp.Eq(y, 3))), (2, sp.Ne(x, 4) | (y <= 5)),
                         (y**2, True))
    assert parse_latex(latex(value)) == parse_expression(
        "cases(x if y == 3 and x < 1, 2 if y <= 5 or x != 4, y^2 otherwise)")


def test_an_unfinished_cases_environment_is_a_located_error():
    with pytest.raises(DslSyntaxError) as info:
        parse_latex(r"\begin{cases} a & x < 0 \\ b")
    assert info.value.diagnostics[0].span.column == 29        # just after the text


def test_dynsyms_latex_of_a_greek_capital_like_a_latin_letter_reads_back_as_itself():
    """Found by the mutation tests: a vector in frame Nu (ex 5.50) printed as
    hat{x}_{mathrm{N}}, sympy's capital nu, which read back as frame N."""
    from dynsym.output.latex import unit
    assert parse_latex(unit("x", "Nu")) == parse_expression("Nu.x")
    assert parse_latex(unit("y", "Beta")) == parse_expression("Beta.y")
    assert parse_latex(unit("z", "Omega")) == parse_expression("Omega.z")


def test_dynsyms_latex_of_an_absolute_value_reads_back():
    """A rotor's whirl frequency |Omega sqrt(m) - sqrt(k)|/sqrt(m) printed in a document
    was refused as an answer: "unexpected '|' (in LaTeX)" (trial8)."""
    import sympy as sp
    from dynsym.output.printing import latex
    W, k, m = sp.symbols("Omega k m", positive=True)
    written = latex(sp.Abs(W * sp.sqrt(m) - sp.sqrt(k)) / sp.sqrt(m))
    assert r"\left|" in written
    assert parse_latex(written) == parse_expression("abs(Omega*sqrt(m) - sqrt(k))/sqrt(m)")


def test_dynsyms_latex_of_a_matrix_result_is_a_right_answer():
    """A plate's inertia at its corner, copied from a document as printed
    (\\left[\\begin{matrix}...\\end{matrix}\\right]), was "unexpected '\\\\' (in
    LaTeX)"; now it is right, and with an entry's sign changed, wrong."""
    import sympy as sp
    import dynsym
    from dynsym.check.answers import parse_answers
    from dynsym.check.checker import check
    from dynsym.check.reference import reference
    from dynsym.output.printing import latex
    from .test_evaluation import PLATE
    ref = reference(dynsym.parse(PLATE, "plate.dyn"))
    written = latex(sp.Matrix(3, 3, ref["IK"].values))
    signed = written.replace("- \\frac", "\\frac", 1)
    assert written.startswith(r"\left[\begin{matrix}") and signed != written
    for answer, right in ((written, True), (signed, False)):
        report = check(ref, parse_answers(f"[answers]\nIK = '{answer}'\n"), isolate=False)
        (verdict,) = [v for v in report.results if v.name == "IK"]
        assert verdict.correct is right, (answer, verdict.feedback)


def test_a_doubled_backslash_is_shown_as_typed_and_explained():
    """``\\\\frac`` typed in a TOML '...' string (a backslash escaped where nothing is):
    the error showed it as '\\\\\\\\' (Python's repr, four for the two typed) and did not
    say why; it shows the two typed and says how TOML's strings take backslashes."""
    with pytest.raises(DslSyntaxError) as info:
        parse_latex("-\\\\frac{m g}{2}")
    (diagnostic,) = info.value.diagnostics
    assert diagnostic.message == "unexpected '\\\\' (in LaTeX)"
    assert diagnostic.span.column == 2
    assert diagnostic.hint.endswith("in a TOML '...' string a command's backslash is "
                                    "written once (\\frac), twice only in \"...\"")
