"""A real ``dynsym serve`` in a child process, on a free loopback port (the browser, load
and restart tests, and benchmarks/serve_load.py)."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Server:
    """``dynsym serve PROBLEMS --db URL ARGS...`` started by :meth:`start`, stopped by
    :meth:`kill` (SIGKILL) or :meth:`stop` (SIGTERM, then SIGKILL)."""

    def __init__(self, problems, db: str, *args: str, port: int | None = None):
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.command = [sys.executable, "-m", "dynsym", "serve", str(problems), "--db", db,
                        "--port", str(self.port), "--log-level", "warning", *args]
        self.process: subprocess.Popen | None = None

    def start(self, seconds: float = 60.0) -> "Server":
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        self.log = tempfile.TemporaryFile()          # a pipe could fill and stop the server
        self.process = subprocess.Popen(self.command, env=env, cwd=ROOT,
                                        stdout=subprocess.DEVNULL, stderr=self.log)
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                self.log.seek(0)
                raise RuntimeError("dynsym serve stopped: "
                                   + self.log.read().decode(errors="replace"))
            try:
                urllib.request.urlopen(self.url + "/static/style.css", timeout=1).close()
                return self
            except OSError:
                time.sleep(0.1)
        self.stop()
        raise RuntimeError(f"dynsym serve did not answer within {seconds} s")

    def kill(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.send_signal(signal.SIGKILL)
            self.process.wait()
        self.log.close()

    def stop(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                pass
        self.kill()


@contextlib.contextmanager
def serving(problems, db: str, *args: str):
    server = Server(problems, db, *args).start()
    try:
        yield server
    finally:
        server.stop()
