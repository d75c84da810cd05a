"""The generated MATLAB / Octave simulator runs in GNU Octave, agrees with dynsym, and
keeps to the syntax MATLAB shares with Octave."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest
import sympy as sp

from dynsym.codegen import matlab_program
from dynsym.codegen.matlab import _Printer

from .helpers import MODELS, assert_matches_simulate, not_run, tight_program

OCTAVE = shutil.which("octave-cli") or shutil.which("octave")
NO_OCTAVE = not_run("GNU Octave", "MATLAB/Octave", ".ci/run installs Debian's octave")

#: Octave's own syntax, which MATLAB rejects.
OCTAVE_ONLY = [r"#", r"\bend(function|if|for|while|switch)\b", r"\+\+|--|\+=|-=|\*=",
               r"!", r'"', r"\bprintf\(", r"\bputs\(", r"\bunwind_protect\b",
               r"\bargv\(\)\{"]


@pytest.mark.skipif(OCTAVE is None, reason=NO_OCTAVE)
@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_octave_simulator_matches_simulate(tmp_path, name):
    script = tmp_path / "simulate.m"
    script.write_text(matlab_program(tight_program(name)), encoding="utf-8")
    run = subprocess.run([OCTAVE, "--no-gui", "--quiet", "--norc", script.name, "1.5"],
                         capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_only_the_syntax_matlab_shares_with_octave(name):
    source = matlab_program(tight_program(name))
    code = "\n".join(line.split("%")[0] for line in source.splitlines())
    for pattern in OCTAVE_ONLY:
        assert not re.search(pattern, code.replace("~=", "")), pattern
    # a function file: the main function first, the local functions closed by end
    assert source.startswith("function simulate(varargin)\n")
    assert source.count("\nfunction ") == 2
    opened = len(re.findall(r"^\s*(function|if|for|while)\b", code, re.M))
    assert opened == len(re.findall(r"^\s*end\s*$", code, re.M))


def test_the_unit_step_is_arithmetic():
    x = sp.Symbol("x")
    code = _Printer().doprint(sp.Heaviside(x))
    assert code == "(((x) > 0) + 0.5*((x) == 0))"
    for value, step in ((-1.0, 0.0), (0.0, 0.5), (2.0, 1.0)):
        assert eval(code.replace("x", repr(value))) == step  # the same in Python


@pytest.mark.skipif(OCTAVE is None, reason=NO_OCTAVE)
def test_the_function_is_named_after_its_file(tmp_path, capsys):
    from dynsym.cli import main
    from .helpers import FORCED_SPRING
    problem = tmp_path / "spring.dyn"
    problem.write_text(FORCED_SPRING, encoding="utf-8")
    assert main(["code", str(problem), "--lang", "matlab", "-o",
                 str(tmp_path / "spring_sim.m"), "--samples", "3"]) == 0
    assert (tmp_path / "spring_sim.m").read_text().startswith(
        "function spring_sim(varargin)\n")
    run = subprocess.run([OCTAVE, "--no-gui", "--quiet", "--norc", "spring_sim.m", "1"],
                         capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert run.returncode == 0 and "does not agree" not in run.stderr, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "t [s],x [ft],x' [ft/s]" and len(lines) == 4
