"""Units benchmark: what the dimension check costs when a file is read.

Run as ``python benchmarks/units.py [--repeat N]``.

Each problem file (every one gives units) is read (``dynsym.parse``: parse, build, check)
``--repeat`` times, and so is the same text with its units taken out (the ``units``
line and every ``[...]`` after a name or a number; the problems' numbers are in their
system's units, so the two models are the same). The table gives the best wall time of
each in milliseconds and the difference; pint's registry is loaded once before timing.
"""

from __future__ import annotations

import argparse
import re
import time
from pathlib import Path

import dynsym
from dynsym.units.registry import registry

ROOT = Path(__file__).resolve().parents[1]
UNIT = re.compile(r"(?<=[\w.)])\s*\[[A-Za-z0-9_*/^() .-]*\]")
SYSTEM = re.compile(r"^units \w+.*$", re.M)


def without_units(text: str) -> str:
    """``text`` with its ``units`` line and unit brackets taken out."""
    return UNIT.sub("", SYSTEM.sub("", text))


def best(text: str, name: str, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        dynsym.parse(text, name)
        times.append(time.perf_counter() - start)
    return min(times) * 1000


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    registry()
    print(f"{'problem':<58} {'units ms':>9} {'plain ms':>9} {'check ms':>9}")
    totals = [0.0, 0.0]
    for path in sorted((ROOT / "problems").rglob("*.dyn")):
        text = path.read_text()
        plain = without_units(text)
        assert not dynsym.parse(plain, path.name).uses_units, path
        timed = best(text, path.name, args.repeat), best(plain, path.name, args.repeat)
        totals = [a + b for a, b in zip(totals, timed)]
        print(f"{str(path.relative_to(ROOT / 'problems')):<58} {timed[0]:9.1f} {timed[1]:9.1f}"
              f" {timed[0] - timed[1]:9.1f}")
    print(f"{'total':<58} {totals[0]:9.1f} {totals[1]:9.1f} {totals[0] - totals[1]:9.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
