"""``dynsym latex``: worked-solution documents in LaTeX (compiled when a TeX engine is
installed) and Markdown."""

from __future__ import annotations

import re

import pytest

import dynsym
from dynsym.cli import EXIT_INPUT, EXIT_OK, main
from dynsym.errors import ToolError
from dynsym.output import pdf
from dynsym.output.document import document
from dynsym.output.latex import escape_text

from .. import models
from ..acceptance.answers import PROBLEMS, explained
from ..robots import ARM3
from ..trace.test_constraints import SLOT
from ..trace.test_eom import TOP

FILES = sorted(p.relative_to(PROBLEMS).as_posix() for p in PROBLEMS.rglob("*.dyn"))
needs_tex = pytest.mark.skipif(pdf.engine() is None, reason="no TeX engine installed")

SOURCE = """\
# A slider on a turning rod
#
# The rod turns at w; the slider's distance s is free (50% of the rod's length_max).
constants w, m
coordinates s
frame N
frame B = rotate(N, z, w*t)
point O
point P = O + s*B.x
particle P, mass m
find a_P = acc(P, N) in B
eom kane
"""


@pytest.fixture(scope="module")
def slider():
    model = dynsym.parse(SOURCE)
    return model, dynsym.derive(model, explain=True)


def test_the_document_reads_like_a_worked_solution(slider):
    text = document(*slider, SOURCE)
    assert r"\title{A slider on a turning rod}" in text
    assert r"50\% of the rod's length\_max" in text          # the statement, escaped
    assert text.index(r"\section*{The model}") < text.index(r"\section*{Results}") \
        < text.index(r"\section*{Equations of motion}")
    assert "Five-term acceleration in a moving frame (1.66): moving frame B with origin O" \
        in text
    assert r"\text{(Coriolis acceleration)}" in text
    assert r"m \ddot{s}" in text                            # dot notation
    assert text.rstrip().endswith(r"\end{document}")


def test_equations_in_declared_speeds_say_so():
    """(the document said "in the coordinates a, b, c" above equations in w1', ...)"""
    source = ("constants A > 0, B > 0, C > 0\ncoordinates a, b, c\nframe N\n"
              "frame D = euler(N, xyz, a, b, c) speeds w1, w2, w3\npoint O\n"
              "body s: frame D, center O, mass 1, inertia A, B, C\neom kane")
    model = dynsym.parse(source)
    assert "Kane's equations, in the speeds $w_{1}$, $w_{2}$, $w_{3}$:" in \
        document(model, dynsym.derive(model), source)


def test_markdown_has_the_same_content_with_dollar_math(slider):
    text = document(*slider, SOURCE, "markdown")
    assert text.startswith("# A slider on a turning rod\n")
    assert r"### \[1\] a\_P = acc(P, N) in B" in text
    assert text.count("$$") % 2 == 0 and "\\begin{aligned}" in text
    assert "\\section" not in text



@pytest.mark.parametrize("fmt, heading", [
    ("latex", r"\subsection*{[1] acc(P, N) via B from Q in B}"),
    ("markdown", r"### \[1\] acc(P, N) via B from Q in B")])
def test_a_decomposition_is_headed_by_its_via_clause(fmt, heading):
    """The heading said ``acc(P, N) in B``: not which moving frame and origin the terms
    below it are of."""
    source = SOURCE.replace("find a_P = acc(P, N) in B", "point Q = O + B.y\n"
                            "find acc(P, N) via B from Q in B")
    model = dynsym.parse(source)
    text = document(model, dynsym.derive(model), source, fmt)
    assert heading in text
    assert r"\operatorname{acc}\left(P, N\right)\ \text{via }B\text{ from }Q &= " in text

NEWTON = "# A symmetric top\n" + TOP + "eom newton\n"
SLOT_DOCUMENT = "# A particle in a slot x' = 2 y'\n" + SLOT + "eom newton\n"


@pytest.fixture(scope="module")
def top():
    model = dynsym.parse(NEWTON)
    return model, dynsym.derive(model, explain=True)


@pytest.mark.parametrize("fmt", ["latex", "markdown"])
def test_the_newton_euler_steps_are_in_the_document(top, fmt):
    text = document(*top, NEWTON, fmt)
    for words in ["Free-body diagram: loads at point G", "Newton's second law m a = F for body top",
                  "Euler's equation about the mass centre G", r"Newton-Euler equation for $\dot{\psi}$"]:
        assert words in text
    assert r"\text{(gyroscopic term w x H of body top)}" in text
    assert r"\dot{\vec H}_{G}" in text and r"\hat{\mathbf{x}}_{B}" in text    # in B's basis


@pytest.mark.parametrize("fmt", ["latex", "markdown"])
def test_the_constraint_steps_are_in_the_document(fmt):
    model = dynsym.parse(SLOT_DOCUMENT)
    text = document(model, dynsym.derive(model, explain=True), SLOT_DOCUMENT, fmt)
    for words in ["Motion constraint 1 (= 0)", r"Dependent speed $\dot{y}$, solved",
                  r"Constrained equation for $\dot{x}$ (= 0): the equation of $\dot{x}$ plus "
                  r"each dependent speed's equation times the coefficient of $\dot{x}$ in that "
                  "speed",
                  r"\text{(equation of the dependent speed y')}",
                  "Constraint 1 at acceleration level (= 0)"]:
        assert words in text
    for log in ("E_d", "M u' - f", "u_d = C u_i"):      # worded as a textbook, not a log
        assert log not in text


def test_escape_text_makes_every_special_character_safe():
    assert escape_text("a_b {c} 5% #1 $x ^2 ~ \\") == (
        r"a\_b \{c\} 5\% \#1 \$x \textasciicircum{}2 \textasciitilde{} \textbackslash{}")
    assert escape_text("θ") == r"\textless{}GREEK SMALL LETTER THETA\textgreater{}"
    # pdfLaTeX's default text font sets < > | as ¡ ¿ and a dash (a comment's V'' < 0)
    assert escape_text("a < b > c | d") == r"a \textless{} b \textgreater{} c \textbar{} d"


#: How far (pt) a line may stick out of the page before it counts as running off it.
SLACK = 3.0
#: Problem files with a line TeX cannot break, and why.
UNBREAKABLE = {"appendix/appendix_inertia_transfer.dyn":
               "its inertia matrix about O in R is a 3x3 matrix of long fractions, wider than "
               "the page (matrices are not broken)",
               "ch2/ex2_05b_damping_regimes_in_rotating_slot.dyn":
               "its solutions are piecewise values (cases) with long branches, which are not "
               "broken"}


def _fits(log) -> bool:
    return max(pdf.overfull(log.read_text(encoding="latin-1")), default=0.0) <= SLACK


@needs_tex
@pytest.mark.parametrize("name", FILES)
def test_every_problem_compiles_within_the_page(name, tmp_path):
    model, results = explained(name)
    source = (PROBLEMS / name).read_text(encoding="utf-8")
    log = tmp_path / "solution.log"
    target = pdf.compile_pdf(document(model, results, source), tmp_path / "solution.pdf",
                             log=log)
    assert target.read_bytes().startswith(b"%PDF")
    assert _fits(log) != (name in UNBREAKABLE), UNBREAKABLE.get(name, "a line runs off the page")


@needs_tex
def test_the_equations_of_a_long_chain_fit_the_page(tmp_path):
    """The 4-link pendulum's document: each equation of motion's two sides wider than the
    page, broken (the same document read back: test_printed_equations)."""
    source = models.chain(4)
    model = dynsym.parse(source)
    log = tmp_path / "chain.log"
    tex = document(model, dynsym.derive(model, explain=True, simplify=False), source)
    pdf.compile_pdf(tex, tmp_path / "chain.pdf", log=log)
    assert r"\left." in tex and r"&\quad = " in tex        # broken brackets, long left sides
    assert _fits(log)


@needs_tex
def test_the_equations_of_a_robot_fit_the_page(tmp_path):
    """The closed-form equations of motion of a 2-joint arm from URDF (tests/build's 3-joint
    arm, its prismatic joint welded): products of long sums, broken inside their brackets."""
    from dynsym.build.robot_text import joint_torques, robot_dsl
    from dynsym.build.urdf import read_urdf
    from dynsym.output.document import LatexWriter
    from dynsym.output.result_latex import eom_rows
    robot = read_urdf(ARM3.read_bytes(), "arm3.urdf", ["slide"])
    model = dynsym.parse(robot_dsl(robot, "arm3.urdf", joint_torques(robot, [])))
    writer = LatexWriter()
    rows = eom_rows(dynsym.derive(model).eom)
    log = tmp_path / "arm.log"
    pdf.compile_pdf(writer.begin("arm") + writer.math(rows) + writer.end(),
                    tmp_path / "arm.pdf", log=log)
    assert len(rows) > 40 and any(row.startswith("&\\quad \\left.") for row in rows)
    assert _fits(log)


@needs_tex
def test_the_command_writes_the_tex_and_the_pdf(tmp_path):
    out = tmp_path / "solution.tex"
    problem = PROBLEMS / "ch1" / "ex1_10_particle_on_platform_rotating_frame.dyn"
    assert main(["latex", str(problem), "-o", str(out), "--pdf"]) == EXIT_OK
    assert out.read_text(encoding="utf-8").startswith(r"\documentclass")
    assert out.with_suffix(".pdf").read_bytes().startswith(b"%PDF")


@needs_tex
def test_an_output_named_pdf_is_typeset_with_its_tex_beside_it(tmp_path):
    out = tmp_path / "solution.pdf"
    problem = PROBLEMS / "ch1" / "ex1_10_particle_on_platform_rotating_frame.dyn"
    assert main(["latex", str(problem), "-o", str(out)]) == EXIT_OK
    assert out.read_bytes().startswith(b"%PDF")
    assert out.with_suffix(".tex").read_text(encoding="utf-8").startswith(r"\documentclass")


def test_markdown_cannot_be_typeset_as_a_pdf(tmp_path, capsys):
    path = tmp_path / "slider.dyn"
    path.write_text(SOURCE, encoding="utf-8")
    assert main(["latex", str(path), "--format", "markdown", "-o",
                 str(tmp_path / "x.pdf")]) == EXIT_INPUT
    assert "--pdf needs the LaTeX format" in capsys.readouterr().err


def test_the_command_prints_markdown(tmp_path, capsys):
    path = tmp_path / "slider.dyn"
    path.write_text(SOURCE, encoding="utf-8")
    assert main(["latex", str(path), "--format", "markdown"]) == EXIT_OK
    assert capsys.readouterr().out.startswith("# A slider on a turning rod")


def test_pdf_needs_a_tex_file(tmp_path, capsys):
    path = tmp_path / "slider.dyn"
    path.write_text(SOURCE, encoding="utf-8")
    assert main(["latex", str(path), "--pdf"]) == EXIT_INPUT
    assert "--pdf needs the LaTeX format and an output file" in capsys.readouterr().err


def test_no_tex_engine_is_a_clear_error(monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))          # an empty PATH: no engine on it
    with pytest.raises(ToolError) as info:
        pdf.compile_pdf("\\documentclass{article}", tmp_path / "x.pdf")
    assert "no TeX engine is installed" in info.value.diagnostics[0].message


@needs_tex
def test_a_tex_failure_reports_the_end_of_the_log(tmp_path):
    with pytest.raises(ToolError) as info:
        pdf.compile_pdf("\\documentclass{article}\\begin{document}\\undefinedmacro"
                        "\\end{document}", tmp_path / "x.pdf")
    assert "Undefined control sequence" in info.value.diagnostics[0].message


def _hostile(secret) -> str:
    """The slider under comments that try to leave the listing (verbatim, flushleft or a
    Markdown fence) and read ``secret`` into the document, or write raw HTML."""
    return (f"# Title \\input{{{secret}}} <script>alert(1)</script>\n"
            f"# [link](javascript:alert(1)) $\\input{{{secret}}}$ *x*\n"
            + SOURCE.replace("constants w, m", f"constants w, m  # \\end{{verbatim}}"
                             f"\\input{{{secret}}}\\begin{{verbatim}}\n"
                             f"# \\end{{flushleft}}\\input{{{secret}}}\x07\n"
                             "# ```\n# <img src=x onerror=alert(1)>\n# ````"))


def _pdf_text(pdf_bytes: bytes) -> str:
    """The strings a PDF shows, from its (deflated) page content streams: not from its
    fonts' programs (``/Length1``), images, object or cross-reference streams, whose
    bytes are no text (the CI run of 2026-12-25 found the secret's digits in this
    extraction once, and 7 runs here did not: read from the pages alone, a digit string
    is the page's)."""
    import re
    import zlib
    shown = []
    for header, stream in re.findall(rb"<<((?:[^<>]|<<[^<>]*>>)*)>>\s*stream\r?\n(.*?)\r?\nendstream",
                                     pdf_bytes, re.S):
        if re.search(rb"/Length1|/Type\s*/(XRef|ObjStm|XObject)|/Subtype\s*/Image", header):
            continue
        try:
            content = zlib.decompress(stream)
        except zlib.error:
            continue
        shown += re.findall(rb"\(((?:\\.|[^\\)])*)\)", content)
    return b"".join(shown).decode("latin-1")


def test_a_hostile_comment_stays_text_in_the_latex(tmp_path):
    source = _hostile(tmp_path / "secret.txt")
    model = dynsym.parse(source)
    text = document(model, dynsym.derive(model, explain=True), source)
    assert "\\input" not in text and "\\end{verbatim}" not in text
    assert text.count("\\end{flushleft}") == 1 and "\x07" not in text
    assert r"\textbackslash{}input\{" in text


@needs_tex
@pytest.mark.parametrize("hostile", [
    pytest.param(_hostile, id="every trick"),
    pytest.param(lambda secret: SOURCE + f"# \\end{{verbatim}}\\input{{{secret}}}"
                 "\\begin{verbatim}\n", id="verbatim")])
def test_a_hostile_comment_does_not_put_a_file_into_the_pdf(tmp_path, hostile):
    secret = tmp_path / "secret.txt"
    secret.write_text("31415926535\n", encoding="utf-8")
    shown = tmp_path / "shown.pdf"
    pdf.compile_pdf("\\documentclass{article}\\begin{document}31415926535\\end{document}",
                    shown)
    assert "31415926535" in _pdf_text(shown.read_bytes())     # the check sees shown text
    source = hostile(secret)
    model = dynsym.parse(source)
    target = pdf.compile_pdf(document(model, dynsym.derive(model, explain=True), source),
                             tmp_path / "solution.pdf")
    text = _pdf_text(target.read_bytes())
    assert "31415926535" not in text and "input" in text      # the comment shown as text


@needs_tex
@pytest.mark.parametrize("body", [
    "\\input{SECRET}",                                        # reading by absolute path
    "\\newread\\f\\openin\\f=SECRET \\read\\f to\\x \\x",
    "\\immediate\\write18{touch MARK}done",                   # running a command
    "\\newwrite\\f\\immediate\\openout\\f=MARK \\immediate\\write\\f{x}done",
])
def test_tex_runs_restricted_to_its_directory(tmp_path, body):
    """The document itself tries to read a file outside TeX's directory, write one there,
    or run a command: TeX refuses (a ToolError) or does nothing."""
    secret, mark = tmp_path / "secret.txt", tmp_path / "mark"
    secret.write_text("31415926535\n", encoding="utf-8")
    tex = ("\\documentclass{article}\\begin{document}"
           + body.replace("SECRET", str(secret)).replace("MARK", str(mark))
           + "\\end{document}")
    try:
        target = pdf.compile_pdf(tex, tmp_path / "x.pdf")
    except ToolError:
        pass
    else:
        assert "31415926535" not in _pdf_text(target.read_bytes())
    assert not mark.exists()


def test_a_hostile_comment_stays_text_in_the_markdown(tmp_path):
    source = _hostile("/secret.txt")
    model = dynsym.parse(source)
    text = document(model, dynsym.derive(model, explain=True), source, "markdown")
    assert text.startswith(r"# Title \\input{/secret.txt} \<script\>alert(1)\</script\>")
    assert r"\[link\](javascript:alert(1)) \$\\input{/secret.txt}\$ \*x\*" in text
    listing = text.split("## The model\n", 1)[1].lstrip("\n")
    fence = listing.split("\n", 1)[0]
    assert fence == "`````"                             # longer than the comment's ````
    assert listing.split("\n", 1)[1].split("\n" + fence + "\n")[0] == source.rstrip()
    outside = text.replace(listing.split("\n" + fence + "\n")[0], "")
    assert "<img" not in outside and "<script" not in outside.replace(r"\<script", "")


def test_long_math_is_set_in_environments_tex_can_hold():
    """A robot's closed-form equations ran to an ``align*`` of 4453 lines, beyond TeX's main
    memory (pdflatex: "TeX capacity exceeded"): the rows are set in environments of at
    most ALIGN_LINES lines, in order, each line whole."""
    from dynsym.output.document import ALIGN_LINES, LatexWriter
    rows = [f"x_{{{i}}} &= a_{{{i}}} \\\\\n&\\quad + b_{{{i}}}" for i in range(ALIGN_LINES)]
    tex = LatexWriter().math(rows)
    blocks = re.findall(r"\\begin\{align\*\}\n(.*?)\n\\end\{align\*\}", tex, re.S)
    assert len(blocks) == 2
    lines = [line for block in blocks for line in block.split(" \\\\\n")]
    assert all(len(block.split(" \\\\\n")) <= ALIGN_LINES for block in blocks)
    assert lines == [part for row in rows for part in row.split(" \\\\\n")]


def test_an_impacts_steps_set_their_formulas_as_math_only():
    """The impulse-momentum heading was ASCII in the prose ("M (u+ - u-) = J^T Lambda",
    which its first row sets as math), and the coefficient of restitution a row e = e."""
    model, results = explained("ch4/ex4_05_impacting_cars.dyn")
    text = document(model, results)
    assert "Impulse-momentum:\n" in text and "Restitution:\n" in text
    assert "u+ - u-" not in text and "J u+" not in text
    assert r"M\,(u^+ - u^-) &= J^T \Lambda" in text
    assert not re.search(r"^e &= e\b", text, re.M)


@needs_tex
def test_a_find_no_break_fits_is_set_with_its_widest_sum_named(tmp_path):
    """The dumbbell satellite's frequency (trial9b) ran 216 pt off the page in one
    unbreakable root (it now reads short: its radicands were perfect squares). A root
    of a long fraction of constants of no known sign stays one root: it is set with its
    six-term sum named X_1, defined beneath it."""
    source = (
        "constants a, b, c, d, k\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
        "particle P, mass 1\n"
        "find p = 2*sqrt(2*k*(a^2*sqrt(a^2 + b^2 + c*d) - b^2*sqrt(a^2 - a*b + c^2)"
        " + a*b*sqrt(b^2 + c^2 + a*d) + c*d*sqrt(a^2 + d^2 + b*c) - d^2*sqrt(c^2 + a*b + d^2)"
        " + a*c*sqrt(b^2 + a*c + d^2))/(d*(a^4 + b^3*c + c^2*d^2 + a*d^3)^(3/2)))\n")
    model = dynsym.parse(source)
    log = tmp_path / "root.log"
    tex = document(model, dynsym.derive(model), source)
    pdf.compile_pdf(tex, tmp_path / "root.pdf", log=log)
    assert r"&\text{where}" in tex and "X_{1} &= " in tex
    assert _fits(log)
