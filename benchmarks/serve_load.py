"""Web-checker load benchmark: 50 students submitting at once to ``dynsym serve`` for a
minute, the server killed (SIGKILL) half-way and started again.

Run as ``python benchmarks/serve_load.py [--students 50] [--seconds 60] [--kill-at 30]``
(``--kill-at 0``: no kill). Loopback only.

What is measured
----------------
Each student sends submissions of the slotted guide (Example 1.6: four answers, a few
right and wrong texts, one drawn from twelve values) one after another, ``--pause``
seconds apart (0: as fast as the server answers, past its rate limit of one a second), each
with its own ``Idempotency-Key``, sending it again when the server does not answer. The
latency is that of each acknowledged request (a retry's clock starts again). At the end the
database is read: every acknowledged submission must be there, with the id the server
gave, and none twice.
"""

from __future__ import annotations

import argparse
import collections
import os
import pathlib
import platform
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from dynsym.serve.store import Store  # noqa: E402
from tests.serve.conftest import SLOTTED  # noqa: E402
from tests.serve.live import Server  # noqa: E402
from tests.serve.load import run_students  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=50)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--kill-at", type=float, default=30.0)
    parser.add_argument("--pause", type=float, default=1.0,
                        help="seconds a student waits between submissions (default 1: "
                             "the server's rate limit is 1 a second after a burst of 10)")
    parser.add_argument("--distinct", action="store_true",
                        help="every submission has an answer written as no other is, so "
                             "that each is checked in a child (else most are the memo's)")
    args = parser.parse_args()
    folder = pathlib.Path(tempfile.mkdtemp())
    (folder / "slotted.dyn").write_text((ROOT / SLOTTED).read_text())
    db = f"sqlite:///{folder / 'load.sqlite'}"
    store = Store(db)
    tokens = {f"s{i:03d}": store.issue(f"s{i:03d}") for i in range(args.students)}
    store.close()
    server = Server(folder, db).start()
    restarted = []

    def kill_and_restart(outcome):
        if args.kill_at <= 0:
            return
        time.sleep(args.kill_at)
        with outcome.lock:
            before = dict(outcome.acknowledged)
        server.kill()
        started = time.monotonic()
        server.start()
        restarted.append((before, time.monotonic() - started))

    started = time.monotonic()
    try:
        outcome = run_students(server.url, tokens, count=10_000, seconds=args.seconds,
                               pause=args.pause, during=kill_and_restart,
                               distinct=args.distinct)
    finally:
        server.stop()
    wall = time.monotonic() - started
    stored = Store(db).submissions()
    ids = {s.id for s in stored}
    keys = collections.Counter((s.student, s.key) for s in stored)
    lost = [k for k, number in outcome.acknowledged.items() if number not in ids]
    print(f"# dynsym serve under load: {args.students} students, {args.seconds:g} s, "
          f"{args.pause:g} s between a student's submissions, "
          f"{'distinct answers' if args.distinct else 'answers drawn from a few texts'}, "
          f"{os.cpu_count()} CPUs, Python {platform.python_version()}")
    print(outcome.table())
    print(f"{'throughput (acknowledged/s)':32s} {len(outcome.acknowledged) / wall:.1f}")
    print(f"{'stored rows':32s} {len(stored)}")
    print(f"{'acknowledged but lost':32s} {len(lost)}")
    print(f"{'stored twice':32s} {sum(n > 1 for n in keys.values())}")
    if restarted:
        before, seconds = restarted[0]
        kept = sum(number in ids for number in before.values())
        print(f"{'acknowledged before the kill':32s} {len(before)} (all kept: "
              f"{kept == len(before)})")
        print(f"{'restart took (s)':32s} {seconds:.1f}")


if __name__ == "__main__":
    main()
