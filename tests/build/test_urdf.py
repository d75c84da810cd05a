"""Reading URDF: coordinates in the joint order named after the joints, fixed links merged,
limits and damping kept, and every unsupported element refused at its line."""

import numpy as np
import pytest

from dynsym.cli import main
from dynsym.build.urdf import UrdfError, dsl_name, read_urdf
from dynsym.errors import DynsymError

from ..robots import ARM3

HEAD = '<?xml version="1.0"?>\n<robot name="r">\n  <link name="base"/>\n'


def _links(*names) -> str:
    return "".join(f'  <link name="{n}"><inertial><mass value="1"/><inertia ixx="1" '
                   f'iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>\n'
                   for n in names)


def _joint(name, kind, parent, child, extra="") -> str:
    return (f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="{child}"/>{extra}</joint>\n')


def test_arm_is_read_in_joint_order_with_the_weld_merged():
    robot = read_urdf(ARM3.read_bytes(), str(ARM3))
    assert robot.coordinates == ("shoulder", "elbow_1", "slide")
    shoulder, elbow, slide = robot.joints
    assert (shoulder.kind, elbow.kind, slide.kind) == ("revolute", "revolute", "prismatic")
    assert (shoulder.lower, shoulder.upper, shoulder.damping) == (-2.5, 2.5, 0.2)
    assert elbow.lower is None and slide.damping == 1.5     # continuous: no limits
    assert elbow.axis == pytest.approx((0, 0.6, -0.8))
    assert elbow.body.mass == pytest.approx(0.8 + 0.3)      # the sensor welded to the forearm
    assert slide.parent == 1 and slide.line == 54
    # the weld's placement (xyz 0.2 0 0.01, pitch 0.5) carried into the slide's origin
    c, s = np.cos(0.5), np.sin(0.5)
    expected = np.array([0.2, 0, 0.01]) + np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ [
        0.05, 0, 0.03]
    assert np.allclose(slide.offset, expected)


def test_names_a_dsl_name_cannot_hold_are_replaced():
    assert dsl_name("elbow-1") == "elbow_1" and dsl_name("9th joint") == "_9th_joint"


def test_every_unsupported_element_is_refused_at_its_line():
    text = (HEAD + _links("a", "b", "c", "d")
            + _joint("free", "floating", "base", "a")
            + _joint("flat", "planar", "a", "b")
            + _joint("one", "revolute", "b", "c", '<axis xyz="0 0 1"/>')
            + _joint("two", "revolute", "c", "d",
                     '<axis xyz="0 0 1"/>\n    <mimic joint="one"/>')
            + _joint("loop", "revolute", "a", "d", '<axis xyz="0 0 1"/>')
            + "</robot>\n")
    with pytest.raises(UrdfError) as caught:
        read_urdf(text.encode(), "bad.urdf")
    found = {(d.span.line, d.message.split(":")[0]) for d in caught.value.diagnostics}
    assert found == {(8, "joint free"), (9, "joint flat"), (12, "joint two"),
                     (13, "joint loop")}
    text = str(caught.value)
    assert "floating base" in text and "planar" in text and "mimic" in text
    assert "closed loop" in text and "bad.urdf:12:5" in text    # the <mimic> element


def test_xml_that_is_not_well_formed_is_refused_at_its_place():
    with pytest.raises(UrdfError) as caught:
        read_urdf(b'<robot name="r">\n  <link name="a">\n</robot>\n', "broken.urdf")
    assert caught.value.diagnostics[0].span.line == 3
    assert isinstance(caught.value, DynsymError) and isinstance(caught.value, ValueError)


def test_every_command_reads_urdf_and_reports_its_problems(tmp_path, capsys):
    bad = tmp_path / "bad.urdf"
    bad.write_text(HEAD + _links("a") + _joint("free", "floating", "base", "a") + "</robot>")
    assert main(["derive", str(bad)]) == 2
    assert f"{bad}:5:3: error: joint free" in capsys.readouterr().err
    assert main(["convert", str(ARM3), "-o", str(tmp_path / "arm3.dyn")]) == 0
    text = (tmp_path / "arm3.dyn").read_text()
    assert "coordinates shoulder, elbow_1, slide" in text
    assert "frame J_elbow_1 = euler(upper, zyx, -0.3, 0.1, pi/2)" in text
    assert main(["convert", str(tmp_path / "arm3.dyn")]) == 2       # not a URDF


def test_convert_refuses_a_torque_naming_an_unknown_symbol(tmp_path, capsys):
    """``convert --torque shoulder="-5*(q - 1)"`` wrote a file that derive then refused
    (``q`` is no name of the robot's); ``simulate --recursive`` refused it at once."""
    out = tmp_path / "arm3.dyn"
    assert main(["convert", str(ARM3), "--torque", "shoulder=-5*(q - 1)", "-o",
                 str(out)]) == 2
    assert "--torque shoulder:1:5: error: unknown name 'q'" in capsys.readouterr().err
    assert not out.exists()
    assert main(["convert", str(ARM3), "--torque", "shoulder=-5*(shoulder - 1)", "-o",
                 str(out)]) == 0


def test_numbers_and_bodies_no_robot_can_have_are_refused_at_their_elements():
    text = (HEAD
            + '  <link name="a"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" '
              'izz="5" ixy="0" ixz="0" iyz="0"/></inertial></link>\n'
            + '  <link name="b"><inertial><mass value="nan"/></inertial></link>\n'
            + _joint("j1", "revolute", "base", "a", '<axis xyz="0 0 0"/>')
            + _joint("j2", "revolute", "a", "b", '<origin xyz="1 x 0"/><axis xyz="0 0 1"/>')
            + "</robot>\n")
    with pytest.raises(UrdfError) as caught:          # numbers first: yourdfpy reads them
        read_urdf(text.encode(), "bad.urdf")
    assert [(d.span.line, d.message) for d in caught.value.diagnostics] == [
        (5, '<mass value="nan">: not 1 finite number'),
        (7, '<origin xyz="1 x 0">: not 3 finite numbers')]
    text = text.replace('"nan"', '"1"').replace('"1 x 0"', '"1 0 0"')
    with pytest.raises(UrdfError) as caught:
        read_urdf(text.encode(), "bad.urdf")
    messages = [(d.span.line, d.message.split(":")[1].strip()[:20])
                for d in caught.value.diagnostics]
    assert messages == [(4, "the mass -1 is negat"), (4, "no rigid body has th"),
                        (6, "the axis has length ")]


def test_welded_joints_are_read_as_fixed(tmp_path, capsys):
    robot = read_urdf(ARM3.read_bytes(), "arm3.urdf", welded=("slide",))
    assert robot.coordinates == ("shoulder", "elbow_1")
    assert robot.joints[1].body.mass == pytest.approx(0.8 + 0.3 + 0.5)     # slider welded
    with pytest.raises(UrdfError, match="--weld wrist: no such joint"):
        read_urdf(ARM3.read_bytes(), "arm3.urdf", welded=("wrist",))
    text = _joint("one", "revolute", "base", "a", '<axis xyz="0 0 1"/>') + _joint(
        "two", "prismatic", "a", "b", '<axis xyz="1 0 0"/><mimic joint="one"/>')
    path = tmp_path / "mimic.urdf"
    path.write_text(HEAD + _links("a", "b") + text + "</robot>\n")
    assert main(["convert", str(path)]) == 2 and "mimic" in capsys.readouterr().err
    assert main(["convert", str(path), "--weld", "two"]) == 0
    assert "coordinates one\n" in capsys.readouterr().out
