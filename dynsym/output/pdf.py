"""Compile a LaTeX document to PDF with the TeX engine installed on the machine.

Examples
--------
>>> engine() in (None, "pdflatex", "lualatex", "xelatex")
True
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from ..errors import Diagnostic, ToolError

#: Engines tried in order; the documents need nothing beyond amsmath and geometry.
ENGINES = ("pdflatex", "lualatex", "xelatex")


def engine() -> str | None:
    """The first TeX engine found on the ``PATH``, or ``None``."""
    return next((name for name in ENGINES if shutil.which(name)), None)


def compile_pdf(tex: str, target: Path, timeout: float = 120.0) -> Path:
    """Typeset ``tex`` and write the PDF to ``target``.

    Raises
    ------
    ToolError
        When no TeX engine is installed, or when it fails (with the end of its log).
    """
    program = engine()
    if program is None:
        raise ToolError(Diagnostic("no TeX engine is installed (looked for "
                                   + ", ".join(ENGINES) + ")",
                                   hint="install one (e.g. Debian's texlive-latex-base) "
                                        "or typeset the .tex file elsewhere"))
    with tempfile.TemporaryDirectory() as work:
        source = Path(work) / "document.tex"
        source.write_text(tex, encoding="utf-8")
        try:
            run = subprocess.run([program, "-interaction=nonstopmode", "-halt-on-error",
                                  source.name], cwd=work, capture_output=True, text=True,
                                 timeout=timeout, errors="replace")
        except subprocess.TimeoutExpired:
            raise ToolError(Diagnostic(f"{program} took longer than {timeout:g} s")) from None
        if run.returncode != 0:
            log = [line for line in run.stdout.splitlines() if line.strip()]
            raise ToolError(Diagnostic(f"{program} failed:\n    " + "\n    ".join(log[-12:])))
        shutil.copyfile(Path(work) / "document.pdf", target)
    return target
