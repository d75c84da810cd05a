"""Models to generate simulators of, reading their CSV output, and comparing it with
dynsym's own run."""

from __future__ import annotations

import io

import numpy as np

import dynsym
from dynsym.codegen import Program
from dynsym.numeric import simulate

from ..eom.test_agreement import ASYMMETRIC_TOP

#: Tight tolerances, so that two integrators of the same equations agree to 1e-8.
TIGHT = {"rtol": 1e-11, "atol": 1e-12}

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


def not_run(tool: str, simulator: str, installed_by: str = "") -> str:
    """The reason a test of a generated simulator is skipped, saying plainly what is not
    checked in this run."""
    return (f"{tool} is not installed: the {simulator} simulator is NOT built or run in "
            "this test run" + (f" ({installed_by})" if installed_by else ""))


def read_csv(text: str) -> tuple[list[str], np.ndarray]:
    header, *rows = text.strip().splitlines()
    return header.split(","), np.array([[float(v) for v in row.split(",")] for row in rows])

# The asymmetric heavy top with values and an initial state: a 3-D rigid body whose
# right-hand side has long expressions.
HEAVY_TOP = ASYMMETRIC_TOP.replace(
    "constants m, g, h, e, I1, I2, I3",
    "constants m = 1, g = 9.81, h = 0.3, e = 0.05, I1 = 0.012, I2 = 0.015, I3 = 0.008"
) + "initial psi = 0, theta = 1, phi = 0, psi' = 0, theta' = 0.5, phi' = 20\n"

# Time in the equations, a unit step, no parameters, and units: US, x declared in inches
# (its CSV header is simulate's, "t [s],x [ft],x' [ft/s]"; it starts at 1 in = 1/12 ft).
FORCED_SPRING = """\
units US
coordinates x [in]
frame N
point O
point P = O + x*N.x
particle P, mass 1 [slug]
spring P, O: 4 [lbf/ft]
force P: (sin(3 [1/s]*t) + unit_step(t - 0.5 [s]))*1 [lbf]*N.x
initial x = 1, x' = 0
"""

#: The models the compiled simulators are run on, with the parameters they lack.
MODELS = {"double pendulum": (DOUBLE_PENDULUM, {"c": 0.1}), "heavy top": (HEAVY_TOP, {}),
          "forced spring": (FORCED_SPRING, {})}


def tight_program(name: str, samples: int = 21) -> Program:
    """The program of one of :data:`MODELS` to 2 s, at :data:`TIGHT` tolerances."""
    text, params = MODELS[name]
    return Program.of(dynsym.parse(text), params, t_end=2.0, samples=samples, **TIGHT)


def csv_header_of(trajectory) -> str:
    """The header line of the CSV ``dynsym simulate`` writes of ``trajectory``."""
    written = io.StringIO()
    trajectory.to_csv(written)
    return written.getvalue().splitlines()[0]


def assert_matches_simulate(output: str, name: str, t_end: float, samples: int) -> None:
    """The CSV ``output`` of a simulator of ``MODELS[name]`` run to ``t_end`` has dynsym's
    header (units included) and agrees with :func:`dynsym.numeric.simulate` to 1e-8."""
    text, params = MODELS[name]
    reference = simulate(dynsym.parse(text), t_end, params, samples=samples, **TIGHT)
    assert output.splitlines()[0] == csv_header_of(reference)
    names, table = read_csv(output)
    assert len(table) == samples and table[-1, 0] == t_end
    np.testing.assert_allclose(table[:, 0], reference.t, rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(table[:, 1:], reference.y, rtol=1e-8, atol=1e-8)
