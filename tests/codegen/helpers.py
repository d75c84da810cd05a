"""A model to generate simulators of, and reading their CSV output."""

from __future__ import annotations

import numpy as np

DOUBLE_PENDULUM = """\
# A damped double pendulum
constants m1 = 1, m2 = 0.5, l1 = 1, l2 = 0.7, g = 9.81, c
coordinates q1, q2
frame N
frame A = rotate(N, z, q1)
frame B = rotate(N, z, q2)
point O
point P1 = O + l1*A.x
point P2 = P1 + l2*B.x
particle P1, mass m1
particle P2, mass m2
gravity g*N.x
damper P1, O: c
initial q1 = 1, q2 = 0.5, q1' = 0, q2' = 0
eom kane
"""


def read_csv(text: str) -> tuple[list[str], np.ndarray]:
    header, *rows = text.strip().splitlines()
    return header.split(","), np.array([[float(v) for v in row.split(",")] for row in rows])
