"""Simulation benchmark: dynsym's generated right-hand sides and compiled stepper against
sympy.physics.mechanics + lambdify + solve_ivp.

Run as ``python benchmarks/simulation.py [--quick] [--json out.json]``.

What is measured
----------------
The systems are those of ``benchmarks/eom_derivation.py`` (imported from there): the
n-link planar pendulum (n = 2, 4, 8, 12; ``--quick``: 2, 4) and the 3-D chain of n rigid
bodies on ball joints, absolute xyz angles (n = 2, 3, 4, 5; ``--quick``: 2). Constants
are random (``--seed``); the motion starts at rest from moderate angles (0.1 rad for the
pendulum; 0.2, -0.1, 0.15 rad per body for the chain). These systems are chaotic even
so: over 100 s a difference of 1e-12 in the state grows to order one, so besides the
error against the reference the table gives the relative energy drift ``drift`` of the
dopri5 run and ``vs RK45``, the largest difference of its final state from the
``c+RK45`` run's (the same method and step control, so the same steps).

For each system, in one process:

``derive``
    ``dynsym.parse`` + ``derive_eom`` (Kane), seconds.
``cold`` / ``warm``
    seconds to a callable compiled RHS. ``cold``: from the equations
    (``make_rhs(backend="c")``: the system, CSE, the C source, compiling), the best of
    ``--cold-repeats`` runs, each with an empty cache; the JSON's ``cold_outputs_s`` is one
    such run that also generates the outputs ``simulate`` evaluates (energy, positions,
    constraint errors: what ``make_rhs`` made by default before). ``warm``: from the DSL
    text through the cache of prepared simulations (``dynsym.numeric.prepared``: the key
    of the text, the entry, the compiled module loaded), what a warm ``dynsym simulate``
    does. The JSON also has ``compile_cached_s``: ``make_rhs`` again with only the
    compiled module cached (the system, CSE and the C source are made anew).
``RHS us/call``
    microseconds per call ``f(t, y, p)`` from Python, best of 5 repeats: dynsym ``c``
    (generated C through cffi), dynsym ``lambdify`` (numpy, CSE, numpy.linalg.solve), and
    sympy (``KanesMethod`` mass matrix and forcing, ``lambdify`` without CSE, numpy
    solve), PyDy (``generate_ode_function(generator="cython")`` on sympy's mass matrix
    and forcing, where pydy and Cython are installed; its generation time is in the JSON
    as ``pydy_generate_s``; not a dynsym dependency), plus ``C loop``: the generated C
    alone, called in a C loop. For the 8-link pendulum the JSON's ``optimisation`` gives,
    for each of -O0 ... -O3, the seconds to compile the generated unit and its C-loop
    microseconds per call: how ``dynsym.numeric.compiled.COMPILE_ARGS`` was chosen.
``T = 10 s`` / ``T = 100 s``
    wall seconds to integrate T seconds at rtol = atol = 1e-8: dynsym C RHS + compiled
    dopri5 stepper (``c+dopri5``), dynsym C RHS + ``solve_ivp(RK45)`` (``c+RK45``), and
    sympy lambdify + ``solve_ivp(RK45)`` (``sympy+RK45``), and PyDy's Cython RHS +
    ``solve_ivp(RK45)`` (``pydy+RK45``). When a sympy or PyDy run is estimated (its
    us/call times the evaluations the same steps take) to need more than ``--budget``
    seconds it is not run and the estimate is shown with ``~``. ``err`` is the
    largest difference of the final state from a reference (DOP853 at rtol = atol = 1e-12
    on dynsym's C RHS); ``evals`` counts RHS evaluations.

Then ``end to end``: wall seconds of ``dynsym simulate`` (a subprocess: interpreter start,
imports, 100 s of the 4-link pendulum, its CSV of 1001 rows) cold (an empty cache:
parsing, derivation, code generation, compiling; the best of ``--cold-repeats``) and warm
(the prepared cache: no parsing, derivation, sympy or numpy; the best of 5), against a
script doing the same with sympy.physics.mechanics, lambdify and ``solve_ivp(RK45)``
(subprocess, the same CSV), with dynsym's energy drift, in wall and in CPU seconds (user +
system: on a shared machine the wall time of a short run varies most). The subprocesses
run with Python's default of caching bytecode (``PYTHONDONTWRITEBYTECODE`` removed from
their environment).
``csv_ms`` times writing that trajectory's CSV: dynsym's writer and ``numpy.savetxt``.

The issue's targets are printed next to the measured ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from eom_derivation import (DSL, constant_names, coordinate_names,  # noqa: E402
                            derive_sympy_kane, random_state)

PENDULUM_SIZES, PENDULUM_QUICK = (2, 4, 8, 12), (2, 4)
CHAIN_SIZES, CHAIN_QUICK = (2, 3, 4, 5), (2,)
TOLERANCE = 1e-8
HORIZONS = (10.0, 100.0)

LOOP = r"""
#include <time.h>
/* Seconds per call of dynsym_rhs, timed in a C loop of reps calls. */
double dynsym_loop(long reps, const double *y, const double *p)
{
    double dy[DYNSYM_N];
    volatile double sink = 0.0;
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long i = 0; i < reps; ++i) { dynsym_rhs(0.0, y, p, dy); sink += dy[DYNSYM_N - 1]; }
    clock_gettime(CLOCK_MONOTONIC, &b);
    (void)sink;
    return ((b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec)) / reps;
}
"""


LOOP_DECLARATION = "double dynsym_loop(long, const double *, const double *);"
LEVELS = ("-O0", "-O1", "-O2", "-O3")


def optimisation_levels(source: str, y, p) -> dict:
    """For each optimisation level of the generated unit: the seconds to compile
    ``source`` (a right-hand side and ``LOOP``; best of 2, each in an empty cache) and
    the microseconds per call of its right-hand side in the C loop (best of 3)."""
    from dynsym.numeric import compiled
    from dynsym.numeric.codegen import DECLARATIONS

    flags, levels = compiled.COMPILE_ARGS, {}
    try:
        for level in LEVELS:
            compiled.COMPILE_ARGS = (level,) + tuple(f for f in flags if not f.startswith("-O"))
            seconds = []
            with tempfile.TemporaryDirectory() as cache:
                for i in range(2):
                    os.environ["DYNSYM_CACHE"] = os.path.join(cache, str(i))
                    start = time.perf_counter()
                    module, _ = compiled.build(source, DECLARATIONS + LOOP_DECLARATION)
                    seconds.append(time.perf_counter() - start)
            ffi = module.ffi
            us = min(1e6 * module.lib.dynsym_loop(200_000, ffi.from_buffer("double[]", y),
                                                  ffi.from_buffer("double[]", p))
                     for _ in range(3))
            levels[level] = {"compile_s": min(seconds), "loop_us": us}
    finally:
        compiled.COMPILE_ARGS = flags
    return levels


def start_state(problem: str, n: int) -> dict:
    names = coordinate_names(problem, n)
    if problem == "pendulum":
        angles = [0.1] * n
    else:
        angles = [(0.2, -0.1, 0.15)[i % 3] for i in range(len(names))]
    state = dict(zip(names, angles))
    state.update({name + "'": 0.0 for name in names})
    return state


def numba_rhs(system):
    """``(f, seconds to compile)``: the same CSE'd equations as Python source (state and
    parameters read from ``y[i]``, ``p[j]``), compiled by ``numba.njit``; ``None`` when
    numba is not installed. (A measurement only: numba is not a dynsym back end.)"""
    try:
        import numba
    except ImportError:
        return None, None
    import math

    import sympy as sp

    n, k = system.n_coordinates, system.mass_matrix.rows
    exprs = list(system.rates) + list(system.mass_matrix) + list(system.forcing)
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    lines = ["def rhs(t, y, p):"]
    lines += [f"    {s} = y[{i}]" for i, s in enumerate(system.state)]
    lines += [f"    {s} = p[{i}]" for i, s in enumerate(system.parameters)]
    lines += [f"    {a} = {sp.pycode(b)}" for a, b in replacements]
    lines += [f"    dy = np.empty({2 * n})", f"    M = np.empty(({k}, {k}))", f"    F = np.empty({k})"]
    targets = ([f"dy[{i}]" for i in range(n)] + [f"M[{i // k}, {i % k}]" for i in range(k * k)]
               + [f"F[{i}]" for i in range(k)])
    lines += [f"    {target} = {sp.pycode(e)}" for target, e in zip(targets, reduced)]
    lines += [f"    dy[{n}:] = np.linalg.solve(M, F)[:{n}]", "    return dy"]
    namespace = {"math": math, "np": np}
    exec(compile("\n".join(lines), "<numba rhs>", "exec"), namespace)     # our own code
    f = numba.njit(cache=False)(namespace["rhs"])
    start = time.perf_counter()
    f(0.0, np.zeros(2 * n), np.ones(len(system.parameters)))
    return f, time.perf_counter() - start


def per_call(f, *args, calls: int = 2000, repeats: int = 5) -> float:
    """Best microseconds per call."""
    best = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            f(*args)
        best = min(best, (time.perf_counter() - start) / calls)
    return best * 1e6


def sympy_rhs(problem: str, n: int):
    """``(f(t, y, p), constant names, seconds to derive, seconds to lambdify)``."""
    import sympy as sp
    from sympy.physics import mechanics as me

    start = time.perf_counter()
    mass, forcing, _, _ = derive_sympy_kane(problem, n)
    derived = time.perf_counter()
    names = coordinate_names(problem, n)
    q = me.dynamicsymbols(names)
    u = me.dynamicsymbols(["u_" + name for name in names])
    constants = [sp.Symbol(c) for c in constant_names(problem, n)]
    parts = sp.lambdify((q, u, constants), (mass, forcing), modules="numpy")
    lambdified = time.perf_counter()
    count = len(names)

    def f(t, y, p):
        m, rhs = parts(y[:count], y[count:], p)
        return np.concatenate([y[count:], np.linalg.solve(m, rhs).ravel()])

    return f, constant_names(problem, n), derived - start, lambdified - derived


def pydy_rhs(problem: str, n: int):
    """``(f(t, y, p), seconds to generate)``: PyDy's Cython right-hand side of sympy's
    Kane equations (constants in the order of ``constant_names``); ``(None, None)`` when
    pydy (or Cython) is not installed. (A measurement only: pydy is not a dynsym
    dependency.)"""
    from importlib.util import find_spec

    if find_spec("pydy") is None or find_spec("Cython") is None:
        return None, None
    from pydy.codegen.ode_function_generators import generate_ode_function
    import sympy as sp
    from sympy.physics import mechanics as me

    mass, forcing, _, _ = derive_sympy_kane(problem, n)
    names = coordinate_names(problem, n)
    q = me.dynamicsymbols(names)
    u = me.dynamicsymbols(["u_" + name for name in names])
    start = time.perf_counter()
    f = generate_ode_function(forcing, q, u, [sp.Symbol(c) for c in constant_names(problem, n)],
                              mass_matrix=mass, coordinate_derivatives=sp.Matrix(u),
                              generator="cython", constants_arg_type="array")
    seconds = time.perf_counter() - start

    def rhs(t, y, p):
        return f(y, t, p)

    return rhs, seconds


def run_scipy(f, y0, p, horizon, method="RK45", tol=TOLERANCE):
    from scipy.integrate import solve_ivp

    start = time.perf_counter()
    sol = solve_ivp(f, (0.0, horizon), y0, method=method, args=(p,), rtol=tol, atol=tol)
    return time.perf_counter() - start, sol.y[:, -1], sol.nfev


def energy_drift(rhs, times, states, p) -> float:
    """``|E(T) - E(0)|`` relative to ``max(|E(0)|, T(0), T(T))``."""
    outputs = rhs.functions.outputs(times, states, p)
    energy = outputs[:, rhs.output_names.index("energy")]
    kinetic = outputs[:, rhs.output_names.index("kinetic_energy")]
    scale = max(abs(energy[0]), float(np.max(np.abs(kinetic))))
    return float(abs(energy[-1] - energy[0]) / scale)


def bench_case(problem: str, n: int, args) -> dict:
    import dynsym
    from dynsym.eom import derive_eom
    from dynsym.numeric import compiled, make_rhs, prepared
    from dynsym.numeric.codegen import DECLARATIONS, rhs_source
    from dynsym.numeric.integration import Settings, integrate
    from dynsym.numeric.system import DEFAULT_OUTPUTS

    record = {"problem": problem, "n": n}
    text = DSL[problem](n)
    start = time.perf_counter()
    model = dynsym.parse(text)
    eom = derive_eom(model, "kane")
    eom.mass_matrix, eom.forcing
    record["derive_s"] = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as cache:
        def cold(outputs, repeats: int):
            """The last RHS and the best seconds of ``repeats`` builds, each in an empty
            cache."""
            seconds = []
            for _ in range(repeats):
                os.environ["DYNSYM_CACHE"] = tempfile.mkdtemp(dir=cache)
                start = time.perf_counter()
                f = make_rhs(model, eom=eom, backend="c", outputs=outputs)
                seconds.append(time.perf_counter() - start)
            return f, min(seconds)

        _, record["cold_s"] = cold((), args.cold_repeats)
        f_c, record["cold_outputs_s"] = cold(DEFAULT_OUTPUTS, 1)
        start = time.perf_counter()
        f_c = make_rhs(model, eom=eom, backend="c", outputs=DEFAULT_OUTPUTS)
        record["compile_cached_s"] = time.perf_counter() - start
        options = {"outputs": list(DEFAULT_OUTPUTS)}
        prepared.store(prepared.cache_key(text.encode(), options), prepared.Prepared.of(f_c, model))
        start = time.perf_counter()
        entry = prepared.lookup(prepared.cache_key(text.encode(), options))
        record["warm_s"] = time.perf_counter() - start
        record["warm_hit"] = entry is not None and f_c.functions.cache_hit
        loop_source = rhs_source(f_c.system) + LOOP
        loop, _ = compiled.build(loop_source, DECLARATIONS + LOOP_DECLARATION)
    f_l = make_rhs(model, eom=eom, backend="lambdify")            # (the RHS alone)
    values = random_state(problem, n, args.seed)
    state = start_state(problem, n)
    p = f_c.parameter_vector({k: values[k] for k in f_c.parameter_names})
    y0 = np.array([state[name] for name in f_c.state_names])
    f_s, sympy_constants, record["sympy_derive_s"], record["sympy_lambdify_s"] = \
        sympy_rhs(problem, n)
    p_s = np.array([values[c] for c in sympy_constants])
    y_probe = y0 + 0.01
    check = np.max(np.abs(f_c(0.0, y_probe, p) - f_s(0.0, y_probe, p_s)))
    record["rhs_agreement"] = float(check)
    record["rhs_us"] = {"c": per_call(f_c, 0.0, y_probe, p),
                        "lambdify": per_call(f_l, 0.0, y_probe, p, calls=200),
                        "sympy": per_call(f_s, 0.0, y_probe, p_s, calls=100, repeats=3)}
    f_p, record["pydy_generate_s"] = pydy_rhs(problem, n)
    if f_p is not None:
        record["pydy_agreement"] = float(np.max(np.abs(f_c(0.0, y_probe, p)
                                                       - f_p(0.0, y_probe, p_s))))
        record["rhs_us"]["pydy"] = per_call(f_p, 0.0, y_probe, p_s)
    f_n, record["numba_compile_s"] = numba_rhs(f_c.system)
    if f_n is not None:
        assert np.allclose(f_n(0.0, y_probe, p), f_c(0.0, y_probe, p), rtol=1e-10, atol=1e-12)
        record["rhs_us"]["numba"] = per_call(f_n, 0.0, y_probe, p)
    ffi = loop.ffi
    record["rhs_us"]["C loop"] = 1e6 * loop.lib.dynsym_loop(
        200_000, ffi.from_buffer("double[]", y_probe), ffi.from_buffer("double[]", p))
    if (problem, n) == ("pendulum", 8):
        record["optimisation"] = optimisation_levels(loop_source, y_probe, p)
    record["runs"] = {}
    settings = Settings(rtol=TOLERANCE, atol=TOLERANCE)
    for horizon in HORIZONS:
        ref_time, reference, _ = run_scipy(f_c, y0, p, horizon, "DOP853", 1e-12)
        runs = {}
        start = time.perf_counter()
        sol = integrate(f_c, y0, p, [0.0, horizon], "dopri5", settings)
        runs["c+dopri5"] = {"s": time.perf_counter() - start, "nfev": sol.nfev,
                            "err": float(np.max(np.abs(sol.y[-1] - reference))),
                            "drift": energy_drift(f_c, sol.t, sol.y, p)}
        seconds, final, nfev = run_scipy(f_c, y0, p, horizon)
        runs["c+RK45"] = {"s": seconds, "nfev": nfev,
                          "err": float(np.max(np.abs(final - reference)))}
        runs["c+dopri5"]["vs RK45"] = float(np.max(np.abs(sol.y[-1] - final)))
        for name, f, us in (("sympy+RK45", f_s, record["rhs_us"]["sympy"]),
                            ("pydy+RK45", f_p, record["rhs_us"].get("pydy"))):
            if f is None:
                continue
            estimate = us * 1e-6 * sol.nfev
            if estimate > args.budget:
                runs[name] = {"s": estimate, "estimated": True, "nfev": sol.nfev}
            else:
                seconds, final, nfev = run_scipy(f, y0, p_s, horizon)
                runs[name] = {"s": seconds, "nfev": nfev,
                              "err": float(np.max(np.abs(final - reference)))}
        record["runs"][str(horizon)] = runs
    return record


# ---- end to end --------------------------------------------------------------------------
BASELINE = r"""
import sys, numpy as np
sys.path.insert(0, {bench!r})
from simulation import sympy_rhs, start_state
from eom_derivation import random_state, coordinate_names
from scipy.integrate import solve_ivp
f, constants, _, _ = sympy_rhs("pendulum", 4)
values = random_state("pendulum", 4, {seed})
state = start_state("pendulum", 4)
names = coordinate_names("pendulum", 4)
y0 = [state[n] for n in names] + [state[n + "'"] for n in names]
times = np.linspace(0, 100, 1001)
sol = solve_ivp(f, (0, 100), y0, t_eval=times, args=(np.array([values[c] for c in constants]),),
                rtol=1e-8, atol=1e-8)
header = ",".join(["t"] + names + [n + "'" for n in names])
np.savetxt({csv!r}, np.column_stack([sol.t, sol.y.T]), delimiter=",", header=header,
           comments="", fmt="%.17g")
"""


def _children_cpu() -> float:
    import resource

    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _best(argv, env, repeats: int, fresh=None) -> tuple:
    """``(best wall seconds, best CPU seconds, the last run's standard output)`` of
    ``repeats`` runs (CPU: user + system of the process and its children, less sensitive
    than wall time to other work on the machine); ``fresh(i)`` prepares run ``i``."""
    wall, cpu, out = np.inf, np.inf, ""
    for i in range(repeats):
        if fresh:
            fresh(i)
        used, start = _children_cpu(), time.perf_counter()
        done = subprocess.run(argv, env=env, check=True, capture_output=True, text=True)
        wall, out = min(wall, time.perf_counter() - start), done.stdout
        cpu = min(cpu, _children_cpu() - used)
    return wall, cpu, out


def csv_ms(path: Path) -> dict:
    """Milliseconds (best of 5) to write the trajectory in ``path`` again: dynsym's CSV
    writer and ``numpy.savetxt`` (the same format)."""
    from dynsym.numeric.motion import write_csv

    names = path.read_text().splitlines()[0].split(",")[1:]
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    t, y = data[:, 0].tolist(), data[:, 1:].tolist()
    out = path.with_name("again.csv")

    def savetxt():
        np.savetxt(out, data, delimiter=",", fmt="%.17g", header=",".join(["t"] + names),
                   comments="")

    return {name: 1e3 * min(_seconds_of(f) for _ in range(5))
            for name, f in (("dynsym", lambda: write_csv(out, names, t, y)),
                            ("numpy.savetxt", savetxt))}


def _seconds_of(f) -> float:
    start = time.perf_counter()
    f()
    return time.perf_counter() - start


def end_to_end(args) -> dict:
    from eom_derivation import pendulum_dsl

    work = Path(tempfile.mkdtemp())
    values = random_state("pendulum", 4, args.seed)
    state = start_state("pendulum", 4)
    model = work / "pendulum4.dyn"
    model.write_text(pendulum_dsl(4), encoding="utf-8")
    argv = [sys.executable, "-m", "dynsym", "simulate", str(model), "--t-end", "100",
            "--out", str(work / "dynsym.csv")]
    argv += [x for c in constant_names("pendulum", 4) for x in ("--set", f"{c}={values[c]}")]
    argv += [x for name, v in state.items() for x in ("--init", f"{name}={v}")]
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    subprocess.run([sys.executable, "-c", "import dynsym.cli"], env=env, check=True)  # bytecode
    env["DYNSYM_CACHE"] = str(work / "cache")
    cold_s, cold_cpu, _ = _best(argv, env, args.cold_repeats,
                                lambda i: env.update(DYNSYM_CACHE=str(work / f"cache{i}")))
    warm_s, warm_cpu, out = _best(argv, env, 5)
    drift = next(line.split(":")[1].split()[0] for line in out.splitlines()
                 if line.startswith("energy drift"))
    script = work / "baseline.py"
    script.write_text(BASELINE.format(bench=str(Path(__file__).resolve().parent),
                                      seed=args.seed, csv=str(work / "sympy.csv")))
    sympy_s, sympy_cpu, _ = _best([sys.executable, str(script)], env, 1)
    ours = np.loadtxt(work / "dynsym.csv", delimiter=",", skiprows=1)
    theirs = np.loadtxt(work / "sympy.csv", delimiter=",", skiprows=1)
    return {"dynsym_s": warm_s, "dynsym_cold_s": cold_s, "sympy_s": sympy_s,
            "cpu_s": {"dynsym": warm_cpu, "dynsym_cold": cold_cpu, "sympy": sympy_cpu},
            "energy_drift": float(drift), "csv_difference": float(np.max(np.abs(ours - theirs))),
            "csv_ms": csv_ms(work / "dynsym.csv")}


# ---- report ------------------------------------------------------------------------------
def _seconds(run: dict) -> str:
    return ("~" if run.get("estimated") else "") + f"{run['s']:.4g}"


def _run_cell(runs: dict, name: str, width: int) -> str:
    return f"{_seconds(runs[name]) if name in runs else '-':>{width}}"


def format_table(report: dict) -> str:
    head = (f"{'system':<11} {'derive':>7} {'cold':>6} {'warm':>6} | {'RHS us/call: c':>14} "
            f"{'lambdify':>9} {'sympy':>9} {'C loop':>7} {'numba':>6} {'pydy':>6} |")
    for horizon in HORIZONS:
        head += (f" T={horizon:g}s: {'c+dopri5':>9} {'c+RK45':>8} {'sympy+RK45':>10}"
                 f" {'pydy+RK45':>9} {'evals':>7} {'err':>8} {'drift':>8} {'vs RK45':>8} |")
    lines = [head, "-" * len(head)]
    nan = float("nan")
    for r in report["cases"]:
        us = r["rhs_us"]
        line = (f"{r['problem'] + ' ' + str(r['n']):<11} {r['derive_s']:7.3f} {r['cold_s']:6.3f} "
                f"{r['warm_s']:6.4f} | {us['c']:14.2f} {us['lambdify']:9.1f} {us['sympy']:9.1f} "
                f"{us['C loop']:7.3f} {us.get('numba', nan):6.2f} {us.get('pydy', nan):6.2f} |")
        for horizon in HORIZONS:
            runs = r["runs"][str(horizon)]
            line += (f" {'':>8} {_run_cell(runs, 'c+dopri5', 9)} {_run_cell(runs, 'c+RK45', 8)} "
                     f"{_run_cell(runs, 'sympy+RK45', 10)} {_run_cell(runs, 'pydy+RK45', 9)} "
                     f"{runs['c+dopri5']['nfev']:>7} {runs['c+dopri5']['err']:8.1e} "
                     f"{runs['c+dopri5']['drift']:8.1e} {runs['c+dopri5']['vs RK45']:8.1e} |")
        lines.append(line)
    e2e = report.get("end_to_end")
    if e2e:
        lines += ["", f"{'end to end: pendulum 4, T = 100 s, CSV':<40} {'seconds':>8} "
                      f"{'vs sympy':>9} {'CPU s':>7} {'vs sympy':>9}"]
        cpu = e2e["cpu_s"]
        for label, key, used in (("dynsym simulate, warm (prepared cache)", "dynsym_s", "dynsym"),
                                 ("dynsym simulate, cold (empty cache)", "dynsym_cold_s",
                                  "dynsym_cold"),
                                 ("sympy.physics.mechanics + RK45 script", "sympy_s", "sympy")):
            lines.append(f"{label:<40} {e2e[key]:8.3f} {e2e['sympy_s'] / e2e[key]:8.1f}x "
                         f"{cpu[used]:7.3f} {cpu['sympy'] / cpu[used]:8.1f}x")
        lines.append("CSV of 1001 rows: " + ", ".join(f"{k} {v:.2f} ms"
                                                     for k, v in e2e["csv_ms"].items()))
    return "\n".join(lines)


def format_targets(report: dict) -> str:
    cases = {(r["problem"], r["n"]): r for r in report["cases"]}
    lines = ["targets (issue 5) and measured:"]
    if ("pendulum", 8) in cases:
        r = cases[("pendulum", 8)]
        us = r["rhs_us"]
        lines.append(f"  RHS at n = 8: >= 100x fewer us than lambdify: sympy lambdify "
                     f"{us['sympy'] / us['c']:.0f}x, dynsym lambdify+CSE "
                     f"{us['lambdify'] / us['c']:.0f}x")
        lines.append(f"  generated C in a C loop at n = 8 < 1 us: {us['C loop']:.3f} us")
        for other, compile_key in (("numba", "numba_compile_s"), ("pydy", "pydy_generate_s")):
            if other in us:
                lines.append(f"  back end by measurement at n = 8: C through cffi {us['c']:.2f} "
                             f"us per call, {other} {us[other]:.2f} us ({other} compile "
                             f"{r[compile_key]:.2f} s, C cold {r['cold_s']:.2f} s)")
        if "optimisation" in r:
            lines.append("  optimisation of the generated C at n = 8 (compile s, C loop us): "
                         + ", ".join(f"{level} {v['compile_s']:.2f} s {v['loop_us']:.3f} us"
                                     for level, v in r["optimisation"].items()))
        lines.append(f"  compiled RHS at n = 8 < 1 s cold, ~0 warm: {r['cold_s']:.3f} s cold, "
                     f"{r['warm_s']:.4f} s warm from the prepared cache (cache hit: "
                     f"{r['warm_hit']}; {r['compile_cached_s']:.3f} s with only the module "
                     f"cached; cold with the outputs {r['cold_outputs_s']:.3f} s)")
    if ("pendulum", 4) in cases:
        runs = cases[("pendulum", 4)]["runs"][str(HORIZONS[0])]
        lines.append(f"  integration, 4-link pendulum, 10 s: >= 100x faster than lambdify + "
                     f"RK45 at the same steps: "
                     f"{runs['sympy+RK45']['s'] / runs['c+dopri5']['s']:.0f}x "
                     f"(evals {runs['c+dopri5']['nfev']} vs {runs['sympy+RK45']['nfev']}, "
                     f"err {runs['c+dopri5']['err']:.1e} vs "
                     f"{runs['sympy+RK45'].get('err', float('nan')):.1e})")
    e2e = report.get("end_to_end")
    if e2e:
        lines.append(f"  dynsym simulate, 4-link pendulum, 100 s with CSV: >= 50x faster end "
                     f"to end: {e2e['sympy_s']:.2f} s / {e2e['dynsym_s']:.3f} s = "
                     f"{e2e['sympy_s'] / e2e['dynsym_s']:.1f}x warm (in CPU time "
                     f"{e2e['cpu_s']['sympy'] / e2e['cpu_s']['dynsym']:.1f}x) "
                     f"({e2e['sympy_s'] / e2e['dynsym_cold_s']:.1f}x cold, "
                     f"{e2e['dynsym_cold_s']:.2f} s); energy drift "
                     f"{e2e['energy_drift']:.2g} (< 1e-6); CSVs differ by "
                     f"{e2e['csv_difference']:.1e}")
    return "\n".join(lines)


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="small sizes only")
    parser.add_argument("--json", default="simulation.json", metavar="OUT",
                        help="write the results here (default simulation.json)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--budget", type=float, default=60.0, metavar="S",
                        help="estimate sympy and pydy runs expected to take longer "
                             "(default 60 s)")
    parser.add_argument("--cold-repeats", type=int, default=3, metavar="K",
                        help="cold timings: the best of K runs, each with an empty cache")
    parser.add_argument("--no-end-to-end", action="store_true")
    return parser.parse_args(argv)


def main(argv=None) -> int:
    args = parse_args(argv)
    report = {"meta": {"python": sys.version.split()[0], "machine": platform.machine(),
                       "processor": platform.processor(), "cpus": os.cpu_count(),
                       "rtol": TOLERANCE, "seed": args.seed}, "cases": []}
    sizes = {"pendulum": PENDULUM_QUICK if args.quick else PENDULUM_SIZES,
             "chain": CHAIN_QUICK if args.quick else CHAIN_SIZES}
    for problem, ns in sizes.items():
        for n in ns:
            print(f"  {problem} n={n} ...", file=sys.stderr, flush=True)
            report["cases"].append(bench_case(problem, n, args))
    if not args.no_end_to_end:
        print("  end to end ...", file=sys.stderr, flush=True)
        report["end_to_end"] = end_to_end(args)
    print(format_table(report))
    print(format_targets(report))
    Path(args.json).write_text(json.dumps(report, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
