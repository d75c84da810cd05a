"""Robots the tests share: URDFs of the example-robot-data package (Panda with its fingers
welded, UR5, the double pendulum), ``tests/build/urdf/arm3.urdf``, and Pinocchio's values at
random signed states."""

from importlib import metadata
from pathlib import Path

import numpy as np
import pytest

ARM3 = Path(__file__).parent / "build" / "urdf" / "arm3.urdf"
#: The URDFs of example-robot-data, under its share folder.
EXAMPLES = {"panda": "panda_description/urdf/panda.urdf",
            "ur5": "ur_description/urdf/ur5_robot.urdf",
            "double_pendulum": "double_pendulum_description/urdf/double_pendulum.urdf"}


def example_urdf(name: str) -> bytes:
    """The URDF text of an example-robot-data robot (Panda's fingers welded: its second
    finger mimics the first, which dynsym refuses; Pinocchio reads the same text)."""
    try:
        dist = metadata.distribution("example-robot-data")
    except metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed (pip install '.[test]'): the "
                    "robots of the Pinocchio comparison are NOT checked")
    path = Path(dist.locate_file(f"cmeel.prefix/share/example-robot-data/robots/"
                                 f"{EXAMPLES[name]}"))
    data = path.read_bytes()
    if name == "panda":
        from lxml import etree
        root = etree.fromstring(data)
        for joint in root.iter("joint"):
            if "finger" in joint.get("name"):
                joint.set("type", "fixed")
                for mimic in joint.findall("mimic"):
                    joint.remove(mimic)
        data = etree.tostring(root)
    return data


def pinocchio_model(data: bytes):
    """``(model, data)`` of Pinocchio for the URDF text ``data`` (skipped without it)."""
    pin = pytest.importorskip("pinocchio", reason="pip install pin: the Pinocchio "
                                                  "comparison is NOT run")
    model = pin.buildModelFromXML(data.decode())
    return model, model.createData()


def configuration(model, q):
    """Pinocchio's configuration of joint angles ``q`` (a continuous joint: cos, sin)."""
    out = []
    for joint, x in zip(model.joints[1:], q):
        out += [np.cos(x), np.sin(x)] if joint.nq == 2 else [x]
    return np.array(out)


def states(n: int, count: int = 100, seed: int = 18):
    """``count`` random signed ``(q, v, a)`` triples of ``n`` joints."""
    rng = np.random.default_rng(seed)
    return [tuple(rng.uniform(-3, 3, n) for _ in range(3)) for _ in range(count)]


def relative(x, reference) -> float:
    """The largest difference relative to the largest reference value."""
    x, reference = np.asarray(x), np.asarray(reference)
    error = float(np.abs(x - reference).max() / np.abs(reference).max())
    return error if np.isfinite(error) else np.inf      # (max() would keep 0 over a NaN)
