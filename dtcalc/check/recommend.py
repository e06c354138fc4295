"""The fourth stage of ``check``: the recommended step. The smallest of the pairs' accuracy steps, capped at
F·T_R, the pairs' stability limit and LIGGGHTS' skin test (§10's limits), then checked again at every pair:
lowered 0.5 % at a time until every pair passes."""

from __future__ import annotations

import math

DECK_FRACTION = "deck"  # --rayleigh-limit's default: the deck's own check/timestep/gran fraction, else 0.4
RECHECK_RATIO = 1.005  # the recommended step is lowered by this factor until every pair passes
RECHECK_MAX = 40  # … at most this many times (18 %)


def rayleigh_fraction_of(deck, rayleigh_limit=DECK_FRACTION):
    """F of the Rayleigh cap: the option's, else the deck's own check/timestep/gran fraction, else 0.4."""
    from ..studies import DEFAULT_RAYLEIGH_LIMIT

    if rayleigh_limit != DECK_FRACTION:
        return rayleigh_limit
    check = getattr(deck, "timestep_check", None)
    return DEFAULT_RAYLEIGH_LIMIT if check is None else float(check[0])


def governing_pair(rows) -> int:
    """The index of the pair whose accuracy step is the smallest (0 where no pair has one)."""
    candidates = [i for i, row in enumerate(rows) if row.dt_solved is not None]
    return min(candidates, key=lambda i: rows[i].dt_solved) if candidates else 0


def step_limits(rows, governing: int, fraction, deck, velocity: float, springs=()) -> dict:
    """The limits the recommended step meets, by name (accuracy, rayleigh, stability, tangential_stability,
    skin), those known: none where a pair has no step within the target (no step every pair meets: nothing to
    recommend). ``springs``: the tangential springs' stability limits of the pairs whose friction is judged."""
    limits = {"accuracy": rows[governing].dt_solved}
    rayleigh = [row.rayleigh_time for row in rows if row.rayleigh_time]
    if fraction is not None and rayleigh:
        limits["rayleigh"] = fraction * min(rayleigh)
    limits["stability"] = min(row.stability_limit for row in rows)
    springs = [s for s in springs if math.isfinite(s)]  # (a contact without a tangential spring has no such limit)
    if springs:
        limits["tangential_stability"] = min(springs)
    skin = getattr(deck, "skin", None)
    if skin is not None:
        limits["skin"] = skin[0] / (2.0 * velocity)  # LIGGGHTS' skin test: 2·v·Δt below the skin
    known = {k: v for k, v in limits.items() if v is not None}
    if any(row.dt_solved is None and not row.sticks for row in rows):  # a pair with no step within the target:
        known = {}  # no step that every pair meets, so nothing to recommend (the pairs are named: DeckCheck.unsolved)
    return known


def governing_limit(known: dict) -> str | None:
    """The name of the smallest limit (the accuracy step first among equals), None where none is known."""
    return min(known, key=lambda k: (known[k], k != "accuracy")) if known else None


def recheck(recommended: float | None, judged_at, error: float) -> tuple[dict, list | None]:
    """The recommended step checked again at every pair (``judged_at(step)``: each pair's judged α, None where
    not judged), lowered by :data:`RECHECK_RATIO` until every pair is within ``error`` or
    :data:`RECHECK_MAX` times: the re-check (its step, how often lowered, whether it passed, the worst α) and
    each pair's judged α at its step (None where nothing is recommended)."""
    if recommended is None:
        return {"dt": None, "lowered": 0, "passed": None, "worst": None}, None
    for lowered in range(RECHECK_MAX + 1):
        judged = judged_at(recommended)
        worst = max((x for x in judged if x is not None), default=None)
        if worst is None:  # no pair has a verdict (each sticks head-on or is undefined): nothing to check again
            return {"dt": recommended, "lowered": 0, "passed": None, "worst": None}, judged
        if worst <= error or lowered == RECHECK_MAX:
            break
        recommended /= RECHECK_RATIO
    return {"dt": recommended, "lowered": lowered, "passed": worst <= error, "worst": worst}, judged
