"""Judging a step by the whole contact: the rebound error ε and the tangential error α_t of an oblique collision.

The normal error α is eq 20's. The judged measure is the rebound error, the error of what the collision hands
back to the flow: the relative velocity of the centres after it, along n₀ and t₀, against the same collision
converged in the step,

    ε = |v′(Δt) − v′(ref)| / |v′(ref)| × 100

(head-on it is eq 20's α exactly: the paper's criterion is its θ = 0 case). ``criterion="coulomb"`` judges
the Coulomb-scaled α_t below instead (the tangential impulse of grazing hits, where wear is the question).

The tangential error compares the tangential impulse of the
collision on body a along t₀, J_t = m*·Δw_t (the same relative error as that of the spin each
body leaves with and of the change of the tangential velocity), with the same collision
converged in the step:

    α_t = |J_t(Δt) − J_t(ref)| / |J_t(ref)| × 100

(not applicable when J_t(ref) = 0: no friction, or head-on without spin). The reference halves
the step from ΔT/1000. A stick–slip transition is resolved to one step, so the tangential
motion converges at first order, not at the second order of velocity Verlet: each halving is
combined with the one before it (Richardson, 2·X(h/2) − X(h)), and the agreement of the last two
combinations is reported with the reference (reading notes §15).
"""

from __future__ import annotations

import math
from typing import ClassVar, NamedTuple

import numpy as np

from .._record import Record
from ..bodies import Impact, Pair
from ..sim.headon import DEFAULT_MAX_STEPS
from ..sim.oblique import ObliqueCollisions, ObliqueJob, collide_oblique
from ..sim.steps import OBLIQUE_LANE_WEIGHT, run_steps
from .measures import normal_error, rebound_error, spin_error, tangential_error
from .peak import largest_peak, peak_fields
from .sticking import outcome_errors, reference_budget, sticking_errors

REFERENCE_START = 1000  # the reference's first step: ΔT/1000
REFERENCE_HALVINGS = 3  # … halved down to ΔT/8000
EXTRAPOLATED = ("normal_after", "tangential_after", "spin_a", "spin_b", "tangential_impulse")
REFERENCE_TOLERANCE = 1e-9  # agreement of two halvings at which the halving stops early
REFERENCE_ACCEPTED = 1e-2  # agreement (a fraction of μ·|J_n|) beyond which the reference is not converged
# … and the spread of J_t over onset phases at the reference's finest step beyond which it is not either: there the
# outcome is a branch the onset picks (stick or slip at an edge), at every step, and no step converges to one value
SMALL_IMPULSE = 0.1  # |J_t| under this fraction of μ·|J_n|: the spin error is that of a small quantity
DEFAULT_ANGLES = tuple(float(a) for a in range(0, 90, 5))  # 0, 5, …, 85 degrees
OBLIQUE_STEP_OVERHEAD = 1200.0  # one oblique engine step's own cost, in head-on lane steps (measured: 27–37 µs)


def slip_velocity(pair: Pair, w_t, spin_a, spin_b):
    """The tangential velocity of the contact point of a relative to b, along t₀ (m/s), free bodies."""
    slip = w_t + pair.a.radius * spin_a
    if not pair.b_is_fixed:
        slip = slip + pair.b.radius * spin_b
    return slip


def body_motion(pair: Pair, w_n, w_t) -> dict:
    """Each body's velocity along n₀ and t₀ for a relative velocity w, in the centre-of-mass frame (for a
    wall or a fixed body: its frame)."""
    if pair.b_is_fixed:
        return {"a": (w_n, w_t), "b": (0.0, 0.0)}
    m_a, m_b = pair.a.mass, pair.b.mass
    share_a, share_b = m_b / (m_a + m_b), -m_a / (m_a + m_b)
    return {"a": (share_a * w_n, share_a * w_t), "b": (share_b * w_n, share_b * w_t)}


class Reference(Record):
    """The collision converged in the step: ``result`` the motion after it (one lane; the first-order
    extrapolation of the two finest runs), ``dt`` the finest step (s), ``agreement`` the difference
    of J_t between the last two extrapolations as a fraction of μ·|J_n| (of |J_t| without friction),
    ``converged`` when it is ≤ 1 % (:data:`REFERENCE_ACCEPTED`); ``onset_spread`` the spread of J_t over
    onset phases at the finest step, as the same fraction (0 where only the touching start was run), which
    must be ≤ 1 % too. ``rebound_agreement`` and ``rebound_spread`` are the same two for the rebound
    velocity v′, as fractions of |v′(ref)|: ε's reference is converged when both are ≤ 1 %. ``stuck``: every
    run of the reference stuck (a cohesive law): v′(ref) = 0, an outcome, converged."""

    _fields = ("result", "dt", "agreement", "onset_spread", "rebound_agreement", "rebound_spread", "stuck")
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"onset_spread": 0.0, "rebound_agreement": 0.0, "rebound_spread": 0.0, "stuck": False}

    @property
    def converged(self) -> bool:
        """Whether J_t(ref) is converged: α_t (and the spin error) are defined."""
        return self.agreement <= REFERENCE_ACCEPTED and self.onset_spread <= REFERENCE_ACCEPTED

    @property
    def rebound_converged(self) -> bool:
        """Whether v′(ref) is converged: ε is defined."""
        return self.rebound_agreement <= REFERENCE_ACCEPTED and self.rebound_spread <= REFERENCE_ACCEPTED

    def converged_for(self, criterion: str) -> bool:
        """Whether the measure the ``criterion`` judges is defined."""
        return self.rebound_converged if criterion == "rebound" else self.converged

    @property
    def rebound(self) -> tuple[float, float]:
        """v′(ref): the relative velocity of the centres after the collision, along n₀ and t₀ (m/s)."""
        return float(self.result.normal_after[0]), float(self.result.tangential_after[0])

    def normal_impulse(self, pair: Pair, impact: Impact) -> float:
        """J_n(ref), the normal impulse on body a along n₀ (N·s; negative: it pushes a back)."""
        return normal_impulse(pair, float(self.result.normal_after[0]), impact.normal)


def normal_impulse(pair: Pair, normal_after, normal_before):
    """J_n on body a along n₀, m*·(w_n,after − w_n,before) (N·s): m_a times the change of a's velocity
    in the centre-of-mass frame, m_a itself against a wall or a fixed body."""
    return pair.effective_mass * (np.asarray(normal_after) - normal_before)


def reference(
    law, tangential, pair, impacts: list[Impact], contact_time, *, contact_end="overlap", phases=None
) -> list[Reference]:
    """The converged collision of each impact: ΔT/1000 halved until two extrapolations agree to 1e-9
    of μ·|J_n| (at most down to ΔT/8000), every impact and halving one batch of lanes (velocity
    Verlet, touching start; ``contact_time`` ΔT, or one per impact). With onset ``phases`` the finest
    step is run at each of them too, and an impact whose J_t spreads over them by more than 1 % of
    μ·|J_n| is not converged."""
    return run_steps(reference_steps(law, tangential, pair, impacts, contact_time, contact_end=contact_end,
                                     phases=phases))  # fmt: skip


def reference_steps(law, tangential, pair, impacts, contact_time, *, contact_end="overlap", phases=None):
    """:func:`reference` as steps (:mod:`dtcalc.sim.steps`): one batch of lanes."""
    levels = REFERENCE_START * 2.0 ** np.arange(REFERENCE_HALVINGS + 1)
    onsets = np.zeros(0) if phases is None else np.asarray(phases, dtype=float).reshape(-1)
    onsets = onsets[onsets != 0.0]  # (the touching start is the finest level's own lane)
    per = levels.size + onsets.size
    n = len(impacts)
    times = np.broadcast_to(np.asarray(contact_time, dtype=float), (n,))  # ΔT of each impact
    ladder = np.concatenate([levels, np.full(onsets.size, levels[-1])])  # ΔT divided by these
    (result,) = yield [
        ObliqueJob(
            law,
            tangential,
            pair,
            np.repeat([i.velocity for i in impacts], per),
            np.repeat([i.angle for i in impacts], per),
            (times[:, None] / ladder[None, :]).reshape(-1),
            spin_a=np.repeat([i.spin_a for i in impacts], per),
            spin_b=np.repeat([i.spin_b for i in impacts], per),
            onset_phase=np.tile(np.concatenate([np.zeros(levels.size), onsets]), n),
            contact_end=contact_end,
            max_steps=reference_budget(law, impacts, times, levels[-1]),
        )
    ]
    friction = np.broadcast_to(np.asarray(tangential.friction, dtype=float), (n,))
    # every impact at once (a row each): its halvings' runs, their extrapolations (first order), and the finest
    # step at every onset; then, per impact, the first extrapolation that agrees with the one before
    by_impact = {name: getattr(result, name).reshape(n, per) for name in ObliqueCollisions._fields}
    runs = {name: lanes[:, : levels.size] for name, lanes in by_impact.items()}
    finest = by_impact["tangential_impulse"][:, levels.size - 1 :]  # the finest step, every onset
    finest_n = by_impact["normal_after"][:, levels.size - 1 :]
    finest_t = by_impact["tangential_after"][:, levels.size - 1 :]
    rebound_spreads = np.hypot(np.ptp(finest_n, axis=1), np.ptp(finest_t, axis=1))
    extrapolated = {name: 2.0 * runs[name][:, 1:] - runs[name][:, :-1] for name in EXTRAPOLATED}
    impulses = extrapolated["tangential_impulse"]
    normal_before = np.array([i.normal for i in impacts])[:, None]
    coulomb = np.abs(friction[:, None] * normal_impulse(pair, extrapolated["normal_after"], normal_before))
    scales = np.where(coulomb > 0, coulomb, np.abs(impulses))  # μ·|J_n|; |J_t| without friction
    agrees = np.abs(impulses[:, 1:] - impulses[:, :-1]) <= REFERENCE_TOLERANCE * scales[:, 1:]
    lasts = np.where(agrees.any(axis=1), 1 + np.argmax(agrees, axis=1), impulses.shape[1] - 1)
    spreads = np.ptp(finest, axis=1)
    refs = []
    for k in range(n):
        last = int(lasts[k])
        scale = scales[k, last] or 1.0
        agreement = abs(impulses[k, last] - impulses[k, last - 1]) / scale
        spread = float(spreads[k]) / (scales[k, -1] or 1.0)
        lane = {name: runs[name][k, last + 1 : last + 2] for name in ObliqueCollisions._fields}
        lane.update({name: extrapolated[name][k, last : last + 1] for name in EXTRAPOLATED})
        rebound = np.hypot(extrapolated["normal_after"][k], extrapolated["tangential_after"][k])  # |v′| per level
        change = np.hypot(*(extrapolated[name][k, last] - extrapolated[name][k, last - 1]
                            for name in ("normal_after", "tangential_after")))  # fmt: skip
        size = float(rebound[last]) or 1.0
        refs.append(
            Reference(ObliqueCollisions(**lane), float(times[k] / levels[last + 1]), float(agreement), spread,
                      float(change) / size, float(rebound_spreads[k]) / size, bool(by_impact["stuck"][k].all()))
        )  # fmt: skip
    return refs


def _over_phases(by_lane, converged: bool, reduce) -> float | None:
    """An error of each onset phase reduced over them (worst: ``np.max``, mean: ``np.mean``); None where it is
    undefined (``by_lane`` None) or its reference did not converge."""
    return None if by_lane is None or not converged else float(reduce(by_lane))


class ObliqueCheck(Record):
    """One impact at one step, over onset phases: the normal α, the rebound error ε and the tangential α_t
    (worst and mean), and at the worst phase of the judged measure the motion after the collision beside its
    reference. ``criterion`` says which measure is judged beside α: ``rebound`` (ε) or ``coulomb`` (α_t)."""

    _fields = (
        "pair",
        "impact",
        "result",
        "reference",
        "alpha_tangential_by_lane",
        "friction",
        "sliding",
        "alpha_normal_by_lane",
        "spin_error_by_lane",
        "rebound_error_by_lane",
        "criterion",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"spin_error_by_lane": None, "rebound_error_by_lane": None, "criterion": "rebound"}

    @property
    def reference_converged(self) -> bool:
        """Whether the reference of the judged measure converged (ε's: v′; α_t's: J_t)."""
        return self.reference.converged_for(self.criterion)

    @property
    def normal_impulse_ref(self) -> float:
        return float(self.reference.normal_impulse(self.pair, self.impact))

    @property
    def spin_error(self) -> float | None:
        """|ΔJ_t|/|J_t| at the worst phase (%), the relative error of the spin; not judged."""
        a = self.spin_error_by_lane
        return None if a is None else float(np.asarray(a)[self.worst])

    @property
    def small_impulse(self) -> bool:
        """Whether |J_t(ref)| is under 10 % of μ·|J_n(ref)|: the spin error is then that of a small quantity."""
        scale = abs(self.friction * self.normal_impulse_ref)
        return scale > 0 and abs(float(self.reference.result.tangential_impulse[0])) < SMALL_IMPULSE * scale

    @property
    def worst(self) -> int:
        return int(np.argmax(self.judged))

    @property
    def measure(self) -> np.ndarray | None:
        """The judged measure beside α of each lane (%): ε or α_t by the criterion; None where it is undefined
        or its reference did not converge."""
        a = self.rebound_error_by_lane if self.criterion == "rebound" else self.alpha_tangential_by_lane
        return None if a is None or not self.reference_converged else np.asarray(a)

    @property
    def judged(self) -> np.ndarray:
        """max(α_n, ε) of each lane (%) (max(α_n, α_t) with the Coulomb criterion; α_n alone where the measure
        is undefined or its reference did not converge)."""
        if self.measure is None:
            return np.asarray(self.alpha_normal_by_lane)
        return np.maximum(self.alpha_normal_by_lane, self.measure)

    @property
    def governing_measure(self) -> str:
        """Which error is the judged one at the worst phase: ``normal`` (α), ``rebound`` (ε) or ``coulomb`` (α_t)."""
        w = self.worst
        if self.measure is None or self.alpha_normal_by_lane[w] >= self.measure[w]:
            return "normal"
        return self.criterion

    @property
    def rebound_error(self) -> float | None:
        """ε, worst phase (%); None where v′(ref) did not converge."""
        return _over_phases(self.rebound_error_by_lane, self.reference.rebound_converged, np.max)

    @property
    def rebound_error_mean(self) -> float | None:
        return _over_phases(self.rebound_error_by_lane, self.reference.rebound_converged, np.mean)

    @property
    def alpha(self) -> float:
        """The normal error, worst phase, against the converged collision (%)."""
        return float(np.max(self.alpha_normal_by_lane))

    @property
    def collisions(self) -> ObliqueCollisions:
        """The result with its normal α judged as the check judges it (against the converged e_n)."""
        fields = {name: getattr(self.result, name) for name in ObliqueCollisions._fields}
        return ObliqueCollisions(**{**fields, "alpha": np.asarray(self.alpha_normal_by_lane)})

    @property
    def alpha_eq20(self) -> float:
        """The normal error, worst phase, against ζ (eq 20, %)."""
        return float(np.max(self.result.alpha))

    @property
    def alpha_tangential(self) -> float | None:
        """α_t, worst phase (%); None where undefined (μ = 0, J_n(ref) = 0) or J_t(ref) did not converge."""
        return _over_phases(self.alpha_tangential_by_lane, self.reference.converged, np.max)

    @property
    def alpha_tangential_mean(self) -> float | None:
        return _over_phases(self.alpha_tangential_by_lane, self.reference.converged, np.mean)

    @property
    def alpha_judged(self) -> float:
        return float(np.max(self.judged))

    def fields(self) -> dict:
        """The JSON keys of an oblique check (velocities after in the frame of first touch)."""
        r, ref, w = self.result, self.reference.result, self.worst
        pair = self.pair
        before = slip_velocity(pair, self.impact.tangential, self.impact.spin_a, self.impact.spin_b)
        after = slip_velocity(pair, r.tangential_after[w], r.spin_a[w], r.spin_b[w])
        motion = body_motion(pair, r.normal_after[w], r.tangential_after[w])
        motion_ref = body_motion(pair, ref.normal_after[0], ref.tangential_after[0])
        out = {
            "angle": self.impact.angle,
            "friction": self.friction,
            "sliding": self.sliding,
            "spin_a_before": self.impact.spin_a,
            "spin_b_before": self.impact.spin_b,
            "alpha_tangential": self.alpha_tangential,
            "alpha_tangential_mean": self.alpha_tangential_mean,
            "rebound_error": self.rebound_error,
            "rebound_error_mean": self.rebound_error_mean,
            "tangential_criterion": self.criterion,
            "governing_measure": self.governing_measure,
            "alpha_eq20": self.alpha_eq20,
            "normal_restitution_ref": float(-ref.normal_after[0] / self.impact.normal),
            "spin_error": self.spin_error,
            "spin_error_small_impulse": self.small_impulse,
            "normal_impulse_ref": self.normal_impulse_ref,
            "tangential_impulse": float(r.tangential_impulse[w]),
            "tangential_impulse_ref": float(ref.tangential_impulse[0]),
            "reference_dt": self.reference.dt,
            "reference_agreement": self.reference.agreement,
            "reference_converged": self.reference_converged,
            "reference_rebound_agreement": self.reference.rebound_agreement,
            "tangential_restitution": None if before == 0 else float(-after / before),
            "rebound_angle": float(math.degrees(math.atan2(r.tangential_after[w], -r.normal_after[w]))),
        }
        for body in ("a", "b"):
            (n, t), (n_ref, t_ref) = motion[body], motion_ref[body]
            spin, spin_ref = getattr(r, f"spin_{body}")[w], getattr(ref, f"spin_{body}")[0]
            out[f"{body}_velocity_normal"] = float(n)
            out[f"{body}_velocity_tangential"] = float(t)
            out[f"{body}_spin"] = float(spin)
            out[f"{body}_velocity_normal_ref"] = float(n_ref)
            out[f"{body}_velocity_tangential_ref"] = float(t_ref)
            out[f"{body}_spin_ref"] = float(spin_ref)
        return out


def check(simulation, impact: Impact, dt: float, *, ref: Reference | None = None) -> ObliqueCheck:
    """``impact`` at the step ``dt`` for every onset phase of ``simulation`` (a
    :class:`dtcalc.studies.Simulation` with friction: its law, tangential law, integrator, contact end
    and step budget), judged against its converged reference (``ref``, or one run here)."""
    law, tangential, pair = simulation.law, simulation.tangential, simulation.pair
    contact_end = simulation.contact_end
    result = collide_oblique(
        law,
        tangential,
        pair,
        impact.velocity,
        impact.angle,
        dt,
        spin_a=impact.spin_a,
        spin_b=impact.spin_b,
        integrator=simulation.integrator,
        onset_phase=simulation.phases,
        contact_end=contact_end,
        max_steps=simulation.max_steps,
    )
    if ref is None:
        (ref,) = reference(law, tangential, pair, [impact], simulation.paper.contact_time, contact_end=contact_end)
    impulse_ref = float(ref.result.tangential_impulse[0])
    mu = float(tangential.friction)
    alpha_t = tangential_error(result.tangential_impulse, impulse_ref, ref.normal_impulse(pair, impact), mu)
    spin = spin_error(result.tangential_impulse, impulse_ref)
    if impulse_ref == 0.0:  # nothing tangential (head-on without spin): eq 20's α, the head-on engine's own, and ε = α
        alpha_n = np.asarray(result.alpha)
        epsilon = alpha_n
    elif ref.stuck:  # the converged collision sticks: its outcome against the lanes' (outcome_errors)
        alpha_n = epsilon = np.zeros(np.shape(result.alpha))
    else:
        alpha_n = normal_error(result.restitution_sim, float(ref.result.normal_after[0]), impact.normal)
        epsilon = rebound_error(result.normal_after, result.tangential_after, ref.rebound)
    alpha_n, alpha_t, epsilon = outcome_errors(result.stuck, ref.stuck, alpha_n, alpha_t, epsilon)
    criterion = simulation.obliquity.criterion if simulation.obliquity is not None else "rebound"
    return ObliqueCheck(pair, impact, result, ref, alpha_t, mu, tangential.sliding, alpha_n, spin, epsilon, criterion)


class AngleJudge:
    """max(α, ε) of one collision over impact angles and onset phases, at many steps at once, as
    ``solve --friction`` and ``check`` judge a step: the normal error against the converged e_n where
    something tangential happens (eq 20's head-on), the rebound error ε against the converged v′ (with
    ``criterion="coulomb"``: α_t on the Coulomb scale); one batch of references.

    Where an angle's reference does not converge (LAMMPS' mindlin rule; a contact at the edge between
    sticking and sliding, whose tangential impulse jumps with any perturbation), the judged measure is
    undefined there and not judged (:attr:`unconverged_angles` says where); α_t is reported where J_t(ref)
    converged. ``contact_time`` is ΔT of the references'
    steps, or one per angle (``verify``'s: the contact time at each angle's normal speed). With
    ``reference_phases`` the finest reference step is run at those onsets too, and an angle where they
    end on different branches is unconverged. An angle whose converged collision sticks is an outcome.

    ``judge(dts, phases)`` returns per step (a :class:`Judgement`): the worst max(α, ε) (ε alone with
    ``normal=False``; α_t for ``ε`` with the Coulomb criterion), the angle where it is worst, the worst α,
    α_t and ε on their own, and which measure governs. With ``prepared=False`` the references
    are left to :meth:`prepare`'s steps (:mod:`dtcalc.sim.steps`), and :meth:`judge_steps` is ``judge``
    as steps."""

    def __init__(
        self, law, tangential, pair, speed, angles, contact_time, *, spin_a=0.0, spin_b=0.0, integrator="verlet",
        contact_end="overlap", max_steps=DEFAULT_MAX_STEPS, normal=True, reference_phases=None,
        prepared=True, criterion="rebound",
    ):  # fmt: skip
        self.normal, self.criterion = normal, criterion
        self.law, self.tangential, self.pair, self.speed = law, tangential, pair, speed
        self.angles = np.asarray(angles, dtype=float)
        self.spin_a, self.spin_b = spin_a, spin_b
        self.integrator, self.contact_end, self.max_steps = integrator, contact_end, max_steps
        self._contact_time, self._reference_phases = contact_time, reference_phases
        if prepared:
            run_steps(self.prepare())

    def prepare(self):
        """The references, as steps; returns the judge."""
        impacts = [Impact(self.speed, float(a), self.spin_a, self.spin_b) for a in self.angles]
        self.references = yield from reference_steps(
            self.law, self.tangential, self.pair, impacts, self._contact_time, contact_end=self.contact_end,
            phases=self._reference_phases,
        )  # fmt: skip
        refs = self.references
        pair, speed, tangential = self.pair, self.speed, self.tangential
        self.ref_impulse = np.array([float(r.result.tangential_impulse[0]) for r in refs])
        v_n = speed * np.cos(np.radians(self.angles))
        self.ref_normal = np.array([-float(r.result.normal_after[0]) for r in refs]) / v_n
        j_n = np.array(
            [float(normal_impulse(pair, r.result.normal_after[0], v)) for r, v in zip(refs, v_n, strict=True)]
        )
        self.coulomb = np.abs(float(tangential.friction) * j_n)  # μ·|J_n(ref)| per angle
        self.rebound_ref = np.array([r.rebound for r in refs]).reshape(-1, 2)  # v′(ref) per angle
        self.impulse_converged = np.array([r.converged for r in refs])  # α_t defined
        self.ref_stuck = np.array([r.stuck for r in refs], dtype=bool)  # the converged collision sticks
        self.converged_by_angle = np.array([r.converged_for(self.criterion) for r in refs])  # the judged measure
        self.converged = bool(self.converged_by_angle.all())
        return self

    @property
    def unconverged_angles(self) -> list[float]:
        """The angles whose reference did not converge: the judged measure is undefined there and not judged."""
        return [float(a) for a in self.angles[~self.converged_by_angle]]

    @property
    def stuck_angles(self) -> list[float]:
        """The angles where the converged collision sticks: an outcome there, judged by whether the step under
        test sticks too (see :func:`sticking_errors`)."""
        return [float(a) for a in self.angles[self.ref_stuck]]

    def judge(self, dts, phases):
        return run_steps(self.judge_steps(dts, phases))

    def judge_steps(self, dts, phases):
        dts = np.atleast_1d(np.asarray(dts, dtype=float))
        n_d, n_a, n_p = dts.size, self.angles.size, np.size(phases)
        (result,) = yield [
            ObliqueJob(
                self.law, self.tangential, self.pair, self.speed, np.tile(np.repeat(self.angles, n_p), n_d),
                np.repeat(dts, n_a * n_p), spin_a=self.spin_a, spin_b=self.spin_b, integrator=self.integrator,
                onset_phase=np.tile(phases, n_d * n_a), contact_end=self.contact_end, max_steps=self.max_steps,
            )
        ]  # fmt: skip
        judged_t = (self.ref_impulse != 0.0)[None, :, None]
        ref_normal = np.where(self.ref_stuck, 1.0, self.ref_normal)[None, :, None]  # (stuck: set below)
        restitution = result.restitution_sim.reshape(n_d, n_a, n_p)
        against_ref = np.abs(restitution - ref_normal) / np.abs(ref_normal) * 100.0  # (see normal_error)
        alpha = np.where(judged_t, against_ref, result.alpha.reshape(n_d, n_a, n_p))
        impulse = result.tangential_impulse.reshape(n_d, n_a, n_p)
        has_scale = ((self.coulomb > 0) & self.impulse_converged)[None, :, None]
        safe = np.where(self.coulomb > 0, self.coulomb, 1.0)[None, :, None]
        alpha_t = np.where(has_scale, np.abs(impulse - self.ref_impulse[None, :, None]) / safe * 100.0, 0.0)
        ref_n, ref_t = (self.rebound_ref[None, :, k, None] for k in (0, 1))
        change = np.hypot(result.normal_after.reshape(n_d, n_a, n_p) - ref_n,
                          result.tangential_after.reshape(n_d, n_a, n_p) - ref_t)  # fmt: skip
        size = np.hypot(ref_n, ref_t)
        epsilon = np.where(judged_t, change / np.where(size > 0, size, 1.0) * 100.0, alpha)  # head-on: ε = α
        epsilon = np.where(self.converged_by_angle[None, :, None] | (self.criterion != "rebound"), epsilon, 0.0)
        stuck = result.stuck.reshape(n_d, n_a, n_p)
        if stuck.any() or self.ref_stuck.any():
            alpha, alpha_t, epsilon = sticking_errors(stuck, self.ref_stuck[None, :, None], alpha, alpha_t, epsilon)
        measure = epsilon if self.criterion == "rebound" else alpha_t
        by_angle = (np.maximum(alpha, measure) if self.normal else measure).max(axis=2)
        worst_angle = np.argmax(by_angle, axis=1)
        rows = np.arange(n_d)
        normal_governs = alpha.max(axis=2)[rows, worst_angle] >= measure.max(axis=2)[rows, worst_angle]
        return Judgement(
            by_angle.max(axis=1),
            self.angles[worst_angle],
            alpha.max(axis=(1, 2)),
            alpha_t.max(axis=(1, 2)),
            epsilon.max(axis=(1, 2)),
            np.where(normal_governs & self.normal, "normal", self.criterion),
            stuck.all(axis=2),
            by_angle,
            alpha.max(axis=2),
            alpha_t.max(axis=2),
            epsilon.max(axis=2),
        )


class Judgement(NamedTuple):
    """Per step of an :class:`AngleJudge`: the worst judged error, the angle where it is worst, the worst
    α, α_t and ε on their own (%), which measure governs (``normal``, ``rebound`` or ``coulomb``) and, per
    angle, whether the collision at the step sticks at every onset (``sticks``; see :func:`sticking_errors`);
    then per step and angle (worst over the onsets): the judged error, α, α_t and ε (``check --pair``'s rows)."""

    worst: np.ndarray
    angle: np.ndarray
    alpha: np.ndarray
    alpha_tangential: np.ndarray
    rebound_error: np.ndarray
    measure: np.ndarray
    sticks: np.ndarray | None = None
    judged_by_angle: np.ndarray | None = None
    alpha_by_angle: np.ndarray | None = None
    alpha_tangential_by_angle: np.ndarray | None = None
    rebound_error_by_angle: np.ndarray | None = None


def rigid_limit(pair: Pair, impact: Impact, restitution: float, friction: float) -> dict:
    """The rigid-body Coulomb impact of solid spheres: the tangential impulse that stops the slip,
    m*·(2/7)·w_c, or the sliding one, μ·(1 + e)·m*·v_n, whichever is smaller; its rebound angle."""
    m = pair.effective_mass
    slip = slip_velocity(pair, impact.tangential, impact.spin_a, impact.spin_b)
    sticking = 2.0 / 7.0 * abs(slip)
    sliding = friction * (1.0 + restitution) * impact.normal
    dw = -math.copysign(min(sticking, sliding), slip)
    w_t = impact.tangential + dw
    impulse = m * dw
    return {
        "tangential_impulse": impulse,
        "spin_a": impact.spin_a + 2.5 * impulse / (pair.a.mass * pair.a.radius),  # I = (2/5)mR², arm R
        "sliding": sliding < sticking,
        "rebound_angle": math.degrees(math.atan2(w_t, restitution * impact.normal)),
    }


class AngleTable(Record):
    """One step judged over impact angles: ``checks`` one :class:`ObliqueCheck` per angle, ``rigid`` the
    rigid-body Coulomb limit of each; ``dt`` (s), the ``paper`` step record, ``integrator``."""

    _fields = ("paper", "dt", "integrator", "restitution", "friction", "sliding", "checks", "rigid")
    __slots__ = _fields

    @property
    def criterion(self) -> str:
        """What judges the tangential response: ``rebound`` (ε) or ``coulomb`` (α_t)."""
        return self.checks[0].criterion if self.checks else "rebound"

    @property
    def judged_key(self) -> str:
        """The row key of the judged tangential error."""
        return "alpha_tangential" if self.criterion == "coulomb" else "rebound_error"

    def rows(self) -> list[dict]:
        """Per angle: the normal and tangential restitution, rebound angle, spin after, α and α_t, each
        beside the converged collision and the rigid-body limit; the normalised incidence and recoil
        Ψ₁ = w_c/(μ(1 + e)v_n) and Ψ₂ = w_c,after/(μ(1 + e)v_n) of the oblique-impact literature."""
        rows = []
        for c, rigid in zip(self.checks, self.rigid, strict=True):
            f = c.fields()
            w = c.worst
            r, ref = c.result, c.reference.result
            impact = c.impact
            scale = self.friction * (1.0 + self.restitution) * impact.normal
            before = slip_velocity(c.pair, impact.tangential, impact.spin_a, impact.spin_b)
            after = slip_velocity(c.pair, r.tangential_after[w], r.spin_a[w], r.spin_b[w])
            after_ref = slip_velocity(c.pair, ref.tangential_after[0], ref.spin_a[0], ref.spin_b[0])
            psi1 = before / scale if scale else None
            rows.append(
                {
                    "angle": impact.angle,
                    "normal_restitution": float(r.restitution_sim[w]),
                    "normal_restitution_ref": float(-ref.normal_after[0] / impact.normal),
                    "tangential_restitution": f["tangential_restitution"],
                    "tangential_restitution_ref": None if before == 0 else float(-after_ref / before),
                    "rebound_angle": f["rebound_angle"],
                    "rebound_angle_ref": float(math.degrees(math.atan2(ref.tangential_after[0], -ref.normal_after[0]))),
                    "rebound_angle_rigid": rigid["rebound_angle"],
                    "a_spin": f["a_spin"],
                    "a_spin_ref": f["a_spin_ref"],
                    "a_spin_rigid": rigid["spin_a"],
                    "tangential_impulse": f["tangential_impulse"],
                    "tangential_impulse_ref": f["tangential_impulse_ref"],
                    "tangential_impulse_rigid": rigid["tangential_impulse"],
                    "alpha": c.alpha,
                    "alpha_eq20": c.alpha_eq20,
                    "alpha_tangential": c.alpha_tangential,
                    "rebound_error": c.rebound_error,
                    "spin_error": c.spin_error,
                    "normal_impulse_ref": c.normal_impulse_ref,
                    "psi1": psi1,
                    "psi2": None if psi1 is None else float(after / scale),
                    "psi2_ref": None if psi1 is None else float(after_ref / scale),
                    "psi2_rigid": None if psi1 is None else float(max(psi1 - 3.5, 0.0)),
                    **peak_fields(float(np.max(r.peak_overlap)), float(np.max(r.peak_normal_force)),
                                  c.pair.effective_radius),
                }
            )
        return rows

    def peak(self, rows) -> dict:
        """The largest peak of ``rows`` (those of :meth:`rows`; the most nearly head-on): :func:`largest_peak`."""
        return largest_peak(rows)

    def as_dict(self) -> dict:
        rows = self.rows()
        return {
            "model": self.paper.model,
            "dt": self.dt,
            "c_dt": self.dt / self.paper.contact_time,
            "integrator": self.integrator,
            "friction": self.friction,
            "sliding": self.sliding,
            "restitution": self.restitution,
            "tangential_criterion": self.criterion,
            **self.peak(rows),
            "angles": rows,
        }


def angle_table(simulation, angles, dt: float) -> AngleTable:
    """The step ``dt`` judged at every angle of ``angles`` (degrees) for the frictional ``simulation`` (a
    :class:`dtcalc.studies.Simulation`: its relative speed and spins at each angle), against one batch of
    references; its ``progress(fraction, lane_steps)`` is told after the references and after each angle."""
    sim, progress = simulation, simulation.progress
    law, tangential, pair, paper = sim.law, sim.tangential, sim.pair, sim.paper
    impacts = [Impact(sim.velocity, float(a), sim.obliquity.spin_a, sim.obliquity.spin_b) for a in angles]
    # the estimate, in head-on lane steps: each engine step costs its lanes' oblique steps and its own overhead
    per_angle = paper.contact_time / dt * (sim.phases.size * OBLIQUE_LANE_WEIGHT + OBLIQUE_STEP_OVERHEAD)
    refs_work = 15000.0 * (len(impacts) * OBLIQUE_LANE_WEIGHT + OBLIQUE_STEP_OVERHEAD)  # ΔT/1000 … ΔT/8000
    total = refs_work + per_angle * len(impacts)
    if progress is not None:
        progress(0.0, total)
    refs = reference(law, tangential, pair, impacts, paper.contact_time, contact_end=sim.contact_end)
    checks = []
    for k, (impact, ref) in enumerate(zip(impacts, refs, strict=True)):
        if progress is not None:
            progress((refs_work + k * per_angle) / total, total)
        checks.append(check(sim, impact, dt, ref=ref))
    if progress is not None:
        progress(1.0, total)
    zeta = float(law.restitution)
    mu = float(tangential.friction)
    rigid = [rigid_limit(pair, impact, zeta, mu) for impact in impacts]
    return AngleTable(paper, dt, sim.integrator, zeta, mu, tangential.sliding, checks, rigid)


__all__ = [
    "DEFAULT_ANGLES",
    "AngleJudge",
    "AngleTable",
    "Impact",
    "Judgement",
    "ObliqueCheck",
    "Reference",
    "angle_table",
    "body_motion",
    "check",
    "normal_impulse",
    "rebound_error",
    "reference",
    "rigid_limit",
    "slip_velocity",
    "spin_error",
    "tangential_error",
]
