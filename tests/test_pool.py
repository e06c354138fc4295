"""The worker processes (dtcalc.sim.processes): the same results in the same order, a worker's error raised
here, a worker's death a clear error, and no worker left alive when this process is interrupted.

The work handed to a worker is a module's function (a worker is a fresh interpreter that imports it by
name): those of this module below, each of which tells a worker from this process by DTCALC_WORKERS, which
a worker sets to 1 for itself and the tests set to 2 here.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import threading
import time

import pytest

from dtcalc.errors import BadInputFile, InvalidInput
from dtcalc.sim import processes


def _in_a_worker() -> bool:
    return os.environ.get("DTCALC_WORKERS") == "1"


def _pid_after(delay: float) -> int:
    time.sleep(delay)
    return os.getpid()


def _square(x: int) -> int:
    return x * x


def _fails_in_a_worker(k: int) -> int:
    if _in_a_worker():
        raise BadInputFile("deck.liggghts", 7 + k, "a worker's error")
    return k


def _dies_in_a_worker(how: str) -> int:
    if _in_a_worker():
        if how == "exit":
            os._exit(3)
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(0.2)
    return 0


def _sleeps_in_a_worker_and_is_interrupted_here(k: int) -> int:
    if _in_a_worker():
        time.sleep(60)
    time.sleep(1.0)  # (the worker is at its item by now)
    raise KeyboardInterrupt


def _children_left(timeout: float = 10.0) -> list:
    """The child processes still alive ``timeout`` s from now at the latest (a worker ended a moment ago may still
    be on its way out under a loaded machine: ended, not yet reaped)."""
    deadline = time.monotonic() + timeout
    while (children := multiprocessing.active_children()) and time.monotonic() < deadline:
        time.sleep(0.05)
    return children


@pytest.fixture(autouse=True)
def _two_workers(monkeypatch):
    monkeypatch.setenv("DTCALC_WORKERS", "2")
    yield
    processes.shutdown()
    assert _children_left() == []


def test_share_gives_every_items_result_in_order_the_first_from_a_worker_the_last_from_here():
    # (the workers take items from the front, this process from the back; the first is handed to a worker
    # before this process takes any)
    pids = processes.share(_pid_after, [0.3, 0.3, 0.3, 0.3])
    assert pids[0] != os.getpid()
    assert pids[-1] == os.getpid()
    assert processes.share(_square, list(range(7))) == [0, 1, 4, 9, 16, 25, 36]


def test_with_one_worker_everything_runs_in_this_process(monkeypatch):
    processes.shutdown()  # (a pool an earlier test of this process left to the interpreter's end: -n's workers)
    monkeypatch.setenv("DTCALC_WORKERS", "1")
    assert processes.share(_pid_after, [0.0, 0.0, 0.0]) == [os.getpid()] * 3
    assert not processes.started()


def test_a_workers_error_is_raised_here_and_not_run_again_here():
    with pytest.raises(BadInputFile, match=r"^deck\.liggghts:7: a worker's error$") as raised:
        processes.share(_fails_in_a_worker, [0, 1, 2])
    assert raised.value.line == 7  # (item 0: a worker's; had it been run again here, it would not have failed)
    with pytest.raises(BadInputFile, match=r"^deck\.liggghts:9: a worker's error$"):
        processes.Background(_fails_in_a_worker, 2).result()


def test_a_workers_error_of_a_refusal_keeps_its_fields():
    with pytest.raises(InvalidInput, match="DTCALC_WORKERS must be a whole number") as raised:
        processes.Background(_refusal).result()
    assert raised.value.quantity == "workers"


def _refusal():
    raise InvalidInput("workers", "two", "DTCALC_WORKERS must be a whole number of worker processes (1: none)")


@pytest.mark.parametrize("how", ["exit", "kill"])
def test_a_workers_death_is_a_clear_error_with_no_hang_and_the_next_round_runs(how):
    started = time.monotonic()
    with pytest.raises(processes.WorkerDied, match="a worker process ended without its result"):
        processes.share(_dies_in_a_worker, [how, how, how])
    with pytest.raises(processes.WorkerDied, match="a worker process ended without its result"):
        processes.Background(_dies_in_a_worker, how).result()
    assert time.monotonic() - started < 60.0
    assert _children_left() == []
    assert processes.share(_square, [3, 4, 5]) == [9, 16, 25]  # (a new pool)


def test_an_interrupt_here_while_a_worker_runs_ends_the_worker_and_goes_on():
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        processes.share(_sleeps_in_a_worker_and_is_interrupted_here, [0, 1])
    assert time.monotonic() - started < 30.0  # (the worker's minute not waited for)
    assert _children_left() == []


@pytest.fixture
def _ctrl_c_raises():
    """Python's own Ctrl-C handler for the test (a run a shell started in the background inherits SIGINT
    ignored, and Python then installs none), the one before restored after."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.mark.usefixtures("_ctrl_c_raises")
def test_ctrl_c_while_waiting_for_a_background_worker_ends_it_and_goes_on():
    background = processes.Background(_pid_after, 60.0)
    assert processes.Background(_pid_after, 0.0).result() != os.getpid()  # (the pool is up and its workers busy)
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))  # (Ctrl-C, to this process alone)
    timer.start()
    started = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            background.result()
    finally:
        timer.cancel()
    assert time.monotonic() - started < 30.0
    assert _children_left() == []


def test_a_workers_count_that_is_no_whole_number_is_refused(monkeypatch):
    monkeypatch.setenv("DTCALC_WORKERS", "two")
    with pytest.raises(InvalidInput, match="DTCALC_WORKERS must be a whole number"):
        processes.workers()
    monkeypatch.setenv("DTCALC_WORKERS", "3")
    assert processes.workers() == 3


def test_a_record_handed_to_a_worker_comes_back_equal_and_immutable():
    import pickle

    from dtcalc.bodies import Body

    body = Body(radius=0.01, density=2500.0)
    again = pickle.loads(pickle.dumps(body))
    assert again == body and type(again) is Body
    with pytest.raises(AttributeError, match="immutable"):
        again.radius = 1.0
    assert processes.Background(_radius_of, body).result() == 0.01


def _radius_of(body) -> float:
    return body.radius


def test_beside_another_thread_the_workers_are_spawned_not_forked_with_the_same_results():
    stop = threading.Event()
    other = threading.Thread(target=stop.wait)  # (as rich's progress thread)
    other.start()
    try:
        assert processes._context().get_start_method() == "spawn"
        pids = processes.share(_pid_after, [0.3, 0.3, 0.3, 0.3])
        assert pids[0] != os.getpid() and pids[-1] == os.getpid()
        assert processes.share(_square, list(range(5))) == [0, 1, 4, 9, 16]
    finally:
        stop.set()
        other.join()


def test_alone_on_linux_the_workers_are_forked():
    if not sys.platform.startswith("linux"):
        assert processes._context().get_start_method() == "spawn"
    else:
        assert threading.active_count() == 1
        assert processes._context().get_start_method() == "fork"
