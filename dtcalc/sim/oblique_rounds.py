"""A round of oblique engine calls: the lanes of many jobs put into calls of like lengths and kinds, the
calls shared out among worker processes where the round is large enough (:mod:`dtcalc.sim.processes`), each
call driven, and its results scattered back into its jobs'.
"""

from __future__ import annotations

import math

import numpy as np

from . import processes
from .lanes import drive
from .oblique_lanes import MAX_LANES

PARALLEL_FROM = 5e6  # lane steps of a round of calls from which they are shared out among worker processes
MIN_SPLIT_LANES = 1024  # a call split for an even share keeps at least this many lanes


def _in_workers(calls, meter=None) -> list:
    """``calls`` (lanes kind, members) as (lanes class, members, results), shared out among worker processes
    where the round is large enough to gain by it (results None where not: the caller runs those). A call of
    more than its share of the round's work is split into calls of fewer lanes first; the calls of one kind
    that a process would run are merged into one (:func:`_shares`). The merged calls go costliest first to
    :func:`~dtcalc.sim.processes.share`, which has this process take the cheapest while the workers take the
    costliest, so that a process that ends early takes what is left (the estimates of the calls' costs miss
    by a third either way on a busy machine). The lanes are independent, so the results are those of one
    process to the last digit. A :class:`~dtcalc.sim.steps.Meter` is told each call's work as its result comes
    back (those the caller runs, by the caller)."""
    count = processes.workers()
    total = sum(_work(kind[0], members) for kind, members in calls)
    if count < 2 or total < PARALLEL_FROM:
        return [(cls, members, None) for cls, members in _shares(calls, 1)[0]]
    share = total / (2 * count)  # no call whose lanes' work is more than half a worker's share, …
    pieces = [math.ceil(_work(kind[0], members, own_steps=0.0) / share) for kind, members in calls]
    calls = [piece for call, n in zip(calls, pieces, strict=True) for piece in _split(call, n)]
    # (… its own steps, which every piece pays again, left out: a call that has many steps but few lanes stays whole)
    merged = sorted((call for mine in _shares(calls, count) for call in mine), key=lambda call: -_work(*call))
    from .steps import OBLIQUE_LANE_WEIGHT

    if meter is None:
        results = processes.share(_drive_alone, merged)
    else:  # (a call run here reports as it goes; one a worker ran, its estimated work once its result is in)
        costs = [OBLIQUE_LANE_WEIGHT * _lane_steps(members) for _, members in merged]
        results = processes.share(_drive_alone, merged, done=lambda k: meter.add(costs[k]),
                                  here=lambda call: _drive(*call, meter.part(OBLIQUE_LANE_WEIGHT)))  # fmt: skip
    return [(cls, members, result) for (cls, members), result in zip(merged, results, strict=True)]


def _drive_alone(call) -> tuple:
    """:func:`_drive` of a call (lanes class, members) with no progress bar: what a worker process runs."""
    return _drive(*call, None)


def _shares(calls, count: int) -> list:
    """``calls`` (lanes kind, members) shared out among ``count`` processes as lists of (lanes class, members):
    the costliest first, each to the process whose work it raises least. A process runs the calls of one
    kind it is given as one call (up to :data:`MAX_LANES` lanes), the longer one's steps carrying the shorter
    ones' lanes, so a call of a kind held already adds only its lanes' work and the steps it runs beyond."""
    loads = [0.0] * count
    held = [{} for _ in range(count)]  # per process: kind -> the calls it runs, each [lanes, steps, members]
    for kind, members in sorted(calls, key=lambda call: -_work(call[0][0], call[1])):
        lanes, steps = sum(m.size for m in members), _steps(members)
        best = None
        for j in range(count):
            last = held[j].get(kind, [None])[-1]
            joins = last is not None and last[0] + lanes <= MAX_LANES
            added = _work(kind[0], members, own_steps=max(0.0, steps - last[1]) if joins else steps)
            if best is None or loads[j] + added < best[0]:
                best = (loads[j] + added, j, joins)
        load, j, joins = best
        loads[j] = load
        if joins:
            last = held[j][kind][-1]
            last[0], last[1] = last[0] + lanes, max(last[1], steps)
            last[2].extend(members)
        else:
            held[j].setdefault(kind, []).append([lanes, steps, list(members)])
    return [[(kind[0], call[2]) for kind, mine in share.items() for call in mine] for share in held]


def _steps(members) -> float:
    """The estimated steps of a call: those of its longest lane."""
    return max(m.longest for m in members)


def _lane_steps(members) -> float:
    """The estimated steps of a call's lanes, summed."""
    return sum(m.lane_steps for m in members)


def _work(cls, members, own_steps=None) -> float:
    """The estimated cost of a call of ``cls`` lanes, in lane steps of :class:`PairHertzMindlinLanes`: its
    lanes' steps and, for each step of its own (``own_steps``, else those of its longest lane),
    ``cls.STEP_COST`` lane steps, both weighted by ``cls.LANE_COST``."""
    own = _steps(members) if own_steps is None else own_steps
    return cls.LANE_COST * (_lane_steps(members) + cls.STEP_COST * own)


def _split(call, pieces: int) -> list:
    """``call`` as ``pieces`` calls of consecutive lanes (of at least :data:`MIN_SPLIT_LANES` each)."""
    kind, members = call
    lanes = sum(m.size for m in members)
    pieces = max(1, min(pieces, lanes // MIN_SPLIT_LANES))
    if pieces == 1:
        return [call]
    rows = np.concatenate([np.arange(m.vn0.size)[m.rows] for m in members])
    owner = np.concatenate([np.full(m.size, k) for k, m in enumerate(members)])
    steps = np.concatenate([m.steps_needed for m in members])
    out = []
    for part in np.array_split(np.arange(lanes), pieces):
        slices = []
        for mine in np.split(part, np.flatnonzero(np.diff(owner[part])) + 1):  # (a run of lanes per member)
            slices.append(_Slice(members[owner[mine[0]]].prepared, _contiguous(rows[mine]), steps[mine]))
        out.append((kind, slices))
    return out


def _chunks(members):
    """The lanes of ``members`` in calls of lanes of like lengths: a call per octave of the estimated
    steps (lanes that end within a factor two of each other, so that few calls drop lanes at many steps),
    at most :data:`MAX_LANES` lanes a call."""
    steps = np.concatenate([p.steps_needed for p in members])
    owner = np.concatenate([np.full(p.lanes.size, k) for k, p in enumerate(members)])
    local = np.concatenate([np.arange(p.lanes.size) for p in members])
    octave = np.floor(np.log2(np.maximum(steps, 1.0)))
    order = np.argsort(octave, kind="stable")  # (by octave, then as concatenated: by job, then lane)
    bounds = np.flatnonzero(np.diff(octave[order])) + 1
    for part in np.split(order, bounds):
        for start in range(0, part.size, MAX_LANES):
            lanes = part[start : start + MAX_LANES]
            chunk = []
            for run in np.split(lanes, np.flatnonzero(np.diff(owner[lanes])) + 1):  # (sorted: a run per job)
                mine = local[run]
                p = members[owner[run[0]]]
                chunk.append(_Slice(p, _contiguous(p.lanes[mine]), p.steps_needed[mine]))
            yield chunk


def _contiguous(rows):
    """``rows`` (increasing) as a slice where they are consecutive, so that reading and writing them copies a
    block (no index), else as they are."""
    return slice(int(rows[0]), int(rows[-1]) + 1) if rows[-1] - rows[0] + 1 == rows.size else rows


class _Slice:
    """Some of a prepared job's oblique lanes: ``rows`` their index in the job's arrays."""

    def __init__(self, prepared, rows, steps_needed):
        self.prepared, self.job, self.rows, self.steps_needed = prepared, prepared.job, rows, steps_needed
        self.vn0 = prepared.vn0
        self.size = rows.size if isinstance(rows, np.ndarray) else len(range(self.vn0.size)[rows])
        # (the estimated steps of its longest lane, and of all summed, which sharing out a round reads often)
        self.longest, self.lane_steps = float(np.max(steps_needed)), float(np.sum(steps_needed))

    def piece(self, name):
        """These lanes of the job's per-lane array ``name``."""
        return getattr(self.prepared, name)[self.rows]


def _drive(cls, members, progress) -> tuple:
    """Run the lanes of ``members`` (:class:`_Slice` of jobs of one lanes kind) as one engine call; their
    results, for :func:`_scatter`: the block of :data:`RESULT_ROWS` and the steps in contact."""
    first = members[0].job
    with np.errstate(all="ignore"):
        state = cls(members)
        drive(
            state,
            first.integrator,
            max_steps=first.max_steps,
            steps_needed=np.concatenate([p.steps_needed for p in members]),
            progress=progress,
            stick=first.law.name if first.law.cohesive else None,
        )
    return state.block, state.results["steps_in_contact"]


def _scatter(members, results):
    """The results of a call (its block of :data:`RESULT_ROWS` and its steps in contact), each member's into
    its job's."""
    block, steps = results
    start = 0
    for p in members:
        stop = start + p.size
        rows, out = p.rows, p.prepared.rows_out
        if isinstance(rows, slice):  # consecutive rows: one block copied
            out[:, rows] = block[:, start:stop]
        else:  # (row by row: an index over two axes costs half as much again)
            for to, row in zip(out, block, strict=True):
                to[rows] = row[start:stop]
        p.prepared.out["steps_in_contact"][rows] = steps[start:stop]
        start = stop
