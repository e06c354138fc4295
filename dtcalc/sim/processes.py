"""Work shared out among worker processes: the standard library's pool, kept for the process's life.

A worker is only ever a way to run the same work sooner: the results are those of one process to the last
digit, and a worker's error is raised here as it was raised there. ``DTCALC_WORKERS=1`` runs everything in
this process; a worker that dies (killed, out of memory) is a :class:`WorkerDied`, never a hang; when this
process is interrupted (Ctrl-C) while workers run, they are ended before the interrupt goes on (after a
worker's error they are kept, idle, for the next round); and they end with this process.

The start method (:func:`_context`): *fork* where this process runs no other thread when the pool starts
(on Linux, where fork is the default: the workers start at once, with nothing to import), else *spawn*
(a fresh interpreter each). Never a fork beside another thread: rich's progress thread may be running when
the workers start, and a fork copies a process with its threads' locks in whatever state they were (Python
3.12 warns on it). A fork pool starts all its workers as it is made, in the calling thread, before its own
threads start (:func:`_pool`); the pool is then kept for the process's life, so no later fork happens
beside a thread. ``forkserver`` would be as safe, but its first call waits for its server to import dtcalc.
"""

from __future__ import annotations

import atexit
import collections
import contextlib
import os
import sys
import threading
import time

from ..errors import DtcalcError, ExitStatus, InvalidInput


class WorkerDied(DtcalcError, RuntimeError):
    """A worker process ended without sending its result back (killed, out of memory, ``os._exit``)."""

    exit_status = ExitStatus.SIMULATION_FAILED


def workers() -> int:
    """Worker processes for a round of engine calls: ``DTCALC_WORKERS``, else the cores this process may run
    on (at most 8; 1: none, the calls run in this process)."""
    value = os.environ.get("DTCALC_WORKERS")
    if value is not None:
        try:
            return max(1, int(value))
        except ValueError:
            raise InvalidInput(
                "workers", value, "DTCALC_WORKERS must be a whole number of worker processes (1: none)"
            ) from None
    return min(8, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)


_POOL: dict = {}  # workers() -> the pool of that many worker processes (one at a time)
_LOCK = threading.Lock()
_POOL_EVER: list = []  # [True] once a pool was made here (its shutdown then registered with atexit)
_WORKERS: set = set()  # every worker process started and not yet ended here (see _remember_workers)


def _pool(count: int):
    """The pool of ``count`` worker processes, started where there is none of that size (spawned workers
    start as work needs them, forked ones at once)."""
    from concurrent.futures import ProcessPoolExecutor

    with _LOCK:
        pool = _POOL.get(count)
        if pool is None:
            for old in _POOL.values():
                old.shutdown(wait=True)
            _POOL.clear()
            context = _context()
            if not _POOL_EVER:  # (ended before the interpreter tears its modules down: no noise at exit)
                atexit.register(shutdown)
                _POOL_EVER.append(True)
            pool = _POOL[count] = ProcessPoolExecutor(count, mp_context=context, initializer=_in_worker)
            if context.get_start_method() == "fork":  # (all its workers forked now, while no other thread runs)
                pool.submit(int)
            _remember_workers(pool)
        return pool


def _remember_workers(pool):
    """Keep the pool's worker processes known here: a pool broken by a worker's death forgets its own table
    before its other workers have ended, and :func:`end_workers` must still end and reap every one."""
    _WORKERS.update((getattr(pool, "_processes", None) or {}).values())


def _context():
    """The start method of the workers (why: the module's docstring)."""
    import multiprocessing

    alone = threading.active_count() == 1 and sys.platform.startswith("linux")
    return multiprocessing.get_context("fork" if alone else "spawn")


def _submit(pool, function, args):
    """``function(*args)`` (through :func:`_call`) handed to ``pool``, whose spawned workers start as work is
    handed to them: they start with the main module unseen, as the work they run never needs it (a script
    that calls dtcalc with no ``if __name__ == "__main__"`` would otherwise be run again by every worker)."""
    with _LOCK, _main_unseen():
        future = pool.submit(_call, function, args)
        _remember_workers(pool)  # (spawned workers start as work is handed to them)
        return future


@contextlib.contextmanager
def _main_unseen():
    main = sys.modules.get("__main__")
    if main is None:
        yield
        return
    path, spec = main.__dict__.pop("__file__", None), getattr(main, "__spec__", None)
    main.__spec__ = None
    try:
        yield
    finally:
        main.__spec__ = spec
        if path is not None:
            main.__file__ = path


def _in_worker():
    """A worker's start: Ctrl-C is the parent's to handle (the terminal sends it to the whole group, and the
    parent ends its workers), a worker starts no workers of its own, and it ends with its parent (killed, or
    ended by ``os._exit`` as the command line ends) rather than be left waiting for work."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    os.environ["DTCALC_WORKERS"] = "1"
    parent = os.getppid()

    def watch():  # (by the parent's pid, not its sentinel pipe: a pipe's fd, closed and reused, would end a worker)
        while os.getppid() == parent:
            time.sleep(PARENT_POLL)
        os._exit(0)

    threading.Thread(target=watch, daemon=True).start()


def started() -> bool:
    """Whether worker processes were started (and not ended since)."""
    return bool(_POOL)


def shutdown() -> bool:
    """End the worker processes once their work is done (as this process ends: the pool is kept till then).
    True where they were spawned: their pool's semaphores are then named ones, which only a normal exit of
    this process releases (else multiprocessing's resource tracker warns of them on stderr)."""
    with _LOCK:
        pools = list(_POOL.values())
        _POOL.clear()
    spawned = False
    for pool in pools:
        spawned = spawned or pool._mp_context.get_start_method() != "fork"  # (the context it was given)
        pool.shutdown(wait=True)
    with _LOCK:
        _WORKERS.clear()  # (joined by their pools' shutdown)
    return spawned


def end_workers():
    """End the pool's worker processes at once (none is left alive), whatever they are running."""
    with _LOCK:
        pools = list(_POOL.values())
        _POOL.clear()
        for pool in pools:
            _remember_workers(pool)  # (the pool's own table: no public one)
        children = list(_WORKERS)
        _WORKERS.clear()
    for child in children:
        with contextlib.suppress(ValueError):  # (a process object closed already: ended)
            child.terminate()
    for pool in pools:
        pool.shutdown(wait=False, cancel_futures=True)
    for child in children:
        with contextlib.suppress(ValueError):
            child.join(5.0)
            if child.is_alive():
                child.kill()
                child.join()


def _died() -> WorkerDied:
    """The error of a pool a worker of which died (the pool's other workers ended with it)."""
    end_workers()
    return WorkerDied(
        "a worker process ended without its result (killed, or out of memory?); DTCALC_WORKERS=1 runs the "
        "work in this process"
    )


class _Failed:
    """A worker's exception, sent back whole: an exception whose ``__init__`` takes other arguments than its
    ``args`` (most of dtcalc's) does not survive pickle's own round trip."""

    def __init__(self, exc: BaseException):
        import traceback

        self.kind, self.args, self.state = type(exc), exc.args, dict(getattr(exc, "__dict__", {}))
        self.trace = "".join(traceback.format_exception(exc))

    def rebuilt(self) -> BaseException:
        try:
            exc = self.kind.__new__(self.kind, *self.args)
            exc.args = self.args
            exc.__dict__.update(self.state)
        except Exception:  # (an exception that cannot be rebuilt so: said in a line)
            exc = WorkerDied(f"a worker process failed: {self.kind.__name__}: {self.args}")
        exc.__cause__ = _RemoteTraceback(self.trace)
        return exc


class _RemoteTraceback(Exception):
    def __str__(self) -> str:
        return "\n" + self.args[0]


def _call(function, args):
    """``function(*args)`` in a worker: its result, or its exception as a :class:`_Failed`."""
    try:
        return False, function(*args)
    except Exception as exc:
        return True, _Failed(exc)


PARENT_POLL = 0.5  # s: a worker looks this often whether its parent is still there
WAKE_EVERY = 0.2  # s: a wait for a worker wakes this often, so that a Ctrl-C reaches this process at once


def _outcome(future):
    """The result of a future of :func:`_call`, or its worker's exception raised. The wait wakes every
    :data:`WAKE_EVERY` s: a signal the system hands to another thread of this process (Ctrl-C sent to the
    process, not to its main thread) is then handled by the main thread within that time, not once the
    worker is done."""
    from concurrent.futures import wait
    from concurrent.futures.process import BrokenProcessPool

    while not wait([future], timeout=WAKE_EVERY).done:
        pass
    try:
        failed, value = future.result()
    except BrokenProcessPool:
        raise _died() from None
    if failed:
        raise value.rebuilt()
    return value


class Background:
    """``function(*args)`` run in a worker process while this one goes on (``function`` and ``args``
    picklable: a module's function); :meth:`result` waits for it."""

    def __init__(self, function, *args):
        self._future = _submit(_pool(workers()), function, args)

    def result(self):
        """The function's result, or its exception raised here; where this process is interrupted while it
        waits, the workers are ended first."""
        try:
            return _outcome(self._future)
        except Exception:
            raise
        except BaseException:
            end_workers()
            raise

    def abandon(self):
        """Ended, where it still runs: this process raised and will not wait for it."""
        if not self._future.done():
            end_workers()


def share(function, items, done=None, here=None) -> list:
    """``[function(item) for item in items]`` (``items`` costliest first; ``function`` a module's function,
    it and the items picklable), shared out among this process and ``workers() − 1`` worker processes: the
    workers take the items from the front, one at a time as each is free, and this process takes them from
    the back, so that none is idle while another item is left, whatever the items' costs turn out to be.
    Where an item fails, no further one starts; the error of the first failed item (in ``items``' order) is
    raised once those running have ended (the workers, then idle, are kept for the next round: a worker of
    the pool may be running a :class:`Background` beside it). Where this process is interrupted, the workers
    are ended first. For a progress bar: ``here``, where given, is what this process runs instead of
    ``function`` (the same result; it may report as it goes), and ``done(k)`` is called in this thread once
    the result of item ``k`` a worker ran is in, as this thread next looks."""
    count = workers()
    here = function if here is None else here
    if count < 2 or len(items) < 2:
        return [here(item) for item in items]
    left = collections.deque(enumerate(items))
    lock = threading.Lock()
    results, failures = {}, {}

    def take(front: bool):
        with lock:
            if not left:
                return None
            return left.popleft() if front else left.pop()

    def stop():
        with lock:
            left.clear()

    feeder = threading.Thread(
        target=_feed, args=(_pool(count), function, count - 1, take, stop, results, failures), daemon=True
    )
    feeder.start()
    told = set()  # the items run here, and those a worker ran whose result was told to ``done``

    def tell():
        for k in [k for k in list(results) if k not in told] if done is not None else ():
            told.add(k)
            done(k)

    try:
        while (item := take(front=False)) is not None:
            try:
                told.add(item[0])
                results[item[0]] = here(item[1])
            except Exception as exc:
                failures[item[0]] = exc
                stop()
            tell()
        while feeder.is_alive():  # (woken every WAKE_EVERY s: see _outcome)
            feeder.join(WAKE_EVERY)
            tell()
    except BaseException:
        stop()
        end_workers()
        raise
    if failures:
        raise failures[min(failures)]
    return [results[k] for k in range(len(items))]


def _feed(pool, function, slots, take, stop, results, failures):
    """The workers' side of :func:`share` (a thread of this process): an item to each free worker, until none
    is left; each result, or failure, filed by the item's place."""
    from concurrent.futures import FIRST_COMPLETED, wait

    running = {}
    while True:
        while len(running) < slots and (item := take(front=True)) is not None:
            try:
                running[_submit(pool, function, (item[1],))] = item[0]
            except RuntimeError:  # (a pool broken already, or ended: a worker died)
                failures[item[0]] = _died()
                stop()
        if not running:
            return
        done, _ = wait(running, return_when=FIRST_COMPLETED)
        for future in done:
            k = running.pop(future)
            try:
                results[k] = _outcome(future)
            except Exception as exc:
                failures[k] = exc
                stop()


__all__ = ["Background", "WorkerDied", "end_workers", "share", "shutdown", "started", "workers"]
