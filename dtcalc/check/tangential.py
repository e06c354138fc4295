"""The third stage of ``check``: the tangential verdict. The rebound error ε (with the Coulomb criterion:
α_t) of every pair with the deck's friction over the impact angles (5–85°, or ``--angles``) at a step,
and each pair's friction-aware accuracy step, one simulation (its
references, its judgement and its friction solve) per shared dimensionless collision (a kind)."""

from __future__ import annotations

import numpy as np

from ..decks.laws import PairCheck, pair_tangential
from ..sim.headon import DEFAULT_MAX_STEPS
from .pairs import DeckPair, contact_times_of

TANGENTIAL_ANGLES = tuple(a for a in range(5, 90, 5))  # friction judged at the deck's step: 5, 10, …, 85°
CHECK_SAFE_BELOW = (
    1.1  # the friction scan's fine window: 10 % below each kind's step (the recommended one is re-checked)
)
SCAN_ROUNDS = 6  # the rounds of a kind's friction scan, about (for the progress bar's estimate)
CHECK_SCAN_BATCH = 8  # the friction scans of all kinds go 8 grid points a round (a round is one engine call)
REFERENCE_PHASE_STRIDE = 4  # every 4th judged onset phase is run at the reference's finest step too
UNDEFINED_FROM = 4  # more than 1/4 of the angles left out (reference not converged): the pair's verdict is undefined


def _significant(x: float) -> float:
    """``x`` to 9 significant digits: groups equal in exact arithmetic, unequal by rounding, fall together."""
    return float(f"{float(x):.9g}")


def tangential_kind(
    i: int, c: PairCheck, law, tangential, velocity: float, contact_end: str, share_sizes: bool = False
) -> tuple:
    """Everything the pair's oblique collision depends on, made dimensionless: pairs with equal kinds run the
    same collision to a scale, so one simulation (its steps mapped by the contact times) gives each its own
    α_t. For a power-form law Fⁿ = k·δ^p + c·δ^q·δ̇ (the paper's two, and a deck's Hertz or spring without
    cohesion) and the tangential k_t = k_t0·δ^{p_t}, γ_t = γ_t0·δ^{q_t}, with the undamped peak overlap
    δ_u (k·δ_u^{p+1}/(p+1) = m*·v²/2) as the length and δ_u/v as the time: p, q, the damping c·δ_u^q·v
    and the tangential k_t0·δ_u^{p_t+1}, γ_t0·δ_u^{q_t}·v against the normal force k·δ_u^p, μ and the
    Coulomb rule; the lever arms R − δ/2 and the turning line of centres through δ_u/R_a and δ_u/R_b; the
    spins through m*·R²/I = 2.5·m*/m of each body (solid spheres; 0 for a wall or a fixed body). Any other
    law (cohesion, an adhesive normal part, a dashpot of the normal part) is its own kind (``i``).

    With ``share_sizes`` the sizes and masses are left out (δ_u/R_a, δ_u/R_b, 2.5·m*/m): pairs of one law
    and material pair share one collision whatever their sizes. For solid spheres the slip answers the
    tangential force through 1/m* + R_a²/I_a + R_b²/I_b = 3.5/m* whatever the sizes, so what is left out
    acts only through δ/R and the spins' shares; measured, it moves α_t by up to 0.38 points (a 2 mm ball on
    a 40 mm one judged on equal balls' collision: 2.18 against its own 1.80 %). On a deck of many sizes that
    is one collision per law and material pair instead of nearly one per pair, and check's time with it."""
    power = law.power_form
    if (
        power is None or law.coulomb_offset is not None or tangential.normal_damping_factor is not None
        or tangential.on_contact_radius
    ):  # fmt: skip
        return ("own", i)
    k, p, damping, q = (float(x) for x in power)
    pair = c.pair
    m = float(law.effective_mass)
    overlap = float(law.normal.peak_overlap(m, velocity))
    force = k * overlap**p
    free_b = not (pair.is_wall or pair.b_is_fixed)
    groups = (
        p, q, damping * overlap**q * velocity / force,
        float(tangential.stiffness) * overlap ** (float(tangential.stiffness_exponent) + 1.0) / force,
        float(tangential.damping) * overlap ** float(tangential.damping_exponent) * velocity / force,
        float(tangential.friction),
    )  # fmt: skip
    geometry = (
        overlap / pair.a.radius, overlap / pair.b.radius if not pair.is_wall else 0.0,
        2.5 * m / pair.a.mass, 2.5 * m / pair.b.mass if free_b else 0.0,
    )  # fmt: skip
    if not share_sizes:
        groups += geometry
    return (
        "power", tangential.sliding, pair.is_wall, pair.b_is_fixed, contact_end, *(_significant(g) for g in groups),
    )  # fmt: skip


class TangentialHalf:
    """The tangential half of the verdict of ``pairs``: each pair's tangential part as its deck defines it
    (None where its friction is not judged: ``friction`` off, μ = 0, a part dtcalc does not run, or the pair
    sticks), the kinds of collision they share (:func:`tangential_kind`) and, once :meth:`build_judges` has
    run, one :class:`~dtcalc.studies.tangential.AngleJudge` per kind."""

    def __init__(
        self, pairs: list[DeckPair], velocity, error, phases, basis, friction: bool, share_sizes: bool,
        criterion: str = "rebound", angles=TANGENTIAL_ANGLES, max_steps=DEFAULT_MAX_STEPS,
    ):  # fmt: skip
        self.pairs, self.velocity, self.error, self.phases, self.basis = pairs, velocity, error, phases, basis
        self.max_steps = max_steps  # the step budget of one collision (check --max-steps)
        self.criterion, self.angles = criterion, tuple(float(a) for a in angles)
        self.missed_at: dict[tuple, tuple] = {}  # kind -> (angle, measure) where its scan's first step missed
        self.governed_by: dict[tuple, tuple] = {}  # kind -> (angle, measure) that set its accuracy step
        self.parts = [pair_tangential(p.check, p.law) if friction and not p.sticks else None for p in pairs]
        self.laws = [None if t is None else t.law(p.law, p.check.pair) for p, t in zip(pairs, self.parts, strict=True)]
        self.kinds: dict[tuple, list[int]] = {}
        self.kind_of: dict[int, tuple] = {}
        for i, p in enumerate(pairs):
            if self.judged(i):
                key = tangential_kind(i, p.check, p.law, self.laws[i], velocity, p.check.contact_end, share_sizes)
                self.kinds.setdefault(key, []).append(i)
                self.kind_of[i] = key
        self.judges: dict[tuple, tuple] = {}  # kind -> (the index of its first pair, its AngleJudge)

    def judged(self, i: int) -> bool:
        """Whether the pair's friction is judged."""
        return self.parts[i] is not None

    def build_judges(self) -> None:
        """One judge per kind, on its first pair's collision: the references' steps from each angle's contact
        time at its normal speed v·cos θ, as verify's, so that the pair's verify command at any angle gives
        its α_t there to rounding."""
        from ..studies.tangential import AngleJudge

        normal_speeds = self.velocity * np.cos(np.radians(self.angles))
        for key, idx in self.kinds.items():
            i = idx[0]
            p = self.pairs[i]
            c = p.check
            times = contact_times_of(c, p.law, [float(v_n) for v_n in normal_speeds], self.error)
            self.judges[key] = (
                i, AngleJudge(p.law, self.laws[i], c.pair, self.velocity, self.angles, times, normal=False,
                              contact_end=c.contact_end, reference_phases=self.phases[::REFERENCE_PHASE_STRIDE],
                              prepared=False, criterion=self.criterion, max_steps=self.max_steps)
            )  # fmt: skip

    def deck_steps(self, step_dt, key):
        """``step_dt`` for each pair of the kind ``key`` as the same fraction of the pair's contact time, on the
        kind's own collision."""
        return step_dt / self.basis[self.kinds[key]] * self.basis[self.judges[key][0]]

    def kind_work(self, key, dt) -> float:
        """The estimated work of kind ``key`` in head-on lane steps (for the progress bar): its references (ΔT/1000
        halved to ΔT/8000, and the finest at every 4th onset), its judgement at the deck's step ``dt`` and at the
        recommended one (estimated as the deck's), its friction scan (:data:`SCAN_ROUNDS` rounds of
        :data:`CHECK_SCAN_BATCH` steps at about the deck's), every angle, an oblique lane step as ten head-on."""
        from ..sim.steps import OBLIQUE_LANE_WEIGHT
        from ..studies.tangential import REFERENCE_HALVINGS, REFERENCE_START

        ladder = REFERENCE_START * (2.0 ** (REFERENCE_HALVINGS + 1) - 1.0)
        ladder += REFERENCE_START * 2.0**REFERENCE_HALVINGS * self.phases[::REFERENCE_PHASE_STRIDE].size
        steps = float(self.basis[self.kinds[key][0]]) / dt + 2.0  # (the kind's collision at the deck's step)
        runs = 2 + SCAN_ROUNDS * CHECK_SCAN_BATCH
        return OBLIQUE_LANE_WEIGHT * len(self.angles) * (ladder + runs * self.phases.size * steps)

    def judge_and_solve(self, dt, meter=None) -> tuple[list, list]:
        """Every kind's references, its judgement at the deck's step ``dt`` and its friction solve, as lanes of
        shared engine calls: the judgement's lanes and the solve's first ones need no reference (their α_t
        does, once the references are known), so they run in the references' round. Returns the judgements
        at ``dt`` and the friction solves, kind by kind."""
        from ..sim.steps import lockstep, run_together
        from ..studies import Obliquity, Simulation
        from ..studies.solve import friction_solve_steps

        solves = []
        for key, idx in self.kinds.items():
            c = self.pairs[idx[0]].check
            simulation = Simulation(
                model=c.model, pair=c.pair, integrator="verlet", restitution=c.restitution, velocity=self.velocity,
                stiffness=c.stiffness, error=self.error, contact_end=c.contact_end, phases=self.phases,
                obliquity=Obliquity(friction=c.friction, criterion=self.criterion), given_law=c.law,
                max_steps=self.max_steps,
            )  # fmt: skip
            solves.append(friction_solve_steps(
                simulation, self.angles, judge=self.judges[key][1],
                safe_below=CHECK_SAFE_BELOW, oblique_normal=False, normal_only=False, scan_batch=CHECK_SCAN_BATCH,
            ))  # fmt: skip
        outcomes = run_together(
            (lockstep([judge.prepare(), _judged_once(judge, self.deck_steps(dt, key), self.phases), solve])
             for (key, (_, judge)), solve in zip(self.judges.items(), solves, strict=True)), meter,
        )  # fmt: skip
        return [outcome[1] for outcome in outcomes], [outcome[2] for outcome in outcomes]

    def accuracy(self, solutions, normal_c_of) -> dict:
        """kind -> the friction-aware accuracy C_ΔT: ε (or α_t) over the angles and α head-on, each within the
        target (None where either has no step: where the friction scan has none, :attr:`missed_at` says at which
        angle and by which measure its smallest step missed; else :attr:`governed_by` says which set the step)."""
        c_accuracy = {}
        for key, found in zip(self.kinds, solutions, strict=True):
            normal_c = normal_c_of(self.kinds[key][0])
            c_accuracy[key] = None if found.c_dt is None or normal_c is None else min(found.c_dt, normal_c)
            if found.c_dt is None:
                self.missed_at[key] = (found.governing_angle, found.governing_measure)
            elif normal_c is not None:  # the smaller step sets it: the head-on α's, or the angle where the scan stopped
                head_on = normal_c <= found.c_dt
                self.governed_by[key] = (0.0, "normal") if head_on else (found.governing_angle, found.governing_measure)
        return c_accuracy

    def spring_limits(self) -> list[float]:
        """The tangential spring's stability limit 2/ω_t of every pair whose friction is judged (s)."""
        pairs = enumerate(self.pairs)
        return [float(self.laws[i].stability_limit(p.law, self.velocity)) for i, p in pairs if self.judged(i)]

    def unconverged(self, i: int) -> list:
        """The angles where the pair's reference did not converge."""
        if not self.judged(i):
            return []
        return self.judges[self.kind_of[i]][1].unconverged_angles or []

    def stuck_angles(self, i: int) -> list:
        """The angles where the pair's converged collision sticks (a cohesive law): outcomes, not left out."""
        if not self.judged(i):
            return []
        return self.judges[self.kind_of[i]][1].stuck_angles

    def converged(self, i: int) -> bool:
        """Whether the pair's judged tangential error is defined: its reference converged at three quarters of
        the angles at least (an angle left out is not a pass: where more are, the verdict is undefined)."""
        return self.judged(i) and UNDEFINED_FROM * len(self.unconverged(i)) <= len(self.angles)

    def undefined(self, i: int) -> bool:
        """Whether the pair's verdict is undefined: its friction judged, but more than a quarter of the angles
        left out (their reference did not converge)."""
        return self.judged(i) and not self.converged(i)

    def shared_with(self, i: int) -> int:
        """The index of the pair whose collision gives the pair's α_t (its kind's first; itself if none)."""
        return self.judges[self.kind_of[i]][0] if self.judged(i) else i

    def judged_at(self, step_dt, judged=None, meter=None):
        """Per pair at ``step_dt`` (None where not judged): the judged measure (ε, or α_t by the Coulomb
        criterion) worst over the angles and onsets, α_t and ε on their own, the angle where the judged one
        is worst (from each kind's ``judged`` there where given) and the angles where the collision at the step
        sticks at every onset (a cohesive law)."""
        from ..sim.steps import run_together

        worst = [None] * len(self.pairs)
        alpha_t = [None] * len(self.pairs)
        epsilon = [None] * len(self.pairs)
        angle, sticks = {}, {}
        if judged is None:  # every kind's lanes in shared engine calls
            judged = run_together(
                (_judged_once(self.judges[key][1], self.deck_steps(step_dt, key), self.phases) for key in self.kinds),
                meter,
            )
        for idx, judgement in zip(self.kinds.values(), judged, strict=True):
            for k, i in enumerate(idx):
                worst[i], angle[i] = float(judgement.worst[k]), float(judgement.angle[k])
                alpha_t[i], epsilon[i] = float(judgement.alpha_tangential[k]), float(judgement.rebound_error[k])
                if judgement.sticks is not None:
                    sticks[i] = [a for a, stuck in zip(self.angles, judgement.sticks[k], strict=True) if stuck]
        return worst, alpha_t, epsilon, angle, sticks


def _judged_once(judge, dts, phases):
    """``judge.judge_steps(dts, phases)`` with each distinct step simulated once, as steps: pairs of one kind at
    one scale (a class against walls of one law, classes of one size and material) are judged at the same
    step. The lanes are independent, so each pair's judgement is the one its own lanes give."""
    from ..studies.tangential import Judgement

    steps, inverse = np.unique(np.asarray(dts, dtype=float), return_inverse=True)
    if steps.size == np.size(dts):
        return (yield from judge.judge_steps(dts, phases))
    judgement = yield from judge.judge_steps(steps, phases)
    return Judgement(*(np.asarray(field)[inverse] for field in judgement))
