"""Report formats of ``dynsym derive``: text, LaTeX and JSON."""

from __future__ import annotations

import json

import pytest

import dynsym
from dynsym.output.formats import FORMATS, json_report, text_report

SOURCE = """
constants l > 0
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x + 3*N.z
instant I: theta = 0, theta' = 2
find vel(P, N) in A
find w = angvel(A, N) in N at I
find s = speed(P, N)
solve theta'' at I: dot(acc(P, N), N.y) = 3*l
find acc(P, N) via A in A at I
find root = sqrt(2)*l at l = 3
"""


@pytest.fixture(scope="module")
def results():
    return dynsym.derive(dynsym.parse(SOURCE))


def test_registry():
    assert set(FORMATS) == {"text", "latex", "json"}
    assert FORMATS["json"] is json_report and FORMATS["text"] is text_report


def test_text_report_blocks(results):
    report = text_report(results)
    blocks = report.split("\n\n")
    assert len(blocks) == len(results.items)
    assert blocks[0].splitlines() == ["[1] vel(P, N) in A", "    A.x: 0", "    A.y: l*theta'",
                                      "    A.z: 0"]
    assert blocks[1].splitlines()[0] == "[2] w = angvel(A, N) in N at I"
    assert blocks[1].splitlines()[3] == "    N.z: 2"
    assert blocks[2].splitlines() == ["[3] s = speed(P, N)", "    = l*abs(theta')"]
    assert blocks[3].splitlines() == ["[solve] at I", "    theta'' = 3"]


def test_text_report_shows_primes_and_no_functions_of_t(results):
    report = text_report(results)
    assert "theta'" in report and "theta''" in report
    assert "(t)" not in report and "Derivative" not in report


def test_text_report_lists_decomposition_terms(results):
    block = text_report(results).split("\n\n")[4].splitlines()
    assert block[0] == "[4] acc(P, N) via A in A at I"        # the derivation asked
    names = [line.split()[0] for line in block[4:]]
    assert names == ["transport", "euler", "centripetal", "relative", "coriolis"]
    assert "2 w x rho'_r" in block[-1]


def test_text_report_gives_decimal_approximations_of_irrational_numbers(results):
    block = text_report(results).split("\n\n")[5]
    assert block.splitlines()[1] == "    = 3*sqrt(2)   (≈ 4.24264)"
    assert "≈" not in text_report(results).split("\n\n")[1]      # integers are exact


def test_latex_report_uses_dots(results):
    report = FORMATS["latex"](results)
    assert report.startswith("\\begin{align*}\n") and report.endswith("\n\\end{align*}")
    assert r"\dot{\theta}" in report and r"\ddot{\theta}" in report
    assert "theta'" not in report and "Derivative" not in report
    assert r"w = \operatorname{angvel}\left(A, N\right)" in report
    assert r"\text{coriolis}" in report
    assert r"\text{solved at I}: \ddot{\theta} = 3" in report


def test_json_report_is_the_results_dict(results):
    report = json_report(results)
    assert json.loads(report) == results.to_dict()
    assert report == json.dumps(results.to_dict(), indent=2)
    first = json.loads(report)["finds"][0]
    assert first == {"query": "vel(P, N)", "frame": "A",
                     "components": ["0", "l*Derivative(theta(t), t)", "0"]}


def test_the_equations_header_names_declared_speeds_as_the_unknowns():
    """Euler's equations in the speeds w1, w2, w3: the header said M q'' = f, q = (a, b,
    c) above rows in w1', w2', w3'."""
    model = dynsym.parse("constants A > 0, B > 0, C > 0\ncoordinates a, b, c\nframe N\n"
                         "frame D = euler(N, xyz, a, b, c) speeds w1, w2, w3\npoint O\n"
                         "body s: frame D, center O, mass 1, inertia A, B, C\neom kane")
    header = text_report(dynsym.derive(model)).splitlines()[0]
    assert header == "[eom] kane: M u' = f, u = (w1, w2, w3)"


def test_the_equations_header_letters_are_no_names_of_the_model():
    """A cart of mass M with a coordinate x and a pushing function f: the header said
    ``M q'' = f`` (M the cart's mass, f the push); its letters are now the first that the
    equations leave free. Declared speeds named u: the header's vector is w."""
    model = dynsym.parse("constants M > 0, k\nfunctions f\ncoordinates q\nframe N\npoint O\n"
                         "point P = O + q*N.x\nparticle P, mass M\nspring P, O: k\n"
                         "force P: f*N.x\neom kane")
    header = text_report(dynsym.derive(model)).splitlines()[0]
    assert header == "[eom] kane: A x'' = F, x = (q)"
    speeds = dynsym.parse("constants A > 0, B > 0, C > 0\ncoordinates a, b, c\nframe N\n"
                          "frame D = euler(N, xyz, a, b, c) speeds u, v, w\npoint O\n"
                          "body s: frame D, center O, mass 1, inertia A, B, C\neom kane")
    header = text_report(dynsym.derive(speeds)).splitlines()[0]
    assert header == "[eom] kane: M s' = f, s = (u, v, w)"


def test_the_json_imaginary_unit_reads_back_exactly_with_sympify():
    """The JSON writes the imaginary unit as ``1j`` (a model may name an inertia ``I``):
    ``sympify`` of the string is the exact value (``3*sqrt(109)*1j/(10*sqrt(l))`` is
    ``3*sqrt(109)*I/(10*sqrt(l))``, no float), as dynsym's answer reader reads the text."""
    import sympy as sp

    from dynsym.check.reading import read
    from dynsym.expr.evaluate import Evaluator
    from dynsym.queries.functions import FUNCTIONS
    model = dynsym.parse("constants m > 0, l > 0, g = 9.81, k > 0, I\ncoordinates theta, x\n"
                         "frame N\nframe A = rotate(N, z, theta)\npoint O\npoint Q = O + x*N.x\n"
                         "point P = O + l*A.x\nparticle Q, mass m\nparticle P, mass m\n"
                         "spring Q, O: k\ngravity -g*N.x\n"
                         "instant down: theta = pi, theta' = 0, x = 0, x' = 0\n"
                         "find eigenvalues(down)\n")
    results = dynsym.derive(model)
    (row,) = json.loads(json_report(results))["finds"]
    values = results.finds[0].matrix
    l, k, m = (sp.Symbol(n, positive=True) for n in "lkm")
    for (written,), (value,) in zip(row["matrix"], values):
        assert "1j" in written
        back = sp.sympify(written, locals={"l": l, "k": k, "m": m})
        assert back == value and not back.atoms(sp.Float), written
    evaluator = Evaluator(model, functions=FUNCTIONS, imaginary=True)
    for line in text_report(results).splitlines()[1:]:
        shown = line.strip()[1:-1]
        assert evaluator.scalar(read(shown).left) in {v for (v,) in values}, shown


def test_the_equations_say_which_given_values_they_keep_by_name():
    """A find puts the file's g = 9.81 in (9.81*m) where the equations of motion keep g:
    the text's equations end saying so, the JSON's eom lists the given values as given, and
    the equation at the given value is the find's value (eom(theta) at the instant)."""
    import sympy as sp

    from dynsym.expr.instant import at_instant

    from ..models import pendulum
    source = pendulum("m > 0, g = 9.81, l > 0", "instant S: theta = 0, theta' = 0\n"
                      "find r = eom(theta) at S\neom kane\n")
    model = dynsym.parse(source)
    results = dynsym.derive(model)
    out = text_report(results)
    assert out.endswith("\n    (given g = 9.81: kept by name; finds and solves put the values in)")
    assert "g" not in out.split("\n")[1] and "9.81" in out.split("\n")[1]
    data = json.loads(json_report(results))
    assert data["eom"]["given"] == {"g": "9.81"}          # as the file gives it
    (row,) = results.eom.rows()
    found = results["r"]
    assert sp.simplify(at_instant(row, dict(found.at), model.given_values) - found.value) == 0
    for length, shown in (("0.5", "0.5"), ("1/3", "1/3")):   # a half as written (not 1/2)
        report = text_report(dynsym.derive(dynsym.parse(source.replace("l > 0",
                                                                       f"l = {length}"))))
        assert f"(given g = 9.81, l = {shown}: kept by name;" in report


def test_a_decomposition_echoes_its_via_clause_in_every_format():
    """``find acc(P, N) via A from Q``: the text's heading, the JSON's ``query`` and the
    LaTeX label said ``acc(P, N)`` alone, so that a reader could not tell which moving
    frame and origin the labelled terms were of."""
    results = dynsym.derive(dynsym.parse(SOURCE + "point Q = O + l*A.y\n"
                                                  "find acc(P, N) via A from Q in N\n"),
                            explain=True)
    assert text_report(results).split("\n\n")[-1].splitlines()[0] == \
        "[6] acc(P, N) via A from Q in N"
    assert "\n    acc(P, N) via A from Q in N\n" in text_report(results)    # its derivation
    finds = json.loads(json_report(results))["finds"]
    assert [f["query"] for f in finds][3:] == ["acc(P, N) via A", "sqrt(2)*l",
                                                "acc(P, N) via A from Q"]
    assert finds[-1]["derivation"]["query"] == "acc(P, N) via A from Q"
    latex = FORMATS["latex"](results)
    assert r"\operatorname{acc}\left(P, N\right)\ \text{via }A\text{ from }Q = " in latex
    assert r"\operatorname{acc}\left(P, N\right)\ \text{via }A = " in latex


LONG_DECIMAL = """
constants m = 0.123456789012345, g = 9.81, l = 1/3, k
coordinates x
frame N
point O
point P = O + x*N.x
particle P, mass m
force P: -k*x*N.x + 0.123456789012345*g*N.x
eom lagrange
find m*g*x
find m*l
"""


def test_a_long_decimal_prints_as_the_file_gives_it():
    """A 15-digit decimal printed as a fraction of 30 digits in the JSON's given values,
    and its product with 9.81 (18 digits) as 24222222004222089*x/20000000000000000 in
    the text and the LaTeX: the given value as given, the product as a decimal to 15
    digits; a third stays a fraction."""
    import sympy as sp

    results = dynsym.derive(dynsym.parse(LONG_DECIMAL))
    blocks = text_report(results).split("\n\n")
    assert blocks[0].splitlines()[1] == "    = 1.2111111002111*x"
    assert blocks[1].splitlines()[1] == "    = 0.041152263004115"      # 15 digits: exact
    assert "eom_1 (x): m*x'' = 0.123456789012345*g - k*x" in blocks[2]
    assert "(given m = 0.123456789012345, g = 9.81: kept" in blocks[2]
    latex = FORMATS["latex"](results)
    assert "&g m x = 1.2111111002111 x" in latex
    data = json.loads(json_report(results))
    assert data["eom"]["given"] == {"m": "0.123456789012345", "g": "9.81"}
    assert sp.Rational(data["eom"]["given"]["m"]) == sp.Rational("0.123456789012345")
    third = dynsym.derive(dynsym.parse(LONG_DECIMAL.replace("find m*l", "find m + l")))
    assert text_report(third).split("\n\n")[1].splitlines()[1] == \
        "    = 274074073407407/600000000000000   (≈ 0.45679)"


def test_the_documents_constants_are_given_as_the_file_gives_them():
    """The document's model listed m = 0.125 as 1/8 (halves, quarters and eighths print
    as fractions elsewhere)."""
    from dynsym.output.model_latex import model_latex

    model = dynsym.parse(LONG_DECIMAL.replace("m = 0.123456789012345", "m = 0.125"))
    assert r"m = 0.125,\; g = 9.81,\; l = \frac{1}{3},\; k" in model_latex(model)


#: A pendulum whose angle is declared in degrees and whose length is asked in millimetres.
_DEGREES = """constants m [kg] > 0, g [m/s^2] > 0, l [m] > 0, k [N/m] > 0
coordinates theta [deg], x [mm]
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x
point Q = O + x*N.x
particle P, mass m
particle Q, mass m
gravity -g*N.y
spring O, Q: k
find V = k*x^2/2 at x = 5
find w = angvel(A, N) at theta = 30, theta' = 2, l = 3
"""


def test_a_finds_inline_values_are_shown_in_the_units_the_file_gives_them():
    """``find V = k*x^2/2 at x = 5`` with ``x [mm]`` printed ``at x = 1/200 [N*m]``: the
    value in metres, bare, beside the result's unit. The heading says ``at x = 5 mm`` in
    the text and the LaTeX, each value in its unit as a solve's are (a bare name in the
    one it was declared in, a rate in the system's); the value itself is found in the
    system's units (k/80000 N*m)."""
    results = dynsym.derive(dynsym.parse(_DEGREES))
    report = text_report(results)
    assert "[1] V = k*x^2/2 at x = 5 mm [N*m]\n    = k/80000" in report
    assert "at theta = 30 deg, theta' = pi/90 1/s, l = 3 m [1/s]" in report
    latex = FORMATS["latex"](results)
    assert r"\text{at } x = 5\,\mathrm{mm}" in latex
    assert r"\theta = 30\,\mathrm{deg}, \dot{\theta} = \frac{\pi}{90}\,\mathrm{1/s}" in latex
