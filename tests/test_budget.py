"""The CPU budget of a step: raised past it, the outer budget kept, none off the main
thread."""

import threading
import time

import pytest

from dynsym.budget import OverBudget, cpu_budget


def _spin(seconds: float) -> None:
    end = time.process_time() + seconds
    while time.process_time() < end:
        pass


def test_a_step_past_its_budget_is_stopped_and_one_within_it_is_not():
    with pytest.raises(OverBudget) as info:
        with cpu_budget(0.05):
            _spin(5.0)
    assert info.value.seconds == 0.05
    with cpu_budget(5.0):
        _spin(0.02)


def test_an_inner_budget_keeps_the_outer_ones_end():
    started = time.process_time()
    with pytest.raises(OverBudget):
        with cpu_budget(0.2):
            with cpu_budget(10.0):
                pass
            _spin(5.0)                 # stopped by the outer budget, restored after
    assert time.process_time() - started < 2.0


def test_a_budget_whose_exception_was_lost_is_raised_again():
    """Python drops an exception raised while it runs a finalizer (a sympy solve went on
    20 minutes past its 0.5 s budget): the budget raises again until its block ends, and
    leaves no timer behind."""
    started = time.process_time()
    with pytest.raises(OverBudget):
        with cpu_budget(0.05):
            try:
                _spin(5.0)
            except OverBudget:
                pass                            # lost, as in a finalizer
            _spin(5.0)                          # stopped again
    assert time.process_time() - started < 2.0
    _spin(0.2)                                  # nothing raised after the block


def test_an_inner_budget_that_ran_out_gives_the_outer_one_its_rest():
    with pytest.raises(OverBudget):
        with cpu_budget(0.3):
            with pytest.raises(OverBudget):
                with cpu_budget(0.05):
                    _spin(5.0)
            started = time.process_time()
            _spin(5.0)
    assert 0.15 < time.process_time() - started < 1.0


def test_off_the_main_thread_the_step_runs_unbounded():
    done = []

    def step():
        with cpu_budget(0.01):
            _spin(0.1)
        done.append(True)

    thread = threading.Thread(target=step)
    thread.start()
    thread.join()
    assert done == [True]
