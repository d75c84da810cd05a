"""A bound on the CPU time of one step whose cost cannot be foreseen (sympy's ``solve`` of
equations that have no closed form runs without end): past it, :class:`OverBudget` is
raised in the step, which the caller turns into a diagnostic.

The bound is kept by the process's profiling timer, so it holds only where signals can be
handled: in the main thread of a POSIX process (a command, a notebook's kernel). Elsewhere
(a web server's worker thread) the step runs unbounded, and the limits of the process that
runs it apply.

Examples
--------
>>> with cpu_budget(5.0):
...     sum(range(1000))
499500
>>> try:
...     with cpu_budget(0.01):
...         while True:
...             pass
... except OverBudget as exc:
...     print(exc.seconds)
0.01
"""

from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager


class OverBudget(Exception):
    """The step ran past its ``seconds`` of CPU time."""

    def __init__(self, seconds: float):
        super().__init__(f"over the budget of {seconds:g} CPU seconds")
        self.seconds = seconds


def _bounded() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


#: Seconds after which a timer that ran out raises again, until its block ends: an
#: exception raised while Python runs a finalizer or a garbage collector's callback is
#: printed and dropped, and a long sympy solve ran on for 20 minutes past its budget.
_AGAIN = 0.05

#: The signal each interval timer sends when it runs out.
_SIGNALS = {signal.ITIMER_REAL: signal.SIGALRM, signal.ITIMER_VIRTUAL: signal.SIGVTALRM,
            signal.ITIMER_PROF: signal.SIGPROF} if hasattr(signal, "setitimer") else {}


@contextmanager
def interval_timer(which: int, seconds: float, expired):
    """Run the block with the interval timer ``which`` (``signal.ITIMER_REAL``: wall
    clock; ``ITIMER_VIRTUAL``: this process's user CPU time; ``ITIMER_PROF``: its user
    and system CPU time) set to ``seconds``; when it runs out, the exception
    ``expired()`` is raised in the block. A timer inside another of the same kind keeps
    the outer one's end and gives it back, less what the block spent, after. Only in the
    main thread (:func:`signal.signal` refuses others).

    Examples
    --------
    >>> try:
    ...     with interval_timer(signal.ITIMER_VIRTUAL, 0.01, lambda: TimeoutError("cpu")):
    ...         while True:
    ...             pass
    ... except TimeoutError as exc:
    ...     print(exc)
    cpu
    """
    signum = _SIGNALS[which]
    outer_left, _ = signal.getitimer(which)
    own = seconds if not outer_left else min(seconds, outer_left)
    state = {"running": True, "ran_out": False}

    def over(signum, frame):
        if state["running"]:
            state["ran_out"] = True
            signal.setitimer(which, _AGAIN)         # raised again if this one is lost
            raise expired()

    previous = signal.signal(signum, over)
    signal.setitimer(which, own)
    try:
        yield
    finally:
        state["running"] = False
        left, _ = signal.setitimer(which, 0)
        left = 0.0 if state["ran_out"] else left
        signal.signal(signum, previous)
        if outer_left:                     # the outer timer, less what this block spent
            signal.setitimer(which, max(outer_left - (own - left), 1e-6))


def scheduled_seconds(pid: int | str = "self") -> float:
    """Seconds the process ``pid`` (its main thread) has been on a CPU or ready to run and
    waiting for one, from Linux's ``/proc/PID/schedstat``; 0.0 where the kernel does not
    keep it (then all the time a process lives counts as waiting).

    Examples
    --------
    >>> scheduled_seconds() >= 0.0
    True
    """
    try:
        with open(f"/proc/{pid}/schedstat") as schedstat:
            on_cpu, ready = schedstat.read().split()[:2]
    except (OSError, ValueError):
        return 0.0
    return (int(on_cpu) + int(ready)) / 1e9


def waiting_clock() -> float:
    """This process's waiting clock: seconds of wall-clock time less those it computed or
    was ready to compute (:func:`scheduled_seconds`), i.e. that it slept or was blocked;
    only differences of it mean something. It never runs faster than the wall clock, and
    does not run while the process computes, however loaded the machine.

    Examples
    --------
    >>> import time
    >>> start = waiting_clock(); time.sleep(0.05); waiting_clock() - start >= 0.04
    True
    """
    return time.monotonic() - scheduled_seconds()


class _WaitingAlarm:
    """The ``SIGALRM`` handler of :func:`waiting_timer`: the end of its block on the
    waiting clock; at each alarm, the block's exception once the clock is there, else the
    alarm again for what is left (the process computed meanwhile)."""

    def __init__(self, end: float, expired):
        self.end, self.expired = end, expired

    def arm(self) -> None:
        signal.setitimer(signal.ITIMER_REAL, max(self.end - waiting_clock(), 1e-6))

    def __call__(self, signum, frame):
        if waiting_clock() >= self.end:
            signal.setitimer(signal.ITIMER_REAL, _AGAIN)    # raised again if this one is lost
            raise self.expired()
        self.arm()


@contextmanager
def waiting_timer(seconds: float, expired):
    """Run the block with at most ``seconds`` of waiting (:func:`waiting_clock`: sleeping
    or blocked, not computing nor ready to): then the exception ``expired()`` is raised in
    it. A safety net for a block that waits, whose verdict must not depend on how loaded
    the machine is: computing, or waiting for a CPU, does not count. Kept by
    ``ITIMER_REAL`` (the alarm comes at the earliest moment the end can be reached and is
    set again while it is not); inside another, it keeps the outer one's end and gives
    its alarm back after. Only in the main thread.

    Examples
    --------
    >>> import time
    >>> try:
    ...     with waiting_timer(0.05, lambda: TimeoutError("waited")):
    ...         time.sleep(5)
    ... except TimeoutError as exc:
    ...     print(exc)
    waited
    """
    outer = signal.getsignal(signal.SIGALRM)
    end = waiting_clock() + seconds
    if isinstance(outer, _WaitingAlarm):
        end = min(end, outer.end)
    alarm = _WaitingAlarm(end, expired)
    previous = signal.signal(signal.SIGALRM, alarm)
    alarm.arm()
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if isinstance(outer, _WaitingAlarm):
            outer.arm()


@contextmanager
def cpu_budget(seconds: float):
    """Run the block with at most ``seconds`` of CPU time (process time) for it, or raise
    :class:`OverBudget` in it; a budget inside another keeps the outer one's end."""
    if not _bounded():
        yield
        return
    with interval_timer(signal.ITIMER_PROF, seconds, lambda: OverBudget(seconds)):
        yield
