"""Collisions that stick (a cohesive or adhesive law at a low normal speed, as every grazing angle has): an
outcome of the collision, judged by whether the step under test gives the same outcome."""

from __future__ import annotations

import numpy as np


def sticking_errors(stuck, ref_stuck, alpha, alpha_t, epsilon):
    """α, α_t and ε of lanes where a collision sticks (a cohesive law), by the definition of the rebound error
    (bodies that move together leave with the relative velocity 0):

    - the converged collision sticks and so does the lane's: the same outcome, no error (0 %);
    - the lane's sticks where the converged one rebounds: ε = |0 − v′(ref)|/|v′(ref)| = 100 %, and α (e = 0)
      and α_t alike, 100 %: a failure of the step;
    - the converged one sticks where the lane's rebounds: the step changes the outcome; ε is undefined
      (|v′(ref)| = 0), counted as 100 %, a failure too.

    Elsewhere the errors are as given."""
    changed = stuck != ref_stuck
    both = stuck & ref_stuck
    return tuple(np.where(changed, 100.0, np.where(both, 0.0, x)) for x in (alpha, alpha_t, epsilon))


def reference_budget(law, impacts, times, finest) -> int:
    """The step budget of the references' lanes: four contact times at the finest step; for a cohesive law, as
    long as a lane may run before it is called stuck (:data:`~dtcalc.sim.lanes.STICK_AFTER` times its estimate)."""
    budget = int(finest * 4) + 1000
    if law.cohesive:
        from ..sim.lanes import STICK_AFTER

        with np.errstate(all="ignore"):
            estimate = np.asarray(law.duration(np.array([i.normal for i in impacts])), dtype=float) / times * finest
        budget = max(budget, int(STICK_AFTER * (float(np.nanmax(estimate)) + 2.0)) + 1000)
    return budget


def outcome_errors(stuck, ref_stuck: bool, alpha, alpha_t, epsilon):
    """α, α_t (None where undefined) and ε of one impact's lanes (``stuck`` per lane, None: none) against a
    reference that sticks or not, by :func:`sticking_errors`; as given where nothing sticks."""
    if not ref_stuck and (stuck is None or not np.any(stuck)):
        return alpha, alpha_t, epsilon
    stuck = np.zeros(np.shape(alpha), dtype=bool) if stuck is None else np.asarray(stuck)
    judged_t = np.zeros(np.shape(alpha)) if alpha_t is None else alpha_t
    alpha, judged_t, epsilon = sticking_errors(stuck, np.bool_(ref_stuck), alpha, judged_t, epsilon)
    return alpha, None if alpha_t is None else judged_t, epsilon


__all__ = ["outcome_errors", "reference_budget", "sticking_errors"]
