"""The command line's conventions (issue 15, item 5): ``-`` for standard input and output,
``-o/--output`` everywhere, ``--progress/--no-progress``, ``--format json`` summaries, shell
completion, ``grade``'s progress and empty folder, and an honest fallback without a C
compiler."""

from __future__ import annotations

import csv
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from dynsym.cli import EXIT_INPUT, EXIT_OK, _parser, main

from .models import pendulum

ROOT = Path(__file__).resolve().parents[1]
PENDULUM = pendulum("m = 1, g = 9.81, l = 1", "initial theta = 0.5, theta' = 0\n")
ARM = "constants l\ncoordinates theta\nframe N\nframe A = rotate(N, z, theta)\npoint O\n" \
      "point P = O + l*A.x\nfind vel(P, N) in A\n"


@pytest.fixture
def stdin(monkeypatch):
    """Give a command's standard input these bytes."""
    def give(data: bytes) -> None:
        monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data)))
    return give


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A private compile cache (a simulate run stores its entry there)."""
    monkeypatch.setenv("DYNSYM_CACHE", str(tmp_path / "cache"))


@pytest.fixture
def pend(tmp_path):
    path = tmp_path / "pend.dyn"
    path.write_text(PENDULUM, encoding="utf-8")
    return path


def test_a_dash_reads_the_problem_from_standard_input(stdin, capsys, tmp_path):
    stdin(ARM.encode())
    assert main(["derive", "-", "--format", "json"]) == EXIT_OK
    assert json.loads(capsys.readouterr().out)["finds"][0]["components"][1] == \
        "l*Derivative(theta(t), t)"
    stdin(b"frame N\nfrme A = rotate(N, z, t)\n")          # errors name <stdin>
    assert main(["derive", "-"]) == EXIT_INPUT
    assert "<stdin>:2:1: error: unknown statement 'frme'" in capsys.readouterr().err
    stdin(ARM.encode())
    assert main(["latex", "-", "--format", "markdown"]) == EXIT_OK
    assert "$$" in capsys.readouterr().out


def test_dash_output_prints_and_writes_no_file_named_dash(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "arm.dyn").write_text(ARM, encoding="utf-8")
    for argv in (["derive", "arm.dyn", "-o", "-"], ["latex", "arm.dyn", "--output", "-"],
                 ["completion", "bash", "-o", "-"]):
        assert main(argv) == EXIT_OK
        assert capsys.readouterr().out.strip()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["arm.dyn"]


def test_every_command_takes_output_and_progress():
    commands = _parser()._subparsers._group_actions[0].choices
    lacking = {name: [flag for flag in ("-o", "--output")
                      if flag not in cmd._option_string_actions]
               for name, cmd in commands.items()}
    assert not any(lacking.values()), lacking
    reporting = ("derive", "latex", "check", "grade", "simulate")
    assert all("--no-progress" in commands[name]._option_string_actions for name in reporting)


#: The commands that print a summary or a report (the others write a file, a document,
#: a script, a bundle, or serve pages).
SUMMARIES = ("derive", "check", "grade", "simulate", "eigenvalues", "linearize", "sweep",
             "examples")


def test_every_summary_can_be_json():
    commands = _parser()._subparsers._group_actions[0].choices
    assert [name for name in SUMMARIES
            if "json" not in commands[name]._option_string_actions["--format"].choices] == []
    quiet = {"latex", "autograder", "code", "convert", "completion", "serve"}
    assert set(commands) == set(SUMMARIES) | quiet          # a new command is placed


def test_simulate_output_old_spelling_and_csv_on_standard_output(pend, cache, tmp_path, capsys):
    old, new = tmp_path / "old.csv", tmp_path / "new.csv"
    argv = ["simulate", str(pend), "--t-end", "1", "--samples", "11", "--no-progress"]
    assert main(argv + ["--out", str(old)]) == EXIT_OK
    assert main(argv + ["-o", str(new)]) == EXIT_OK
    assert old.read_text() == new.read_text()
    capsys.readouterr()
    assert main(argv + ["-o", "-"]) == EXIT_OK
    out, err = capsys.readouterr()
    assert out == new.read_text()                  # the CSV alone on standard output
    assert "right-hand side evaluations" in err    # the summary gives way to it
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["t", "theta", "theta'"] and len(rows) == 12


def test_simulate_summary_as_json(pend, cache, capsys):
    assert main(["simulate", str(pend), "--t-end", "1", "--samples", "11", "--format",
                 "json"]) == EXIT_OK
    summary = json.loads(capsys.readouterr().out)
    assert summary["success"] and summary["t_end"] == 1.0
    assert summary["balance"] == "energy" and summary["balance_error"] < 1e-6
    assert summary["steps"] > 0 and summary["nfev"] >= 6 * summary["steps"]
    assert set(summary["seconds"]) == {"prepare", "integrate", "write"}


def test_progress_bar_on_request_and_never_with_no_progress(pend, cache, capsys):
    argv = ["simulate", str(pend), "--t-end", "1", "--samples", "11"]
    assert main(argv + ["--progress"]) == EXIT_OK
    assert "100%" in capsys.readouterr().err
    assert main(argv + ["--no-progress"]) == EXIT_OK
    assert "%" not in capsys.readouterr().err


def test_plot_to_standard_output_is_a_png(pend, tmp_path):
    env = {"PYTHONPATH": str(ROOT), "DYNSYM_CACHE": str(tmp_path / "cache"),
           "PATH": "/usr/bin:/bin"}
    run = subprocess.run([sys.executable, "-m", "dynsym", "simulate", str(pend), "--t-end", "1",
                          "--samples", "11", "--plot", "-"], capture_output=True, env=env,
                         timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout[:4] == b"\x89PNG" and b"steps" in run.stderr


def test_without_a_compiler_one_line_and_no_step_count(pend, cache, monkeypatch, capsys):
    monkeypatch.setenv("CC", "/nonexistent/cc")
    assert main(["simulate", str(pend), "--t-end", "1", "--samples", "11"]) == EXIT_OK
    out, err = capsys.readouterr()
    assert err.splitlines() == ["dynsym: no C compiler found: simulating with the lambdify "
                                "back end and scipy's RK45 (slower; install gcc or clang for "
                                "compiled code)"]
    assert "RuntimeWarning" not in err and " steps" not in out   # solve_ivp counts no steps
    assert "right-hand side evaluations" in out


def test_a_compiler_that_fails_is_one_line_too(pend, cache, monkeypatch, capsys):
    monkeypatch.setenv("CC", "false")                # found, but compiles nothing
    assert main(["simulate", str(pend), "--t-end", "0.5", "--samples", "6"]) == EXIT_OK
    err = capsys.readouterr().err
    assert err.splitlines() == ["dynsym: the generated C did not compile: simulating with the "
                                "lambdify back end and scipy's RK45 (slower; install gcc or "
                                "clang for compiled code)"]


def test_shell_completion_scripts_name_the_commands(capsys):
    for shell in ("bash", "zsh", "tcsh"):
        assert main(["completion", shell]) == EXIT_OK
        script = capsys.readouterr().out
        assert all(name in script for name in ("derive", "simulate", "examples", "--format"))
    with pytest.raises(SystemExit):
        main(["completion", "fish"])


def test_completion_script_loads_in_bash(tmp_path, capsys):
    assert main(["completion", "bash", "-o", str(tmp_path / "dynsym.bash")]) == EXIT_OK
    run = subprocess.run(["bash", "-c", f"source {tmp_path / 'dynsym.bash'} && "
                          "complete -p dynsym"], capture_output=True, text=True, timeout=30)
    assert run.returncode == 0 and "dynsym" in run.stdout, run.stderr


GRADED = "constants a\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n" \
         "find v = vel(P, N) in N\n"


def test_grade_shows_progress_and_refuses_an_empty_folder(tmp_path, capsys):
    problem = tmp_path / "p.dyn"
    problem.write_text(GRADED, encoding="utf-8")
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "notes.txt").write_text("not an answers file")
    assert main(["grade", str(problem), str(empty), "-o", str(tmp_path / "out")]) == EXIT_INPUT
    err = capsys.readouterr().err
    assert "no answers file to grade (1 other entries: notes.txt)" in err and "*.toml" in err
    assert not (tmp_path / "out").exists()
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "ada.toml").write_text("[answers]\nv = \"x'*N.x\"\n")
    (folder / "bob.toml").write_text("[answers]\nv = \"2*x'*N.x\"\n")
    assert main(["grade", str(problem), str(folder), "-o", str(tmp_path / "out"),
                 "--progress", "--format", "json", "--jobs", "1"]) == EXIT_OK
    out, err = capsys.readouterr()
    assert "100%" in err
    summary = json.loads(out)
    assert summary["status"] == "complete" and summary["students"] == 2
    assert summary["mean"] == 0.5


def test_check_reads_answers_from_standard_input(tmp_path, stdin, capsys):
    problem = tmp_path / "p.dyn"
    problem.write_text(GRADED, encoding="utf-8")
    stdin(b"[answers]\nv = \"x'*N.x\"\n")
    assert main(["check", str(problem), "--answers", "-", "--format", "json"]) == EXIT_OK
    assert json.loads(capsys.readouterr().out)["score"] == 1.0
    (tmp_path / "ada.toml").write_text("[answers]\nv = \"2*x'*N.x\"\n")
    stdin(GRADED.encode())                                      # the problem from stdin
    assert main(["check", "-", "--answers", str(tmp_path / "ada.toml")]) == 1
    assert "v: " in capsys.readouterr().out
    assert main(["check", "-", "--answers", "-"]) == EXIT_INPUT
    assert "only one of the problem, the answers and the settings can come from standard " \
        "input" in capsys.readouterr().err


def test_examples_list_print_and_copy(tmp_path, capsys):
    assert main(["examples", "--format", "json"]) == EXIT_OK
    listed = json.loads(capsys.readouterr().out)
    names = [e["name"] for e in listed]
    assert len(names) == len(list((ROOT / "problems").rglob("*.dyn"))) >= 50
    assert "ch2/ex2_05_mass_on_spring_in_rotating_viscous_slot" in names
    assert main(["examples", "rolling_disc"]) == EXIT_OK
    assert capsys.readouterr().out == (ROOT / "problems" / "rolling_disc.dyn").read_text()
    assert main(["examples", "ex1_06_slotted_guide", "-o", str(tmp_path / "one")]) == EXIT_OK
    assert [p.relative_to(tmp_path).as_posix() for p in (tmp_path / "one").rglob("*.dyn")] \
        == ["one/ch1/ex1_06_slotted_guide.dyn"]
    assert main(["examples", "-o", str(tmp_path / "all")]) == EXIT_OK
    assert len(list((tmp_path / "all").rglob("*.dyn"))) == len(names)
    capsys.readouterr()
    assert main(["examples", "rolling"]) == EXIT_INPUT       # the closest names are offered
    assert "no bundled example is called 'rolling'; expected one of rolling_disc" in \
        capsys.readouterr().err
    # a word no name is close to, but several names and titles hold (it offered none)
    assert main(["examples", "pendulum"]) == EXIT_INPUT
    offered = capsys.readouterr().err.split("expected one of ", 1)[1]
    assert "ch3/ex3_04_natural_frequency_of_mathematical_pendulum" in offered
    assert "ch4/ex4_10_projectile_striking_pendulum" in offered


def test_a_copied_example_derives(tmp_path, capsys):
    assert main(["examples", "ex2_05_mass_on_spring_in_rotating_viscous_slot", "-o",
                 str(tmp_path)]) == EXIT_OK
    assert capsys.readouterr().out.startswith(f"copied 1 example(s) to {tmp_path}")
    copied, = tmp_path.rglob("*.dyn")
    assert main(["derive", str(copied), "--format", "json"]) == EXIT_OK
    assert json.loads(capsys.readouterr().out)["eom"]["coordinates"] == ["y"]


def test_no_progress_switches_the_phases_off(tmp_path, monkeypatch, capsys):
    import dynsym.cli
    from dynsym.progress import Phases

    asked = []
    monkeypatch.setattr(dynsym.cli, "Phases",
                        lambda **show: asked.append(show) or Phases(io.StringIO(), **show))
    (tmp_path / "arm.dyn").write_text(ARM, encoding="utf-8")
    for flag in (["--no-progress"], ["--progress"], []):
        assert main(["derive", str(tmp_path / "arm.dyn"), *flag]) == EXIT_OK
    assert asked == [{"show": False}, {"show": True}, {}]   # {}: shown on a terminal only


URDF = (ROOT / "tests" / "build" / "urdf" / "arm3.urdf").read_bytes()
LEVEL = PENDULUM + "instant S: theta = -pi/2, theta' = 0\n"
#: command -> (its arguments after the ``-`` standard input stands for, what it reads
#: there, a line of what it then prints or writes): every command that reads a file.
FROM_STDIN = {
    "derive": ([], ARM, "vel(P, N)"),
    "latex": (["--format", "markdown"], PENDULUM, "$$"),
    "eigenvalues": (["S", "--format", "json"], LEVEL, '"status": "neutral"'),
    "linearize": (["S", "--format", "json"], LEVEL, '"states"'),
    "simulate": (["--t-end", "0.1", "--samples", "3", "--no-progress"], PENDULUM, "energy"),
    "check": (["--answers", "{tmp}/ada.toml"], GRADED, "v: "),
    "grade": (["{tmp}", "-o", "{tmp}/out", "--jobs", "1", "--no-progress"], GRADED,
              "graded 1 submission "),
    "autograder": (["-o", "{tmp}/bundle"], GRADED, "autograder bundle"),
    "code": (["--lang", "python"], PENDULUM, "Standalone simulator of <stdin>"),
    "convert": ([], URDF, "coordinates"),
    "sweep": (["--set", "m=1:2:2", "-o", "{tmp}/study.csv", "--t-end", "0.1", "--samples",
               "3", "--no-progress", "--format", "json"], PENDULUM, '"simulations": 2'),
}


def test_every_command_that_reads_a_file_is_listed():
    commands = _parser()._subparsers._group_actions[0].choices
    reading = {name for name, cmd in commands.items()
               if any(a.dest == "file" for a in cmd._actions)}
    assert reading == set(FROM_STDIN)


#: The commands among them whose ``-o`` names a file (grade's and autograder's a folder,
#: sweep's summary gives way to a table on standard output: tested with simulate's).
TO_STDOUT = {"derive", "latex", "eigenvalues", "linearize", "check", "code", "convert"}


@pytest.mark.parametrize("command", sorted(FROM_STDIN))
def test_a_dash_reads_standard_input_on_every_command(command, stdin, cache, tmp_path,
                                                      capsys, monkeypatch):
    arguments, data, shown = FROM_STDIN[command]
    monkeypatch.chdir(tmp_path)
    (tmp_path / "ada.toml").write_text("[answers]\nv = \"x'*N.x\"\n")
    stdin(data if isinstance(data, bytes) else data.encode())
    printed = ["-o", "-"] if command in TO_STDOUT else []
    status = main([command, "-", *(a.format(tmp=tmp_path) for a in arguments), *printed])
    out, err = capsys.readouterr()
    assert status in (EXIT_OK, 1), err               # check: 1 when an answer is wrong
    assert shown in out, out[-2000:]
    assert not (tmp_path / "-").exists()
    if command == "autograder":
        assert (tmp_path / "bundle" / "problem.dyn").read_text() == GRADED


def test_a_sweeps_table_on_standard_output_and_its_summary_beside_it(pend, cache, tmp_path,
                                                                     capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["sweep", str(pend), "--set", "m=1:2:2", "-o", "-", "--t-end", "0.1",
                 "--samples", "3", "--no-progress", "--format", "json"]) == EXIT_OK
    out, err = capsys.readouterr()
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [float(row["m"]) for row in rows] == [1.0, 2.0]
    assert json.loads(err) == {"simulations": 2, "failed": 0, "output": "standard output"}
    assert not (tmp_path / "-").exists()


#: Every command's positional file arguments and what ``-`` is for each: read from
#: standard input, or refused (a folder).
DASHES = {"derive": {"file": "- reads"}, "latex": {"file": "- reads"},
          "eigenvalues": {"file": "- reads"}, "linearize": {"file": "- reads"},
          "simulate": {"file": "- reads"}, "check": {"file": "- reads"},
          "grade": {"file": "- reads", "submissions": "not -"},
          "autograder": {"file": "- reads"}, "code": {"file": "- reads"},
          "convert": {"file": "- reads"}, "sweep": {"file": "- reads"}}


def test_every_file_argument_says_what_a_dash_is():
    commands = _parser()._subparsers._group_actions[0].choices
    for name, arguments in DASHES.items():
        helps = {a.dest: a.help for a in commands[name]._actions}
        for argument, says in arguments.items():
            assert says in helps[argument], (name, argument)


def test_an_eigenvalue_plot_to_standard_output_is_a_png(tmp_path):
    path = tmp_path / "level.dyn"
    path.write_text(LEVEL.replace("m = 1", "m"), encoding="utf-8")
    done = subprocess.run([sys.executable, "-m", "dynsym", "eigenvalues", str(path), "S",
                           "--set", "m=1", "--sweep", "l=0.5:2:5", "--plot", "-"],
                          capture_output=True, cwd=ROOT, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == 0, done.stderr
    assert done.stdout[:4] == b"\x89PNG" and b"eigenvalues" in done.stderr
    assert main(["eigenvalues", str(path), "S", "--set", "m=1", "--sweep", "l=0.5:2:5",
                 "--plot", "-", "-o", "-"]) == EXIT_INPUT


def test_latex_recursive_reads_a_urdf_from_a_dash(stdin, capsys):
    stdin(URDF)
    assert main(["latex", "-", "--recursive", "--format", "markdown"]) == EXIT_OK
    assert "$$" in capsys.readouterr().out


def test_a_folder_argument_refuses_a_dash_in_one_line(tmp_path, capsys):
    problem = tmp_path / "p.dyn"
    problem.write_text(GRADED, encoding="utf-8")
    (tmp_path / "class").mkdir()
    for argv in (["grade", str(problem), "-"],
                 ["grade", str(problem), str(tmp_path / "class"), "-o", "-"],
                 ["autograder", str(problem), "-o", "-"]):
        assert main(argv) == EXIT_INPUT
        err = capsys.readouterr().err
        assert err.startswith("error: - (standard input or output) cannot be ") and \
            err.count("\n") == 1, err
    assert main(["serve", "-", "--open"]) == EXIT_INPUT
    assert capsys.readouterr().err == "error: -: not a folder of problems\n"


def test_the_settings_read_a_dash(tmp_path, stdin, capsys):
    problem = tmp_path / "p.dyn"
    problem.write_text(GRADED, encoding="utf-8")
    (tmp_path / "ada.toml").write_text("[answers]\nv = \"x'*N.x\"\n")
    stdin(b"[check]\nrtol = 1e-3\n")
    assert main(["check", str(problem), "--answers", str(tmp_path / "ada.toml"),
                 "--settings", "-"]) == EXIT_OK
    stdin(b"[check]\nrtol = 7\n")                        # errors name <stdin>
    assert main(["check", str(problem), "--answers", str(tmp_path / "ada.toml"),
                 "--settings", "-"]) == EXIT_INPUT
    assert "<stdin>" in capsys.readouterr().err
