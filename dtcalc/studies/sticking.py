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


__all__ = ["sticking_errors"]
