"""The language-neutral content of a generated simulator."""

from __future__ import annotations

import shutil
import subprocess
import sys

import numpy as np
import pytest

import dynsym
from dynsym.codegen import LANGUAGES, Program
from dynsym.errors import ModelError

from .helpers import DOUBLE_PENDULUM, not_run, read_csv


def test_values_come_from_the_model_and_the_overrides():
    model = dynsym.parse(DOUBLE_PENDULUM)
    program = Program.of(model, {"c": 0.2, "m2": 0.25}, {"q2'": 1.5}, t_end=3.0)
    assert program.system.parameter_names == ("m1", "m2", "l1", "l2", "g", "c")
    assert program.parameters == (1.0, 0.25, 1.0, 0.7, 9.81, 0.2)
    assert program.system.state_names == ("q1", "q2", "q1'", "q2'")
    assert program.initial == (1.0, 0.5, 0.0, 1.5)
    assert "Parameters p = [m1, m2, l1, l2, g, c]" in program.header[2]


def test_a_constant_the_equations_do_not_use_needs_no_value():
    """The damper along the rigid link does nothing: c is in no equation. As dynsym
    simulate, the program needs no value for it (a crank-slider's rate given at an
    instant, a reaction solved for: --set w=1 was demanded) and is not its argument."""
    program = Program.of(dynsym.parse(DOUBLE_PENDULUM))
    assert program.argument_names == () and program.parameters[-1] == 0.0


def test_an_initial_state_without_a_value_is_named():
    model = dynsym.parse(DOUBLE_PENDULUM.replace(", q2' = 0", ""))
    with pytest.raises(ModelError) as info:
        Program.of(model, {"c": 0.1})
    assert "q2'" in info.value.diagnostics[0].message


def test_the_header_documents_units():
    model = dynsym.parse("units US\nconstants m = 1 [slug], k = 3 [lbf/in], e = 0.5\n"
                         "coordinates x [in], theta\nframe N\nframe B = rotate(N, z, theta)\n"
                         "point O\npoint P = O + x*N.x\nparticle P, mass m\n"
                         "spring O, P: e*k\ninitial x = 1, theta = 0, x' = 0, theta' = 0")
    header = Program.of(model).header
    assert header[1].startswith("State y = [x [ft], theta [rad], x' [ft/s], theta' [rad/s]]")
    assert header[2] == "Parameters p = [m [slug], k [lbf/ft], e [1]] = [1.0, 36.0, 0.5]."


def test_a_header_without_units_is_as_before():
    header = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 1}).header
    assert header[1].startswith("State y = [q1, q2, q1', q2']")


#: The double pendulum with g left without a value: an argument of the simulators.
FREE_G = DOUBLE_PENDULUM.replace("g = 9.81", "g")

#: How each generated simulator is built (None: run as it is) and run, with its tool.
BUILDS = {
    "c": (shutil.which("cc") or shutil.which("gcc"),
          lambda tool, src, exe: [tool, "-std=c99", "-O2", "-Wall", "-Werror", src, "-o", exe,
                                  "-lm"], lambda tool, src, exe: [exe]),
    "python": (sys.executable, None, lambda tool, src, exe: [tool, "-I", src]),
    "fortran": (shutil.which("gfortran"),
                lambda tool, src, exe: [tool, "-std=f2008", "-Wall", "-Werror", src, "-o", exe],
                lambda tool, src, exe: [exe]),
    "matlab": (shutil.which("octave-cli") or shutil.which("octave"), None,
               lambda tool, src, exe: [tool, "--no-gui", "--quiet", "--norc", src]),
    "rust": (shutil.which("rustc"),
             lambda tool, src, exe: [tool, "-O", "-D", "warnings", src, "-o", exe],
             lambda tool, src, exe: [exe]),
}
TOOLS = {"c": "a C compiler (cc or gcc)", "python": "python", "fortran": "gfortran",
         "matlab": "GNU Octave", "rust": "rustc"}


@pytest.fixture(scope="module")
def free_g_reference(tmp_path_factory):
    """``dynsym simulate --set g=9.81`` of :data:`FREE_G` to 1 s, as CSV rows."""
    from dynsym.cli import main
    folder = tmp_path_factory.mktemp("free_g")
    (folder / "pendulum.dyn").write_text(FREE_G, encoding="utf-8")
    out = folder / "reference.csv"
    assert main(["simulate", str(folder / "pendulum.dyn"), "--set", "g=9.81", "--set",
                 "c=0.1", "--t-end", "1", "--samples", "11", "--rtol", "1e-11", "--atol",
                 "1e-12", "-o", str(out), "--no-progress"]) == 0
    return folder, read_csv(out.read_text())[1]


@pytest.mark.parametrize("lang", sorted(BUILDS))
def test_a_constant_without_value_is_an_argument_of_the_simulator(lang, free_g_reference,
                                                                  capsys):
    """``dynsym code`` with g left out: the header names the argument, a run with g =
    9.81 follows ``dynsym simulate --set g=9.81``, a run without it stops with a message."""
    from dynsym.cli import main
    tool, build, run = BUILDS[lang]
    if tool is None:
        pytest.skip(not_run(TOOLS[lang], lang))
    folder, reference = free_g_reference
    source = folder / f"free_g{LANGUAGES[lang][1]}"
    assert main(["code", str(folder / "pendulum.dyn"), "--lang", lang, "--set", "c=0.1",
                 "--samples", "11", "--rtol", "1e-11", "--atol", "1e-12", "-o",
                 str(source)]) == 0
    text = source.read_text(encoding="utf-8")
    assert "Arguments: g [t_end]: g (a constant without a value in the model, required)" \
        in text and "= [1.0, 0.5, 1.0, 0.7, argument 1, 0.1]" in text
    exe = str(folder / f"free_g_{lang}")
    if build is not None:
        built = subprocess.run(build(tool, str(source), exe), capture_output=True, text=True,
                               timeout=300, cwd=folder)
        assert built.returncode == 0, built.stderr
    command = run(tool, source.name if lang == "matlab" else str(source), exe)
    ran = subprocess.run(command + ["9.81", "1"], capture_output=True, text=True,
                         timeout=300, cwd=folder)
    assert ran.returncode == 0, ran.stderr
    np.testing.assert_allclose(read_csv(ran.stdout)[1], reference, rtol=1e-8, atol=1e-8)
    bare = subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=folder)
    assert bare.returncode != 0 and bare.stdout == ""
    assert ("the constant g has no value: give it as argument 1 (arguments: g [t_end])"
            in bare.stderr)
    for arguments, message in BAD_ARGUMENTS:
        refused = subprocess.run(command + arguments, capture_output=True, text=True,
                                 timeout=300, cwd=folder)
        assert (refused.returncode != 0, refused.stdout) == (True, ""), arguments
        assert message in refused.stderr, arguments


#: Arguments every simulator refuses, with its message: a constant that is no finite
#: number, an end time that is none or not positive (a negative one printed times running
#: backwards beside the initial state; NaN a header alone), one argument too many.
BAD_ARGUMENTS = [
    (["inf"], "the constant g (argument 1) is not a finite number"),
    (["nan", "1"], "the constant g (argument 1) is not a finite number"),
    (["9.81", "-1"], "t_end (argument 2) is not a positive number"),
    (["9.81", "nan"], "t_end (argument 2) is not a positive number"),
    (["9.81", "0"], "t_end (argument 2) is not a positive number"),
    (["9.81", "1", "2"], "too many arguments (arguments: g [t_end])")]


@pytest.mark.parametrize("t_end, samples", [(-1.0, 11), (float("inf"), 11), (1.0, 1)])
def test_a_simulator_runs_forward_to_two_samples_or_more(t_end, samples):
    """``dynsym code --t-end -1`` wrote a simulator that printed times running backwards
    beside the initial state; ``dynsym simulate`` refuses it, so does the writer."""
    with pytest.raises(ModelError, match="a simulator runs to a positive end time"):
        Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 0.1}, t_end=t_end, samples=samples)


def test_a_constant_the_constraints_use_still_needs_a_value():
    """The initial state is solved from the constraints when the program is written: l
    (in x^2 + y^2 = l^2) is refused at its declaration; g, in the equations only, is an
    argument."""
    from ..models import CARTESIAN_PENDULUM
    model = dynsym.parse(CARTESIAN_PENDULUM + "initial x = 0, y = -0.7, x' = 0\n")
    with pytest.raises(ModelError) as info:
        Program.of(model, {"m": 1})
    problem, = info.value.diagnostics
    assert problem.message.startswith("the constant l has no value, and the constraints use")
    assert problem.span.line == 2 and problem.hint == "give it, e.g. --set l=1"
    assert Program.of(model, {"m": 1, "l": 0.7}).argument_names == ("g",)


def test_the_header_names_the_csv_line_without_quotes_the_primes_would_close():
    """``Output: CSV 't,q1,q2,q1',q2''``: the rates' primes read as the closing quote."""
    line = Program.of(dynsym.parse(DOUBLE_PENDULUM), {"c": 0.1}).header[-1]
    assert line.startswith("Output: CSV, header line t,q1,q2,q1',q2', at 1001 times")
