"""Start-up benchmark: where a fresh ``dynsym derive`` / ``dynsym simulate`` process spends
its imports, by package.

Run as ``python benchmarks/startup.py [--repeat R] [--json out.json]`` from the checkout
(``PYTHONPATH`` set to it, as for ``commands.py``).

What is measured
----------------
Each command of ``benchmarks/commands.py``'s ``derive pendulum-20`` and ``simulate cold
pendulum-4`` rows (the same files and arguments, a new cache per simulate) is run ``R``
times (default 7) as a fresh process with ``python -X importtime``; each module's own
import time (``self``, microseconds) is the smallest of the runs (the least disturbed by
other processes), and the table sums them by the package the module belongs to
(``sympy``, ``numpy``, ``symengine``, ``mpmath``, ``lark`` with ``regex`` and
``logging`` that it loads, ``cffi`` with ``pycparser``, ``dynsym``, ``site``: what the
interpreter's start-up imports, ``.pth`` files included, and ``other``: the rest of the
standard library). ``process`` is the median CPU seconds (user + system) of the same
commands run without ``-X importtime``; ``python -c pass`` is the floor. ``dataclasses``
counts the dataclasses dynsym creates on the way (their methods are compiled at import).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from commands import _CWD, _ENV, T_END, Bench, _initial, _value, run  # noqa: E402
from eom_derivation import constant_names  # noqa: E402

GROUPS = {"regex": "lark", "logging": "lark", "pycparser": "cffi", "_cffi_backend": "cffi"}
NAMED = ("sympy", "numpy", "symengine", "mpmath", "lark", "cffi", "dynsym", "site")


def _group(name: str, top: str) -> str:
    if top == "site":
        return "site"
    package = GROUPS.get(name.split(".")[0], name.split(".")[0])
    return package if package in NAMED else "other"


def import_times(argv: list[str], env: dict | None = None) -> dict:
    """``{module: (self us, group)}`` of one run of ``argv`` under ``-X importtime``."""
    import subprocess

    done = subprocess.run([argv[0], "-X", "importtime", *argv[1:]], capture_output=True,
                          text=True, env={**_ENV, **(env or {})}, cwd=_CWD)
    times, top = {}, ""
    # (a module's line follows those of the modules it imported: read from the end, the
    # first line at depth 0 is the top of those below it)
    for line in reversed(done.stderr.splitlines()):
        if not line.startswith("import time:") or "self [us]" in line:
            continue
        own, _, name = (part for part in line[len("import time:"):].split("|"))
        depth = (len(name) - len(name.lstrip()) - 1) // 2
        name = name.strip()
        top = name if depth == 0 else top
        times[name] = (int(own), _group(name, top))
    return times


def profile(argv: list[str], repeat: int, env=None) -> dict:
    """The row of ``argv``: milliseconds by group (least of ``repeat`` runs per module) and
    the median process CPU seconds."""
    best: dict = {}
    for _ in range(repeat):
        for name, (own, group) in import_times(argv, env() if env else None).items():
            best[name] = (min(own, best.get(name, (own,))[0]), group)
    row = {group: sum(v for v, g in best.values() if g == group) / 1000 for group in NAMED}
    row["other"] = sum(v for v, g in best.values() if g == "other") / 1000
    row["imports"] = sum(v for v, _ in best.values()) / 1000
    row["process"] = statistics.median(run(argv, env() if env else None)[0]
                                       for _ in range(repeat))
    return row


def dataclass_count(modules: str) -> int:
    """How many dataclasses dynsym creates importing ``modules``."""
    import subprocess

    code = ("import dataclasses, sys\nmade = []\nreal = dataclasses._process_class\n"
            "def counted(cls, *a, **k):\n    made.append(cls.__module__)\n"
            "    return real(cls, *a, **k)\n"
            "dataclasses._process_class = counted\n"
            f"import {modules}\n"
            "print(sum(m.startswith('dynsym') for m in made))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=_ENV, cwd=_CWD, check=True)
    return int(done.stdout)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--json", help="write the rows to this file")
    args = parser.parse_args(argv)
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        bench = Bench(Path(tmp), args.repeat)
        n = 4
        sets = [f"--set={c}={_value(c)}" for c in constant_names("pendulum", n)]
        names = [f"q{i}" for i in range(1, n + 1)]
        inits = [f"--init={q}={v}" for q, v in zip(names + [q + "'" for q in names],
                                                    _initial(n))]
        run(bench.dynsym("derive", bench.model("pendulum", 4)))         # bytecode compiled
        rows["python -c pass"] = {"process": statistics.median(
            run([sys.executable, "-c", "pass"])[0] for _ in range(args.repeat))}
        rows["derive pendulum-20"] = profile(
            bench.dynsym("derive", bench.model("pendulum", 20), "--format", "json"),
            args.repeat)
        rows["simulate cold pendulum-4"] = profile(
            bench.dynsym("simulate", bench.model("pendulum", n), "--t-end", T_END, "--out",
                         Path(tmp) / "out.csv", *sets, *inits), args.repeat,
            lambda: {"DYNSYM_CACHE": tempfile.mkdtemp(dir=tmp)})
    rows["derive pendulum-20"]["dataclasses"] = dataclass_count(
        "dynsym.cli, dynsym.build.source, dynsym.queries.derive, dynsym.output.formats")
    rows["simulate cold pendulum-4"]["dataclasses"] = dataclass_count(
        "dynsym.cli, dynsym.build.source, dynsym.numeric.rhs, dynsym.numeric.simulation")
    columns = ("process", "imports", *NAMED, "other", "dataclasses")
    print(f"{'command':<26}" + "".join(f"{c:>12}" for c in columns))
    print(f"{'':<26}{'cpu s':>12}" + "".join(f"{'ms':>12}" for c in columns[1:-1]))
    for name, row in rows.items():
        cells = []
        for c in columns:
            value = row.get(c)
            cells.append(" " * 12 if value is None else
                         f"{value:12.3f}" if c == "process" else
                         f"{value:12d}" if c == "dataclasses" else f"{value:12.1f}")
        print(f"{name:<26}" + "".join(cells))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
