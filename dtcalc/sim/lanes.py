"""One driver for the lanes of both engines: the step budget, lanes dropped as they end, non-finite
states and progress.

A state of lanes provides, besides the integrator's operations (:mod:`~dtcalc.sim.integrators`):
``count`` (lanes still running), ``ended()`` (the mask of lanes whose contact ended in the last step,
or None; it raises :class:`~dtcalc.errors.NonFiniteState` for a state that overflowed), ``finish(mask,
step)`` (record those lanes' results and drop them: None; or drop some, the ended ones among them or not,
and return the index of the lanes it keeps) and ``check_finite(step)``. Lanes that can stick one by one
(the oblique ones) provide ``stick(mask)`` too: the lanes of ``mask`` are stuck, and the ``finish`` that
follows records them so.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import BodiesStick, StepBudgetExceeded
from .integrators import stepper

CHECK_EVERY = 256  # steps between the checks of finiteness and the progress reports
STICK_AFTER = 50  # a cohesive contact still on after 50 times its estimated steps has stuck


def drive(lanes, integrator: str, *, max_steps: int, steps_needed, progress=None, stick=None) -> None:
    """Advance every lane until its contact ends.

    ``steps_needed`` is each lane's estimated number of steps (for progress: the work still to do
    counts steps, not lanes); ``progress(done_fraction, lane_steps)`` is called before, now and then,
    and after. ``stick`` (the law's name, for a cohesive law) stops a run that lasts
    :data:`STICK_AFTER` times its estimate with :class:`~dtcalc.errors.BodiesStick`; lanes that can stick
    one by one (``lanes.stick``) are instead each marked stuck and dropped once they last
    :data:`STICK_AFTER` times their own estimate, and the others go on.
    """
    step_once = stepper(integrator, lanes)
    per_lane = stick is not None and hasattr(lanes, "stick")
    patience = STICK_AFTER * float(np.max(steps_needed)) if stick is not None and not per_lane else math.inf
    if per_lane:  # each lane's own patience, kept beside the lanes as they are dropped
        limits = STICK_AFTER * np.array(steps_needed, dtype=float).reshape(-1)
        first_limit = float(np.min(limits))
    if progress is not None:  # (the steps still to run, and their sum: read by the progress reports alone)
        remaining = np.array(steps_needed, dtype=float).reshape(-1)
        total, last_report = float(np.sum(remaining)), 0.0
        progress(0.0, total)
    step = 0
    while lanes.count:
        step += 1
        if step > max_steps:
            raise StepBudgetExceeded(step, max_steps, during_run=True)
        if step > patience:
            raise BodiesStick(step, stick)
        step_once()
        if step == 1:
            continue  # every lane is in contact after the first step (its first overlap (1 − φ)·v·Δt > 0)
        ended = lanes.ended(step)
        if per_lane and step > first_limit:
            stuck = step > limits
            lanes.stick(stuck)
            ended = stuck if ended is None else ended | stuck
        if ended is not None:
            kept = lanes.finish(ended, step)
            if per_lane:
                limits = limits[~ended] if kept is None else np.where(ended, math.inf, limits)[kept]
                first_limit = float(np.min(limits)) if limits.size else math.inf
            if progress is not None:
                if kept is None:  # the ended lanes dropped
                    remaining = remaining[~ended]
                else:  # the lanes ``kept`` of those held (ended ones among them kept, frozen: PairHertzMindlinLanes)
                    remaining[ended] = 0.0
                    remaining = remaining[kept]
        if step % CHECK_EVERY == 0:
            lanes.check_finite(step)
            if progress is not None:
                done = total - float(np.sum(np.maximum(remaining - step, 0.0)))
                if done - last_report > 0.01 * total:
                    progress(done / total, total)
                    last_report = done
    if progress is not None:
        progress(1.0, total)
