r"""An estimate of how wide a piece of math LaTeX sets, in ems of the text font, so that
long equations can be broken inside the page before TeX sees them.

The estimate reads the LaTeX the printers of :mod:`.printing` write, token by token:
letters and digits about half an em, binary operators and relations with their spaces,
operator names (``\cos``) upright letter by letter, sub- and superscripts at script size,
a fraction as its wider part, accents and fonts (``\dot``, ``\mathbf``) as what they
carry, ``\left``/``\right`` as their delimiter alone. It errs on the wide side; TeX's own
log (an ``Overfull \hbox``) is the test of whether a line fits.

Examples
--------
>>> round(width(r"\cos{\left(\theta \right)}"), 1)
3.1
>>> width("x_{1}") < width("x 1")
True
>>> width(r"\begin{matrix}a & b\\c & d\end{matrix}") < width("a b c d") + 1.5
True
"""

from __future__ import annotations

import re

#: Tokens: a control word, a control symbol, or one character.
_TOKEN = re.compile(r"\\[A-Za-z]+|\\.|\S", re.S)
#: Widths in em of math italic letters (Computer Modern's, rounded), of an upright
#: letter or digit (:data:`LETTER`) and of capitals.
ITALIC = dict(zip("abcdefghijklmnopqrstuvwxyz",
                  (0.53, 0.43, 0.43, 0.52, 0.47, 0.49, 0.48, 0.58, 0.35, 0.41, 0.52, 0.30,
                   0.88, 0.60, 0.49, 0.50, 0.45, 0.45, 0.47, 0.36, 0.57, 0.49, 0.72, 0.57,
                   0.49, 0.47)))
LETTER, CAPITAL = 0.5, 0.75
#: Widths in em of other characters and of control sequences.
GLYPHS = {"+": 1.25, "-": 1.25, "=": 1.35, "<": 1.35, ">": 1.35, ",": 0.45, ";": 0.45,
          "(": 0.4, ")": 0.4, "[": 0.3, "]": 0.3, "|": 0.3, ".": 0.3, "/": 0.5, "!": 0.3,
          "'": 0.3, "&": 0.0, "~": 0.33,
          r"\,": 0.17, r"\:": 0.22, r"\;": 0.28, r"\!": -0.17, r"\ ": 0.33,
          r"\quad": 1.0, r"\qquad": 2.0, r"\cdot": 0.8, r"\times": 1.25, r"\pm": 1.25,
          r"\mp": 1.25, r"\leq": 1.35, r"\geq": 1.35, r"\neq": 1.35, r"\approx": 1.35,
          r"\infty": 1.0, r"\partial": 0.6, r"\{": 0.5, r"\}": 0.5, r"\%": 0.8,
          r"\_": 0.5, r"\&": 0.8, r"\#": 0.8, r"\$": 0.5, r"\vec": 0.0, r"\hat": 0.0}
#: Control words that set their one argument at its own width (accents, fonts).
CARRIERS = frozenset({"dot", "ddot", "dddot", "ddddot", "hat", "vec", "bar", "tilde",
                      "mathbf", "mathrm", "mathit", "mathcal", "boldsymbol", "overline",
                      "mathsf", "mathtt"})
#: Control words whose argument is set as upright text.
TEXTS = frozenset({"text", "operatorname", "textrm", "mbox"})
#: Script size relative to the text size.
SCRIPT = 0.7


class _Reader:
    """A cursor over the tokens of one piece of LaTeX."""

    def __init__(self, tex: str):
        self.tokens = _TOKEN.findall(tex)
        self.at = 0

    def next(self) -> str | None:
        if self.at >= len(self.tokens):
            return None
        self.at += 1
        return self.tokens[self.at - 1]

    def group(self) -> float:
        """The width of the next argument: a braced group, or one token."""
        token = self.next()
        if token == "{":
            return self.until("}")
        return 0.0 if token is None else self.one(token)

    def raw_group(self) -> str:
        """The next braced argument's text, unset (for text-mode arguments)."""
        if self.next() != "{":
            return ""
        depth, start = 1, self.at
        while self.at < len(self.tokens) and depth:
            depth += {"{": 1, "}": -1}.get(self.tokens[self.at], 0)
            self.at += 1
        return "".join(self.tokens[start:self.at - 1])

    def until(self, stop: str | None) -> float:
        total = 0.0
        while (token := self.next()) is not None and token != stop:
            total += self.one(token)
        return total

    def table(self) -> float:
        """The width of an environment's body (a matrix, cases) up to its ``\\end``: its
        widest row, each cell as wide as the widest in its column, a quad between."""
        rows, row, cell = [], [], 0.0
        while (token := self.next()) not in (None, r"\end"):
            if token in ("&", r"\\"):
                row.append(cell)
                cell = 0.0
                if token == r"\\":
                    rows.append(row)
                    row = []
            else:
                cell += self.one(token)
        rows.append(row + [cell])
        self.at -= token is not None                   # \end is read by the caller
        columns = [max(row[i] if i < len(row) else 0.0 for row in rows)
                   for i in range(max(map(len, rows)))]
        return sum(columns) + 1.0 * (len(columns) - 1) + 0.5

    def one(self, token: str) -> float:
        """The width of ``token`` and of the arguments it takes."""
        if token == "{":
            return self.until("}")
        if token in ("^", "_"):
            return SCRIPT * self.group()
        if token in (r"\left", r"\right"):
            delimiter = self.next()
            return 0.0 if delimiter == "." else GLYPHS.get(delimiter, 0.4)
        if token in GLYPHS:
            return GLYPHS[token]
        if not token.startswith("\\") or len(token) == 2:
            return ITALIC.get(token, CAPITAL if token.isupper() else LETTER)
        name = token[1:]
        if name in ("frac", "dfrac", "tfrac", "binom"):
            return max(self.group(), self.group()) + 0.3
        if name == "sqrt":
            return self.group() + 0.9
        if name in CARRIERS:
            return self.group()
        if name in TEXTS:
            return LETTER * len(self.raw_group())
        if name == "begin":
            self.raw_group()
            return self.table()
        if name == "end":
            self.raw_group()
            return 0.0
        if len(name) > 2 and name.islower() and name not in _SYMBOL_WORDS:
            return LETTER * len(name) + 0.17          # \cos, \sin, \log: upright words
        return 0.6                                     # a Greek letter or a symbol


#: Control words longer than two letters that set one symbol, not an upright word.
_SYMBOL_WORDS = frozenset({"alpha", "beta", "gamma", "delta", "epsilon", "varepsilon",
                           "zeta", "eta", "theta", "vartheta", "iota", "kappa", "lambda",
                           "mu", "nu", "xi", "pi", "varpi", "rho", "varrho", "sigma",
                           "varsigma", "tau", "upsilon", "phi", "varphi", "chi", "psi",
                           "omega", "hbar", "ell", "nabla", "cdots", "ldots", "prime",
                           "wedge", "vee", "circ", "bullet", "star", "dagger", "to",
                           "rightarrow", "mapsto", "sum", "prod", "int", "oint"})


def width(tex: str) -> float:
    r"""The estimated width of math ``tex`` in ems of an 11 pt text font.

    Examples
    --------
    >>> width(r"\dot{\theta}^{2}") < width(r"\dot{\theta} \theta")
    True
    """
    return _Reader(tex).until(None)
