"""dynsym <-> sympy.physics.mechanics: what the translations cost, and that they agree.

Run as ``python benchmarks/interop.py [FILE.dyn ...]`` (default: a few problem files).

For each model the table gives wall times in seconds (``time.perf_counter``, one run, in
this process, in this order, so later stages may reuse sympy's cache): ``to_sympy``
(building the System), ``form_eoms`` (sympy's Kane equations of it), ``from_sympy`` (the
System back to a dynsym model), ``dynsym kane`` (dynsym's Kane equations of the original
model, not simplified) and ``round trip kane`` (of the model that came back). ``max rel
diff`` is the largest relative difference of the accelerations, sympy's and the round
trip's against dynsym's, at one random signed state that satisfies the constraints (the
state and the evaluation are those of ``tests/interop/states.py``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import dynsym  # noqa: E402
from dynsym.eom import derive_eom  # noqa: E402
from dynsym.interop import from_sympy, to_sympy  # noqa: E402
from tests.interop.states import (dynsym_accelerations, state,  # noqa: E402
                                  sympy_accelerations)

#: (The benchmark bicycle is left out: sympy's form_eoms of it had not finished after
#: 4 minutes.)
FILES = ["rolling_disc.dyn", "ch5/eq5_50_symmetric_body_in_euler_angles.dyn",
         "ch4/ex4_08_elastic_mechanism_on_rotating_platform.dyn",
         "ch3/ex3_07_hammer_stamping_mechanism.dyn"]


def _timed(function):
    start = time.perf_counter()
    value = function()
    return value, time.perf_counter() - start


def measure(path: Path) -> dict:
    model = dynsym.load(path)
    system, to_time = _timed(lambda: to_sympy(model))
    _, eoms_time = _timed(system.form_eoms)
    back, from_time = _timed(lambda: from_sympy(system))
    _, kane_time = _timed(lambda: derive_eom(model, "kane").mass_matrix)
    _, back_time = _timed(lambda: derive_eom(back, "kane").mass_matrix)
    values = state(model, 1)
    reference = dynsym_accelerations(model, values)
    others = [sympy_accelerations(system, values), dynsym_accelerations(back, values)]
    scale = max(abs(v) for v in reference.values()) or 1.0
    diff = max(abs(other[k] - reference[k]) for other in others for k in reference) / scale
    return {"model": str(path.relative_to(ROOT / "problems")), "to_sympy": to_time,
            "form_eoms": eoms_time, "from_sympy": from_time, "dynsym kane": kane_time,
            "round trip kane": back_time, "max rel diff": diff}


def table(rows: list[dict]) -> str:
    columns = list(rows[0])
    width = max(len(r["model"]) for r in rows)
    lines = ["  ".join([columns[0].ljust(width)] + [c.rjust(15) for c in columns[1:]])]
    for row in rows:
        cells = [f"{row[c]:15.3f}" if c != "max rel diff" else f"{row[c]:15.1e}"
                 for c in columns[1:]]
        lines.append("  ".join([row["model"].ljust(width)] + cells))
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("files", nargs="*", help="problem files (default: a few)")
    args = parser.parse_args(argv)
    paths = [Path(f).resolve() for f in args.files] or [ROOT / "problems" / f for f in FILES]
    print(table([measure(p) for p in paths]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
