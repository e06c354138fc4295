"""``check --pair A-B``: one pair's verdict angle by angle, so that a user sees which impacts drive the step.

The pair's judged error is the worst of its head-on α (the normal verdict) and, where its friction is judged,
of the tangential measure (ε, or α_t by the Coulomb criterion) over the impact angles, each the worst over the
onset phases. Here every one of those is listed on its own — head on, then each angle — at the deck's step and
at the recommended step, from the same simulations as the verdict (the pair's kind's references and judge), so
that the largest judged value of the rows is the pair's judged error to rounding."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InvalidInput


class NoSuchPair(InvalidInput):
    """``--pair`` names no pair of the deck."""


def _key(label: str) -> str:
    """A name as a user may type it: no spaces, any case."""
    return "".join(label.split()).lower()


def _names(side: str) -> set[str]:
    """What names one side of a pair: its label (``1:2.8mm``, ``hop (zcylinder)``), or its type or wall alone
    (``1``, ``hop``)."""
    return {_key(side), _key(side.split(":")[0]), _key(side.split("(")[0])}


def pair_index(pairs, text: str) -> int:
    """The index of the pair ``text`` names as ``A-B`` (either order; each side its label as the table prints
    it, or its type or wall name alone, where that names one pair); :class:`NoSuchPair` where none or several
    match, naming the deck's pairs."""
    wanted = _key(text.replace("–", "-").replace("—", "-"))
    splits = [(wanted[:k], wanted[k + 1:]) for k, ch in enumerate(wanted) if ch == "-"]
    found = []
    for i, p in enumerate(pairs):
        a, b = _names(p.check.a), _names(p.check.b)
        if any((x in a and y in b) or (x in b and y in a) for x, y in splits):
            found.append(i)
    if len(found) == 1:
        return found[0]
    labels = ", ".join(f"{_key(pairs[i].check.a)}-{_key(pairs[i].check.b)}" for i in (found or range(len(pairs))))
    if found:
        raise NoSuchPair("pair", text, f"it names several pairs; name one by its labels: {labels}")
    raise NoSuchPair("pair", text, f"name one of the deck's pairs as A-B: {labels}")


MEASURES = ("judged", "alpha", "rebound_error", "alpha_tangential")  # each row's errors (%), at each step


def _row(angle: float, converged: bool, at_deck: dict, at_recommended: dict | None) -> dict:
    """One row: the angle, its errors at the deck's step, whether its reference converged, its errors at the
    recommended step (None where none is recommended)."""
    row = {"angle": angle, **at_deck, "converged": converged}
    row.update({f"{name}_recommended": (at_recommended or {}).get(name) for name in MEASURES})
    return row


def _head_on(alpha) -> dict:
    """Head on, α is the judged error (ε = α there) and there is no tangential impulse."""
    return {"judged": alpha, "alpha": alpha, "rebound_error": alpha, "alpha_tangential": None}


def pair_angles(i: int, pairs, tangential, velocity, phases, dt: float, dt_recommended) -> dict:
    """The breakdown of pair ``i`` (its head-on α, then per angle of ``tangential`` the judged measure, α at
    that angle, α_t and ε, each worst over the onsets) at the deck's step ``dt`` and at ``dt_recommended``
    (None: no step recommended)."""
    from .normal import normal_alpha

    steps = [dt] if dt_recommended is None else [dt, dt_recommended]
    head_on = [float(normal_alpha([pairs[i]], velocity, s, phases, tangential.max_steps)[0]) for s in steps]
    sticks = pairs[i].sticks
    rows = [] if sticks else [_row(0.0, True, _head_on(head_on[0]), _head_on(head_on[1]) if len(steps) > 1 else None)]
    if tangential.judged(i) and not sticks:
        rows.extend(_angle_rows(tangential, i, steps))
    p = pairs[i]
    return {
        "pair": f"{p.check.a} – {p.check.b}",
        "dt": dt,
        "dt_recommended": dt_recommended,
        "friction_judged": tangential.judged(i),
        "tangential_criterion": tangential.criterion if tangential.judged(i) else None,
        "sticks": sticks,
        "angles": rows,
    }


def _value(x) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def _angle_rows(tangential, i: int, steps) -> list[dict]:
    """The rows of the impact angles, from the judge of the pair's kind at the pair's steps mapped onto the
    kind's collision (as :meth:`~.tangential.TangentialHalf.judged_at` maps them)."""
    key = tangential.kind_of[i]
    first, judge = tangential.judges[key]
    kind_steps = np.asarray(steps, dtype=float) / tangential.basis[i] * tangential.basis[first]
    j = judge.judge(kind_steps, tangential.phases)
    converged = judge.converged_by_angle
    rows = []
    for k, angle in enumerate(judge.angles):
        ok, impulse_ok = bool(converged[k]), bool(judge.impulse_converged[k])
        at = [
            {
                "judged": _value(j.judged_by_angle[n, k]) if ok else None,
                "alpha": _value(j.alpha_by_angle[n, k]),
                "rebound_error": _value(j.rebound_error_by_angle[n, k]) if ok else None,
                "alpha_tangential": _value(j.alpha_tangential_by_angle[n, k]) if impulse_ok else None,
            }
            for n in range(len(steps))
        ]
        rows.append(_row(float(angle), ok, at[0], at[1] if len(at) > 1 else None))
    return rows
