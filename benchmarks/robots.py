"""Robots from URDF against Pinocchio, and the throughput of ``dynsym sweep``.

For Panda (7 joints, fingers welded), UR5 (6) and the double pendulum of
example-robot-data:

- cold: reading the URDF, deriving the four programs and compiling them, with an empty
  compile cache, in CPU seconds (this process and the compilers it runs);
- per call from Python, in the same process and interleaved (each round times every
  function once, the best round counts): ``forward_dynamics`` against ``pinocchio.aba``,
  ``mass_matrix`` against ``pinocchio.crba``, ``inverse_dynamics`` against
  ``pinocchio.rnea``, ``bias`` against ``pinocchio.nonLinearEffects``;
- the generated C timed in a C loop (the same unit and flags as the extension's).

Then ``dynsym sweep`` of the 4-link pendulum (10 s each, the sweep's default tolerances)
on this machine's processes: simulations per minute.

Run: ``PYTHONPATH=. python benchmarks/robots.py [--quick]`` (needs ``pin`` and
``example-robot-data``, see the ``test`` extra).
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

sys.path[:0] = [str(Path(__file__).resolve().parents[1]), str(Path(__file__).resolve().parent)]
from eom_derivation import DSL  # noqa: E402
from tests.robots import example_urdf  # noqa: E402

from dynsym.build.urdf import read_urdf  # noqa: E402
from dynsym.numeric import compiled  # noqa: E402
from dynsym.numeric.robot import RobotFunctions, robot_source  # noqa: E402

ROBOTS = ("panda", "ur5", "double_pendulum")

LOOP = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}
int main(int argc, char **argv)
{
    long reps = argc > 1 ? atol(argv[1]) : 100000;
    double q[DOF], v[DOF], a[DOF], out[DOF * DOF];
    volatile double sink = 0.0;
    for (int i = 0; i < DOF; ++i) { q[i] = 0.3 * i - 1; v[i] = 0.2 - 0.1 * i; a[i] = 0.5; }
    double t0 = now();
    for (long r = 0; r < reps; ++r) {
        q[0] += 1e-9; forward_dynamics(q, v, a, out); sink += out[0];
    }
    double t1 = now();
    for (long r = 0; r < reps; ++r) { q[0] += 1e-9; mass_matrix(q, out); sink += out[0]; }
    double t2 = now();
    for (long r = 0; r < reps; ++r) {
        q[0] += 1e-9; inverse_dynamics(q, v, a, out); sink += out[0];
    }
    double t3 = now();
    for (long r = 0; r < reps; ++r) { q[0] += 1e-9; bias(q, v, out); sink += out[0]; }
    double t4 = now();
    printf("%g %g %g %g\n", (t1 - t0) / reps, (t2 - t1) / reps, (t3 - t2) / reps,
           (t4 - t3) / reps);
    return 0;
}
"""


def _cpu() -> float:
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def cold(data: bytes) -> tuple:
    """``(functions, CPU seconds)``: read, derive, compile with an empty compile cache."""
    os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp(prefix="dynsym-robots-")
    start = _cpu()
    functions = RobotFunctions.of(read_urdf(data))
    return functions, _cpu() - start


def per_call(pairs, repeats: int, number: int) -> dict:
    """Best seconds per call of each ``name: f``, timed round by round, interleaved."""
    best = dict.fromkeys(pairs, float("inf"))
    for _ in range(repeats):
        for name, f in pairs.items():
            best[name] = min(best[name], timeit.timeit(f, number=number) / number)
    return best


def c_loop(robot, reps: int) -> list:
    """Seconds per call of forward_dynamics, mass_matrix, inverse_dynamics, bias in C."""
    folder = Path(tempfile.mkdtemp(prefix="dynsym-loop-"))
    (folder / "loop.c").write_text(robot_source(robot) + f"\n#define DOF {robot.dof}\n" + LOOP)
    subprocess.run([*compiled.compiler(), *compiled.COMPILE_ARGS, str(folder / "loop.c"),
                    "-o", str(folder / "loop"), "-lm"], check=True)
    out = subprocess.run([str(folder / "loop"), str(reps)], check=True, capture_output=True,
                         text=True).stdout
    return [float(x) for x in out.split()]


def bench_robot(name: str, repeats: int, number: int) -> dict:
    import pinocchio as pin

    data = example_urdf(name)
    functions, seconds = cold(data)
    model = pin.buildModelFromXML(data.decode())
    pdata = model.createData()
    rng = np.random.default_rng(1)
    q, v, a = (rng.uniform(-3, 3, model.nv) for _ in range(3))
    times = per_call({
        "pinocchio.aba": lambda: pin.aba(model, pdata, q, v, a),
        "forward_dynamics": lambda: functions.forward_dynamics(q, v, a),
        "pinocchio.crba": lambda: pin.crba(model, pdata, q),
        "mass_matrix": lambda: functions.mass_matrix(q),
        "pinocchio.rnea": lambda: pin.rnea(model, pdata, q, v, a),
        "inverse_dynamics": lambda: functions.inverse_dynamics(q, v, a),
        "pinocchio.nonLinearEffects": lambda: pin.nonLinearEffects(model, pdata, q, v),
        "bias": lambda: functions.bias(q, v)}, repeats, number)
    loop = c_loop(functions.robot, 20 * number)
    return {"robot": name, "dof": model.nv, "cold_cpu_s": seconds, "per_call": times,
            "c_loop": dict(zip(("forward_dynamics", "mass_matrix", "inverse_dynamics",
                                "bias"), loop))}


def pendulum_text(n: int) -> bytes:
    """The n-link planar pendulum of ``benchmarks/eom_derivation.py`` with values and an
    initial state."""
    text = DSL["pendulum"](n)
    names = text.splitlines()[0].removeprefix("constants ").split(", ")
    values = ", ".join(f"{c} = {9.81 if c == 'g' else 1}" for c in names)
    coords = [f"q{i}" for i in range(1, n + 1)]
    return (text.replace(text.splitlines()[0], f"constants {values}") + "\ninitial "
            + ", ".join([f"{c} = 0.1" for c in coords] + [f"{c}' = 0" for c in coords])
            + "\n").encode()


def bench_sweep(count: int, jobs: int) -> dict:
    from dynsym.numeric.sweep import Range, Spec, run_study

    data = pendulum_text(4)
    spec = Spec((Range("m1", 0.5, 2.0, count // 20), Range("l4", 0.5, 1.5, 20)), t_end=10.0,
                records=("q4",))
    run_study(data, "pendulum4.dyn", Spec(spec.ranges[:1], t_end=0.1))   # compiled, cached
    start = time.perf_counter()
    table = run_study(data, "pendulum4.dyn", spec, jobs=jobs)
    seconds = time.perf_counter() - start
    rows = len(table["status"])
    return {"simulations": rows, "failed": sum(s != "ok" for s in table["status"]),
            "seconds": seconds, "per_minute": 60 * rows / seconds, "jobs": jobs}


def format_report(robots, sweep) -> str:
    lines = ["Robots: cold (parse + derive + compile, empty cache) and per call from Python, "
             "interleaved with Pinocchio (us)", ""]
    head = f"{'robot':16} {'dof':>3} {'cold CPU s':>10}  " + "  ".join(
        f"{k:>10}" for k in ("aba", "fd", "crba", "M", "rnea", "id", "nle", "h"))
    lines += [head, "-" * len(head)]
    for r in robots:
        t = r["per_call"]
        cells = [t[k] * 1e6 for k in ("pinocchio.aba", "forward_dynamics", "pinocchio.crba",
                                      "mass_matrix", "pinocchio.rnea", "inverse_dynamics",
                                      "pinocchio.nonLinearEffects", "bias")]
        lines.append(f"{r['robot']:16} {r['dof']:>3} {r['cold_cpu_s']:>10.2f}  "
                     + "  ".join(f"{c:>10.3f}" for c in cells))
    lines += ["", "ratio Pinocchio / dynsym (> 1: dynsym faster)", ""]
    for r in robots:
        t = r["per_call"]
        lines.append(f"{r['robot']:16} aba/fd {t['pinocchio.aba'] / t['forward_dynamics']:.2f}"
                     f"  crba/M {t['pinocchio.crba'] / t['mass_matrix']:.2f}"
                     f"  rnea/id {t['pinocchio.rnea'] / t['inverse_dynamics']:.2f}"
                     f"  nle/h {t['pinocchio.nonLinearEffects'] / t['bias']:.2f}")
    lines += ["", "generated C in a C loop (us per call, flags " + " ".join(
        compiled.COMPILE_ARGS) + ")", ""]
    for r in robots:
        lines.append(f"{r['robot']:16} " + "  ".join(f"{k} {v * 1e6:.3f}"
                                                     for k, v in r["c_loop"].items()))
    lines += ["", f"dynsym sweep, 4-link pendulum, 10 s each, {sweep['jobs']} processes: "
              f"{sweep['simulations']} simulations ({sweep['failed']} failed) in "
              f"{sweep['seconds']:.2f} s = {sweep['per_minute']:.0f} per minute "
              "(target >= 10000)"]
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer calls and simulations")
    args = parser.parse_args(argv)
    repeats, number = (3, 2000) if args.quick else (7, 20000)
    robots = [bench_robot(name, repeats, number) for name in ROBOTS]
    sweep = bench_sweep(400 if args.quick else 4000, jobs=os.cpu_count() or 1)
    print(format_report(robots, sweep))
    return 0


if __name__ == "__main__":
    sys.exit(main())
