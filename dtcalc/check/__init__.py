"""Judging the time step of a LIGGGHTS or LAMMPS input deck (``dtcalc check``), in the order a deck walks
through it:

1. :mod:`dtcalc.decks.laws`: the deck read into pairs — every pair of particle classes and every
   class–wall pair, each with its contact law exactly as its engine defines it for the deck;
2. :mod:`.pairs`: each pair's law built, and what it gives at the impact speed (the deck's own, else
   :func:`estimate_velocity`): the Rayleigh time, the contact time and the steps per contact, LIGGGHTS
   ``check/timestep/gran``'s own fractions, the stability limit;
3. :mod:`.normal`: the normal verdict — α simulated at the deck's step with velocity Verlet (what both
   engines run), the worst over onset phases, and the head-on step ``solve`` gives for the error;
4. :mod:`.tangential`: the tangential verdict — α_t with the deck's friction over the impact angles
   5–85°, and the friction-aware step;
5. :mod:`.recommend`: the recommended step, the smallest of the pairs' (the governing pair's), capped at
   F·T_R, the stability limit and the skin test, and checked again at every pair;
6. :mod:`.report`: each pair's :class:`PairRow`, the judged :class:`DeckCheck`, its warnings.
"""

from __future__ import annotations

import functools

import numpy as np

from ..decks import Deck, refuse_not_yet_judged
from ..decks.laws import PairCheck, pair_tangential, pairs_of, restitution_for
from ..errors import BadInputFile, BodiesStick, InvalidInput, NonFiniteState, OutOfNumericRange, StepBudgetExceeded
from ..models import tsuji_eta  # LAMMPS' damping tsuji η(e)
from ..relations import DEFAULT_ERROR
from ..sim.headon import DEFAULT_MAX_STEPS
from ..sim.steps import Meter
from .breakdown import NoSuchPair, pair_angles, pair_index
from .normal import first_of_each_kind, head_on_c_dts, normal_alpha, normal_kind, normal_simulation
from .pairs import DeckPair, contact_time_of, contact_times_of, deck_pairs, estimate_velocity
from .recommend import (
    DECK_FRACTION,
    governing_limit,
    governing_pair,
    rayleigh_fraction_of,
    recheck,
    step_limits,
)
from .report import (
    CHECK_PHASES,
    DeckCheck,
    PairRow,
    estimate_warnings,
    overlap_warnings,
    skin_warnings,
    stick_warnings,
    verify_command,
)
from .tangential import TANGENTIAL_ANGLES, TangentialHalf

HEAD_ON_SOLVE_LANE_STEPS = 6e6  # the head-on solve of one normal kind, about (for the progress bar)


def check_deck(deck: Deck, **options) -> DeckCheck:
    """Judge the deck's step for every pair (:func:`judge_deck`); what the deck's values make impossible
    to judge is refused naming the deck's line (:class:`~dtcalc.errors.BadInputFile`)."""
    try:
        return judge_deck(deck, **options)
    except NoSuchPair:
        raise
    except BodiesStick as exc:
        where = deck.law.where
        raise BadInputFile(where.file, where.line, f"{deck.law.model}: {exc}") from None
    except (StepBudgetExceeded, NonFiniteState, OutOfNumericRange) as exc:
        where = deck.timestep_where
        raise BadInputFile(where.file, where.line, f"timestep {deck.timestep:g}: {exc}") from None
    except InvalidInput as exc:
        where = deck.law.where
        raise BadInputFile(where.file, where.line, f"the law's values cannot be judged: {exc}") from None


def judge_deck(
    deck: Deck,
    *,
    velocity: float | None = None,
    error: float = DEFAULT_ERROR,
    friction: bool = True,
    onset_phases: int = CHECK_PHASES,
    rayleigh_limit=DECK_FRACTION,
    progress=None,
    share_sizes: bool = False,
    tangential_criterion: str = "rebound",
    angles=TANGENTIAL_ANGLES,
    pair: str | None = None,
    max_steps=DEFAULT_MAX_STEPS,
) -> DeckCheck:
    """Judge the deck's step for every pair: α (one vectorised engine call per model), α_t with the deck's
    friction (one batch per shared dimensionless collision), the accuracy step of each pair (``solve``,
    friction-aware), the recommended step min(accuracy, F·T_R, stability limit, skin test) and its re-check.
    With ``share_sizes`` pairs of one law and material pair share one collision whatever their sizes, an
    approximation (see :func:`~.tangential.tangential_kind`); without, every pair's α_t is that of its own
    collision. ``pair`` (a label, ``A-B``) adds that pair's verdict angle by angle (:mod:`.breakdown`);
    ``max_steps`` is the step budget of one collision (the references' own are theirs)."""
    from ..studies import onset_phase_values

    refuse_not_yet_judged(deck)
    velocity, source = (velocity, "--velocity") if velocity is not None else estimate_velocity(deck)
    phases = onset_phase_values(onset_phases)
    fraction = rayleigh_fraction_of(deck, rayleigh_limit)
    pairs = deck_pairs(deck, velocity, error)
    chosen = None if pair is None else pair_index(pairs, pair)
    basis = np.array([p.paper_contact_time for p in pairs])  # what each pair's steps are fractions of
    tangential = TangentialHalf(
        pairs, velocity, error, phases, basis, friction, share_sizes, tangential_criterion, angles, max_steps
    )
    tangential.build_judges()
    firsts = first_of_each_kind(pairs)  # normal kind -> its first pair: one head-on solve per kind
    work = None if progress is None else estimated_work(pairs, deck.timestep, phases, firsts, tangential)
    meter = None if progress is None else Meter(progress, work)

    # one head-on solve per normal kind
    head_on = [normal_simulation(pairs[i], velocity, error, phases, max_steps) for i in firsts.values()]
    c_dts, (at_deck_step, tangential_solutions) = run_beside(
        head_on_c_dts, head_on, functools.partial(tangential.judge_and_solve, deck.timestep, meter),
        bool(tangential.kinds), meter, len(firsts) * HEAD_ON_SOLVE_LANE_STEPS,
    )
    solved = dict(zip(firsts, c_dts, strict=True))

    def normal_c_of(i):
        return None if pairs[i].sticks else solved[normal_kind(i, pairs[i])]

    c_accuracy = tangential.accuracy(tangential_solutions, normal_c_of)
    peaks = {}  # the peak overlap and normal force of each pair's head-on collision at the deck's step
    alpha = normal_alpha(pairs, velocity, deck.timestep, phases, max_steps, meter, peaks)
    at_step = tangential.judged_at(deck.timestep, at_deck_step)  # (judged, α_t, ε, governing angle, sticks) per pair
    rows = [
        _row(i, p, deck, velocity, onset_phases, alpha, at_step, tangential,
             c_accuracy[tangential.kind_of[i]] if tangential.judged(i) else normal_c_of(i)).replace(
            **_peak_of(p, deck.timestep, peaks["overlap"][i], peaks["force"][i]))
        for i, p in enumerate(pairs)
    ]  # fmt: skip
    governing = governing_pair(rows)
    known = step_limits(rows, governing, fraction, deck, velocity, tangential.spring_limits())
    limit = governing_limit(known)
    again, judged_again = recheck(known[limit] if known else None,
                                  _judge_at(pairs, velocity, phases, tangential, meter), error)  # fmt: skip
    rows = [row.replace(alpha_recommended=None if judged_again is None else judged_again[i])
            for i, row in enumerate(rows)]  # fmt: skip
    breakdown = None if chosen is None else pair_angles(chosen, pairs, tangential, velocity, phases, deck.timestep,
                                                        again["dt"])  # fmt: skip
    if meter is not None:
        meter.finish()
    laws = [p.law for p in pairs]
    friction_judged = friction and any(tangential.judged(i) for i in range(len(pairs)))
    return DeckCheck(
        deck, velocity, source, error, rows, governing, friction_judged, fraction, known, again["dt"], limit, again,
        skin_warnings(deck, velocity) + estimate_warnings(deck, velocity, source)
        + overlap_warnings([p.check for p in pairs], laws, velocity, deck.units)
        + stick_warnings(rows, velocity, deck.units, laws), onset_phases, tangential.angles, breakdown,
    )  # fmt: skip


def run_beside(function, argument, second, parallel: bool, meter=None, work: float = 0.0):
    """``(function(argument), second())``: with ``parallel`` and worker processes to share the cores,
    ``function`` (a module's function: a worker is handed it) in a worker beside ``second`` here, else here,
    first: the same numbers. Where ``second`` raises, the worker's own error is raised first, as where
    ``function`` runs before it; where this process is interrupted, the worker is ended. With a ``meter``
    (:class:`~dtcalc.sim.steps.Meter`) ``function`` run here is handed it, and one run in a worker has its work
    (estimated at ``work`` lane steps) told to it when its result is in."""
    from ..sim import processes

    if not (parallel and processes.workers() > 1):
        return (function(argument) if meter is None else function(argument, meter)), second()
    background = processes.Background(function, argument)
    try:
        out = second()
    except Exception:
        background.result()  # its error first, as where the head-on half runs before the tangential one
        raise
    except BaseException:
        background.abandon()
        raise
    first = background.result()
    if meter is not None:
        meter.add(work)
    return first, out


def _row(i, p: DeckPair, deck, velocity, onset_phases, alpha, at_step, tangential, c_dt):
    """The :class:`PairRow` of the pair ``p`` (index ``i``): its figures, its verdicts at the deck's step and
    its accuracy step (``c_dt`` times its contact time); its α at the recommended step comes later."""
    c, dt = p.check, deck.timestep
    worst_t, alpha_t, epsilon, governing_t, sticks_at_step = at_step
    rep = tangential.shared_with(i)
    defined = tangential.converged(i)
    undefined = tangential.undefined(i)  # more than a quarter of its angles left out: no verdict
    judged = None if p.sticks or undefined else max(float(alpha[i]), worst_t[i] or 0.0)
    own_t = tangential.judged(i) and rep == i  # α_t simulated on its own collision: the oblique command
    row_alpha = None if p.sticks else float(alpha[i])
    return PairRow(
        a=c.a, b=c.b, model=c.model, radius_a=c.pair.a.radius, radius_b=None if c.pair.is_wall else c.pair.b.radius,
        rayleigh_time=p.rayleigh_time, rayleigh_fraction=None if p.rayleigh_time is None else dt / p.rayleigh_time,
        contact_time=p.contact_time, steps_per_contact=p.contact_time / dt, alpha=row_alpha,
        alpha_tangential=alpha_t[i] if defined else None,  # undefined: no reference
        dt_solved=None if c_dt is None else float(c_dt * tangential.basis[i]),
        liggghts_hertz_fraction=None if p.liggghts_hertz_time is None else dt / p.liggghts_hertz_time,
        restitution=c.restitution if p.reference is None else p.reference, restitution_deck=c.restitution_deck,
        friction=c.friction, judged=judged,
        stability_limit=p.stability_limit, unconverged_angles=tangential.unconverged(i),
        verify_command=None if p.sticks else verify_command(
            c, velocity, dt, onset_phases, tangential.parts[i] if own_t else None, governing_t.get(i), defined,
            tangential.criterion, deck.units,
        ),
        tangential_shared_with=None if rep == i else tangential.pairs[rep].check.label,
        sticks=p.sticks,
        rebound_error=epsilon[i] if defined else None,
        tangential_criterion=tangential.criterion if tangential.judged(i) else None,
        governing_measure=None if p.sticks else (tangential.criterion if (worst_t[i] or 0.0) > alpha[i] else "normal"),
        governing_angle=governing_t.get(i) if defined else None,
        missed_at=tangential.missed_at.get(tangential.kind_of.get(i)) if c_dt is None else None,
        stuck_angles=tangential.stuck_angles(i), stuck_angles_deck_step=sticks_at_step.get(i, []),
        verdict_undefined=undefined, **_accuracy_governed_by(i, p, tangential, c_dt),
    )  # fmt: skip


def _peak_of(p: DeckPair, dt: float, overlap: float, force: float) -> dict:
    """The pair's peak fields: none where it sticks or the step is above its stability limit."""
    if p.sticks or not dt <= p.stability_limit or not np.isfinite(overlap):
        return {}
    fraction = float(overlap) / p.check.pair.effective_radius
    return {"peak_overlap": float(overlap), "peak_overlap_fraction": fraction, "peak_normal_force": float(force)}


def _accuracy_governed_by(i: int, p: DeckPair, tangential: TangentialHalf, c_dt) -> dict:
    """The angle and the measure that set the pair's accuracy step: head-on α where its friction is not judged."""
    if c_dt is None or p.sticks:
        return {}
    angle, measure = tangential.governed_by.get(tangential.kind_of.get(i), (0.0, "normal"))
    return {"accuracy_governing_angle": angle, "accuracy_governing_measure": measure}


def _judge_at(pairs: list[DeckPair], velocity, phases, tangential: TangentialHalf, meter=None):
    """The judged α of every pair at a step: max(α, ε) (α_t by the Coulomb criterion), None where the pair
    sticks head-on or its verdict is undefined."""

    def judged_at(step_dt) -> list:
        again = normal_alpha(pairs, velocity, step_dt, phases, tangential.max_steps, meter)
        again_t, *_ = tangential.judged_at(step_dt, meter=meter)
        return [None if p.sticks or tangential.undefined(i) else max(float(again[i]), again_t[i] or 0.0)
                for i, p in enumerate(pairs)]  # fmt: skip

    return judged_at


def estimated_work(pairs: list[DeckPair], dt: float, phases, firsts: dict, tangential: TangentialHalf) -> float:
    """The whole check's work, estimated up front in head-on engine lane steps (for the progress bar, never a
    result): every normal kind's head-on solve; α of every pair at the deck's step and again at the recommended
    one (estimated as the deck's); and every tangential kind's references, its judgement at the deck's step,
    its friction scan and its re-check (:meth:`~.tangential.TangentialHalf.kind_work`)."""
    with np.errstate(all="ignore"):
        steps = [float(p.law.duration(tangential.velocity)) / dt + 2.0 for p in pairs if not p.sticks]
    normal = len(firsts) * HEAD_ON_SOLVE_LANE_STEPS + 2.0 * phases.size * float(np.nansum(steps))
    return normal + sum(tangential.kind_work(key, dt) for key in tangential.kinds)


__all__ = [
    "CHECK_PHASES",
    "DECK_FRACTION",
    "TANGENTIAL_ANGLES",
    "DeckCheck",
    "DeckPair",
    "PairCheck",
    "PairRow",
    "check_deck",
    "contact_time_of",
    "contact_times_of",
    "estimate_velocity",
    "judge_deck",
    "pair_tangential",
    "pairs_of",
    "restitution_for",
    "run_beside",
    "tsuji_eta",
    "verify_command",
]
