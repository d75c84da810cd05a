"""The recursive dynamics of a robot as a document: every joint force and mass-matrix
entry written, and the LaTeX typeset (where pdflatex is present)."""

import shutil

import pytest

from dynsym.cli import main
from dynsym.build.urdf import read_urdf
from dynsym.eom import recursive
from dynsym.model.symbols import coordinate
from dynsym.output.printing import latex
from dynsym.output.robot import robot_document

from ..robots import ARM3


def test_the_document_writes_every_joint_force_and_mass_matrix_entry():
    robot = read_urdf(ARM3.read_bytes())
    programs = recursive.inverse_dynamics(robot), recursive.mass_matrix(robot)
    doc = robot_document(robot, "coordinates shoulder, elbow_1, slide", programs, "markdown")
    shown = {n: latex(coordinate(n)) for n in robot.coordinates}
    for name in robot.coordinates:
        label = r"\tau_{" + shown[name] + "} &= "
        assert sum(line.startswith(label) for line in doc.splitlines()) == 1, label
    assert sum(line.startswith("M_{") for line in doc.splitlines()) == 6    # upper triangle
    assert f"{shown['shoulder']}'" in doc and f"{shown['slide']}''" in doc   # words: primes


@pytest.mark.skipif(shutil.which("pdflatex") is None,
                    reason="no pdflatex: the robot's PDF is NOT typeset")
def test_the_command_typesets_the_recursive_document(tmp_path):
    out = tmp_path / "arm3.tex"
    assert main(["latex", str(ARM3), "--recursive", "-o", str(out), "--pdf"]) == 0
    assert out.with_suffix(".pdf").read_bytes()[:4] == b"%PDF"
    assert main(["latex", str(tmp_path / "arm3.tex"), "--recursive"]) == 2   # not a URDF
