"""Command benchmark: the commands people run, as whole processes, against their peers.

Run as ``python benchmarks/commands.py [--quick] [--repeat R] [--json out.json]`` from the
checkout (``PYTHONPATH`` set to it, as for ``eom_derivation.py``).

What is measured
----------------
Each row is one command on one model, run as a fresh process (``python -m dynsym ...``),
timed by CPU seconds (user + system of the child, ``resource.getrusage``) and wall
seconds, with Python's default of caching bytecode (``PYTHONDONTWRITEBYTECODE`` removed
from the children's environment, dynsym's modules compiled before the first row; the
dynsym measured is the one ``PYTHONPATH`` names, the children running in the temporary
directory); where there is a peer (the same result from a script using
sympy.physics.mechanics), the two are run interleaved, ``A B B A A B ...``, ``--repeat``
times each, and the medians are shown, with ``ratio`` = peer CPU / dynsym CPU.

``derive pendulum-n`` / ``derive chain-5`` / ``derive relchain-4``
    ``dynsym derive FILE --format json`` with the default flags on the n-link planar
    pendulum, the 5-body 3-D ball-joint chain (absolute angles) and the 4-body one in
    relative Euler angles with declared speeds of ``eom_derivation.py``; the peer builds the same model with sympy.physics.mechanics,
    forms ``KanesMethod``'s mass matrix and forcing and prints them.
``derive pendulum-20 newton`` / ``derive chain-5 newton``
    the same with ``eom newton``, against ``KanesMethod`` (sympy has no Newton-Euler
    method).
``derive chain-3 lagrange``
    the same with ``eom lagrange`` on the 3-body chain, against ``LagrangesMethod``. ``ops`` is
    ``count_ops`` of mass matrix + forcing of each output, read back from what the
    process printed (not timed).
``derive relchain-8 (no peer)``
    ``dynsym derive FILE --format json`` on the 8-body chain in relative Euler angles, alone:
    sympy.physics.mechanics takes about a minute for 4 bodies and does not finish 8 in the
    benchmark's time; the row shows that the simplification's work budget bounds dynsym's.
``derive problems``
    ``dynsym derive FILE`` (text, default flags) on every file under ``problems/``, one
    process each: ``cpu``/``wall`` are the totals over the files, and the slowest file is
    printed below the row (the issue's bound: none over 10 CPU seconds); no peer.
``latex`` / ``check``
    ``dynsym latex`` and ``dynsym check`` (the answers: the equations of motion as
    ``dynsym derive`` prints them) on the 8-link pendulum; no peer.
``simulate cold`` / ``simulate new`` / ``simulate warm``
    ``dynsym simulate`` of 100 s of the 4-link pendulum with ``--out CSV``, with an empty
    cache (cold: ``DYNSYM_CACHE`` a new directory per run), on a file never simulated in a
    cache that other models used (new: the pendulum with its gravity tilted by a
    different small angle each run, so that its code is new, while the compiled stepper
    and the cffi interface all models share are kept) and with the cache filled (warm);
    the peer is a script: KanesMethod, ``lambdify``, ``solve_ivp`` (RK45, the same
    tolerances), ``savetxt``.

``--quick`` leaves out the 20- and 32-link pendulums and the chains and runs each pair
once; ``--only derive|latex|simulate`` runs those rows. ``python benchmarks/commands.py --peer KIND ARGS`` runs one peer script (what the
benchmark times).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from eom_derivation import DSL, constant_names, sympy_system  # noqa: E402

T_END = 100.0
PROBLEMS = Path(__file__).resolve().parent.parent / "problems"
RTOL, ATOL = 1e-6, 1e-8


# ---- the peers (sympy.physics.mechanics scripts) ---------------------------------------
def _kane(problem: str, n: int):
    from sympy.physics import mechanics as me

    N, q, u, masses, loads = sympy_system(problem, n)
    kd = [qi.diff(me.dynamicsymbols._t) - ui for qi, ui in zip(q, u)]
    km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    km.kanes_equations(masses, loads)
    return q, u, km


def peer_derive(problem: str, n: int, method: str = "kane") -> None:
    """Print KanesMethod's (or LagrangesMethod's) mass matrix and forcing (as JSON lists of
    strings)."""
    if method in ("kane", "newton"):         # sympy has no Newton-Euler method: Kane's
        _, _, found = _kane(problem, n)
    else:
        from sympy.physics import mechanics as me

        N, q, _, masses, loads = sympy_system(problem, n)
        found = me.LagrangesMethod(me.Lagrangian(N, *masses), q, forcelist=loads, frame=N)
        found.form_lagranges_equations()
    print(json.dumps({"mass_matrix": [[str(e) for e in row] for row in found.mass_matrix.tolist()],
                      "forcing": [str(e) for e in found.forcing]}))


def peer_simulate(n: int, out: str) -> None:
    """100 s of the n-link pendulum: KanesMethod, lambdify, solve_ivp, savetxt."""
    import numpy as np
    import sympy as sp
    from scipy.integrate import solve_ivp

    q, u, km = _kane("pendulum", n)
    constants = [sp.Symbol(c) for c in constant_names("pendulum", n)]
    values = [_value(c.name) for c in constants]
    mass = sp.lambdify([q, u, constants], km.mass_matrix)
    forcing = sp.lambdify([q, u, constants], km.forcing)

    def rhs(_, y):
        qs, us = y[:n], y[n:]
        return np.concatenate([us, np.linalg.solve(mass(qs, us, values),
                                                   np.ravel(forcing(qs, us, values)))])

    samples = np.linspace(0, T_END, 1001)
    sol = solve_ivp(rhs, (0, T_END), _initial(n), t_eval=samples, rtol=RTOL, atol=ATOL)
    np.savetxt(out, np.column_stack([sol.t, sol.y.T]), delimiter=",")


def _value(name: str) -> float:
    return 9.81 if name == "g" else 1.0


def _initial(n: int) -> list[float]:
    return [0.5] + [0.0] * (2 * n - 1)


# ---- measuring -----------------------------------------------------------------------------
#: The children's environment: Python's default of caching bytecode, as an installed
#: dynsym has it (``PYTHONDONTWRITEBYTECODE`` would make every run compile dynsym's
#: modules again).
_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
#: ... and their working directory: ``python -m`` and ``-c`` put it first on ``sys.path``,
#: ahead of ``PYTHONPATH``, so that run from a checkout they would time the checkout.
_CWD = tempfile.gettempdir()


def run(argv: list[str], env: dict | None = None, check: bool = True,
        timeout: float | None = None) -> tuple[float, float, str]:
    """``(cpu, wall, stdout)`` of one child process (``check``: that it succeeded; a
    problem file may rightly exit 2, as the bicycle, which asks nothing to derive; past
    ``timeout`` wall seconds the child is killed and ``subprocess.TimeoutExpired``
    raised)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, env={**_ENV, **(env or {})},
                          cwd=_CWD, timeout=timeout)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if check and done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed:\n{done.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, wall, done.stdout


def interleaved(a, b, repeat: int) -> tuple[list, list]:
    """Run ``a()`` and ``b()`` as A B B A A B ... (``repeat`` each); their results."""
    results_a, results_b = [], []
    for i in range(repeat):
        order = (a, b) if i % 2 == 0 else (b, a)
        for f in order:
            (results_a if f is a else results_b).append(f())
    return results_a, results_b


def ops(output: str) -> int:
    """``count_ops`` of mass matrix + forcing in a printed JSON (dynsym's or the peer's)."""
    import sympy as sp

    data = json.loads(output)
    data = data.get("eom", data)
    entries = [e for row in data["mass_matrix"] for e in row] + list(data["forcing"])
    return sum(sp.count_ops(sp.sympify(e)) for e in entries)


# ---- the rows --------------------------------------------------------------------------------
class Bench:
    def __init__(self, workdir: Path, repeat: int):
        self.dir, self.repeat = workdir, repeat
        self.python = sys.executable
        self.rows = []

    def model(self, problem: str, n: int, method: str = "kane") -> Path:
        path = self.dir / f"{problem}{n}{method}.dyn"
        if not path.exists():
            path.write_text(DSL[problem](n) + f"eom {method}\n", encoding="utf-8")
        return path

    def tilted(self, path: Path) -> Path:
        """A copy of the model ``path`` with gravity tilted by a new small angle (new code)."""
        self.tilts = getattr(self, "tilts", 0) + 1
        text = path.read_text(encoding="utf-8")
        if "gravity -g*N.y" not in text:
            raise ValueError(f"{path}: no 'gravity -g*N.y' to tilt")
        text = text.replace("gravity -g*N.y", f"gravity -g*N.y + g*N.x/{1000003 + self.tilts}")
        tilted = self.dir / f"tilted{self.tilts}.dyn"
        tilted.write_text(text, encoding="utf-8")
        return tilted

    def dynsym(self, *args) -> list[str]:
        return [self.python, "-m", "dynsym", *map(str, args)]

    def peer(self, *args) -> list[str]:
        return [self.python, __file__, "--peer", *map(str, args)]

    def row(self, name: str, mine, theirs=None, counted: bool = False) -> None:
        if theirs is None:
            measured, other = [mine() for _ in range(self.repeat)], []
        else:
            measured, other = interleaved(mine, theirs, self.repeat)
        row = {"command": name, "cpu": _median(measured, 0), "wall": _median(measured, 1)}
        if other:
            row.update(peer_cpu=_median(other, 0), peer_wall=_median(other, 1))
            row["ratio"] = row["peer_cpu"] / row["cpu"]
        if counted:
            row["ops"], row["peer_ops"] = ops(measured[0][2]), ops(other[0][2])
        self.rows.append(row)
        print(_line(row), flush=True)

    def derive(self, problem: str, n: int, method: str = "kane") -> None:
        path = self.model(problem, n, method)
        self.row(f"derive {problem}-{n}" + ("" if method == "kane" else f" {method}"),
                 lambda: run(self.dynsym("derive", path, "--format", "json")),
                 lambda: run(self.peer("derive", problem, n, method)), counted=True)

    def derive_alone(self, problem: str, n: int) -> None:
        """``derive`` of a model the peer does not finish in the benchmark's time."""
        path = self.model(problem, n)
        self.row(f"derive {problem}-{n} (no peer)",
                 lambda: run(self.dynsym("derive", path, "--format", "json")))

    def problems(self) -> None:
        files = sorted(PROBLEMS.rglob("*.dyn"))
        slowest = []

        def everyone():
            runs = [(run(self.dynsym("derive", f), check=False), f) for f in files]
            slowest.append(max((r[0], f.relative_to(PROBLEMS.parent)) for r, f in runs))
            return (sum(r[0] for r, _ in runs), sum(r[1] for r, _ in runs), "")
        self.row(f"derive problems ({len(files)})", everyone)
        cpu, name = max(slowest)
        print(f"  slowest: {name}, {cpu:.2f} cpu s", flush=True)

    def latex_and_check(self, n: int) -> None:
        path = self.model("pendulum", n)
        self.row(f"latex pendulum-{n}",
                 lambda: run(self.dynsym("latex", path, "-o", self.dir / "out.tex")))
        answers = self.dir / f"answers{n}.toml"
        _, _, printed = run(self.dynsym("derive", path))
        lines = [line.split(": ", 1) for line in printed.splitlines() if "eom_" in line]
        answers.write_text("[answers]\n" + "".join(
            f'{label.split()[0].strip()} = "{equation.strip()}"\n' for label, equation in lines),
            encoding="utf-8")
        self.row(f"check pendulum-{n}",
                 lambda: run(self.dynsym("check", path, "--answers", answers)))

    def simulate(self, n: int) -> None:
        path = self.model("pendulum", n)
        sets = [f"--set={c}={_value(c)}" for c in constant_names("pendulum", n)]
        names = [f"q{i}" for i in range(1, n + 1)]
        inits = [f"--init={q}={v}" for q, v in zip(names + [q + "'" for q in names], _initial(n))]
        args = ["simulate", path, "--t-end", T_END, "--out", self.dir / "dynsym.csv",
                "--rtol", RTOL, "--atol", ATOL, *sets, *inits]
        peer = lambda: run(self.peer("simulate", n, self.dir / "peer.csv"))  # noqa: E731
        self.row(f"simulate cold pendulum-{n}",
                 lambda: run(self.dynsym(*args), {"DYNSYM_CACHE": tempfile.mkdtemp(dir=self.dir)}),
                 peer)
        used = {"DYNSYM_CACHE": str(self.dir / "used-cache")}
        run(self.dynsym(*args), used)
        self.row(f"simulate new pendulum-{n}",
                 lambda: run(self.dynsym(*[self.tilted(path) if a == path else a
                                           for a in args]), used), peer)
        warm = {"DYNSYM_CACHE": str(self.dir / "warm-cache")}
        run(self.dynsym(*args), warm)
        self.row(f"simulate warm pendulum-{n}", lambda: run(self.dynsym(*args), warm), peer)


def _median(results, index: int) -> float:
    return statistics.median(r[index] for r in results)


HEADER = (f"{'command':<28} {'cpu s':>8} {'wall s':>8} {'peer cpu':>9} {'peer wall':>9} "
          f"{'ratio':>7} {'ops':>8} {'peer ops':>9}")


def _line(row: dict) -> str:
    def cell(key, width, fmt):
        return f"{row[key]:{width}{fmt}}" if key in row else " " * width
    return (f"{row['command']:<28} {cell('cpu', 8, '.2f')} {cell('wall', 8, '.2f')} "
            f"{cell('peer_cpu', 9, '.2f')} {cell('peer_wall', 9, '.2f')} "
            f"{cell('ratio', 7, '.1f')} {cell('ops', 8, 'd')} {cell('peer_ops', 9, 'd')}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeat", type=int, default=None, help="runs of each (default 3, "
                        "--quick 1)")
    parser.add_argument("--json", help="write the rows to this file")
    parser.add_argument("--only", choices=("derive", "latex", "simulate"),
                        help="only these rows (latex: latex and check)")
    parser.add_argument("--peer", nargs="+", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.peer:
        kind, *rest = args.peer
        if kind == "derive":
            peer_derive(rest[0], int(rest[1]), *rest[2:])
        else:
            peer_simulate(int(rest[0]), rest[1])
        return 0
    repeat = args.repeat or (1 if args.quick else 3)
    subprocess.run([sys.executable, "-c", "import compileall, os, dynsym; compileall."
                    "compile_dir(os.path.dirname(dynsym.__file__), quiet=1)"], env=_ENV,
                   check=True, cwd=_CWD)     # every module: the commands import them lazily
    with tempfile.TemporaryDirectory() as tmp:
        bench = Bench(Path(tmp), repeat)
        print(HEADER, flush=True)
        if args.only in (None, "derive"):
            for n in (4, 8) if args.quick else (4, 8, 20, 32):
                bench.derive("pendulum", n)
            if not args.quick:
                bench.derive("pendulum", 20, "newton")
                bench.derive("chain", 5)
                bench.derive("chain", 5, "newton")
                bench.derive("relchain", 4)
                bench.derive_alone("relchain", 8)
                bench.derive("chain", 3, "lagrange")
        if args.only in (None, "derive") and not args.quick:
            bench.problems()
        if args.only in (None, "latex"):
            bench.latex_and_check(8)
        if args.only in (None, "simulate"):
            bench.simulate(4)
    if args.json:
        Path(args.json).write_text(json.dumps(bench.rows, indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
