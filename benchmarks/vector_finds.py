"""Vector-query benchmark: the finds a user adds to a large model, as whole processes.

Run as ``python benchmarks/vector_finds.py [--sizes 8 20] [--repeat R] [--limit S]
[--finds ...]`` from the checkout (``PYTHONPATH`` set to it, as for ``commands.py``).

The model is the n-link planar pendulum of ``eom_derivation.py`` with values (``m_i = l_i
= 1``, ``g = 9.81``) and an instant ``down`` (every ``q_i = -pi/2``). Each row is
``dynsym derive FILE`` with one find (``{n}`` in a find is the model's size), timed by CPU
seconds of the child (user + system) as ``commands.py`` times them, the median of
``--repeat`` runs; ``find s`` is that minus the row without a find (the parse and the
kinematics every find starts from). A run over ``--limit`` wall seconds is stopped and
shown as ``>S``. The last row, at the first size, is ``derive --explain`` of the model with
``eom newton`` (the Newton-Euler steps printed).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from commands import run  # noqa: E402
from eom_derivation import constant_names, pendulum_dsl  # noqa: E402

FINDS = ("euler(P0) in N", "acc(P8, N) in N", "newton() in N", "speed(P{n}, N)",
         "angular_momentum(P0) in N", "kinetic_energy()", "moment(P0) in N",
         "eigenvalues(down)")


def valued_pendulum(n: int, find: str | None = None, eom: str | None = None) -> str:
    """The n-link pendulum's DSL text with values, the instant ``down``, an ``eom``
    statement and one find, if given."""
    lines = pendulum_dsl(n).splitlines()
    lines[0] = "constants " + ", ".join(f"{c} = {9.81 if c == 'g' else 1}"
                                        for c in constant_names("pendulum", n))
    lines.append("instant down: " + ", ".join(f"q{i} = -pi/2" for i in range(1, n + 1)))
    if eom:
        lines.append(f"eom {eom}")
    if find:
        lines.append("find " + find.format(n=n))
    return "\n".join(lines) + "\n"


def cpu(text: str, options: tuple, repeat: int, limit: float, workdir: Path) -> float | None:
    """Median CPU seconds of ``dynsym derive [options] FILE``; ``None`` past ``limit``."""
    path = workdir / "model.dyn"
    path.write_text(text)
    times = []
    for _ in range(repeat):
        try:
            times.append(run([sys.executable, "-m", "dynsym", "derive", *options, str(path)],
                             timeout=limit)[0])
        except subprocess.TimeoutExpired:
            return None
    return statistics.median(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", nargs="+", type=int, default=[8, 20])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--limit", type=float, default=300.0,
                        help="wall seconds after which a run is stopped")
    parser.add_argument("--finds", nargs="+", default=list(FINDS))
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        workdir = Path(tmp)

        def cell(seconds, base=None) -> str:
            if seconds is None:
                return f">{args.limit:.0f}"
            return f"{seconds - base:.1f}" if base is not None else f"{seconds:.2f}"
        print("| model | query | cpu s | find s |\n|---|---|---|---|")
        for n in args.sizes:
            base = cpu(valued_pendulum(n), (), args.repeat, args.limit, workdir)
            print(f"| pendulum-{n} | (derive, no find) | {cell(base)} | |", flush=True)
            for find in args.finds:
                found = cpu(valued_pendulum(n, find), (), args.repeat, args.limit, workdir)
                print(f"| pendulum-{n} | `{find.format(n=n)}` | {cell(found)} | "
                      f"{cell(found, base) if found is not None else ''} |", flush=True)
        n = args.sizes[0]
        found = cpu(valued_pendulum(n, eom="newton"), ("--explain",), args.repeat,
                    args.limit, workdir)
        print(f"| pendulum-{n} | `derive --explain`, `eom newton` | {cell(found)} | |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
