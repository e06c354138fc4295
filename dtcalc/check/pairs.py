"""The first stage of ``check``: the deck read into pairs, each with its law built, the impact speed, and
what each law gives at that speed (its contact times, Rayleigh time and stability limit)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..criteria import liggghts_hertz_time
from ..decks import Deck
from ..decks.laws import PairCheck, pairs_of
from ..errors import BadInputFile, BodiesStick
from ..limits import check
from ..relations import DEFAULT_ERROR, hertz_contact_time, pair_rayleigh_time, step


@dataclass(frozen=True)
class DeckPair:
    """One pair of the deck with its contact law built (:class:`~dtcalc.decks.laws.PairCheck` and the law
    dtcalc runs), and what that law gives at the impact speed."""

    check: PairCheck
    law: object  # the contact law dtcalc runs: the deck's own (check.law) or the paper's built from check
    reference: float | None  # a deck law's converged restitution: what its α is judged against
    sticks: bool  # a cohesive law whose head-on collision at the impact speed sticks: not judged
    paper_contact_time: float  # ΔT of the paper (the law's own for a deck law): what solve scales steps by
    rayleigh_time: float | None  # None for a bare spring (no Young's modulus)
    contact_time: float  # the law's estimated contact duration at the impact speed
    liggghts_hertz_time: float | None
    stability_limit: float

    @property
    def is_deck_law(self) -> bool:
        """Whether the law is the deck's own, none of the paper's two (judged against its converged
        restitution, its steps scaled by its own duration)."""
        return self.check.law is not None


def deck_pairs(deck: Deck, velocity: float, error: float) -> list[DeckPair]:
    """Every pair of the deck (:func:`~dtcalc.decks.laws.pairs_of`) with its law built; refused (the
    collision's :class:`~dtcalc.errors.BodiesStick`) where every pair sticks at the impact speed."""
    from ..relations import paper_law
    from ..studies import converged_restitution

    checks = pairs_of(deck)
    out = []
    stuck = 0
    for c in checks:
        reference, sticks = None, False
        if c.law is not None:
            law = c.law
            try:
                reference = converged_restitution(law, velocity, contact_end=c.contact_end)[0]
            except BodiesStick as exc:  # no rebound at the impact speed: no error of the step to judge
                sticks, stuck = True, stuck + 1
                if stuck == len(checks):  # … at all, for any pair: refused, as before
                    raise exc from None
        else:
            law = paper_law(c.model, c.pair, c.restitution, stiffness=c.stiffness)
        paper_contact_time = contact_time_of(c, law, velocity, error)
        t_r = float(pair_rayleigh_time(c.pair)) if c.material else None  # a bare spring has no Rayleigh time
        contact = float(law.duration(velocity))  # the estimated contact duration
        hertz_time = float(liggghts_hertz_time(c.pair, velocity)) if c.material else None
        out.append(DeckPair(c, law, reference, sticks, paper_contact_time, t_r, contact, hertz_time,
                            float(law.stability_limit(velocity))))  # fmt: skip
    return out


def contact_time_of(c: PairCheck, law, speed: float, error: float = DEFAULT_ERROR) -> float:
    """ΔT of the pair at the impact speed ``speed``: the paper's contact time for its two laws, the law's
    own undamped duration for a deck's law (what ``solve`` and ``verify`` scale their steps by)."""
    if c.law is not None:
        return float(law.duration(speed))
    found = step(c.model, c.pair, error=error, velocity=speed, restitution=c.restitution, stiffness=c.stiffness)
    return found.contact_time


def contact_times_of(c: PairCheck, law, speeds, error: float = DEFAULT_ERROR) -> list[float]:
    """:func:`contact_time_of` at each of ``speeds``, the same numbers: the pair's values checked once (the
    first speed's step), then at the other speeds eq 17 alone for a law whose contact time depends on the
    speed (a linear spring's is the same at every speed), the whole step again only where that fails, for
    its error."""
    if c.law is not None:
        return [float(law.duration(speed)) for speed in speeds]
    first = step(c.model, c.pair, error=error, velocity=speeds[0], restitution=c.restitution, stiffness=c.stiffness)
    if law.normal.exponent == 1.0:  # the linear spring: its contact time does not depend on the speed
        return [first.contact_time] * len(speeds)
    times = [first.contact_time]
    for speed in speeds[1:]:
        check("velocity", speed)
        try:
            duration = hertz_contact_time(c.pair, speed)  # eq 17, as hertz_step takes it
        except ArithmeticError:
            duration = math.nan
        times.append(duration if 0.0 < duration < math.inf else contact_time_of(c, law, speed, error))
    return times


def estimate_velocity(deck: Deck) -> tuple[float, str]:
    """The impact speed the deck suggests: the fastest particle source (insertion, read_data velocities)
    with a free fall over the domain height, plus the fastest moving wall (met head on)."""
    speed = "σ/τ" if deck.units == "lj" else "m/s"
    length, accel = ("σ", "σ/τ²") if deck.units == "lj" else ("m", "m/s²")
    parts, v2 = [], 0.0
    particles = [s for s in deck.speeds if s[2] == "particle"]
    walls = [s for s in deck.speeds if s[2] == "wall"]
    if particles:
        v, source, _ = max(particles)
        v2 += v * v
        parts.append(f"{source.split(' (')[0]} {v:g} {speed} ({source.split(' (', 1)[1]}")
    if deck.gravity is not None and deck.height is not None:
        g, gwhere = deck.gravity
        h, hwhere, *what = deck.height  # (what: the fall's ends, where the deck reads them)
        v2 += 2.0 * g * h
        what = what[0] if what else "over the domain height"
        parts.append(f"free fall {what} {h:g} {length} (g = {g:g} {accel}, {gwhere}; {hwhere})")
    v = math.sqrt(v2)
    if walls:
        w, source, _ = max(walls)
        v += w
        parts.append(f"{source.split(' (')[0]} {w:g} {speed} ({source.split(' (', 1)[1]}")
    if not v > 0:
        raise BadInputFile(
            deck.path, 1, "no impact speed: the deck has no insertion speed, read_data velocities, moving wall, or "
            "gravity and a domain height; give --velocity"
        )  # fmt: skip
    return v, " + ".join(parts)
