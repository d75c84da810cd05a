"""What the closed form of a URDF robot costs from the command line, against its recursive
dynamics: ``dynsym derive`` (simplified, and ``--raw``), ``dynsym simulate`` by the
closed form and by ``--recursive``, for the double pendulum, UR5 (6 joints) and Panda
(7, fingers welded) of example-robot-data. Each command runs in its own process: wall
seconds, CPU seconds (the process and the compilers it runs) and peak memory.

Run: ``PYTHONPATH=. python benchmarks/robot_closed_form.py [--quick]`` (``--quick``
leaves Panda's closed-form derivations out: minutes each; needs ``example-robot-data``).
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path[:0] = [str(Path(__file__).resolve().parents[1])]
from tests.robots import example_urdf  # noqa: E402

from dynsym.build.urdf import read_urdf  # noqa: E402

ROBOTS = ("double_pendulum", "ur5", "panda")


def _commands(path: Path, joints: tuple) -> dict:
    init = [arg for j in joints for arg in ("--init", f"{j}=0.1", "--init", f"{j}'=0")]
    return {"derive": ["derive", str(path)], "derive --raw": ["derive", str(path), "--raw"],
            "simulate": ["simulate", str(path), "--t-end", "0.1", *init],
            "simulate --recursive": ["simulate", str(path), "--t-end", "0.1", "--recursive",
                                     *init]}


def _timed(argv: list) -> tuple[float, float, float, int]:
    """Wall and CPU seconds, peak megabytes and exit status of ``dynsym argv``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    status = subprocess.run([sys.executable, "-m", "dynsym", *argv], capture_output=True,
                            check=False).returncode
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, after.ru_maxrss / 1024, status


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="leave out Panda's closed-form derivations")
    args = parser.parse_args()
    print(f"{'robot':<16} {'command':<22} {'wall s':>8} {'CPU s':>8} {'peak MB':>8} status")
    with tempfile.TemporaryDirectory() as folder:
        for name in ROBOTS:
            data = example_urdf(name)
            path = Path(folder) / f"{name}.urdf"
            path.write_bytes(data)
            for label, argv in _commands(path, read_urdf(data).coordinates).items():
                if args.quick and name == "panda" and label.startswith("derive"):
                    continue
                wall, cpu, peak, status = _timed(argv)
                # (peak: the largest child so far, RUSAGE_CHILDREN's maximum)
                print(f"{name:<16} {label:<22} {wall:8.1f} {cpu:8.1f} {peak:8.0f} {status}")


if __name__ == "__main__":
    main()
