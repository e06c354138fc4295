"""The peak of a simulated collision: its largest overlap δ_max and normal force F_max, as the studies report them.

The engines keep both as running maxima per lane (:mod:`dtcalc.sim.headon`, :mod:`dtcalc.sim.oblique`): δ at
the end of every step, F (spring and dashpot) at every force evaluation. DEM users judge a run by its overlap;
Chung and Ooi's benchmark (2011) asks for both.
"""

from __future__ import annotations

PEAK_KEYS = ("peak_overlap", "peak_overlap_fraction", "peak_normal_force")


def peak_fields(overlap, force, effective_radius) -> dict:
    """The keys of a collision's peak: its overlap δ_max (m), δ_max/R* and its normal force F_max (N); None
    where there is none (an unstable step)."""
    return {
        "peak_overlap": overlap,
        "peak_overlap_fraction": None if overlap is None else overlap / effective_radius,
        "peak_normal_force": force,
    }


def largest_peak(rows) -> dict:
    """The largest of the peaks of ``rows`` (dicts with :func:`peak_fields`' keys and an ``angle``), each key's
    own largest, and ``peak_angle``, the angle of the largest overlap; {} without rows."""
    if not rows:
        return {}
    top = max(rows, key=lambda row: row["peak_overlap"])
    return {**{key: max(row[key] for row in rows) for key in PEAK_KEYS}, "peak_angle": top["angle"]}
