"""Derivation benchmark: dynsym's equations of motion against sympy.physics.mechanics.

Run as ``python benchmarks/eom_derivation.py [--quick] [--json out.json]``.

What is measured
----------------
Two families of systems, each derived by five tools in the same run:

``pendulum``
    The n-link planar pendulum (n = 2, 3, 4, 6, 8, 10, 12, 15, 20; ``--quick``: 2, 4, 8).
    Link i has length ``l_i`` and carries a point mass ``m_i`` at its end; its absolute
    angle ``q_i`` is a rotation about ``N.z`` (frame ``A_i = rotate(N, z, q_i)``, the link
    along ``A_i.x``); gravity is ``-g N.y``.

``chain``
    A 3-D chain of n rigid bodies joined by ball (spherical) joints (n = 2, 3, 4, 5;
    ``--quick``: 2, 3). The first joint ``J_0`` is fixed in N. Body i is oriented
    *relative to the Newtonian frame* (absolute angles) by the body-fixed ``xyz`` Euler
    sequence ``a_i, b_i, c_i`` (dynsym ``euler(N, xyz, a_i, b_i, c_i)``, sympy
    ``orient_body_fixed(N, (a_i, b_i, c_i), 'XYZ')``); the link runs from joint
    ``J_{i-1}`` to ``J_i = J_{i-1} + l B_i.z`` and the body's centre is its middle,
    ``G_i = J_{i-1} + (l/2) B_i.z``. Every body has mass ``m`` and principal central
    inertia ``I1, I2, I3`` in its own axes; gravity is ``-g N.z``.

``relchain``
    The same chain with each body oriented *relative to the previous one* by its joint's
    xyz angles (the textbook way; sympy ``orient_body_fixed(B_{i-1}, ...)`` with
    ``u = q'``, where its expressions grow fastest). dynsym is given the formulation it
    recommends for this case: each body's absolute angular velocity components in its own
    axes as generalized speeds (``frame B_i = euler(B_{i-1}, xyz, ...) speeds ...``); its
    unknowns are then the speeds' rates, so the acceleration check does not apply (the
    agreement of the two forms is tested in ``tests/eom/test_speeds.py``), and Lagrange's
    equations, which need the rates as speeds, are skipped.

The tools (columns):

``dynsym kane`` / ``dynsym lagrange`` / ``dynsym newton``
    ``dynsym.parse(text)`` followed by ``dynsym.eom.derive_eom(model, method)``: the time
    includes building the model from the DSL text (the model caches its kinematics, so a
    new model is built for every derivation).
``sympy Kane``
    ``sympy.physics.mechanics.KanesMethod`` with ``u_i = q_i'``: building the frames,
    points (velocities by ``v2pt_theory``), particles/rigid bodies and loads, then
    ``kanes_equations``. Its ``mass_matrix`` and ``forcing`` (the dynamic equations,
    ``M u' = f``) are counted.
``sympy Lagrange``
    ``sympy.physics.mechanics.LagrangesMethod``: building the system and the Lagrangian,
    then ``form_lagranges_equations()``, ``mass_matrix`` and ``forcing`` (gravity enters as
    a force list). It is skipped for chains of more than ``--sympy-lagrange-chain-max``
    bodies (default 3), where it takes minutes.

For each derivation the table gives the wall time in seconds (``time.perf_counter``; the
fastest of ``--repeat R`` fresh runs, one by default; dynsym's parse time is also recorded
in the JSON as ``parse_time``) and the operation count: ``sympy.count_ops`` summed over
the entries of the mass matrix and of the forcing column, no simplification applied by the
benchmark. ``ratio`` is sympy Kane's time
over dynsym kane's. ``max rel diff`` checks that the results agree: the accelerations
``M^-1 f`` of dynsym kane and of sympy Kane are evaluated numerically (numpy.linalg.solve)
at one random state and random constants (fixed by ``--seed``; symbols matched by name,
``q_i``, ``q_i'`` = ``u_i``), and the column is ``max|a_dynsym - a_sympy| / max|a_sympy|``.
The JSON output also holds that difference for dynsym lagrange, dynsym newton and sympy
Lagrange against sympy Kane.

Every derivation runs in a fresh Python subprocess (so neither sympy's cache nor dynsym's
kinematics cache carries over between cases; ``PYTHONHASHSEED=0`` for repeatable term
order), with a per-case timeout (``--timeout``, default 300 s): a case that has not finished
its derivation by then is killed and reported as ``timeout``. Counting operations and the
numerical check are not timed, and get their own allowance (``--post-timeout``).

The dynsym measured is the one ``import dynsym`` finds (set ``PYTHONPATH`` to a checkout or
an exported snapshot to pin a revision); the JSON's ``meta`` records its path and, in a git
checkout, its commit.

``--profile pendulum:12`` (or ``chain:4``, optionally ``:lagrange``/``:newton``) instead
runs one dynsym derivation in this process under cProfile and prints the top functions by
cumulative time.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import queue
import subprocess
import sys
import threading
import time

PENDULUM_SIZES = (2, 3, 4, 6, 8, 10, 12, 15, 20)
PENDULUM_QUICK = (2, 4, 8)
CHAIN_SIZES = (2, 3, 4, 5)
CHAIN_QUICK = (2, 3)
PROBLEMS = ("pendulum", "chain", "relchain")

TOOLS = ("dynsym-kane", "dynsym-lagrange", "dynsym-newton", "sympy-kane", "sympy-lagrange")
TOOL_TITLES = {"dynsym-kane": "dynsym kane", "dynsym-lagrange": "dynsym lagrange",
               "dynsym-newton": "dynsym newton", "sympy-kane": "sympy Kane",
               "sympy-lagrange": "sympy Lagrange"}
REFERENCE = "sympy-kane"            # the accelerations the others are compared with
CHECKED = "dynsym-kane"             # the one shown in the table's "max rel diff" column

MARK = "@@BENCH "                   # prefix of the worker's result lines


# ---- the systems -------------------------------------------------------------------------
def coordinate_names(problem: str, n: int) -> list[str]:
    if problem == "pendulum":
        return [f"q{i}" for i in range(1, n + 1)]
    return [f"{angle}{i}" for i in range(1, n + 1) for angle in "abc"]


def constant_names(problem: str, n: int) -> list[str]:
    if problem == "pendulum":
        return ["g"] + [f"{c}{i}" for i in range(1, n + 1) for c in "ml"]
    return ["g", "m", "l", "I1", "I2", "I3"]


def pendulum_dsl(n: int) -> str:
    """The n-link planar pendulum as dynsym DSL text."""
    lines = ["constants " + ", ".join(constant_names("pendulum", n)),
             "coordinates " + ", ".join(coordinate_names("pendulum", n)),
             "frame N"]
    lines += [f"frame A{i} = rotate(N, z, q{i})" for i in range(1, n + 1)]
    lines += ["point P0"]
    lines += [f"point P{i} = P{i - 1} + l{i}*A{i}.x" for i in range(1, n + 1)]
    lines += [f"particle P{i}, mass m{i}" for i in range(1, n + 1)]
    lines += ["gravity -g*N.y"]
    return "\n".join(lines) + "\n"


def chain_dsl(n: int) -> str:
    """The n-body spherical-joint chain as dynsym DSL text."""
    lines = ["constants " + ", ".join(constant_names("chain", n)),
             "coordinates " + ", ".join(coordinate_names("chain", n)),
             "frame N"]
    lines += [f"frame B{i} = euler(N, xyz, a{i}, b{i}, c{i})" for i in range(1, n + 1)]
    lines += ["point J0"]
    for i in range(1, n + 1):
        lines += [f"point G{i} = J{i - 1} + l/2*B{i}.z",
                  f"point J{i} = J{i - 1} + l*B{i}.z",
                  f"body R{i}: frame B{i}, center G{i}, mass m, inertia I1, I2, I3"]
    lines += ["gravity -g*N.z"]
    return "\n".join(lines) + "\n"


def relchain_dsl(n: int) -> str:
    """The chain with each body oriented relative to the previous one (the joint angles),
    written the way dynsym recommends: each body's absolute angular velocity components
    in its own axes as generalized speeds."""
    lines = ["constants " + ", ".join(constant_names("chain", n)),
             "coordinates " + ", ".join(coordinate_names("chain", n)),
             "frame N"]
    lines += [f"frame B{i} = euler({'N' if i == 1 else f'B{i - 1}'}, xyz, a{i}, b{i}, c{i}) "
              f"speeds w{i}x, w{i}y, w{i}z" for i in range(1, n + 1)]
    lines += ["point J0"]
    for i in range(1, n + 1):
        lines += [f"point G{i} = J{i - 1} + l/2*B{i}.z",
                  f"point J{i} = J{i - 1} + l*B{i}.z",
                  f"body R{i}: frame B{i}, center G{i}, mass m, inertia I1, I2, I3"]
    lines += ["gravity -g*N.z"]
    return "\n".join(lines) + "\n"


DSL = {"pendulum": pendulum_dsl, "chain": chain_dsl, "relchain": relchain_dsl}


def sympy_system(problem: str, n: int):
    """``(N, q, u, masses, loads)`` built with sympy.physics.mechanics, velocities by
    ``v2pt_theory``; ``u_i`` is named ``u_<q_i>``."""
    import sympy as sp
    from sympy.physics import mechanics as me

    names = coordinate_names(problem, n)
    q = me.dynamicsymbols(names)
    u = me.dynamicsymbols(["u_" + name for name in names])
    c = {name: sp.Symbol(name) for name in constant_names(problem, n)}
    N = me.ReferenceFrame("N")
    origin = me.Point("O")
    origin.set_vel(N, 0)
    masses, loads = [], []
    if problem == "pendulum":
        previous = origin
        for i in range(1, n + 1):
            A = me.ReferenceFrame(f"A{i}")
            A.orient_axis(N, N.z, q[i - 1])
            P = previous.locatenew(f"P{i}", c[f"l{i}"] * A.x)
            P.v2pt_theory(previous, N, A)
            masses.append(me.Particle(f"p{i}", P, c[f"m{i}"]))
            loads.append((P, -c[f"m{i}"] * c["g"] * N.y))
            previous = P
    else:
        joint, parent = origin, N
        for i in range(1, n + 1):
            B = me.ReferenceFrame(f"B{i}")
            B.orient_body_fixed(N if problem == "chain" else parent,
                                tuple(q[3 * i - 3:3 * i]), "XYZ")
            parent = B
            G = joint.locatenew(f"G{i}", c["l"] / 2 * B.z)
            G.v2pt_theory(joint, N, B)
            following = joint.locatenew(f"J{i}", c["l"] * B.z)
            following.v2pt_theory(joint, N, B)
            inertia = me.inertia(B, c["I1"], c["I2"], c["I3"])
            masses.append(me.RigidBody(f"R{i}", G, B, c["m"], (inertia, G)))
            loads.append((G, -c["m"] * c["g"] * N.z))
            joint = following
    return N, q, u, masses, loads


# ---- one derivation (in the worker process) ----------------------------------------------
def derive_dynsym(problem: str, n: int, method: str):
    """Parse the DSL text and derive; returns ``(M, f, names, extra)``, coordinates in
    order, ``extra`` the time spent parsing (part of the total)."""
    import dynsym
    from dynsym.eom import derive_eom

    start = time.perf_counter()
    model = dynsym.parse(DSL[problem](n))
    parsed = time.perf_counter()
    eom = derive_eom(model, method)
    return (eom.mass_matrix, eom.forcing, [str(q.func) for q in eom.coordinates],
            {"parse_time": parsed - start, "speeds": bool(eom.kinematics)})


def derive_sympy_kane(problem: str, n: int):
    from sympy.physics import mechanics as me

    N, q, u, masses, loads = sympy_system(problem, n)
    kd = [qi.diff(me.dynamicsymbols._t) - ui for qi, ui in zip(q, u)]
    km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    km.kanes_equations(masses, loads)
    return km.mass_matrix, km.forcing, [str(qi.func) for qi in q], {}


def derive_sympy_lagrange(problem: str, n: int):
    from sympy.physics import mechanics as me

    N, q, _, masses, loads = sympy_system(problem, n)
    lagrangian = me.Lagrangian(N, *masses)
    lm = me.LagrangesMethod(lagrangian, q, forcelist=loads, frame=N)
    lm.form_lagranges_equations()
    return lm.mass_matrix, lm.forcing, [str(qi.func) for qi in q], {}


def derive(problem: str, n: int, tool: str):
    if tool.startswith("dynsym-"):
        return derive_dynsym(problem, n, tool.split("-", 1)[1])
    if tool == "sympy-kane":
        return derive_sympy_kane(problem, n)
    if tool == "sympy-lagrange":
        return derive_sympy_lagrange(problem, n)
    raise ValueError(f"unknown tool {tool!r}")


def count_ops(mass_matrix, forcing) -> int:
    import sympy as sp
    return sum(sp.count_ops(e) for e in list(mass_matrix) + list(forcing))


def by_name(expr, values: dict):
    """Substitute numbers for every symbol, time function and rate of ``expr``, matched by
    name: ``q1``/``q1(t)`` and ``q1'``/``Derivative(q1(t), t)``/``u_q1(t)``."""
    import sympy as sp
    from sympy.core.function import AppliedUndef

    table = {}
    for d in expr.atoms(sp.Derivative):
        table[d] = values[str(d.expr.func) + "'" * d.derivative_count]
    for f in expr.atoms(AppliedUndef):
        name = str(f.func)
        table[f] = values[name[2:] + "'" if name.startswith("u_") else name]
    for s in expr.free_symbols:
        if s.name != "t":
            table[s] = values[s.name]
    return expr.xreplace({k: sp.Float(v) for k, v in table.items()})


def accelerations(mass_matrix, forcing, values: dict) -> list[float]:
    """``M^-1 f`` at the state ``values`` (by name), solved with numpy."""
    import numpy as np
    import sympy as sp
    from dynsym.model.symbols import freeze

    both = sp.Matrix.hstack(sp.Matrix(mass_matrix), sp.Matrix(forcing))
    frozen, _ = freeze(both)     # dynsym's q1(t), q1'... -> dummies "q1", "q1'" (any tool)
    numeric = by_name(frozen, values)
    array = np.array([[float(e) for e in row] for row in numeric.tolist()], dtype=float)
    return np.linalg.solve(array[:, :-1], array[:, -1]).tolist()


def emit(**record) -> None:
    print(MARK + json.dumps(record), flush=True)


def worker(spec: dict) -> None:
    """Run one case and report, line by line: ``derived`` (time), ``ops``, ``accel``."""
    import sympy  # noqa: F401  (imported before the clock starts, like dynsym below)
    import sympy.physics.mechanics  # noqa: F401
    import dynsym  # noqa: F401
    import dynsym.eom  # noqa: F401

    start = time.perf_counter()
    M, f, names, extra = derive(spec["problem"], spec["n"], spec["tool"])
    elapsed = time.perf_counter() - start
    emit(stage="derived", time=elapsed, coordinates=names, **extra)
    emit(stage="ops", ops=count_ops(M, f))
    # with generalized speeds the unknowns are the speeds' rates, not q'': their agreement
    # with the rates' form is tests/eom/test_speeds.py's
    emit(stage="accel", accelerations=None if extra.get("speeds") else
         accelerations(M, f, spec["values"]))


# ---- running cases (in the parent process) -----------------------------------------------
def random_state(problem: str, n: int, seed: int) -> dict:
    """Constants, coordinates and rates (``q1'``) by name, from ``seed``."""
    import numpy as np

    rng = np.random.default_rng([seed, n, PROBLEMS.index(problem)])
    values = {}
    for name in constant_names(problem, n):
        values[name] = 9.81 if name == "g" else float(rng.uniform(0.5, 2.0))
    angle = np.pi if problem == "pendulum" else 1.0      # xyz: away from b = +-pi/2
    for name in coordinate_names(problem, n):
        values[name] = float(rng.uniform(-angle, angle))
        values[name + "'"] = float(rng.uniform(-1.0, 1.0))
    return values


def run_case(problem: str, n: int, tool: str, values: dict, timeout: float,
             post_timeout: float) -> dict:
    """Run one derivation in a fresh subprocess; a dict with ``status`` ("ok", "timeout",
    "error"), ``time``, ``ops`` and ``accelerations`` (each possibly "timeout")."""
    spec = json.dumps({"problem": problem, "n": n, "tool": tool, "values": values})
    env = dict(os.environ, PYTHONHASHSEED="0")
    proc = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--worker", spec],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=env)
    lines: queue.Queue = queue.Queue()

    def pump():
        for line in proc.stdout:
            lines.put(line)
        lines.put(None)

    threading.Thread(target=pump, daemon=True).start()
    result = {"problem": problem, "n": n, "tool": tool, "status": "error"}
    other = []
    deadline = time.monotonic() + timeout
    killed = False
    while True:
        try:
            line = lines.get(timeout=max(0.0, deadline - time.monotonic()))
        except queue.Empty:
            proc.kill()
            killed = True
            break
        if line is None:
            break
        if not line.startswith(MARK):
            other.append(line.rstrip())
            continue
        record = json.loads(line[len(MARK):])
        stage = record.pop("stage")
        if stage == "derived":
            result.update(record, status="ok")
            deadline = time.monotonic() + post_timeout
        else:
            result.update(record)
    proc.wait()
    if result["status"] != "ok":
        result["status"] = "timeout" if killed else "error"
        if not killed:
            result["error"] = "\n".join(other[-5:]) or f"exit status {proc.returncode}"
    else:
        for key in ("ops", "accelerations"):
            if key not in result:
                result[key] = "timeout" if killed else "error"
        if not killed and proc.returncode:
            result["error"] = "\n".join(other[-5:])
    return result


def relative_difference(a, b) -> float | None:
    if not isinstance(a, list) or not isinstance(b, list) or len(a) != len(b):
        return None
    scale = max(abs(x) for x in b) or 1.0
    return max(abs(x - y) for x, y in zip(a, b)) / scale


def skipped(problem: str, n: int, tool: str, args) -> bool:
    if problem == "relchain" and tool == "dynsym-lagrange":
        return True                   # Lagrange's equations need the rates as speeds
    return (problem in ("chain", "relchain") and tool == "sympy-lagrange"
            and n > args.sympy_lagrange_chain_max)


def run_benchmark(args) -> dict:
    sizes = {"pendulum": PENDULUM_QUICK if args.quick else PENDULUM_SIZES,
             "chain": CHAIN_QUICK if args.quick else CHAIN_SIZES,
             "relchain": CHAIN_QUICK if args.quick else CHAIN_SIZES}
    if args.pendulum_sizes:
        sizes["pendulum"] = tuple(args.pendulum_sizes)
    if args.chain_sizes:
        sizes["chain"] = sizes["relchain"] = tuple(args.chain_sizes)
    rows = []
    for problem in args.problems:
        for n in sizes[problem]:
            values = random_state(problem, n, args.seed)
            cases = {}
            for tool in args.tools:
                if skipped(problem, n, tool, args):
                    cases[tool] = {"problem": problem, "n": n, "tool": tool,
                                   "status": "skipped"}
                    continue
                print(f"  {problem} n={n} {tool} ...", end=" ", file=sys.stderr, flush=True)
                case = run_case(problem, n, tool, values, args.timeout, args.post_timeout)
                times = [case["time"]] if case["status"] == "ok" else []
                for _ in range(args.repeat - 1):
                    if case["status"] != "ok":
                        break
                    again = run_case(problem, n, tool, values, args.timeout, 0.0)
                    if again["status"] == "ok":
                        times.append(again["time"])
                if len(times) > 1:
                    case["times"] = times
                    case["time"] = min(times)
                cases[tool] = case
                print(case["status"] if case["status"] != "ok" else
                      f"{case['time']:.3f} s, {case.get('ops')} ops", file=sys.stderr,
                      flush=True)
            reference = cases.get(REFERENCE, {}).get("accelerations")
            for tool, case in cases.items():
                if tool != REFERENCE:
                    case["max_rel_diff"] = relative_difference(case.get("accelerations"),
                                                               reference)
            ratio = None
            ours, theirs = cases.get("dynsym-kane", {}), cases.get("sympy-kane", {})
            if ours.get("status") == "ok" and theirs.get("status") == "ok":
                ratio = theirs["time"] / ours["time"]
            rows.append({"problem": problem, "n": n, "state": values, "cases": cases,
                         "ratio_sympy_kane_over_dynsym_kane": ratio})
    return {"sizes": sizes, "rows": rows}


# ---- output ------------------------------------------------------------------------------
def _time_cell(case: dict | None) -> str:
    if case is None:
        return "-"
    if case["status"] != "ok":
        return case["status"]
    return f"{case['time']:.3f}"


def _ops_cell(case: dict | None) -> str:
    if case is None:
        return "-"
    if case["status"] != "ok":
        return case["status"]
    return str(case["ops"])


def format_table(report: dict, tools) -> str:
    out = []
    for problem in PROBLEMS:
        rows = [r for r in report["rows"] if r["problem"] == problem]
        if not rows:
            continue
        header = ["n"]
        for tool in tools:
            header += [TOOL_TITLES[tool] + " s", "ops"]
        header += ["ratio", "max rel diff"]
        body = []
        for row in rows:
            cells = [str(row["n"])]
            for tool in tools:
                case = row["cases"].get(tool)
                cells += [_time_cell(case), _ops_cell(case)]
            ratio = row["ratio_sympy_kane_over_dynsym_kane"]
            cells.append("-" if ratio is None else f"{ratio:.2f}")
            diff = row["cases"].get(CHECKED, {}).get("max_rel_diff")
            cells.append("-" if diff is None else f"{diff:.1e}")
            body.append(cells)
        widths = [max(len(r[i]) for r in [header] + body) for i in range(len(header))]
        title = {"pendulum": "n-link planar pendulum (point masses, absolute angles)",
                 "chain": "3-D chain of n rigid bodies, ball joints "
                          "(xyz Euler angles relative to N; 3n coordinates)",
                 "relchain": "3-D chain, each body's xyz angles relative to the previous "
                             "body; dynsym with body angular-velocity speeds, sympy with "
                             "u = q'"}[problem]
        out.append(title)
        out.append("  ".join(h.rjust(w) for h, w in zip(header, widths)))
        out.append("  ".join("-" * w for w in widths))
        out += ["  ".join(c.rjust(w) for c, w in zip(cells, widths)) for cells in body]
        out.append("")
    out.append("times: wall seconds, each in a fresh process; ops: sympy.count_ops of mass "
               "matrix + forcing;")
    out.append("ratio: sympy Kane time / dynsym kane time; max rel diff: accelerations of "
               "dynsym kane vs sympy Kane")
    out.append("at a random state, max|a - a_ref| / max|a_ref|.")
    return "\n".join(out)


def profile(target: str, top: int) -> None:
    """cProfile one dynsym derivation (in this process) and print the top functions, all
    of them and then dynsym's own."""
    import cProfile
    import pstats

    parts = target.split(":")
    problem, n = parts[0], int(parts[1])
    method = parts[2] if len(parts) > 2 else "kane"
    import dynsym.eom  # noqa: F401  (imports kept out of the profile)
    profiler = cProfile.Profile()
    start = time.perf_counter()
    profiler.enable()
    M, f, _, _ = derive_dynsym(problem, n, method)
    profiler.disable()
    print(f"dynsym {method}, {problem} n={n}: {time.perf_counter() - start:.3f} s under "
          f"cProfile, {count_ops(M, f)} ops")
    pstats.Stats(profiler).strip_dirs().sort_stats("cumulative").print_stats(top)
    print(f"dynsym's own functions, top {top} by cumulative time:")
    pstats.Stats(profiler).sort_stats("cumulative").print_stats(r"[/\\]dynsym[/\\]", top)


def git_revision(directory: str) -> str | None:
    """``<commit>`` (``+dirty`` with uncommitted changes under ``directory``) or None."""
    try:
        head = subprocess.run(["git", "-C", directory, "rev-parse", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", directory, "status", "--porcelain", "."],
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return head + ("+dirty" if dirty else "")


def parse_args(argv=None):
    parser = argparse.ArgumentParser(
        prog="eom_derivation.py",
        description="Benchmark the derivation of equations of motion: dynsym's kane, "
                    "lagrange and newton against sympy.physics.mechanics' KanesMethod and "
                    "LagrangesMethod, on the n-link planar pendulum and a 3-D chain of "
                    "rigid bodies with ball joints. Each derivation runs in a fresh "
                    "subprocess; the table gives wall time, operation count (count_ops of "
                    "mass matrix + forcing), the sympy/dynsym Kane time ratio and the "
                    "numerical agreement of the accelerations.",
        epilog="See the module docstring for exactly what is built and timed.")
    parser.add_argument("--quick", action="store_true",
                        help="small sizes only: pendulum n = 2, 4, 8; chain n = 2, 3")
    parser.add_argument("--json", metavar="OUT", help="also write the results to OUT as JSON")
    parser.add_argument("--timeout", type=float, default=300.0, metavar="S",
                        help="seconds allowed for one derivation before it is killed and "
                             "reported as 'timeout' (default: 300)")
    parser.add_argument("--post-timeout", type=float, default=300.0, metavar="S",
                        help="seconds allowed, after the derivation, for counting "
                             "operations and the numerical check (default: 300)")
    parser.add_argument("--repeat", type=int, default=1, metavar="R",
                        help="run each derivation R times (each in a fresh process) and "
                             "report the fastest (default: 1)")
    parser.add_argument("--seed", type=int, default=1,
                        help="seed of the random state used for the check (default: 1)")
    parser.add_argument("--problems", nargs="+", choices=PROBLEMS, default=list(PROBLEMS),
                        help="which systems to run (default: both)")
    parser.add_argument("--tools", nargs="+", choices=TOOLS, default=list(TOOLS),
                        metavar="TOOL",
                        help="which derivations to run, of " + ", ".join(TOOLS)
                             + " (default: all five)")
    parser.add_argument("--pendulum-sizes", nargs="+", type=int, metavar="N",
                        help="override the pendulum sizes")
    parser.add_argument("--chain-sizes", nargs="+", type=int, metavar="N",
                        help="override the chain sizes")
    parser.add_argument("--sympy-lagrange-chain-max", type=int, default=3, metavar="N",
                        help="skip sympy's LagrangesMethod for chains of more than N "
                             "bodies, reported as 'skipped' (default: 3)")
    parser.add_argument("--profile", metavar="PROBLEM:N[:METHOD]",
                        help="instead of the benchmark, profile one dynsym derivation with "
                             "cProfile, e.g. pendulum:12 or chain:4:kane")
    parser.add_argument("--top", type=int, default=15,
                        help="functions listed by --profile (default: 15)")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    return parser.parse_args(argv)


def main(argv=None) -> int:
    args = parse_args(argv)
    if args.worker:
        worker(json.loads(args.worker))
        return 0
    if args.profile:
        profile(args.profile, args.top)
        return 0
    import sympy
    import dynsym
    started = time.perf_counter()
    load_before = os.getloadavg()
    report = run_benchmark(args)
    report["meta"] = {"python": sys.version.split()[0], "sympy": sympy.__version__,
                      "dynsym": dynsym.__version__, "dynsym_path": dynsym.__file__,
                      "dynsym_git": git_revision(os.path.dirname(dynsym.__file__)),
                      "platform": platform.platform(),
                      "seed": args.seed, "timeout": args.timeout, "repeat": args.repeat,
                      "cpus": os.cpu_count(), "loadavg_before": load_before,
                      "loadavg_after": os.getloadavg(),
                      "quick": args.quick, "total_seconds": time.perf_counter() - started}
    table = format_table(report, args.tools)
    print(table)
    print(f"dynsym {report['meta']['dynsym_path']} ({report['meta']['dynsym_git']}), sympy "
          f"{sympy.__version__}, Python {report['meta']['python']}")
    if args.json:
        report["table"] = table
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(report, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
