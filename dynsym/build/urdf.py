"""Read a robot from URDF (with yourdfpy) into a :class:`~dynsym.model.robot.Robot`.

Revolute, continuous and prismatic joints become coordinates, in the file's joint order,
named after the joints (characters a DSL name cannot hold replaced by ``_``); a link welded
by a fixed joint is merged into its parent's body (and the joints below it carry the weld's
placement). Joint origins (``xyz``/``rpy``), axes, limits and damping and the inertials with
their own origin and ``rpy`` are kept. Floating and planar joints, mimic joints and closed
loops are refused at the element's line, every one in the file at once (joints named to be
welded are read as fixed); so is XML that is not well formed.

Examples
--------
>>> robot = read_urdf(b'''<robot name="arm">
...   <link name="base"/>
...   <link name="arm"><inertial><mass value="2"/><origin xyz="0 0 -0.5"/>
...     <inertia ixx="0.1" iyy="0.1" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
...   <joint name="shoulder-1" type="continuous"><parent link="base"/><child link="arm"/>
...     <axis xyz="0 1 0"/></joint>
... </robot>''')
>>> robot.coordinates, robot.joints[0].body.centre
(('shoulder_1',), (0.0, 0.0, -0.5))
"""

from __future__ import annotations

import io
import re

import numpy as np

from ..errors import Diagnostic, ErrorCollector, ModelError, Source, Span
from ..model.robot import NO_BODY, Body, Joint, Robot

#: URDF joint types and what they become.
KINDS = {"revolute": "revolute", "continuous": "revolute", "prismatic": "prismatic"}
REFUSED = {"floating": "a floating base (six coordinates) is not supported",
           "planar": "a planar joint (three coordinates) is not supported"}


#: A robot with more moving joints than this is told that its closed form is slow: the
#: closed-form equations' size grows about exponentially with the joints (measured by
#: benchmarks/robot_closed_form.py: ``dynsym derive`` of the double pendulum 1.3 CPU s, UR5
#: (6 joints) 5.6 s, Panda (7) 40 s and 0.4 GB, most of it simplifying and printing; the
#: recursive dynamics take 2 s).
CLOSED_FORM_JOINTS = 6


def closed_form_note(name: str, joints: int) -> str | None:
    """What a command deriving the closed form of the robot ``name`` (a ``.urdf`` file
    with ``joints`` moving joints) tells its user before it starts, or ``None``.

    Examples
    --------
    >>> print(closed_form_note("panda.urdf", 7))
    dynsym: panda.urdf: a robot of 7 joints: its closed form is slow to derive and print (tens of seconds to minutes; it grows about exponentially with the joints); its recursive dynamics take seconds: dynsym simulate --recursive, dynsym latex --recursive, dynsym code --lang c
    >>> closed_form_note("ur5.urdf", 6) is None
    True
    """
    if not name.lower().endswith(".urdf") or joints <= CLOSED_FORM_JOINTS:
        return None
    return (f"dynsym: {name}: a robot of {joints} joints: its closed form is slow to derive "
            "and print (tens of seconds to minutes; it grows about exponentially with the "
            "joints); its recursive "
            "dynamics take seconds: dynsym simulate --recursive, dynsym latex --recursive, "
            "dynsym code --lang c")


class UrdfError(ModelError):
    """A URDF file that is not XML, or describes what dynsym cannot model."""


def dsl_name(name: str) -> str:
    """``name`` with every character a DSL name cannot hold replaced by ``_`` (and a
    leading ``_`` when it starts with a digit).

    >>> dsl_name("panda-joint 1"), dsl_name("2nd")
    ('panda_joint_1', '_2nd')
    """
    cleaned = re.sub(r"[^A-Za-z0-9_]", "_", name) or "_"
    return "_" + cleaned if cleaned[0].isdigit() else cleaned


def _span(source: Source, element) -> Span | None:
    """The place of an XML ``element``: its line, the column of its start tag (the n-th
    ``<tag`` of the line for the n-th such element starting on it)."""
    line = getattr(element, "sourceline", None)
    if not line:
        return None
    before = [e for e in element.getroottree().getroot().iter(element.tag)
              if e.sourceline == line]
    column, text = 0, source.line(line)
    for _ in range(before.index(element) + 1 if element in before else 1):
        column = text.find("<" + element.tag, column) + 1
    column = column or 1
    return Span(source, line, column, line, column + len(element.tag) + 1)


def _xml(data: bytes, source: Source):
    from lxml import etree

    try:
        return etree.fromstring(data, etree.XMLParser(remove_comments=False,
                                                      resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError as exc:
        line, column = exc.position
        raise UrdfError(Diagnostic(f"not well-formed XML: {exc.msg}",
                                   Span(source, line, column, line, column + 1),
                                   expected="a URDF file (<robot> ... </robot>)")) from None


def _placement(matrix) -> tuple:
    """``(rotation, offset)`` of a 4x4 homogeneous transform (identity for ``None``)."""
    if matrix is None:
        return np.eye(3), np.zeros(3)
    matrix = np.asarray(matrix, dtype=float)
    return matrix[:3, :3], matrix[:3, 3]


def _body(link) -> Body:
    """A link's body in its frame (the inertial's origin and rpy applied)."""
    inertial = link.inertial
    if inertial is None or inertial.mass is None:
        return NO_BODY
    tensor = np.zeros((3, 3)) if inertial.inertia is None else np.asarray(inertial.inertia)
    rotation, offset = _placement(inertial.origin)
    return Body(float(inertial.mass), (0.0, 0.0, 0.0),
                tuple(map(tuple, (tensor + tensor.T) / 2))).moved(rotation, offset)


#: The numeric attributes dynsym reads, by element: how many numbers each holds.
NUMBERS = {"origin": {"xyz": 3, "rpy": 3}, "axis": {"xyz": 3}, "mass": {"value": 1},
           "inertia": dict.fromkeys(("ixx", "iyy", "izz", "ixy", "ixz", "iyz"), 1),
           "limit": dict.fromkeys(("lower", "upper", "effort", "velocity"), 1),
           "dynamics": dict.fromkeys(("damping", "friction"), 1)}


def _numbers(root, source: Source) -> list:
    """Numeric attributes that are not finite numbers (or not as many as they hold)."""
    problems = []
    for element in root.iter(*NUMBERS):
        for name, count in NUMBERS[element.tag].items():
            text = element.get(name)
            if text is None:
                continue
            try:
                values = [float(x) for x in text.split()]
            except ValueError:
                values = []
            if len(values) != count or not all(np.isfinite(values)):
                problems.append(Diagnostic(
                    f"<{element.tag} {name}=\"{text}\">: not {count} finite number"
                    + "s" * (count > 1), _span(source, element),
                    expected="three numbers, e.g. 0 0 1" if count == 3 else "a number"))
    return problems


def _physics(urdf, elements, source: Source) -> list:
    """Bodies no rigid body can be (a negative mass, moments that are not those of a body)
    and joint axes of length zero, at their elements."""
    problems = []
    for link in urdf.robot.links:
        inertial = link.inertial
        where = _span(source, elements.get(("link", link.name)))
        if inertial is None:
            continue
        if inertial.mass is not None and inertial.mass < 0:
            problems.append(Diagnostic(f"link {link.name}: the mass {inertial.mass:g} is "
                                       "negative", where))
        if inertial.inertia is not None:
            moments = np.linalg.eigvalsh((inertial.inertia + inertial.inertia.T) / 2)
            scale = max(abs(moments).max(), 1e-300)
            if moments[0] < -1e-9 * scale or moments[0] + moments[1] < moments[2] - 1e-9 * scale:
                problems.append(Diagnostic(
                    f"link {link.name}: no rigid body has this inertia (principal moments "
                    f"{', '.join(f'{m:.6g}' for m in moments)})", where,
                    hint="the moments are not negative and the two smaller add up to at "
                         "least the largest; ixy, ixz, iyz are tensor entries (-integral of "
                         "x*y dm)"))
    for joint in urdf.robot.joints:
        if joint.type in KINDS and joint.axis is not None and not np.linalg.norm(joint.axis):
            element = elements.get(("joint", joint.name))
            problems.append(Diagnostic(f"joint {joint.name}: the axis has length zero",
                                       _span(source, element.find("axis")),
                                       expected="a direction, e.g. 0 0 1"))
    return problems


def _problems(urdf, elements, source: Source) -> list:
    """What dynsym cannot model, each at its element's line."""
    problems, parents = [], {}
    for joint in urdf.robot.joints:
        where = _span(source, elements.get(("joint", joint.name)))
        if joint.type in REFUSED:
            problems.append(Diagnostic(f"joint {joint.name}: {REFUSED[joint.type]}", where,
                                       expected="revolute, continuous, prismatic or fixed"))
        elif joint.type not in KINDS and joint.type != "fixed":
            problems.append(Diagnostic(f"joint {joint.name}: unknown type {joint.type!r}",
                                       where,
                                       expected="revolute, continuous, prismatic or fixed"))
        if joint.mimic is not None:
            mimic = elements.get(("joint", joint.name)).find("mimic")
            problems.append(Diagnostic(
                f"joint {joint.name}: a mimic joint (following {joint.mimic.joint}) is not "
                "supported", _span(source, mimic) or where,
                hint="make it a fixed joint, or an independent one without <mimic>"))
        if joint.child in parents:
            problems.append(Diagnostic(
                f"joint {joint.name}: link {joint.child} already has the parent joint "
                f"{parents[joint.child]}: a closed loop is not supported", where))
        parents.setdefault(joint.child, joint.name)
    return problems


def read_urdf(data: bytes, name: str = "<urdf>", welded=()) -> Robot:
    """The robot described by the URDF text ``data`` (from the file ``name``), the joints
    named in ``welded`` made fixed (a gripper's fingers, a mimic joint: ``--weld``).

    Raises
    ------
    UrdfError
        With every unsupported element at its line, or where the XML is not well formed;
        naming a joint to weld that the file does not have.
    """
    import yourdfpy

    source = Source(name, data.decode("utf-8", errors="replace"))
    root = _xml(data, source)
    elements = {(e.tag, e.get("name")): e for e in root.iter("joint", "link")}
    bad = _numbers(root, source)
    if bad:
        raise UrdfError(bad)
    try:
        urdf = yourdfpy.URDF.load(io.BytesIO(data), build_scene_graph=False,
                                  load_meshes=False, load_collision_meshes=False)
    except (ValueError, TypeError, AttributeError, KeyError) as exc:
        raise UrdfError(Diagnostic(f"not a URDF robot yourdfpy can read: {exc}",
                                   _span(source, root))) from None
    errors = ErrorCollector()
    names = [j.name for j in urdf.robot.joints]
    for joint in urdf.robot.joints:
        if joint.name in welded:
            joint.type, joint.mimic = "fixed", None
    for missing in sorted(set(welded) - set(names)):
        errors.add(Diagnostic(f"--weld {missing}: no such joint in {name}",
                              expected="one of " + ", ".join(names)))
    for problem in _problems(urdf, elements, source) + _physics(urdf, elements, source):
        errors.add(problem)
    links = {link.name: link for link in urdf.robot.links}
    children = {j.child for j in urdf.robot.joints}
    roots = [link for link in links if link not in children]
    if len(roots) != 1:
        errors.add(Diagnostic(f"the links form {len(roots)} trees ({', '.join(roots)})",
                              _span(source, root), expected="one base link"))
    errors.raise_if_any(UrdfError)
    lines = {n: e.sourceline for (tag, n), e in elements.items() if tag == "joint"}
    return _tree(urdf, links, roots[0], lines)


def _tree(urdf, links, base: str, lines: dict) -> Robot:
    """Walk from ``base`` in the file's joint order: moving joints become :class:`Joint`
    values, fixed ones weld their child into the parent's body."""
    # where each link is: (index of the joint whose body it belongs to, placement in it)
    where = {base: (-1, np.eye(3), np.zeros(3))}
    bodies, joints, pending = {-1: NO_BODY}, [], list(urdf.robot.joints)
    while pending:
        ready = [j for j in pending if j.parent in where]
        for joint in ready:
            owner, r_owner, p_owner = where[joint.parent]
            rotation, offset = _placement(joint.origin)
            r, p = r_owner @ rotation, r_owner @ offset + p_owner
            link = _body(links[joint.child])
            if joint.type == "fixed":
                where[joint.child] = (owner, r, p)
                bodies[owner] = bodies[owner].plus(link.moved(r, p))
                continue
            axis = np.asarray(joint.axis if joint.axis is not None else (1.0, 0.0, 0.0))
            limit, dynamics = joint.limit, joint.dynamics
            index = len(joints)
            joints.append(dict(
                name=dsl_name(joint.name), kind=KINDS[joint.type], parent=owner,
                link=joint.child, axis=tuple(float(v) for v in axis / np.linalg.norm(axis)),
                rotation=tuple(tuple(float(v) for v in row) for row in r),
                offset=tuple(float(v) for v in p),
                lower=None if limit is None or joint.type == "continuous" else limit.lower,
                upper=None if limit is None or joint.type == "continuous" else limit.upper,
                damping=float(dynamics.damping or 0.0) if dynamics is not None else 0.0,
                line=lines.get(joint.name)))
            where[joint.child] = (index, np.eye(3), np.zeros(3))
            bodies[index] = link
        pending = [j for j in pending if j not in ready]
        if not ready:
            break
    return Robot(urdf.robot.name, base,
                 tuple(Joint(body=bodies[i], **fields) for i, fields in enumerate(joints)))


__all__ = ["UrdfError", "dsl_name", "read_urdf"]
