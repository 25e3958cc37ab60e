"""Ctrl-C (SIGINT) interrupts a long run with KeyboardInterrupt, and the process goes on."""

import os
import signal
import threading
import time

import pytest

import rotorsim

# A start-up to 10 000 rpm held for a day of simulated time: minutes of work, no rub.
LONG = {"solver.end_time_s": 86400.0, "solver.output_step_s": 1.0}


@pytest.fixture(autouse=True)
def python_handles_sigint():
    """Python's own SIGINT handler for the test. A process started with SIGINT ignored (a
    shell's background job: `cmd &` without job control) keeps it ignored, and Python then
    installs no handler, so the signal below would do nothing."""
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, before)


def send_sigint_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.parametrize("call", ["run", "sweep"])
def test_ctrl_c_interrupts_a_long_run(call):
    case = rotorsim.Case.paper("fig8-torsion-stiff").with_(**LONG)
    timer = send_sigint_after(0.5)
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt) as caught:
            if call == "run":
                rotorsim.run(case)
            else:
                rotorsim.sweep(case, {"stator.clearance_m": [1e-3, 2e-3, 3e-3]}, as_pandas=False)
    finally:
        timer.cancel()
    assert time.monotonic() - started < 5.0, "stopped within a step or so of the signal"
    # rotorsim.Interrupted is the KeyboardInterrupt, carrying the partial run.
    assert isinstance(caught.value, rotorsim.Interrupted)
    if call == "run":
        r = caught.value.result
        assert r.outcome == "interrupted" and 0 < r.t[-1] < 86400.0 and len(r) == len(r.t)
        assert r.summary["stop_time_s"] >= r.t[-1]
    # The process, the module and its threads are fine afterwards.
    assert rotorsim.run(rotorsim.Case.paper("fig8-torsion-stiff").with_(**{"solver.end_time_s": 1.0})).outcome == "completed"


def test_runs_release_the_gil():
    """A Python thread keeps running while a long run computes."""
    case = rotorsim.Case.paper("fig8-torsion-stiff").with_(**{"solver.end_time_s": 400.0, "solver.output_step_s": 0.1})
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=tick)
    t.start()
    try:
        started = time.monotonic()
        rotorsim.run(case)
        elapsed = time.monotonic() - started
    finally:
        stop.set()
        t.join()
    assert elapsed > 0.2, "long enough to measure"
    during = [x for x in ticks if started <= x <= started + elapsed]
    # Held GIL: next to no ticks; released: most of them (a loose bound for a loaded machine).
    assert len(during) > max(5, 0.1 * elapsed / 0.005)
