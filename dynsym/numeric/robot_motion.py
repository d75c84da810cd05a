"""A robot's motion from its recursive dynamics (no closed form derived): the compiled
stepper over ``y' = (q', forward_dynamics(q, q', tau - d q'))`` with the joint torques
``tau`` given as expressions of the coordinates, rates and time, the joint damping ``d``
of the robot description.

Examples
--------
>>> import tempfile, os
>>> os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp()
>>> from dynsym.model.robot import Body, Joint, Robot
>>> rod = Body(1.0, (0.0, 0.0, -1.0), ((0.0,) * 3,) * 3)
>>> robot = Robot("pendulum", "world", (Joint("q", "revolute", -1, "arm", (0, 1, 0), rod),))
>>> run = simulate_robot(robot, {}, {"q": 0.1, "q'": 0.0}, 0.25, samples=3)
>>> round(run.y[-1][0], 3)                   # small swings: 0.1 cos(sqrt(g) t)
0.071
"""

from __future__ import annotations

import time

import sympy as sp

from ..errors import Diagnostic, ModelError
from ..model.robot import Robot
from ..model.symbols import t as time_symbol
from . import compiled
from .codegen import ALONG, DECLARATIONS, SIZES, c_block, stepper_source
from .prepared import CachedRun
from .robot import robot_source
from .stepper import Settings, dopri5, output_times


def motion_source(robot: Robot, torques: dict) -> str:
    """The C unit of the robot's first-order system: ``torques`` maps joint names to
    sympy expressions in the symbols ``q_j``, ``v_j`` (each joint's coordinate and rate)
    and ``t``."""
    n = robot.dof
    state = {sp.Symbol(f"q_{j}"): f"y[{i}]" for i, j in enumerate(robot.coordinates)}
    state.update({sp.Symbol(f"v_{j}"): f"y[{n + i}]" for i, j in enumerate(robot.coordinates)})
    exprs = [sp.sympify(torques.get(j, 0)) - joint.damping * sp.Symbol(f"v_{j}")
             for j, joint in zip(robot.coordinates, robot.joints)]
    strangers = set().union(*(e.free_symbols for e in exprs)) - set(state) - {time_symbol}
    if strangers:
        raise ModelError(Diagnostic(
            "a joint torque uses " + ", ".join(sorted(map(str, strangers))),
            expected="the joints' coordinates, their rates and t"))
    reads = [f"    const double {s} = {place};" for s, place in state.items()]
    return "\n".join([
        "#include <math.h>", "#include <string.h>", f"#define DYNSYM_N {2 * n}",
        "#define DYNSYM_EVENTS 0", "#define DYNSYM_OUTPUTS 1", SIZES, robot_source(robot),
        "void dynsym_rhs(double t, const double *y, const double *p, double *dy)", "{",
        "    (void)t; (void)p;", *reads, *[f"    (void){s};" for s in state],
        f"    double tau[{n}];", c_block(exprs, [f"tau[{i}]" for i in range(n)]),
        f"    memcpy(dy, y + {n}, {n} * sizeof(double));",
        f"    forward_dynamics(y, y + {n}, tau, dy + {n});", "}",
        "void dynsym_events(double t, const double *y, const double *p, double *g)",
        "{ (void)t; (void)y; (void)p; (void)g; }",
        "static void dynsym_outputs(double t, const double *y, const double *p, double *out)",
        "{ (void)t; (void)y; (void)p; out[0] = 0.0; }", ALONG])


def torque_expressions(robot: Robot, texts) -> dict:
    """``--torque JOINT=EXPR`` texts as joint name to a sympy expression in ``q_j``,
    ``v_j`` and ``t`` (the robot's DSL constants, such as ``m_link1``, by their values).

    Raises
    ------
    DynsymError
        For an unknown joint, or an expression the DSL's grammar or the model refuses.

    Examples
    --------
    >>> from dynsym.model.robot import NO_BODY, Joint, Robot
    >>> robot = Robot("r", "base", (Joint("j1", "revolute", -1, "l1", (0, 0, 1), NO_BODY),))
    >>> torque_expressions(robot, ["j1=-2*(j1 - 1) - j1' + sin(t)"])
    {'j1': -2*q_j1 - v_j1 + sin(t) + 2}
    """
    from ..build.source import parse
    from ..build.robot_text import joint_torques, robot_dsl
    from ..model.symbols import coordinate, derivative
    from .options import expression

    model = parse(robot_dsl(robot), f"<robot {robot.name}>")
    plain = {derivative(coordinate(j), 1): sp.Symbol(f"v_{j}") for j in robot.coordinates}
    coords = {coordinate(j): sp.Symbol(f"q_{j}") for j in robot.coordinates}
    out = {}
    for name, text in joint_torques(robot, texts).items():
        value = expression(model, f"--torque {name}", text).xreplace(model.given_values)
        out[name] = value.subs(plain).subs(coords)
    return out


def simulate_robot(robot: Robot, torques: dict, initial: dict, t_end: float,
                   samples: int = 1001, settings: Settings = Settings(),
                   progress=None) -> CachedRun:
    """The motion of ``robot`` from ``initial`` (``{"j": q0, "j'": v0}``; zero where left
    out) to ``t_end`` under the joint ``torques`` (see :func:`motion_source`).

    Raises
    ------
    ModelError
        For an initial value of no joint, or a torque using another symbol.
    """
    names = list(robot.coordinates) + [f"{j}'" for j in robot.coordinates]
    unknown = sorted(set(initial) - set(names))
    if unknown:
        raise ModelError(Diagnostic(f"--init {', '.join(unknown)}: not a joint or its rate",
                                    expected="one of " + ", ".join(names)))
    module, _ = compiled.build(motion_source(robot, torques), DECLARATIONS,
                               (stepper_source(),))
    start = time.perf_counter()
    solution = dopri5(module, [float(initial.get(n, 0.0)) for n in names], [0.0],
                      output_times(float(t_end), samples), settings, (), progress)
    return CachedRun(solution.t, solution.y, tuple(names), {}, {}, (), False, (),
                     solution.message, solution.success, solution.nfev, solution.steps,
                     time.perf_counter() - start, "")
