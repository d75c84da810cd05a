"""Choices read from registries on first use: checked and listed as before, imported late."""

import subprocess
import sys

import pytest

from dynsym.cli import main


def test_a_bad_choice_names_the_registry(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["simulate", "x.dyn", "--backend", "fortran"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "invalid choice: 'fortran'" in err and "'c', 'lambdify'" in err


def test_help_lists_the_choices(capsys):
    with pytest.raises(SystemExit):
        main(["derive", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "one of json, latex, text" in out and "one of kane, lagrange" in out


def test_building_the_parser_imports_no_registry():
    probe = ("import sys; from dynsym.cli import _parser; _parser(); "
             "print(sorted({m.split('.')[0] for m in sys.modules} & {'sympy', 'numpy', 'lark'}))")
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         timeout=300)
    assert run.stdout.strip() == "[]", run.stderr
