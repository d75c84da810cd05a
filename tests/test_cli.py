"""The command line: ``dynsym derive FILE [--format F] [-o OUT] [--raw]``."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from dynsym import __version__
from dynsym.cli import EXIT_INPUT, EXIT_OK, main, run

PROBLEMS = Path(__file__).resolve().parent.parent / "problems" / "ch1"

ARM = """\
constants l > 0
coordinates theta
frame N
frame A = rotate(N, z, theta)
point O
point P = O + l*A.x
find vel(P, N) in A
find acc(P, N) in N
find s = speed(P, N)
"""


@pytest.fixture
def arm(tmp_path):
    path = tmp_path / "arm.dyn"
    path.write_text(ARM, encoding="utf-8")
    return path


def test_derive_prints_the_text_report(arm, capsys):
    assert main(["derive", str(arm)]) == EXIT_OK == 0
    out, err = capsys.readouterr()
    assert err == ""
    assert out.startswith("[1] vel(P, N) in A\n    A.x: 0\n    A.y: l*theta'\n")
    assert "[3] s = speed(P, N)" in out


def test_explain_prints_the_steps_of_the_finds_and_of_the_equations(tmp_path, capsys):
    path = tmp_path / "pendulum.dyn"
    path.write_text(ARM.replace("constants l > 0", "constants l > 0, m, g")
                    + "particle P, mass m\ngravity -g*N.y\neom newton\n", encoding="utf-8")
    assert main(["derive", str(path), "--explain"]) == EXIT_OK
    out = capsys.readouterr().out
    assert "      velocity in a moving frame (1.63): moving frame A with origin O" in out
    assert "  free-body diagram: loads at point P [in A]\n    weight " in out
    assert "  Newton-Euler equation for theta' (= 0)" in out
    assert out.index("Newton-Euler equation") < out.index("[eom] newton")
    assert main(["derive", str(path)]) == EXIT_OK
    assert "free-body" not in capsys.readouterr().out


def test_json_format_parses(arm, capsys):
    assert main(["derive", str(arm), "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [f["query"] for f in data["finds"]] == ["vel(P, N)", "acc(P, N)", "speed(P, N)"]
    assert data["finds"][0] == {"query": "vel(P, N)", "frame": "A",
                                "components": ["0", "l*Derivative(theta(t), t)", "0"]}


def test_latex_format(arm, capsys):
    assert main(["derive", str(arm), "--format", "latex"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("\\begin{align*}") and r"\dot{\theta}" in out


def test_output_file(arm, tmp_path, capsys):
    target = tmp_path / "out.json"
    assert main(["derive", str(arm), "--format", "json", "-o", str(target)]) == 0
    assert capsys.readouterr().out == ""
    written = target.read_text(encoding="utf-8")
    assert written.endswith("}\n")
    assert json.loads(written)["finds"][2]["value"] == "l*Abs(Derivative(theta(t), t))"
    other = tmp_path / "out.txt"
    assert main(["derive", str(arm), "--output", str(other)]) == 0
    assert other.read_text(encoding="utf-8").startswith("[1] vel(P, N) in A")


def _numeric(text):
    t = sp.Symbol("t")
    theta = sp.Function("theta")(t)
    return float(sp.sympify(text).xreplace({
        sp.Derivative(theta, (t, 2)): 0.4, sp.Derivative(theta, t): -1.1, theta: 0.7,
        sp.Symbol("l"): 1.3}))


def test_raw_skips_simplification_but_gives_the_same_values(arm, capsys):
    assert main(["derive", str(arm), "--format", "json"]) == 0
    tidy = json.loads(capsys.readouterr().out)
    assert main(["derive", str(arm), "--format", "json", "--raw"]) == 0
    raw = json.loads(capsys.readouterr().out)
    assert raw["finds"][2]["value"] == "l*sqrt(Derivative(theta(t), t)**2)"
    assert tidy["finds"][2]["value"] == "l*Abs(Derivative(theta(t), t))"
    for a, b in zip(tidy["finds"][:2], raw["finds"][:2]):
        for x, y in zip(a["components"], b["components"]):
            assert math.isclose(_numeric(x), _numeric(y), abs_tol=1e-12)


def test_a_bad_file_exits_2_with_the_message_on_stderr(tmp_path, capsys):
    bad = tmp_path / "bad.dyn"
    bad.write_text("frame N\nfrme A = rotate(N, z, t)\n", encoding="utf-8")
    assert main(["derive", str(bad)]) == EXIT_INPUT == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert f"{bad}:2:1: error: unknown statement 'frme'" in err
    assert "did you mean 'frame'?" in err


def test_a_model_error_exits_2(tmp_path, capsys):
    bad = tmp_path / "model.dyn"
    bad.write_text("frame N\nfind vel(P, N)\n", encoding="utf-8")
    assert main(["derive", str(bad)]) == 2
    assert "unknown point 'P'" in capsys.readouterr().err


@pytest.mark.parametrize("eom_line, where", [("eom kane\n", ":4:1: error: "),
                                             ("", ": error: ")])
def test_an_error_of_the_whole_model_names_the_file_and_its_eom_line(tmp_path, capsys,
                                                                      eom_line, where):
    """``simulate`` of a file without masses said only "error: the model has no particle
    or body": neither the file nor a line (``derive`` put it at the eom line)."""
    bad = tmp_path / "massless.dyn"
    bad.write_text("coordinates x\nframe N\npoint P\n" + eom_line + "initial x = 1\n",
                   encoding="utf-8")
    assert main(["simulate", str(bad)]) == 2
    assert capsys.readouterr().err.startswith(
        f"{bad}{where}the model has no particle or body")


def test_a_derivation_error_exits_2(tmp_path, capsys):
    bad = tmp_path / "solve.dyn"
    bad.write_text("coordinates q\nframe N\ninstant I\nsolve q' at I: q'^2 = -1\n",
                   encoding="utf-8")
    assert main(["derive", str(bad)]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "no solution" in err


def test_a_missing_file_exits_2(tmp_path, capsys):
    missing = tmp_path / "missing.dyn"
    assert main(["derive", str(missing)]) == 2
    err = capsys.readouterr().err
    assert str(missing) in err and "No such file" in err


def test_a_binary_file_exits_2(tmp_path, capsys):
    binary = tmp_path / "binary.dyn"
    binary.write_bytes(b"frame N\n\xff\xfe\n")
    assert main(["derive", str(binary)]) == 2
    err = capsys.readouterr().err
    assert str(binary) in err and "UTF-8" in err


def test_a_huge_integer_literal_exits_2(tmp_path, capsys):
    bad = tmp_path / "huge.dyn"
    bad.write_text("frame N\nfind " + "9" * 200 + "\n", encoding="utf-8")
    assert main(["derive", str(bad)]) == 2
    assert "digits" in capsys.readouterr().err


def test_usage_errors_exit_2(arm, capsys):
    with pytest.raises(SystemExit) as info:
        main(["derive", str(arm), "--format", "html"])
    assert info.value.code == 2
    with pytest.raises(SystemExit) as info:
        main([])
    assert info.value.code == 2


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"dynsym {__version__}"


def test_console_entry_point_exits_with_the_status(arm, monkeypatch, capsys):
    monkeypatch.setattr("sys.argv", ["dynsym", "derive", str(arm)])
    with pytest.raises(SystemExit) as info:
        run()
    assert info.value.code == 0
    assert "[1] vel(P, N) in A" in capsys.readouterr().out


def test_a_problem_file_of_the_book(capsys):
    path = PROBLEMS / "ex1_06_slotted_guide.dyn"
    assert main(["derive", str(path), "--format", "json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["solutions"][0]["values"][0] == {
        "unknown": "theta'", "target": "Derivative(theta(t), t)", "value": "3", "unit": "1/s"}
    v = [sp.sympify(c) for c in data["finds"][0]["components"]]
    assert v == [-3, 3 * sp.sqrt(3), 0]
    assert sp.sympify(data["finds"][2]["value"]) == 6


def test_a_reader_that_stops_early_is_not_an_error(arm):
    """``dynsym derive FILE | head -1``: the closed pipe ends the report quietly (here the
    reader is gone before the report is written)."""
    process = subprocess.Popen([sys.executable, "-m", "dynsym", "derive", str(arm)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()
    status = process.wait(timeout=120)
    assert (status, process.stderr.read()) == (EXIT_OK, b"")


ONE_JOINT = b"""<robot name="arm">
  <link name="base"/>
  <link name="arm"><inertial><mass value="2"/><origin xyz="0 0 -0.5"/>
    <inertia ixx="0.1" iyy="0.1" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="arm"/>
    <axis xyz="0 1 0"/></joint>
</robot>"""


def test_a_big_robot_is_told_its_closed_form_is_slow(tmp_path, capsys, monkeypatch):
    """Panda's closed form took minutes without a word: a robot with more joints than
    CLOSED_FORM_JOINTS is told so before it starts, and what to use instead (the robots
    that are not: dynsym.build.urdf.closed_form_note's examples)."""
    from dynsym.build import urdf
    monkeypatch.setattr(urdf, "CLOSED_FORM_JOINTS", 0)
    path = tmp_path / "arm.urdf"
    path.write_bytes(ONE_JOINT)
    assert main(["derive", str(path)]) == EXIT_OK
    out, err = capsys.readouterr()
    assert "shoulder''" in out
    assert f"{path}: a robot of 1 joints: its closed form is slow to derive" in err
    assert "dynsym simulate --recursive, dynsym latex --recursive" in err


def test_a_file_that_asks_nothing_says_so(tmp_path, capsys):
    path = tmp_path / "quiet.dyn"
    path.write_text("constants m\ncoordinates x\nframe N\npoint O\npoint P = O + x*N.x\n"
                    "particle P, mass m\n", encoding="utf-8")
    assert main(["derive", str(path)]) == 0
    captured = capsys.readouterr()
    assert captured.out.strip() == ""
    assert f"{path}: nothing to derive" in captured.err
    assert main(["derive", str(path), "--format", "json"]) == 0     # every format says it
    captured = capsys.readouterr()
    assert json.loads(captured.out) == {"finds": []}
    assert f"{path}: nothing to derive" in captured.err
    document = tmp_path / "quiet.tex"
    assert main(["latex", str(path), "-o", str(document)]) == 0      # the model, shown
    assert f"{path}: nothing to derive (the document shows the model alone)" in \
        capsys.readouterr().err
    assert r"\section*{The model}" in document.read_text(encoding="utf-8")


def test_a_model_error_without_a_line_names_the_file(tmp_path, capsys):
    """simulate and code need no eom line, where derive puts 'no particle or body': the
    message names the file, once ('f.dyn: error: the model has no instant named 'S'')."""
    path = tmp_path / "massless.dyn"
    path.write_text("coordinates x\nframe N\npoint O\npoint P = O + x*N.x\ninitial x = 0, x' = 0\n")
    for command in (["simulate", str(path), "--no-progress"], ["code", str(path), "--lang", "c"]):
        assert main(command) == EXIT_INPUT
        assert capsys.readouterr().err == f"{path}: error: the model has no particle or body\n"
    assert main(["eigenvalues", str(path), "S"]) == EXIT_INPUT
    assert capsys.readouterr().err.startswith(f"{path}: error: the model has no instant named 'S'")
