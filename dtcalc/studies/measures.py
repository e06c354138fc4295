"""The errors of a step, lane by lane, against the same collision converged in the step (the reference):
the normal α (eq 20's, against the converged e_n), the Coulomb-scaled α_t, the rebound error ε (the judged
one) and the spin error (reported)."""

from __future__ import annotations

import math

import numpy as np


def normal_error(restitution_sim, normal_after_ref, normal_before):
    """α_n (%): the normal restitution of each lane against the converged collision's, |e_n − e_n,ref|/e_n,ref.

    With friction the normal follows the turning line of centres and the tangential force leans on
    it, so even the converged e_n departs from ζ at grazing angles (0.722 against 0.75 at 85° for the
    paper's balls, μ = 0.3): judged against ζ (eq 20) that physics would read as an error of the
    step. Head-on, e_n,ref = ζ exactly and α_n is eq 20's α. Where the line of centres turns so far
    during a long grazing contact that the bodies still close along the first normal after it (e_n,ref
    < 0: in.pour.2d's grains at 85°), the error is taken against |e_n,ref|, so that it is never negative."""
    ref = -normal_after_ref / normal_before
    return np.abs(np.asarray(restitution_sim) - ref) / np.abs(ref) * 100.0


def tangential_error(impulse, impulse_ref, normal_impulse_ref, friction):
    """α_t (%) of each lane, |J_t − J_t(ref)|/(μ·|J_n(ref)|); None where μ = 0 or J_n(ref) = 0."""
    scale = abs(friction * normal_impulse_ref)
    if scale == 0.0:
        return None
    return np.abs(np.asarray(impulse) - impulse_ref) / scale * 100.0


def rebound_error(normal_after, tangential_after, rebound_ref):
    """ε (%) of each lane: |v′ − v′(ref)|/|v′(ref)|, v′ the relative velocity of the centres after the
    collision (components along n₀ and t₀, m/s), ``rebound_ref`` v′(ref) as (normal, tangential)."""
    n_ref, t_ref = rebound_ref
    size = math.hypot(n_ref, t_ref)
    change = np.hypot(np.asarray(normal_after) - n_ref, np.asarray(tangential_after) - t_ref)
    return change / (size or 1.0) * 100.0


def spin_error(impulse, impulse_ref):
    """The relative error of the tangential impulse, and so of the spin each body leaves with (%),
    |J_t − J_t(ref)|/|J_t(ref)|; None where J_t(ref) = 0. Reported, not judged."""
    if impulse_ref == 0.0:
        return None
    return np.abs(np.asarray(impulse) - impulse_ref) / abs(impulse_ref) * 100.0
