"""A complete worked solution of a problem file, as a LaTeX document or as Markdown.

The document gives the problem statement (the file's leading comments, without the
instructor's: :mod:`.statement`), the model as written, the frames' angular velocities and
the masses, then every result in file order
with the steps that produce it (:mod:`dynsym.trace`), and the equations of motion in dot
notation. The two formats share the layout and differ only in their :class:`Writer`.

Examples
--------
>>> import dynsym
>>> source = '''# A rod turning about N.z
... constants l
... coordinates theta
... frame N
... frame A = rotate(N, z, theta)
... point O
... point P = O + l*A.x
... find vel(P, N) in A
... '''
>>> model = dynsym.parse(source)
>>> doc = document(model, dynsym.derive(model, explain=True), source, "markdown")
>>> print(doc.splitlines()[0])
# A rod turning about N.z
"""

from __future__ import annotations

import re
from abc import ABC, abstractmethod

import sympy as sp

from ..expr.simplify import tidy
from .derivation import heading, math_names, named, step_rows
from .latex import escape_text, vector
from .printing import latex, text
from .result_latex import eom_rows, find_rows, solve_rows
from .statement import statement, student_source

#: Method name -> what the equations are called.
METHOD_NAMES = {"kane": "Kane's equations", "lagrange": "Lagrange's equations",
                "newton": "the Newton-Euler equations"}

class Writer(ABC):
    """How the parts of a document are written; subclasses fill in the syntax."""

    @abstractmethod
    def begin(self, title: str) -> str: ...

    @abstractmethod
    def end(self) -> str: ...

    @abstractmethod
    def section(self, title: str) -> str: ...

    @abstractmethod
    def subsection(self, title: str) -> str: ...

    @abstractmethod
    def listing(self, code: str) -> str: ...

    @abstractmethod
    def math(self, rows: list[str]) -> str: ...

    @abstractmethod
    def words(self, words: str) -> str:
        """Plain words for a paragraph, escaped."""

    def paragraph(self, words: str) -> str:
        return self.words(words) + "\n"

    def prose(self, words: str, names: dict[str, str]) -> str:
        """A paragraph whose whole words among ``names`` (a coordinate's or a speed's
        name and its rates as the text writes them, ``theta'``) are set as inline math in
        their LaTeX (``$\\dot{\\theta}$``), the rest as :meth:`words`."""
        return "".join(f"${names[piece]}$" if is_name else self.words(piece)
                       for piece, is_name in named(words, names)) + "\n"


def breakable(words: str) -> str:
    """Text for LaTeX (escaped) whose runs of 16 or more characters without a space (a
    query as written) may break after ``(``, ``,``, ``*``, ``/`` and ``+``.

    Examples
    --------
    >>> print(breakable("f(a) " + "dot(moment(bar,A),R.x)*cos(theta)"))
    f(a) dot(\\allowbreak{}moment(\\allowbreak{}bar,\\allowbreak{}A),\\allowbreak{}R.x)*\\allowbreak{}cos(\\allowbreak{}theta)
    """
    return " ".join(re.sub(r"([(,*/+])", r"\1\\allowbreak{}", escape_text(run)) if len(run) >= 16
                    else escape_text(run) for run in words.split(" "))


#: Characters of a listing's line that fit the page in the text size's typewriter font
#: (0.525 em each, of 45.7 em).
LISTING_WIDTH = 87


#: The most lines of one ``align*`` environment.
ALIGN_LINES = 200


class LatexWriter(Writer):
    """A standalone ``article`` that pdfLaTeX compiles (amsmath only)."""

    def begin(self, title: str) -> str:
        return ("\\documentclass[11pt]{article}\n\\usepackage[utf8]{inputenc}\n"
                "\\usepackage{amsmath,amssymb}\n"
                "\\usepackage[margin=2cm]{geometry}\n\\allowdisplaybreaks\n"
                "\\setlength{\\emergencystretch}{3em}\n"
                f"\\title{{{escape_text(title)}}}\n\\date{{}}\n"
                "\\begin{document}\n\\maketitle\n")

    def end(self) -> str:
        return "\\end{document}\n"

    def section(self, title: str) -> str:
        return f"\\section*{{{escape_text(title)}}}\n"

    def subsection(self, title: str) -> str:
        return f"\\subsection*{{{breakable(title)}}}\n"

    def words(self, words: str) -> str:
        return breakable(words)

    def listing(self, code: str) -> str:
        # not verbatim: a line could end it; each character escaped, spaces kept
        code = code.rstrip().splitlines()
        if max(map(len, code), default=0) <= LISTING_WIDTH:
            lines = [escape_text(line).replace(" ", "~") or "\\mbox{}" for line in code]
            return ("\\begin{flushleft}\\ttfamily\n" + "\\\\\\relax\n".join(lines)
                    + "\n\\end{flushleft}\n")
        # a line wider than the page: each line a paragraph that wraps at its spaces (the
        # indentation kept), its continuation indented
        lines = []
        for line in code:
            body = line.lstrip(" ")
            lines.append("\\hangindent=4em\\hangafter=1 " + "~" * (len(line) - len(body))
                         + (escape_text(body).replace(" ", "\\ ") or "\\mbox{}"))
        return ("\\begin{flushleft}\\ttfamily\n" + "\\par\n".join(lines)
                + "\n\\end{flushleft}\n")

    def math(self, rows: list[str]) -> str:
        """The rows in ``align*`` environments of at most :data:`ALIGN_LINES` lines each:
        TeX holds a whole environment in memory to measure it, and a robot's closed-form
        equations of 4000 lines ran out of it (every line is balanced on its own, so an
        environment may end after any)."""
        lines = re.split(r" ?\\\\\n", " \\\\\n".join(rows))
        return "".join("\\begin{align*}\n" + " \\\\\n".join(lines[i:i + ALIGN_LINES])
                       + "\n\\end{align*}\n" for i in range(0, len(lines), ALIGN_LINES))


#: The characters :func:`escape_markdown` escapes.
MARKDOWN_SPECIALS = frozenset("\\`*_[]<>&$#")


def escape_markdown(words: str) -> str:
    r"""Plain words made safe for Markdown: the characters that start HTML, links, code,
    emphasis, math or headings backslash-escaped (CommonMark), so they show as written.

    Examples
    --------
    >>> print(escape_markdown("<img src=x> [a](b) $x$ *y* #1 `z`"))
    \<img src=x\> \[a\](b) \$x\$ \*y\* \#1 \`z\`
    """
    return "".join("\\" + c if c in MARKDOWN_SPECIALS else c for c in words)


class MarkdownWriter(Writer):
    """Markdown with ``$$ ... $$`` display math (Jupyter, MathJax, KaTeX)."""

    def begin(self, title: str) -> str:
        return f"# {escape_markdown(title)}\n"

    def end(self) -> str:
        return ""

    def section(self, title: str) -> str:
        return f"## {escape_markdown(title)}\n"

    def subsection(self, title: str) -> str:
        return f"### {escape_markdown(title)}\n"

    def words(self, words: str) -> str:
        return escape_markdown(words)

    def listing(self, code: str) -> str:
        # a fence longer than any run of backticks in the code, which so cannot close it
        fence = "`" * max(3, 1 + max(map(len, re.findall("`+", code)), default=0))
        return f"{fence}\n{code.rstrip()}\n{fence}\n"

    def math(self, rows: list[str]) -> str:
        return "$$\n\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}\n$$\n"


WRITERS = {"latex": LatexWriter, "markdown": MarkdownWriter}


def _capital(words: str) -> str:
    return words[:1].upper() + words[1:]


def _frame_rows(model) -> list[str]:
    k = model.kinematics
    rows = []
    for frame in model.frames[1:]:
        omega = k.angvel(frame.name, frame.parent)
        comps = tuple(tidy(c) for c in k.express(omega, frame.name))
        rows.append(rf"\vec{{\omega}}_{{{latex(sp.Symbol(frame.name))}/"
                    rf"{latex(sp.Symbol(frame.parent))}}} &= {vector(comps, frame.name)}")
    return rows


def _mass_rows(model) -> list[str]:
    rows = []
    for mass in model.masses:
        name = latex(sp.Symbol(mass.name))
        if hasattr(mass, "inertia"):
            rows.append(rf"m_{{{name}}} &= {latex(mass.mass)}, \quad "
                        rf"[I_{{{name}}}]_{{{latex(sp.Symbol(mass.frame))}}} = "
                        f"{latex(sp.Matrix(mass.inertia))}"
                        rf" && \text{{about its centre }} {latex(sp.Symbol(mass.center))}")
        else:
            rows.append(rf"m_{{{name}}} &= {latex(mass.mass)} && \text{{particle}}")
    return rows


def _steps_parts(writer: Writer, steps, frame: str | None = None,
                 names: dict | None = None) -> list[str]:
    """Each step under its principle (``names`` set as math there, :meth:`Writer.prose`):
    a derivation's (in ``frame``'s basis) or a closed-form answer's (scalar steps)."""
    parts = []
    for step in steps:
        parts += [writer.prose(_capital(_words(step)) + ":", names or {}),
                  writer.math(step_rows(step, frame))]
    return parts


def _words(step) -> str:
    """A step's heading in the prose: a principle written ``words: plain formula`` with a
    relation keeps its words only, as its first row sets the formula as math (``M (u+ -
    u-) = J^T Lambda`` would be ASCII in the prose)."""
    if step.relation and ": " in step.principle:
        return step.principle.split(": ", 1)[0] + (f": {step.setting}" if step.setting else "")
    return heading(step)


def _result_parts(writer: Writer, item, names: dict) -> list[str]:
    if not hasattr(item, "components"):
        heading = ("Just after the impact" if item.kind == "impact" else "Solved at")
        return ([writer.subsection(f"{heading} {item.instant}")]
                + _steps_parts(writer, item.steps, names=names)
                + [writer.math(solve_rows(item))])
    title = f"[{item.index}] " + (f"{item.name} = " if item.name else "") + item.asked
    if item.is_vector:
        title += f" in {item.frame}"
    parts = [writer.subsection(title)]
    if item.derivation is not None and item.derivation.steps:
        parts += _steps_parts(writer, item.derivation.steps, item.derivation.frame, names)
        parts.append(writer.paragraph("Result:"))
    parts += _steps_parts(writer, item.steps, names=names)
    parts.append(writer.math(find_rows(item.shown())))
    return parts


def document(model, results, source: str = "", fmt: str = "latex") -> str:
    """The worked solution of ``model`` from its ``results`` (derived with
    ``explain=True`` for the steps), in format ``fmt`` (``latex`` or ``markdown``).

    Parameters
    ----------
    model : Model
    results : Results
    source : str
        The problem file's text: its leading comments become the statement (its first
        sentence the title), instructor-only comments (``##``) left out.
    fmt : str
        A key of :data:`WRITERS`.
    """
    writer = WRITERS[fmt]()
    names = math_names(v.function for v in (*model.coordinates, *model.speeds))
    title, paragraphs = statement(source)
    parts = [writer.begin(title)]
    parts += [writer.paragraph(p) for p in paragraphs]
    if source:
        parts += [writer.section("The model"), writer.listing(student_source(source))]
    if len(model.frames) > 1:
        parts += [writer.section("Frames"),
                  writer.paragraph("The angular velocity of each frame relative to its "
                                   "parent:"),
                  writer.math(_frame_rows(model))]
    if model.masses:
        parts += [writer.section("Masses"), writer.math(_mass_rows(model))]
    if results.items:
        parts.append(writer.section("Results"))
        for item in results.items:
            parts += _result_parts(writer, item, names)
    if results.eom is not None:
        eom = results.eom
        unknowns = (f"the speeds {', '.join(text(u) for u in eom.speeds)}" if eom.speeds
                    else f"the coordinates {', '.join(str(q.func) for q in eom.coordinates)}")
        parts.append(writer.section("Equations of motion"))
        if results.eom_derivation is not None:
            parts += _steps_parts(writer, results.eom_derivation.steps, names=names)
        parts += [writer.prose(_capital(METHOD_NAMES.get(eom.method, eom.method))
                               + f", in {unknowns}:", names),
                  writer.math(eom_rows(results.eom))]
    parts.append(writer.end())
    return "\n".join(parts)
