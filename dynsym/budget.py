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
from contextlib import contextmanager


class OverBudget(Exception):
    """The step ran past its ``seconds`` of CPU time."""

    def __init__(self, seconds: float):
        super().__init__(f"over the budget of {seconds:g} CPU seconds")
        self.seconds = seconds


def _bounded() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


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

    def over(signum, frame):
        raise expired()

    previous = signal.signal(signum, over)
    signal.setitimer(which, own)
    try:
        yield
    finally:
        left, _ = signal.getitimer(which)
        signal.setitimer(which, 0)
        signal.signal(signum, previous)
        if outer_left:                     # the outer timer, less what this block spent
            signal.setitimer(which, max(outer_left - (own - left), 1e-6))


@contextmanager
def cpu_budget(seconds: float):
    """Run the block with at most ``seconds`` of CPU time (process time) for it, or raise
    :class:`OverBudget` in it; a budget inside another keeps the outer one's end."""
    if not _bounded():
        yield
        return
    with interval_timer(signal.ITIMER_PROF, seconds, lambda: OverBudget(seconds)):
        yield
