"""Display in Jupyter beyond each result's own ``_repr_latex_``, switched on by the user.

:func:`init_printing` registers LaTeX formatters with the running IPython shell (and
nothing at import, so a plain ``import dynsym`` changes no global state): sympy
expressions taken out of results print in dot notation (``\\dot{\\theta}`` rather than
``\\frac{d}{dt} \\theta{\\left(t \\right)}``), and tuples and lists of results (equations
of motion among them) display as one LaTeX block. The ``text/plain`` form is left as it is.

Examples
--------
>>> import sympy as sp
>>> from dynsym.model.symbols import coordinate, derivative
>>> theta = coordinate("theta")
>>> latex_of(sp.sin(theta) * derivative(theta, 1))
'\\\\sin{\\\\left(\\\\theta \\\\right)} \\\\dot{\\\\theta}'
>>> import dynsym
>>> results = dynsym.derive(dynsym.parse('''
... coordinates x
... frame N
... point O
... point P = O + x*N.x
... find v = vel(P, N) in N
... find s = speed(P, N)
... '''))
>>> print(latex_of((results["v"], results["s"])))
\\begin{gathered}v = \\operatorname{vel}\\left(P, N\\right) = \\dot{x}\\,\\hat{\\mathbf{x}}_{N} \\\\
s = \\operatorname{speed}\\left(P, N\\right) = \\left|{\\dot{x}}\\right|\\end{gathered}
>>> latex_of((results["v"], "a string")) is None       # left to IPython's own display
True
>>> init_printing()                                   # outside IPython: nothing to do
False
"""

from __future__ import annotations

import sympy as sp

from .output.printing import latex

_INLINE = "$\\displaystyle "
_ALIGN = ("\\begin{align*}", "\\end{align*}")


def _inline(value) -> str | None:
    """The math of a value whose ``_repr_latex_`` is one inline formula, or an ``align*``
    block (a model's results) made an ``aligned`` one."""
    shown = value._repr_latex_().strip()
    if shown.startswith(_INLINE) and shown.endswith("$"):
        return shown[len(_INLINE):-1]
    if shown.startswith(_ALIGN[0]) and shown.endswith(_ALIGN[1]):
        return "\\begin{aligned}" + shown[len(_ALIGN[0]):-len(_ALIGN[1])] + "\\end{aligned}"
    return None


def latex_of(value) -> str | None:
    """LaTeX math (without ``$``) for a sympy expression in dot notation, a dynsym result
    (equations of motion included), or a non-empty tuple or list of them; ``None`` for anything else
    (IPython then displays it as it would)."""
    if isinstance(value, (tuple, list)):
        parts = [latex_of(item) for item in value]
        if not parts or None in parts:
            return None
        return "\\begin{gathered}" + " \\\\\n".join(parts) + "\\end{gathered}"
    if isinstance(value, sp.Basic):
        return latex(value)
    if hasattr(value, "_repr_latex_"):
        return _inline(value)
    return None


def _display(value) -> str | None:
    math = latex_of(value)
    return None if math is None else f"$\\displaystyle {math}$"


def init_printing(shell=None) -> bool:
    """Display sympy expressions in dot notation, and tuples and lists of results as LaTeX,
    in the IPython ``shell`` (default: the running one).

    Returns
    -------
    bool
        False when there is no IPython shell (a plain Python session), True otherwise.
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:
            return False
        shell = get_ipython()
    if shell is None:
        return False
    formatter = shell.display_formatter.formatters["text/latex"]
    for kind in (sp.Basic, tuple, list):
        formatter.for_type(kind, _display)
    return True
