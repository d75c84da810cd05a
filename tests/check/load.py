"""A loaded machine for the tests of verdicts that must not depend on load."""

from __future__ import annotations

import os
import subprocess
import sys
from contextlib import contextmanager


@contextmanager
def busy_cpu(spinners: int = 4):
    """Run the block on one CPU shared with ``spinners`` processes that burn it (this
    process and its children get about ``1 / (spinners + 1)`` of it); they are killed and
    this process's CPUs given back after."""
    before = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(before)})
    started = []
    try:
        started = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
                   for _ in range(spinners)]
        yield
    finally:
        for process in started:
            process.kill()
            process.wait()
        os.sched_setaffinity(0, before)
