import os
import time

import pytest

from dynsym.check.sandbox import Budget, BudgetExceeded, run_limited, run_many, run_timed
from dynsym.errors import Diagnostic, ModelError

from .load import busy_cpu


def _allocate(megabytes):
    return len(bytearray(megabytes * 2**20))


def _fail():
    raise ModelError(Diagnostic("bad model"))


def _crash():
    os._exit(3)


def _spin():
    while True:
        pass


def test_a_value_comes_back():
    assert run_limited(pow, (2, 10)) == 1024


def test_memory_beyond_the_budget_is_refused():
    assert run_limited(_allocate, (8,), Budget(memory_mb=64)) == 8 * 2**20
    with pytest.raises(BudgetExceeded, match="memory limit of 64 MB"):
        run_limited(_allocate, (512,), Budget(memory_mb=64))


def _computing(seconds):
    """Burn ``seconds`` of this process's CPU time."""
    end = time.process_time() + seconds
    while time.process_time() < end:
        pass
    return seconds


def test_computing_beyond_the_budget_is_refused_at_the_cpu_time_limit():
    with pytest.raises(BudgetExceeded, match="^error: computed for longer than the CPU time "
                                             "limit of 0.3 s$"):
        run_limited(_spin, (), Budget(seconds=0.3))


def test_waiting_is_stopped_by_the_safety_net():
    with pytest.raises(BudgetExceeded) as info:
        run_limited(time.sleep, (60,), Budget(seconds=0.1))
    assert str(info.value.diagnostics[0].message) == (
        "waited for longer than 0.5 s without computing (a safety net: 5 times the CPU time "
        "limit of 0.1 s)")


def test_a_task_within_its_cpu_time_is_not_stopped_on_a_loaded_cpu(monkeypatch):
    """0.08 s of CPU time within a limit of 0.1 s, on a CPU shared with nine spinning
    processes: about 0.8 s of wall-clock time, past 5 times the CPU time limit. Waiting
    for the CPU is not waiting: only the CPU time decides (a wall-clock net stopped it),
    in the child and in the parent (here without its grace: it kills the child when the
    child's own net would stop it)."""
    monkeypatch.setattr("dynsym.check.sandbox.GRACE_SECONDS", 0.0)
    with busy_cpu(9):
        assert run_limited(_computing, (0.08,), Budget(seconds=0.1)) == 0.08


def test_a_task_past_its_cpu_time_on_a_loaded_cpu_is_stopped_by_it():
    with busy_cpu(9), pytest.raises(BudgetExceeded, match="^error: computed for longer than "
                                                          "the CPU time limit of 0.1 s$"):
        run_limited(_spin, (), Budget(seconds=0.1))


def _computing_then_sleeping():
    _computing(0.15)
    time.sleep(60)


def test_only_the_waiting_counts_towards_the_net():
    """0.15 s of computing, then a sleep: the net, 1 s of waiting, ends the sleep 1 s in,
    at least 1.15 s after the start (a wall-clock net ended it at 1 s)."""
    started = time.monotonic()
    with pytest.raises(BudgetExceeded, match="waited for longer than 1 s without computing"):
        run_limited(_computing_then_sleeping, (), Budget(seconds=0.2))
    assert time.monotonic() - started >= 0.15 + 1.0


def test_dynsym_errors_keep_their_class_and_diagnostics():
    with pytest.raises(ModelError) as info:
        run_limited(_fail)
    assert info.value.diagnostics[0].message == "bad model"


def test_a_dying_child_is_reported():
    with pytest.raises(BudgetExceeded, match="died"):
        run_limited(_crash)


def test_the_parent_is_unaffected():
    before = os.getpid()
    with pytest.raises(BudgetExceeded):
        run_limited(_allocate, (512,), Budget(memory_mb=32))
    assert os.getpid() == before and _allocate(1) == 2**20



def _stopped_then_going_on():
    """In a child: a spinning call stopped by run_timed, then more work in the same
    process."""
    try:
        run_timed(_spin, (), Budget(seconds=0.2))
    except BudgetExceeded as exc:
        return exc.diagnostics[0].message, run_timed(pow, (2, 10))


def _too_deep():
    return _too_deep()


def test_run_timed_stops_one_call_and_the_process_goes_on():
    stopped, value = run_limited(_stopped_then_going_on, (), Budget(seconds=5))
    assert stopped == "computed for longer than the CPU time limit of 0.2 s" and value == 1024


def test_run_timed_reports_running_out_of_stack_as_the_budget():
    with pytest.raises(BudgetExceeded, match="nested too deeply"):
        run_timed(_too_deep)


def test_many_tasks_each_under_its_limits():
    results = dict(run_many([(pow, (2, 10)), (_crash, ()), (_spin, ()), (_fail, ())], jobs=2,
                            budget=Budget(seconds=0.5)))
    assert results[0] == 1024
    assert "died" in str(results[1]) and "CPU time limit" in str(results[2])
    assert isinstance(results[3], ModelError)


def _nested(megabytes):
    try:
        return run_limited(_allocate, (megabytes,), Budget(memory_mb=4096))
    except BudgetExceeded as exc:
        return exc.diagnostics[0].message


def test_a_nested_child_gets_no_more_than_its_parent_had():
    assert run_limited(_nested, (8,), Budget(memory_mb=200)) == 8 * 2**20
    assert "memory limit" in run_limited(_nested, (1024,), Budget(memory_mb=200))


def test_an_interrupted_parent_leaves_no_child():
    import signal
    import time

    def children() -> set:
        return {pid for task in os.listdir("/proc/self/task")
                for pid in open(f"/proc/self/task/{task}/children").read().split()}

    def interrupt(signum, frame):
        raise KeyboardInterrupt
    before = children()
    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, 0.3)
    try:
        with pytest.raises(KeyboardInterrupt):
            dict(run_many([(time.sleep, (30,))] * 2, jobs=2))
    finally:
        signal.signal(signal.SIGALRM, previous)
    assert children() <= before                             # none left, running or not
