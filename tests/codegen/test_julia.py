"""The generated Julia simulator, checked without Julia: no Julia toolchain can be
installed on the test machine (Debian bookworm has no julia package, PyPI none that works
offline), so it is run only where ``julia`` is on the PATH. Everywhere it is checked to be
well formed (brackets and blocks balanced, every name it uses defined), and its
right-hand side, read as Python, to give dynsym's values."""

from __future__ import annotations

import math
import re
import shutil
import subprocess
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp

import dynsym
from dynsym.codegen import julia_program
from dynsym.codegen.julia import _Printer
from dynsym.codegen.layout import constants
from dynsym.model.symbols import t
from dynsym.numeric import simulate

from .helpers import MODELS, assert_matches_simulate, csv_header_of, not_run, tight_program

#: What the simulator may use without defining it: Julia's keywords and Base's names.
JULIA = set("""function end if else elseif for while in return const using true false
    LinearAlgebra MathConstants sin cos tan asin acos atan sinh cosh tanh exp log sqrt abs
    sign ifelse pi zeros reshape Float64 println stderr exit isempty parse copy min max join
    isfinite clamp sum abspath PROGRAM_FILE ARGS length tryparse nothing""".split())
OPENERS = {"function", "if", "for", "while", "begin", "let", "do", "try", "struct",
           "module", "quote"}
TOKEN = re.compile(r'"""(?:.|\n)*?"""|"(?:\\.|[^"\\])*"|#[^\n]*|@\w+'
                   r"|\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|(?<![\w.])\.?[A-Za-z_]\w*!?|[()\[\]{}]")


def _tokens(source: str) -> list[str]:
    """Names, numbers and brackets, without strings, comments and macros."""
    return [t for t in TOKEN.findall(source) if not t.startswith(('"', "#", "@"))]


def _defined(source: str) -> set[str]:
    """The names the source assigns, declares constant, defines as functions or takes as
    arguments or loop variables."""
    names = set(re.findall(r"^\s*(?:const\s+)?(\w+)\s*(?:\[[^\]]*\])?\s*=(?!=)", source, re.M))
    names.update(re.findall(r"^\s*function\s+(\w+)", source, re.M))
    for group in re.findall(r"^\s*(\w+(?:\s*,\s*\w+)+)\s*=", source, re.M):  # a, b = ...
        names.update(n.strip() for n in group.split(","))
    for arguments in re.findall(r"^\s*function\s+\w+\(([^)]*)\)", source, re.M):
        names.update(n.strip() for n in arguments.split(","))
    return names | set(re.findall(r"\bfor\s+(\w+)\s+in\b", source))


def check_well_formed(source: str) -> None:
    """Brackets nest, every block opener has its ``end``, every name is defined."""
    closing, stack, depth = {")": "(", "]": "[", "}": "{"}, [], 0
    for token in _tokens(source):
        if token in "([{":
            stack.append(token)
        elif token in closing:
            assert stack and stack.pop() == closing[token], f"unbalanced {token}"
        elif token in OPENERS:
            depth += 1
        elif token == "end":
            assert not stack, "end inside brackets"
            depth -= 1
            assert depth >= 0, "an end too many"
    assert not stack and depth == 0, "an unclosed bracket or block"
    names = {t for t in _tokens(source) if t[0].isalpha() or t[0] == "_"}
    assert names <= _defined(source) | JULIA, names - _defined(source) - JULIA


#: The time the right-hand side is evaluated at (after the forced spring's unit step).
T = 0.7


class _OneBased:
    """An array indexed from 1, as Julia's are."""

    def __init__(self, values):
        self.values = np.array(values, dtype=float)

    @staticmethod
    def _shift(index):
        return tuple(i - 1 for i in index) if isinstance(index, tuple) else index - 1

    def __getitem__(self, index):
        return self.values[self._shift(index)]

    def __setitem__(self, index, value):
        self.values[self._shift(index)] = value


def _run_rhs_as_python(program, y):
    """``(m, f, dy)`` by the Julia right-hand side's statements, up to the solve."""
    source = julia_program(program)
    body = source.split("function rhs(t, y, p)\n")[1].split("    dy[NQ+1:N]")[0]
    python = (body.replace(".^", "**").replace("^", "**").replace(".*", "*")
              .replace("./", "/").replace("//", "/"))
    scope = {"y": _OneBased(y), "p": _OneBased(program.parameters), "t": T,
             "zeros": lambda *shape: _OneBased(np.zeros(shape)),
             "ifelse": lambda c, a, b: a if c else b,
             "MathConstants": SimpleNamespace(e=math.e), "pi": math.pi,
             **{name: getattr(np, name) for name in ("sin", "cos", "tan", "sqrt", "exp",
                                                    "log", "abs", "sign")}}
    scope.update(constants(program))
    exec("\n".join(line[4:] for line in python.splitlines()), scope)
    return scope["m"].values, scope["f"].values, scope["dy"].values


JULIA_TOOL = shutil.which("julia")


@pytest.mark.skipif(JULIA_TOOL is None, reason=not_run(
    "Julia", "Julia", "none in Debian bookworm or offline from PyPI; only its form and its "
    "right-hand side's values are checked"))
@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_julia_simulator_matches_simulate(tmp_path, name):
    source = tmp_path / "sim.jl"
    source.write_text(julia_program(tight_program(name)), encoding="utf-8")
    run = subprocess.run([JULIA_TOOL, "--startup-file=no", str(source), "1.5"],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert_matches_simulate(run.stdout, name, 1.5, 21)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_julia_simulator_is_well_formed(name):
    source = julia_program(tight_program(name))
    check_well_formed(source)
    text, params = MODELS[name]
    header = csv_header_of(simulate(dynsym.parse(text), 0.1, params, samples=2))
    assert f'const HEADER = "{header}"' in source and "exit(main(ARGS))" in source


@pytest.mark.parametrize("name", sorted(MODELS))
def test_the_julia_right_hand_side_gives_dynsyms_values(name):
    program = tight_program(name)
    s = program.system
    rng = np.random.default_rng(6)
    y = rng.uniform(0.3, 1.2, len(s.state))
    m, f, dy = _run_rhs_as_python(program, y)
    values = dict(zip((t, *s.state, *s.parameters), [T, *y, *program.parameters]))
    n = s.n_coordinates
    np.testing.assert_allclose(m, np.array(s.mass_matrix.subs(values), dtype=float),
                               rtol=1e-12)
    np.testing.assert_allclose(f, np.array(s.forcing.subs(values), dtype=float).ravel(),
                               rtol=1e-12)
    np.testing.assert_allclose(dy[:n], [float(r.subs(values)) for r in s.rates], rtol=1e-12)


def test_the_checker_finds_what_is_missing():
    source = julia_program(tight_program("double pendulum"))
    for broken in (source.replace("    x3 = ", "    x3_unused = "),   # x3 never defined
                   source.replace("\nend\n", "\n", 1),                  # a block left open
                   source.replace("(m \\ f)", "(m \\ f")):              # a bracket left open
        with pytest.raises(AssertionError):
            check_well_formed(broken)


def test_euler_number_and_the_unit_step_are_julia_1():
    x = sp.Symbol("x")
    assert _Printer().doprint(sp.E * x) == "MathConstants.e * x"
    step = "ifelse(x < 0, 0.0, ifelse(x == 0, 0.5, 1.0))"
    assert _Printer().doprint(sp.Heaviside(x)) == step
