"""The problem files of one trial folder (``trial/``, ``trial2/``, ``trial3/``), by name:
derived once per session, compared with a sympy.physics.mechanics reference, and the
checker's verdict on an answer to one of their results."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from .mechanics import agree, derived


def symbols(model, names: str) -> list:
    """The model's constants named in ``names`` (separated by spaces), as symbols."""
    return [model.constant(n).symbol for n in names.split()]


def rates(model) -> list:
    """``(q, q')`` of each of the model's coordinates, in order."""
    from dynsym.model.symbols import derivative
    return [(q.function, derivative(q.function, 1)) for q in model.coordinates]


def given(model) -> dict:
    """The constants the file gives a value (g), as numbers."""
    return {c.symbol: float(c.value) for c in model.constants if c.value is not None}


def named(values: dict) -> dict:
    """Values by dynsym's constants, keyed by plain sympy symbols of the same names."""
    import sympy as sp
    return {sp.Symbol(s.name): v for s, v in values.items()}


def run(capsys, *arguments) -> str:
    """What ``dynsym ARGUMENTS`` prints (it must succeed)."""
    from dynsym.cli import main
    capsys.readouterr()
    assert main([*arguments]) == 0
    return capsys.readouterr().out


@functools.cache
def _reference(path: Path):
    from dynsym.check.reference import reference
    return reference(derived(path)[0])


@dataclass(frozen=True)
class Trial:
    """A folder of problem files, each named by its stem."""

    folder: Path

    def path(self, name: str) -> Path:
        return self.folder / f"{name}.dyn"

    def derived(self, name: str):
        """The problem's model and its results (derived once per session)."""
        return derived(self.path(name))

    def simulated(self, capsys, folder: Path, name: str, *options):
        """``dynsym simulate`` of the problem with ``options``: its CSV, by column."""
        import numpy as np
        out = folder / f"{name}.csv"
        run(capsys, "simulate", str(self.path(name)), *options, "-o", str(out), "--no-progress")
        return np.genfromtxt(out, delimiter=",", names=True, deletechars="")

    def agree(self, name: str, reference, signed_constants=()):
        """The problem's equations and the reference's accelerations agree at random
        signed states (:func:`tests.acceptance.mechanics.agree`)."""
        agree(self.path(name), reference, signed_constants)

    def refused(self, name: str, old: str, new: str, folder: Path, capsys) -> tuple:
        """``(path, line, err)``: the problem with ``old`` replaced once by ``new``, written
        in ``folder``, is refused by ``dynsym derive`` as bad input (no traceback), ``err``
        its report and ``line`` the line of the first line of ``new`` (``None`` when it
        is empty)."""
        from dynsym.cli import EXIT_INPUT, main
        text = self.path(name).read_text()
        assert old in text
        path = folder / f"{name}.dyn"
        path.write_text(text.replace(old, new, 1))
        first = new.strip().splitlines()[0] if new.strip() else None
        line = next((i for i, s in enumerate(path.read_text().splitlines(), 1)
                     if first in s), None) if first else None
        capsys.readouterr()
        assert main(["derive", str(path), "--no-progress"]) == EXIT_INPUT
        err = capsys.readouterr().err
        assert "Traceback" not in err, err
        return path, line, err

    def verdict(self, name: str, result: str, answer: str):
        """The checker's verdict on ``answer`` to the problem's result ``result``."""
        from dynsym.check.answers import parse_answers
        from dynsym.check.checker import check
        answers = parse_answers(f'[answers]\n"{result}" = "{answer}"\n')
        report = check(_reference(self.path(name)), answers, isolate=False)
        (verdict,) = [v for v in report.results if v.name == result]
        return verdict
