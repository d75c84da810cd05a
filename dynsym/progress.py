"""The phase a command is in: shown on standard error once it runs long, and named when
the command is interrupted; the progress bar of a long run, and the option that shows it.

A command marks its phases (``with phases.phase("deriving the equations")``); a phase that
runs past ``after`` seconds (2 by default) shows ``dynsym: deriving the equations (3 s)`` on
the terminal, updated every second and erased when the phase ends. Nothing is written to
standard output, and nothing at all when standard error is not a terminal (or ``show`` is
False), so results never change.

Examples
--------
>>> import io
>>> phases = Phases(io.StringIO(), after=0.0, show=True)
>>> with phases.phase("reading the file"):
...     phases.where()
'reading the file'
>>> phases.where()
'starting'
"""

from __future__ import annotations

import argparse
import sys
import threading
import time
from contextlib import contextmanager


class Phases:
    """The current phase of a command, reported on ``stream`` when it runs past ``after``
    seconds (``show``: default, when ``stream`` is a terminal)."""

    def __init__(self, stream=None, after: float = 2.0, show: bool | None = None,
                 interval: float = 1.0):
        self.stream = stream if stream is not None else sys.stderr
        self.after, self.interval = after, interval
        self.show = self.stream.isatty() if show is None else show
        self._name, self._start = "starting", time.monotonic()
        self._left = None              # (phase, seconds in it) an exception left
        self._written = 0
        self._lock = threading.Lock()

    def where(self) -> str:
        """The current phase's name, or the innermost one an exception left."""
        return self._left[0] if self._left else self._name

    def elapsed(self) -> float:
        """Seconds in :meth:`where`'s phase (until the exception, if one left it)."""
        return self._left[1] if self._left else time.monotonic() - self._start

    @contextmanager
    def phase(self, name: str):
        """Mark the block as the phase ``name`` (phases may nest; the innermost shows)."""
        outer, outer_start = self._name, self._start
        self._name, self._start = name, time.monotonic()
        done = threading.Event()
        ticker = None
        if self.show:
            ticker = threading.Thread(target=self._tick, args=(name, done), daemon=True)
            ticker.start()
        try:
            yield self
        except BaseException:
            self._left = self._left or (name, time.monotonic() - self._start)
            raise
        finally:
            done.set()
            if ticker is not None:
                ticker.join()
            self._erase()
            self._name, self._start = outer, outer_start

    def _tick(self, name: str, done: threading.Event) -> None:
        start = time.monotonic()
        if done.wait(self.after):
            return
        while True:
            self._write(f"dynsym: {name} ({time.monotonic() - start:.0f} s)")
            if done.wait(self.interval):
                return

    def _write(self, message: str) -> None:
        with self._lock:
            self.stream.write("\r" + message.ljust(self._written))
            self.stream.flush()
            self._written = len(message)

    def _erase(self) -> None:
        with self._lock:
            if self._written:
                self.stream.write("\r" + " " * self._written + "\r")
                self.stream.flush()
                self._written = 0


#: The characters of :func:`progress_bar`'s bar.
BAR_WIDTH = 40


def progress_bar(stream=None):
    """A callback drawing ``[####....]  45%`` on ``stream`` (default: standard error)."""
    def show(fraction: float) -> None:
        out = stream or sys.stderr
        filled = int(round(BAR_WIDTH * fraction))
        out.write(f"\r[{'#' * filled}{'.' * (BAR_WIDTH - filled)}] {int(100 * fraction):3d}%")
        if fraction >= 1:
            out.write("\n")
        out.flush()
    return show


def add_progress(cmd) -> None:
    """Add ``--progress`` / ``--no-progress`` (default: shown when standard error is a
    terminal)."""
    cmd.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                     help="show the progress on standard error (default: when it is a "
                          "terminal)")
