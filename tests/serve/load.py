"""Simulated students submitting to a live server at once (the load and restart test, and
benchmarks/serve_load.py).

Each student sends submissions one after another, each with its own ``Idempotency-Key``;
a submission that gets no answer (the server is down, restarting, or says 429 or 5xx) is
sent again with the same key until it is acknowledged (``200``) or the run's deadline
passes. Only loopback addresses are used; every loop is bounded by a count and a deadline.
"""

from __future__ import annotations

import json
import random
import statistics
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field

#: Answers the students draw from: right and wrong ones, and ones nobody else writes.
ANSWERS = ("[-3, 3*sqrt(3), 0]", "[3, 3*sqrt(3), 0]", "-36*N.y", "36*N.y", "6", "18")


@dataclass
class Outcome:
    """What the students saw: the acknowledged submissions (key -> stored id), the
    latency of each acknowledged request (seconds), the failed attempts, and what the
    server answered other than 200."""

    acknowledged: dict = field(default_factory=dict)
    latencies: list = field(default_factory=list)
    failures: int = 0
    refusals: dict = field(default_factory=dict)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def percentile(self, q: float) -> float:
        ordered = sorted(self.latencies)
        return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else 0.0

    def table(self) -> str:
        rows = [("acknowledged submissions", len(self.acknowledged)),
                ("failed attempts (sent again)", self.failures),
                ("refusals by status", dict(sorted(self.refusals.items())) or "none"),
                ("latency p50 (ms)", f"{1000 * self.percentile(0.50):.0f}"),
                ("latency p95 (ms)", f"{1000 * self.percentile(0.95):.0f}"),
                ("latency max (ms)", f"{1000 * max(self.latencies, default=0):.0f}"),
                ("latency mean (ms)",
                 f"{1000 * statistics.fmean(self.latencies):.0f}" if self.latencies else "-")]
        return "\n".join(f"{name:32s} {value}" for name, value in rows)


def _submit(url: str, token: str, key: str, answers: dict) -> int:
    request = urllib.request.Request(
        url + "/api/check", method="POST",
        data=json.dumps({"problem": "slotted", "answers": answers}).encode(),
        headers={"Authorization": f"Bearer {token}", "Idempotency-Key": key,
                 "Content-Type": "application/json"})
    with urllib.request.urlopen(request, timeout=30) as response:
        return int(response.headers["X-Submission-Id"])


def _student(url: str, name: str, token: str, count: int, deadline: float,
             outcome: Outcome, seed: int, pause: float, distinct: bool) -> None:
    rng = random.Random(seed)
    for k in range(count):
        if time.monotonic() >= deadline:
            return
        key = f"{name}-{k}"
        answers = {"v": rng.choice(ANSWERS[:2]), "a": rng.choice(ANSWERS[2:4]),
                   "sdot": f"{rng.randint(1, 12)}/2", "a_n": ANSWERS[5]}
        if distinct:                       # a text nobody wrote before: checked afresh
            answers["sdot"] = f"6*{seed + 1}*{k + 1}/({seed + 1}*{k + 1})"
        while time.monotonic() < deadline:
            started = time.monotonic()
            try:
                stored = _submit(url, token, key, answers)
            except urllib.error.HTTPError as exc:
                with outcome.lock:
                    outcome.refusals[exc.code] = outcome.refusals.get(exc.code, 0) + 1
                time.sleep(0.5)
                continue
            except OSError:                     # refused, reset: the server is down
                with outcome.lock:
                    outcome.failures += 1
                time.sleep(0.2)
                continue
            with outcome.lock:
                outcome.acknowledged[key] = stored
                outcome.latencies.append(time.monotonic() - started)
            break
        time.sleep(pause)


def run_students(url: str, tokens: dict, count: int, seconds: float, pause: float = 0.0,
                 during=None, distinct: bool = False) -> Outcome:
    """Every student of ``tokens`` (name -> token) sends up to ``count`` submissions at
    once with the others, ``pause`` seconds apart, for at most ``seconds``;
    ``during(outcome)`` runs in this thread meanwhile (e.g. killing and restarting the
    server). With ``distinct``, one answer of each submission is written as nobody else
    wrote it (the checker's memo cannot answer it: a child process checks it)."""
    outcome = Outcome()
    deadline = time.monotonic() + seconds
    threads = [threading.Thread(target=_student, args=(url, name, token, count, deadline,
                                                       outcome, i, pause, distinct),
                               daemon=True)
               for i, (name, token) in enumerate(sorted(tokens.items()))]
    for thread in threads:
        thread.start()
    if during is not None:
        during(outcome)
    for thread in threads:
        thread.join(max(0.0, deadline - time.monotonic()) + 35)
    return outcome
