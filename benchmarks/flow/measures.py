"""The bulk measures of a cooling gas, and the error of a step against the reference, paired by seed.

Measures (from the thermo rows: time, E_tr, E_rot; linear interpolation between rows):
- ``t_half``: the time the translational energy takes to halve (the decay rate);
- ``E_tr``: the translational energy at the end time (the decay);
- ``E_rot``: the rotational energy at the end time;
- ``E_rot/E_tr``: their ratio at the end time;
- ``E_rot_early``: the rotational energy at the early time (the spin build-up).

The error of a measure at a step, for one seed, is its relative difference (%) to the same seed at the
reference step; over the seeds: the mean, and the seed spread (sample standard deviation) as the
noise band. A step is within a target when every measure's |mean| + band is within it.
"""

from __future__ import annotations

import numpy as np

MEASURES = ("t_half", "E_tr", "E_rot", "E_rot/E_tr", "E_rot_early")


def bulk(rows: np.ndarray, end: float, early: float) -> dict[str, float]:
    """The measures of one run's thermo rows (time s, E_tr J, E_rot J)."""
    t, tr, rot = rows[:, 0], rows[:, 1], rows[:, 2]
    if t[-1] < end:
        raise ValueError(f"the run ended at {t[-1]:g} s, before the end time {end:g} s")
    below = np.nonzero(tr <= 0.5 * tr[0])[0]
    if below.size == 0 or below[0] == 0:
        raise ValueError("the translational energy did not halve within the run")
    k = below[0]  # halved between rows k-1 and k
    t_half = t[k - 1] + (0.5 * tr[0] - tr[k - 1]) * (t[k] - t[k - 1]) / (tr[k] - tr[k - 1])
    tr_end, rot_end = float(np.interp(end, t, tr)), float(np.interp(end, t, rot))
    return {
        "t_half": float(t_half),
        "E_tr": tr_end,
        "E_rot": rot_end,
        "E_rot/E_tr": rot_end / tr_end,
        "E_rot_early": float(np.interp(early, t, rot)),
    }


def errors(runs: dict[int, dict[str, float]], reference: dict[int, dict[str, float]]) -> dict[str, dict]:
    """Per measure: the per-seed errors (%) of ``runs`` against ``reference`` (both by seed), their
    mean and band (the seeds' sample standard deviation)."""
    seeds = sorted(runs)
    if seeds != sorted(reference):
        raise ValueError("the step and the reference were run on different seeds")
    out = {}
    for name in MEASURES:
        each = [100.0 * (runs[s][name] - reference[s][name]) / reference[s][name] for s in seeds]
        band = float(np.std(each, ddof=1)) if len(each) > 1 else float("nan")
        out[name] = {"per_seed": each, "mean": float(np.mean(each)), "band": band}
    return out


def worst(errs: dict[str, dict]) -> float:
    """The largest |mean| + band over the measures (%): the step is within a target T when this is ≤ T."""
    return max(abs(e["mean"]) + e["band"] for e in errs.values())


def largest_within(steps: list[float], worsts: list[float], target: float) -> float | None:
    """The largest tested step below the first one that misses ``target`` (every smaller step within
    it too); None when the smallest misses."""
    best = None
    for dt, w in sorted(zip(steps, worsts, strict=True)):
        if w > target:
            break
        best = dt
    return best
