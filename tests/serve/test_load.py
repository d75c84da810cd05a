"""50 students submitting at once to a real server, which is killed (SIGKILL) in the
middle and started again: every acknowledged submission is in the database, each
submission once. Each submission has an answer no other has, so each is checked in a child
process. The full minute-long run is benchmarks/serve_load.py."""

from __future__ import annotations

import time

from dynsym.serve.store import Store

from .live import Server
from .load import run_students

STUDENTS = 50


def test_no_acknowledged_submission_is_lost_when_the_server_is_killed(problems, tmp_path):
    db = f"sqlite:///{tmp_path / 'load.sqlite'}"
    store = Store(db)
    tokens = {f"s{i:02d}": store.issue(f"s{i:02d}") for i in range(STUDENTS)}
    store.close()
    server = Server(problems, db).start()
    acknowledged_before_kill = {}

    def kill_and_restart(outcome):
        deadline = time.monotonic() + 30
        while len(outcome.acknowledged) < STUDENTS and time.monotonic() < deadline:
            time.sleep(0.05)
        with outcome.lock:
            acknowledged_before_kill.update(outcome.acknowledged)
        server.kill()
        server.start()

    try:
        outcome = run_students(server.url, tokens, count=2, seconds=120,
                               during=kill_and_restart, distinct=True)
    finally:
        server.stop()
    print("\n" + outcome.table())
    stored = Store(db).submissions()
    keys = [f"s{i:02d}-{k}" for i in range(STUDENTS) for k in range(2)]
    assert len(acknowledged_before_kill) >= STUDENTS and outcome.failures > 0
    assert sorted(outcome.acknowledged) == sorted(keys)             # all answered in the end
    by_id = {s.id: s for s in stored}
    assert sorted(s.key for s in stored) == sorted(keys)            # each stored once
    for key, number in outcome.acknowledged.items():
        assert by_id[number].student == key.split("-")[0]           # and as acknowledged
    assert all(s.report["results"][0]["name"] == "v" for s in stored)
