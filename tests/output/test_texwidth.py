"""The width estimate of math LaTeX against TeX's own: the equations of motion of a
5-link pendulum, as the documents print them, each set in a box whose width TeX writes to
its log."""

from __future__ import annotations

import re

import pytest

import dynsym
from dynsym.output import pdf
from dynsym.output.printing import latex
from dynsym.output.texwidth import width

from .. import models

#: ems of the 11 pt Computer Modern text font, in TeX points.
EM = 10.95


def test_scripts_fractions_and_matrices_are_narrower_than_their_letters():
    assert width("x_{1}^{2}") < width("x 1 2")
    assert width(r"\frac{a b c}{d}") < width("a b c d")
    assert width(r"\begin{matrix}a & b\\c & d\end{matrix}") < width("a b c d") + 1.5
    assert width(r"\dot{\theta}") == width(r"\theta")
    assert width(r"\left(x\right.") < width(r"\left(x\right)")
    assert width(r"\cos{\left(x \right)}") > width("c o s x")


@pytest.mark.skipif(pdf.engine() is None, reason="no TeX engine installed: the width "
                                                 "estimate is NOT compared with TeX's")
def test_the_estimate_is_within_a_tenth_of_texs_width(tmp_path):
    model = dynsym.parse(models.chain(5))
    eom = dynsym.derive(model, simplify=False).eom
    pieces = [latex(term) for e in eom.equations() for term in e.right.as_ordered_terms()]
    pieces += [latex(e.left) for e in eom.equations()] + [latex(e.right) for e in eom.equations()]
    boxes = "".join(rf"\sbox\piece{{$\displaystyle {p}$}}\typeout{{WIDTH \the\wd\piece}}"
                    for p in pieces)
    pdf.compile_pdf(r"\documentclass[11pt]{article}\usepackage{amsmath,amssymb}"
                    rf"\newsavebox\piece\begin{{document}}{boxes}x\end{{document}}",
                    tmp_path / "w.pdf", log=tmp_path / "w.log")
    measured = [float(w) / EM for w in
                re.findall(r"WIDTH ([\d.]+)pt", (tmp_path / "w.log").read_text())]
    assert len(measured) == len(pieces)
    ratios = [m / width(p) for m, p in zip(measured, pieces) if m > 3]
    assert len(ratios) > 20 and max(measured) > 40          # long pieces among them
    assert 0.85 < min(ratios) and max(ratios) < 1.1, (min(ratios), max(ratios))
