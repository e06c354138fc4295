"""Studies written as steps, so that many of them share engine calls.

A study's steps are a generator that yields a list of :class:`~dtcalc.sim.oblique.ObliqueJob` and
:class:`~dtcalc.sim.headon.HeadOnJob` (the collisions it needs next), is sent their results
(:class:`~dtcalc.sim.oblique.ObliqueCollisions`, :class:`~dtcalc.sim.headon.Collisions`, one per job) and
returns its outcome. :func:`run_steps` runs one study; :func:`run_together` runs many in
lockstep, the jobs of every study still running in one :func:`~dtcalc.sim.oblique.collide_oblique_many`
and one :func:`~dtcalc.sim.headon.collide_many` call a round, which pool the lanes alike across studies
(``check`` judges all the collisions of a deck so); :func:`lockstep` makes many studies the steps of one. The
outcomes are those of each study run alone, to the last digit.
"""

from __future__ import annotations

# an oblique lane step counted as this many head-on ones by a Meter (measured in check's rounds on decks of
# tests/decks: 10–60 times the head-on engine's time per lane step; the studies' own estimates count 10)
OBLIQUE_LANE_WEIGHT = 40.0


def run_steps(steps):
    """The outcome of one study's ``steps``."""
    return run_together([steps])[0]


def run_together(studies, meter=None) -> list:
    """The outcome of each study of ``studies`` (generators of steps), run in lockstep; a :class:`Meter`, where
    given, is told the work of every engine call as it ends."""
    steps = lockstep(studies)
    try:
        jobs = next(steps)
        while True:
            jobs = steps.send(_collide(jobs, meter))
    except StopIteration as done:
        return done.value


class Meter:
    """The work done of a run estimated at ``total`` head-on engine lane steps, told to ``progress(fraction,
    total)`` (the callback of :func:`~dtcalc.sim.headon.collide`) as it is done: the fraction never goes back,
    and stays below 1 until :meth:`finish` (where the estimate was short, it waits at :data:`WAIT_AT`)."""

    WAIT_AT = 0.97

    def __init__(self, progress, total: float):
        self.progress, self.total = progress, max(float(total), 1.0)
        self.done = 0.0
        self.shown = 0.0
        progress(0.0, self.total)

    def add(self, lane_steps: float) -> None:
        """``lane_steps`` more done."""
        self.done += float(lane_steps)
        fraction = min(self.done / self.total, self.WAIT_AT)
        if fraction > self.shown + 1e-3:  # (a thousandth at least: a bar's redraw per engine report is wasted)
            self.shown = fraction
            self.progress(fraction, self.total)

    def part(self, cost: float = 1.0):
        """The ``progress(fraction, lane_steps)`` callback of one engine call whose lane steps cost ``cost`` head-on
        ones each: what it reports as done is added here."""
        told = [0.0]

        def report(fraction, steps):
            now = float(fraction) * float(steps) * cost
            self.add(max(now - told[0], 0.0))
            told[0] = max(told[0], now)

        return report

    def finish(self) -> None:
        self.shown = 1.0
        self.progress(1.0, self.total)


def lockstep(studies):
    """``studies`` (generators of steps) as the steps of one study, run in lockstep: each round asks the jobs of
    every study still running, and the outcome is each one's. A round's results are sent to the studies in the
    order given, so that a study may use what one before it has set in the same round (``check`` judges a step
    in the round of the references its judgement reads)."""
    studies = list(studies)
    outcomes = [None] * len(studies)
    pending = {}
    for k, steps in enumerate(studies):
        _advance(k, steps, None, pending, outcomes)
    while pending:
        order = list(pending)
        results = yield [job for k in order for job in pending[k]]
        asked, pending = pending, {}
        start = 0
        for k in order:
            stop = start + len(asked[k])
            _advance(k, studies[k], results[start:stop], pending, outcomes)
            start = stop
    return outcomes


def _collide(jobs, meter=None) -> list:
    """The results of ``jobs``, head-on (:class:`~dtcalc.sim.headon.HeadOnJob`) and oblique ones
    (:class:`~dtcalc.sim.oblique.ObliqueJob`), each kind pooled in its engine's calls (told to ``meter``)."""
    from .headon import HeadOnJob, collide_many

    head_on = [k for k, job in enumerate(jobs) if isinstance(job, HeadOnJob)]
    oblique = [k for k, job in enumerate(jobs) if not isinstance(job, HeadOnJob)]
    results = [None] * len(jobs)
    if head_on:
        for k, result in zip(head_on, collide_many([jobs[k] for k in head_on], meter), strict=True):
            results[k] = result
    if oblique:
        from .oblique import collide_oblique_many  # (only when a study needs an oblique collision)

        for k, result in zip(oblique, collide_oblique_many([jobs[k] for k in oblique], meter), strict=True):
            results[k] = result
    return results


def _advance(k, steps, results, pending, outcomes):
    """Send ``results`` to study ``k`` (None: start it) and note what it asks next, or its outcome."""
    try:
        jobs = next(steps) if results is None else steps.send(results)
        while not jobs:  # a round that needs no collision
            jobs = steps.send([])
        pending[k] = list(jobs)
    except StopIteration as done:
        outcomes[k] = done.value
