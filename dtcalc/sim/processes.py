"""Work done in forked child processes, its result sent back through a pipe.

A child is only ever a way to run the same work sooner: where none can be started (no ``fork`` on
this system, ``DTCALC_WORKERS=1``, or ``fork`` failed) or where it fails, the caller runs the work
itself, so that an error is raised, and a result computed, in this process exactly as without one.
"""

from __future__ import annotations

import itertools
import os

from ..errors import InvalidInput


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


def start(work):
    """A child process that runs ``work()`` and writes its result to a pipe, for :func:`finish` (None: it
    could not be started)."""
    import pickle

    if not hasattr(os, "fork"):
        return None
    try:
        read, write = os.pipe()
        pid = os.fork()
    except OSError:
        return None
    if pid == 0:  # the child: its result, or nothing (then the parent runs the work), and out without clean-up
        status = 1
        try:
            os.close(read)
            data = pickle.dumps(work(), protocol=pickle.HIGHEST_PROTOCOL)
            with os.fdopen(write, "wb") as pipe:
                pipe.write(data)
            status = 0
        finally:
            os._exit(status)
    os.close(write)
    return pid, read


def share_out(queues, run) -> dict:
    """``run(k)`` for every k of ``queues`` (a list of work per process, this process's first, each costliest
    first), by this process and a child per other queue, as {k: result}. Each process runs the items of its
    own queue not yet taken, in order, and then takes the last not yet taken of the others' queues, so that
    none is idle while another has work still queued, whatever the items' costs turn out to be (an item is
    taken once, under a lock: a byte in a pipe). The items a child took but did not finish (it failed) have
    no result: the caller runs them."""
    import mmap

    size = 1 + max((k for queue in queues for k in queue), default=0)
    taken = mmap.mmap(-1, size)  # (anonymous and shared: what any process has taken)
    lock, unlock = os.pipe()  # (one byte in it: the process that reads it holds the lock until it writes it back)
    os.write(unlock, b"\0")

    def take(k) -> bool:
        os.read(lock, 1)
        try:
            free = taken[k] == 0
            taken[k] = 1
        finally:
            os.write(unlock, b"\0")
        return free

    def work(p) -> dict:
        others = [queues[(p + j) % len(queues)] for j in range(1, len(queues))]
        order = itertools.chain(queues[p], *(reversed(queue) for queue in others))
        return {k: run(k) for k in order if take(k)}

    try:
        children = [start(lambda p=p: work(p)) for p in range(1, len(queues)) if queues[p]]
        results = work(0)
        for child in children:
            result = finish(child)
            if result is not FAILED:
                results.update(result)
    finally:
        os.close(lock)
        os.close(unlock)
        taken.close()
    return results


FAILED = object()  # what finish gives for a child that failed or was not started
_unreaped: list[int] = []  # children whose result is read, not yet waited for (see finish)


def finish(child):
    """The result a child of :func:`start` wrote; :data:`FAILED` where it failed or was not started (``child``
    None). A child that wrote its whole result is not waited for: it is reaped later (:func:`_reap`), so that
    this process goes on while the system tears the child down (some milliseconds for a large process)."""
    import pickle

    if child is None:
        return FAILED
    pid, read = child
    with os.fdopen(read, "rb") as pipe:
        data = pipe.read()
    if not data:  # (it failed before writing: nothing to gain by not waiting)
        os.waitpid(pid, 0)
        return FAILED
    _unreaped.append(pid)
    _reap()
    try:
        return pickle.loads(data)  # (a result cut short, by a child killed while writing, does not load)
    except Exception:
        return FAILED


def _reap():
    """Wait for the children of :data:`_unreaped` that have ended, without blocking."""
    for pid in list(_unreaped):
        try:
            ended, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:  # (reaped already)
            ended = pid
        if ended:
            _unreaped.remove(pid)


__all__ = ["FAILED", "finish", "share_out", "start", "workers"]
