"""Closed-form problems benchmark: the time to derive each seed example answered by the
closed-form principles (direct integration, work-energy, impulse-momentum, impacts,
variable mass).

Run as ``python benchmarks/closedform_problems.py [--repeat N] [--json out.json]``.

Each problem file of ``problems/ch2``-``ch4`` that uses a closed-form query is parsed and
derived (``dynsym.derive(dynsym.load(path))``) ``--repeat`` times in a fresh model; the
table gives the best and the median wall time in seconds, and the number of results.
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import time
from pathlib import Path

import dynsym
from dynsym.queries.functions import FUNCTIONS

ROOT = Path(__file__).resolve().parents[1]
#: A problem that calls one of the closed-form functions, or has an impact, is benchmarked.
CLOSED_FORM = re.compile(r"(?<![\w.])(" + "|".join(
    name for name, f in FUNCTIONS.items() if f.group == "closed form") + r"|motion)\(|^impact ",
    re.M)


def problems() -> list[Path]:
    files = sorted(p for chapter in ("ch2", "ch3", "ch4")
                   for p in (ROOT / "problems" / chapter).glob("*.dyn"))
    return [p for p in files if CLOSED_FORM.search(p.read_text())]


def measure(path: Path, repeat: int) -> dict:
    times, count = [], 0
    for _ in range(repeat):
        start = time.perf_counter()
        results = dynsym.derive(dynsym.load(path))
        times.append(time.perf_counter() - start)
        count = len(results)
    return {"problem": path.stem, "best_s": min(times), "median_s": statistics.median(times),
            "results": count}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    rows = [measure(path, args.repeat) for path in problems()]
    print(f"{'problem':60s} {'best s':>8s} {'median s':>9s} {'results':>8s}")
    for row in rows:
        print(f"{row['problem']:60s} {row['best_s']:8.2f} {row['median_s']:9.2f} "
              f"{row['results']:8d}")
    print(f"{'total':60s} {sum(r['best_s'] for r in rows):8.2f}")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
