"""Run a function in a forked child process under a time limit and a memory limit.

Students' answers are never executed, but a legal expression can still be expensive (a huge
expansion, a simplification that does not end). Each answer is therefore checked in a child
process: ``resource.setrlimit`` caps its address space and CPU time, and the parent kills
it at the wall-clock deadline. The child sends back its (picklable) result through a pipe.
Within one child, :func:`run_timed` gives each of several answers its own time limit.

Examples
--------
>>> run_limited(sum, ([1, 2, 3],))
6
>>> import time
>>> run_limited(time.sleep, (5,), Budget(seconds=0.2))
Traceback (most recent call last):
...
dynsym.check.sandbox.BudgetExceeded: error: took longer than the time limit of 0.2 s
"""

from __future__ import annotations

import os
import pickle
import resource
import select
import signal
import time
from dataclasses import dataclass

from ..errors import DynsymError


class BudgetExceeded(DynsymError, RuntimeError):
    """The child ran out of time or memory (or died)."""


@dataclass(frozen=True)
class Budget:
    """Limits of one child: wall-clock seconds and extra memory in megabytes."""

    seconds: float = 10.0
    memory_mb: int = 1024


def _address_space() -> int:
    """This process's current virtual memory size in bytes (the child inherits it)."""
    with open("/proc/self/statm") as statm:
        pages = int(statm.read().split()[0])
    return pages * os.sysconf("SC_PAGE_SIZE")


def _too_long(budget: Budget) -> str:
    return f"took longer than the time limit of {budget.seconds:g} s"


def _exhausted(exc: BaseException, budget: Budget) -> str | None:
    """What running out of memory or of stack is called (``None`` for other errors)."""
    if isinstance(exc, MemoryError):
        return f"used more than the memory limit of {budget.memory_mb} MB"
    if isinstance(exc, RecursionError):
        return "nested too deeply to evaluate"
    return None


def run_timed(func, args=(), budget: Budget = Budget()):
    """``func(*args)`` in this process, stopped at ``budget.seconds`` of wall-clock time.

    The clock is ``SIGALRM``: for the main thread of a process that does nothing else,
    such as a :func:`run_limited` child checking several answers one after another (the
    child's own limits still bound them all).

    Raises
    ------
    BudgetExceeded
        Out of time, of memory or of stack; the process goes on.

    Examples
    --------
    >>> import time
    >>> run_timed(time.sleep, (5,), Budget(seconds=0.2))
    Traceback (most recent call last):
    ...
    dynsym.check.sandbox.BudgetExceeded: error: took longer than the time limit of 0.2 s
    """
    def expire(signum, frame):
        raise BudgetExceeded(_too_long(budget))
    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, budget.seconds)
    try:
        return func(*args)
    except (MemoryError, RecursionError) as exc:
        raise BudgetExceeded(_exhausted(exc, budget)) from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _child(write_end: int, func, args, budget: Budget) -> None:
    limit = _address_space() + budget.memory_mb * 2**20
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    cpu = int(budget.seconds) + 1
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    try:
        outcome = ("value", func(*args))
    except DynsymError as exc:
        outcome = ("dynsym", type(exc), exc.diagnostics)
    except (MemoryError, RecursionError) as exc:
        outcome = ("limit", _exhausted(exc, budget))
    except BaseException as exc:             # reported, never raised in the parent
        outcome = ("limit", f"failed: {type(exc).__name__}: {exc}"[:500])
    try:
        data = pickle.dumps(outcome)
    except Exception as exc:
        data = pickle.dumps(("limit", f"result could not be sent: {exc}"[:500]))
    with os.fdopen(write_end, "wb") as pipe:
        pipe.write(data)


def _read_until(read_end: int, deadline: float) -> bytes | None:
    chunks = []
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return None
        ready, _, _ = select.select([read_end], [], [], remaining)
        if not ready:
            return None
        chunk = os.read(read_end, 1 << 16)
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)


def run_limited(func, args=(), budget: Budget = Budget()):
    """``func(*args)`` computed in a forked child within ``budget``.

    Raises
    ------
    BudgetExceeded
        Out of time or memory, or the child died.
    DynsymError
        Whatever dynsym error the function raised (the same class, the same diagnostics).
    """
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:                                   # the child
        try:
            os.close(read_end)
            _child(write_end, func, args, budget)
        finally:
            os._exit(0)
    os.close(write_end)
    try:
        data = _read_until(read_end, time.monotonic() + budget.seconds)
    finally:
        os.close(read_end)
        if data is None:
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    if data is None:
        raise BudgetExceeded(_too_long(budget))
    if not data:
        raise BudgetExceeded("the evaluation died (out of memory or CPU time)")
    outcome = pickle.loads(data)
    if outcome[0] == "value":
        return outcome[1]
    if outcome[0] == "dynsym":
        raise outcome[1](outcome[2])
    raise BudgetExceeded(outcome[1])
