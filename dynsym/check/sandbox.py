"""Run a function in a forked child process under a time limit and a memory limit.

Students' answers are never executed, but a legal expression can still be expensive (a huge
expansion, a simplification that does not end). Each answer is therefore checked in a child
process: ``resource.setrlimit`` caps its address space, and its time limit is one of CPU
time, the child's own (``ITIMER_VIRTUAL``; ``RLIMIT_CPU`` a second later kills it), so
that the verdict does not depend on what else the machine runs. A limit of waiting
(:data:`WALL_FACTOR` times the CPU time limit of time spent sleeping or blocked, neither
computing nor ready to: :func:`dynsym.budget.waiting_timer` in the child, the parent
killing it a little later) is only a safety net for a child that waits instead of
computing; however loaded the machine, a child that computes is stopped by its CPU time
alone. The child sends back its (picklable) result through a pipe. Within one child,
:func:`run_timed` gives each of several answers its own limits; :func:`run_many` runs many
tasks so, a few children at a time. Limits nest: a child's child gets at most what its
parent had left. Children ignore Ctrl-C: the parent (which gets it) kills them.

Examples
--------
>>> run_limited(sum, ([1, 2, 3],))
6
>>> import time
>>> run_limited(time.sleep, (5,), Budget(seconds=0.1))
Traceback (most recent call last):
...
dynsym.check.sandbox.BudgetExceeded: error: waited for longer than 0.5 s without computing (a safety net: 5 times the CPU time limit of 0.1 s)
"""

from __future__ import annotations

import math
import os
import pickle
import resource
import select
import signal
import time
from dataclasses import dataclass

from ..budget import interval_timer, scheduled_seconds, waiting_timer
from ..errors import DynsymError

#: The limit of a child's waiting (sleeping or blocked), in CPU time limits.
WALL_FACTOR = 5
#: Seconds the parent waits past a child's limit of waiting before it kills it (the child
#: stops itself at the limit, and says so).
GRACE_SECONDS = 1.0


class BudgetExceeded(DynsymError, RuntimeError):
    """The child ran out of time or memory (or died)."""


@dataclass(frozen=True)
class Budget:
    """Limits of one child: CPU seconds and extra memory in megabytes; its limit of
    waiting, :attr:`wall_seconds`, follows from the CPU seconds."""

    seconds: float = 10.0
    memory_mb: int = 1024

    @property
    def wall_seconds(self) -> float:
        """The safety net for waiting: :data:`WALL_FACTOR` times the CPU seconds of
        wall-clock time spent neither computing nor ready to compute.

        Examples
        --------
        >>> Budget(seconds=2).wall_seconds
        10.0
        """
        return WALL_FACTOR * float(self.seconds)


def _address_space() -> int:
    """This process's current virtual memory size in bytes (the child inherits it)."""
    with open("/proc/self/statm") as statm:
        pages = int(statm.read().split()[0])
    return pages * os.sysconf("SC_PAGE_SIZE")


class _Expired(BaseException):
    """A limit of :func:`run_timed` ran out (raised by its timer, turned into
    :class:`BudgetExceeded` by it). Not an ``Exception``, so that no ``except Exception``
    or ``except DynsymError`` on the way (sympy has many; the checker turns a dynsym
    error into a verdict) catches it and goes on past the limit."""


def _over_cpu(budget: Budget) -> str:
    return f"computed for longer than the CPU time limit of {budget.seconds:g} s"


def _over_wall(budget: Budget) -> str:
    return (f"waited for longer than {budget.wall_seconds:g} s without computing (a safety "
            f"net: {WALL_FACTOR} times the CPU time limit of {budget.seconds:g} s)")


def _exhausted(exc: BaseException, budget: Budget) -> str | None:
    """What running out of memory or of stack is called (``None`` for other errors)."""
    if isinstance(exc, MemoryError):
        return f"used more than the memory limit of {budget.memory_mb} MB"
    if isinstance(exc, RecursionError):
        return "nested too deeply to evaluate"
    return None


def run_timed(func, args=(), budget: Budget = Budget()):
    """``func(*args)`` in this process, stopped at ``budget.seconds`` of this process's
    CPU time (``ITIMER_VIRTUAL``: what other processes run does not count) or at
    ``budget.wall_seconds`` of waiting (:func:`dynsym.budget.waiting_timer`: sleeping or
    blocked; not computing, nor waiting for a CPU of a loaded machine), whichever comes
    first.

    For the main thread of a process that does nothing else, such as a
    :func:`run_limited` child checking several answers one after another (the child's own
    limits still bound them all: a limit inside another keeps the outer one's end). The
    profiling timer of :func:`dynsym.budget.cpu_budget` is left to it.

    Raises
    ------
    BudgetExceeded
        Out of CPU time, of time to wait, of memory or of stack (the message says
        which); the process goes on.

    Examples
    --------
    >>> run_timed(sum, (range(4),))
    6
    >>> def spin():
    ...     while True:
    ...         pass
    >>> run_timed(spin, (), Budget(seconds=0.1))
    Traceback (most recent call last):
    ...
    dynsym.check.sandbox.BudgetExceeded: error: computed for longer than the CPU time limit of 0.1 s
    """
    try:
        with interval_timer(signal.ITIMER_VIRTUAL, budget.seconds,
                            lambda: _Expired(_over_cpu(budget))), \
                waiting_timer(budget.wall_seconds, lambda: _Expired(_over_wall(budget))):
            return func(*args)
    except _Expired as exc:
        raise BudgetExceeded(str(exc)) from None
    except (MemoryError, RecursionError) as exc:
        raise BudgetExceeded(_exhausted(exc, budget)) from None


def _limit(kind: int, soft: int, hard: int) -> None:
    """Lower the limit ``kind`` to ``soft``/``hard``, never above what is left (a nested
    child: raising a hard limit is refused)."""
    _, current = resource.getrlimit(kind)
    if current != resource.RLIM_INFINITY:
        soft, hard = min(soft, current), min(hard, current)
    resource.setrlimit(kind, (soft, hard))


def _child(write_end: int, func, args, budget: Budget) -> None:
    limit = _address_space() + budget.memory_mb * 2**20
    cpu = math.ceil(budget.seconds) + 1            # a backstop to run_timed's CPU timer
    try:
        _limit(resource.RLIMIT_AS, limit, limit)
        _limit(resource.RLIMIT_CPU, cpu, cpu + 1)
        outcome = ("value", run_timed(func, args, budget))
    except DynsymError as exc:
        outcome = ("dynsym", type(exc), exc.diagnostics)
    except BaseException as exc:             # reported, never raised in the parent
        outcome = ("limit", f"failed: {type(exc).__name__}: {exc}"[:500])
    try:
        data = pickle.dumps(outcome)
    except Exception as exc:
        data = pickle.dumps(("limit", f"result could not be sent: {exc}"[:500]))
    with os.fdopen(write_end, "wb") as pipe:
        pipe.write(data)


@dataclass(frozen=True)
class _Running:
    """A forked child: its process, the pipe its result comes through, when it started
    (``time.monotonic``), its limits and what it sent so far."""

    pid: int
    pipe: int
    started: float
    budget: Budget
    chunks: list

    def deadline(self) -> float:
        """When the parent kills the child if it has not finished: past its limit of
        waiting (and the grace) of wall-clock time, plus the time it has computed or been
        ready to (Linux's account of it, read now: later only as late or later)."""
        return (self.started + self.budget.wall_seconds + GRACE_SECONDS
                + scheduled_seconds(self.pid))


def _start(func, args, budget: Budget) -> _Running:
    """Fork a child computing ``func(*args)``. Ctrl-C is held back across the fork, so that
    it reaches the parent (which stops the children) and never a child between the fork
    and its ignoring of it (the at-fork handlers run there: logging's printed a traceback
    under a grading interrupted)."""
    read_end, write_end = os.pipe()
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        pid = os.fork()
        if pid == 0:                               # the child
            try:
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                signal.pthread_sigmask(signal.SIG_SETMASK, held)
                os.close(read_end)
                _child(write_end, func, args, budget)
            finally:
                os._exit(0)
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
    os.close(write_end)
    return _Running(pid, read_end, time.monotonic(), budget, [])


def _read(child: _Running) -> bool:
    """Read what is there; True at the end of the child's result."""
    chunk = os.read(child.pipe, 1 << 16)
    child.chunks.append(chunk)
    return not chunk


def _stop(child: _Running, kill: bool) -> None:
    os.close(child.pipe)
    if kill:
        os.kill(child.pid, signal.SIGKILL)
    os.waitpid(child.pid, 0)


def _outcome(child: _Running, finished: bool):
    """The child's value, or the exception it stands for (returned, not raised)."""
    if not finished:
        return BudgetExceeded(_over_wall(child.budget))
    data = b"".join(child.chunks)
    if not data:
        return BudgetExceeded("the evaluation died (out of memory or CPU time)")
    outcome = pickle.loads(data)
    if outcome[0] == "value":
        return outcome[1]
    if outcome[0] == "dynsym":
        return outcome[1](outcome[2])
    return BudgetExceeded(outcome[1])


def _value(result):
    if isinstance(result, DynsymError):
        raise result
    return result


def run_limited(func, args=(), budget: Budget = Budget()):
    """``func(*args)`` computed in a forked child within ``budget``.

    Raises
    ------
    BudgetExceeded
        Out of time or memory, or the child died.
    DynsymError
        Whatever dynsym error the function raised (the same class, the same diagnostics).
    """
    (_, result), = run_many([(func, args)], 1, budget)
    return _value(result)


def run_many(tasks, jobs: int, budget: Budget = Budget()):
    """``(index, result)`` of each ``(func, args)`` of ``tasks`` as it finishes, each
    computed as by :func:`run_limited`, at most ``jobs`` at a time. A result is the value,
    or the :class:`BudgetExceeded` or dynsym error (not raised) that stopped it. Children
    still running when the caller stops (Ctrl-C, an error, ``close()``) are killed.

    Examples
    --------
    >>> sorted(run_many([(pow, (2, 3)), (divmod, (7, 2))], jobs=2))
    [(0, 8), (1, (3, 1))]
    >>> [type(r).__name__ for _, r in run_many([(os._exit, (3,))], jobs=1)]
    ['BudgetExceeded']
    """
    waiting = list(enumerate(tasks))[::-1]
    running: dict[int, tuple[int, _Running]] = {}
    try:
        while waiting or running:
            while waiting and len(running) < max(jobs, 1):
                index, (func, args) = waiting.pop()
                child = _start(func, args, budget)
                running[child.pipe] = index, child
            now = time.monotonic()
            soonest = min(child.deadline() for _, child in running.values())
            ready, _, _ = select.select(list(running), [], [], max(soonest - now, 0))
            now = time.monotonic()
            for pipe in list(running):
                index, child = running[pipe]
                finished = pipe in ready and _read(child)
                if finished or child.deadline() <= now:
                    del running[pipe]
                    _stop(child, kill=not finished)
                    yield index, _outcome(child, finished)
    finally:
        for _, child in running.values():
            _stop(child, kill=True)
