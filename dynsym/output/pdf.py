"""Compile a LaTeX document to PDF with the TeX engine installed on the machine, in a
temporary directory, with shell escape off and file access restricted to that directory
(``openin_any`` and ``openout_any`` paranoid): a document cannot read or write other files
or run commands, whatever text it holds.

Examples
--------
>>> engine() in (None, "pdflatex", "lualatex", "xelatex")
True
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from ..errors import Diagnostic, ToolError

#: Engines tried in order (the documents need nothing beyond amsmath and geometry), with
#: the options that turn off their means of running commands.
ENGINES = {"pdflatex": ("-no-shell-escape",),
           "lualatex": ("-no-shell-escape", "--safer", "--nosocket"),
           "xelatex": ("-no-shell-escape",)}

#: kpathsea's settings that keep TeX to files in its working directory (and its own).
RESTRICTED = {"openin_any": "p", "openout_any": "p", "shell_escape": "f"}


def engine() -> str | None:
    """The first TeX engine found on the ``PATH``, or ``None``."""
    return next((name for name in ENGINES if shutil.which(name)), None)


def overfull(log: str) -> list[float]:
    r"""How far (pt) each box TeX's ``log`` reports overfull sticks out: a line of a
    paragraph or of an equation wider than the page.

    Examples
    --------
    >>> overfull("Overfull \\hbox (12.5pt too wide) at line 9\nOverfull \\vbox (1pt")
    [12.5]
    """
    return [float(x) for x in re.findall(r"^Overfull \\hbox \(([\d.]+)pt too wide\)", log, re.M)]


def compile_pdf(tex: str, target: Path, timeout: float = 120.0,
                log: Path | None = None) -> Path:
    """Typeset ``tex`` and write the PDF to ``target`` (and TeX's log to ``log``: see
    :func:`overfull`).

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
            run = subprocess.run([program, *ENGINES[program], "-interaction=nonstopmode",
                                  "-halt-on-error", source.name], cwd=work,
                                 env={**os.environ, **RESTRICTED}, capture_output=True,
                                 text=True, timeout=timeout, errors="replace")
        except subprocess.TimeoutExpired:
            raise ToolError(Diagnostic(f"{program} took longer than {timeout:g} s")) from None
        if run.returncode != 0:
            log = [line for line in run.stdout.splitlines() if line.strip()]
            raise ToolError(Diagnostic(f"{program} failed:\n    " + "\n    ".join(log[-12:])))
        shutil.copyfile(Path(work) / "document.pdf", target)
        if log is not None:
            shutil.copyfile(Path(work) / "document.log", log)
    return target
