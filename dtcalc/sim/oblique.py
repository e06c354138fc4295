"""The oblique collision: the whole Hertz–Mindlin contact, with friction, rotation and spin.

The head-on engine (:mod:`dtcalc.sim.headon`) judges the normal half of a contact, head-on. Real
collisions are oblique: the tangential spring of two solid spheres acts on (2/7)·m* once
rotation is counted and oscillates about 1.7 times faster than the normal one. This module
integrates the collision in the plane of impact, vectorised over lanes like the head-on
engine (lanes may differ in angle, step, onset phase and friction).

Geometry (2-D). ``d`` is the vector from the centre of body a to that of b (for a wall:
from a's centre to the wall, along the wall's normal), ``w = v_a − v_b`` the relative
velocity of the centres. At first touch the normal n₀ points from a to b and t₀ along the
relative tangential velocity; spins ω are about z = n₀ × t₀. An impact of speed v at angle θ
from the normal has w = v·(cos θ, sin θ). The normal follows the line of centres at every step
(for a wall it is the wall's). Solid spheres, I = (2/5)·m·R²; a wall or a fixed body neither
moves nor turns. The relative motion is integrated with the effective mass m*, the bodies'
velocities after follow from momentum, as in :func:`dtcalc.sim.headon.body_velocities_after`.

The tangential law, matched operation for operation (signs as in the sources: ``en`` points
from b to a, the "j to i" of the pair styles):

- ``sliding="liggghts"`` (default), LIGGGHTS ``tangential history`` (src/surface_model_default.h,
  src/tangential_model_history.h, src/normal_model_hertz.h; EDEM's Hertz–Mindlin no-slip):
  slip velocity w_c = v_t − (r_a·ω_a + r_b·ω_b)·(ẑ × en) with lever arms r = R − δ/2; the spring
  s ← s + w_c·Δt, then projected onto the current tangent plane; F_t = −k_t·s; if k_t·|s| > μ·|Fⁿ|
  the spring is cut back to μ·|Fⁿ|/k_t and no damping acts, else F_t −= γ_t·w_c.
- ``sliding="lammps"``, LAMMPS ``pair_style granular … tangential mindlin`` (29 Sep 2021,
  src/GRANULAR/pair_granular.cpp): the slip velocity with the full radii; the spring first
  rotated into the tangent plane (its length kept) when its normal part matters
  (|s·en|·k_t > 10⁻¹⁰·μ|Fⁿ|), then s ← s + w_c·Δt; F_t = −k_t·s − γ_t·w_c, and if |F_t| > μ·|Fⁿ|
  the spring is rescaled so that the damped force equals μ·|Fⁿ|. Against a wall (LAMMPS
  src/GRANULAR/fix_wall_gran.cpp) the torque, too, takes the full radius.

Torques on both laws: T = −r·(en × F_t) with r = R − δ/2 (the contact point). The spring is
reset when contact ends. Integrators and the lane driver are the head-on engine's
(:mod:`dtcalc.sim`); ``verlet`` is LAMMPS/LIGGGHTS ``fix nve/sphere``, which kicks the spins
with the torques exactly as the velocities with the forces. Lanes without friction, or head-on
without spin, need no tangential part: they are run by the head-on engine, to the last digit
and at its cost. The default law between two bodies (the paper's Hertz–Mindlin under LIGGGHTS'
rule, what every oblique study runs) has its own lanes, :class:`PairHertzMindlinLanes`: the same
formulas in place, at about 60 % of the cost of :class:`ObliqueLanes` (20,000 lanes), which runs
every other law and rule; against a wall it is :class:`WallHertzMindlinLanes`, the same with the
normal fixed (less than half the general lanes' cost on a deck's walls). The in-place lanes drop
their ended lanes only once they are an eighth of those held (:data:`COMPACT_FROM`); until then
those are kept frozen, at rest in contact with no force, which changes no digit.

Where it is written: this module takes the jobs (:func:`collide_oblique`, :func:`collide_oblique_many`),
broadcasts and checks them, and turns their lanes' outcome into results; :mod:`dtcalc.sim.oblique_rounds`
puts the lanes into engine calls, shares a round out among worker processes and drives each call;
:mod:`dtcalc.sim.oblique_lanes` holds :class:`ObliqueLanes` and what every kind of lanes shares, and
:mod:`dtcalc.sim.mindlin_lanes` the default law's lanes. Their public names are all importable from here.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import Pair
from ..errors import StepBudgetExceeded
from ..limits import check, check_count
from ..models import Law, check_force_end
from ..models.tangential import TangentialLaw
from .headon import DEFAULT_MAX_STEPS, check_contact_end, collide
from .integrators import check_integrator
from .mindlin_lanes import PairHertzMindlinLanes, WallHertzMindlinLanes
from .oblique_lanes import COMPACT_FROM, LAMMPS_EPSILON, MAX_LANES, ObliqueLanes, _result_rows, _rows
from .oblique_rounds import PARALLEL_FROM, _chunks, _drive, _in_workers, _scatter, _Slice
from .steps import OBLIQUE_LANE_WEIGHT


class ObliqueCollisions(Record):
    """Results per lane (arrays), in the frame of first touch (n₀ from a to b, t₀, spins about z).

    ``normal_after``/``tangential_after``: the relative velocity of the centres w = v_a − v_b after
    the collision (m/s; normal_after < 0 separates); ``spin_a``/``spin_b`` (rad/s);
    ``restitution_sim`` = −w_n,after/w_n,before and ``alpha`` (eq 19, 20); ``tangential_impulse``
    J_t on body a along t₀ (N·s); ``steps_in_contact``; ``contact_duration`` (s);
    ``separation_x``/``separation_y``: d = x_b − x_a when the lane ended (m; for a wall x is the
    distance to it; NaN for the lanes run by the head-on engine); ``stuck``: a lane of a cohesive law whose
    contact had not ended after :data:`~dtcalc.sim.lanes.STICK_AFTER` times its estimated steps (the bodies
    stick: its relative velocity after is 0, the velocity of bodies that move together).
    ``peak_overlap`` (m) and
    ``peak_normal_force`` (N): the largest overlap and normal force of the collision, as the head-on engine's.
    """

    _fields = (
        "normal_after",
        "tangential_after",
        "spin_a",
        "spin_b",
        "restitution_sim",
        "alpha",
        "tangential_impulse",
        "steps_in_contact",
        "contact_duration",
        "separation_x",
        "separation_y",
        "stuck",
        "peak_overlap",
        "peak_normal_force",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"stuck": None}


class ObliqueJob(Record):
    """The arguments of one :func:`collide_oblique` call, for :func:`collide_oblique_many`."""

    _fields = ("law", "tangential", "pair", "velocity", "angle", "dt", "spin_a", "spin_b", "integrator",
               "onset_phase", "contact_end", "max_steps")  # fmt: skip
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "spin_a": 0.0,
        "spin_b": 0.0,
        "integrator": "verlet",
        "onset_phase": 0.0,
        "contact_end": "overlap",
        "max_steps": DEFAULT_MAX_STEPS,
    }


def collide_oblique(
    law: Law,
    tangential: TangentialLaw,
    pair: Pair,
    velocity,
    angle,
    dt,
    *,
    spin_a=0.0,
    spin_b=0.0,
    integrator: str = "verlet",
    onset_phase=0.0,
    contact_end: str = "overlap",
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
) -> ObliqueCollisions:
    """Run one oblique collision per lane.

    Parameters
    ----------
    law : ContactLaw
        The normal law (:mod:`dtcalc.models`); a float per field.
    tangential : TangentialLaw
        The tangential law (:func:`tangential_law`); its ``friction`` may be per lane.
    pair : Pair
        The bodies (radii, masses and inertias; b may be a wall or a fixed body).
    velocity, angle, dt, onset_phase, spin_a, spin_b : float or array
        Impact speed v (m/s), angle θ from the normal (degrees, [0, 90)), step (s), onset phase
        φ ∈ [0, 1) (the bodies start φ·v·cos θ·Δt apart), initial spins (rad/s); broadcast to lanes.
    integrator, contact_end, max_steps, progress
        As :func:`dtcalc.sim.headon.collide`.

    Returns
    -------
    ObliqueCollisions

    References
    ----------
    LIGGGHTS src/tangential_model_history.h and src/surface_model_default.h; LAMMPS
    src/GRANULAR/pair_granular.cpp (tangential mindlin) and src/fix_nve_sphere.cpp.
    """
    job = ObliqueJob(law, tangential, pair, velocity, angle, dt, spin_a, spin_b, integrator, onset_phase,
                     contact_end, max_steps)  # fmt: skip
    return _run([job], progress)[0]


def collide_oblique_many(jobs, meter=None) -> list[ObliqueCollisions]:
    """:func:`collide_oblique` for each of ``jobs`` (:class:`ObliqueJob`), the same results to the last
    digit, at the cost of fewer and larger engine calls: the lanes of every job whose law, rule and
    integrator take the same lanes (a law's coefficients, the bodies' radii, masses and inertias per lane)
    run together, at most :data:`MAX_LANES` at once; a :class:`~dtcalc.sim.steps.Meter` is told their work as it
    is done (an oblique lane step as :data:`~dtcalc.sim.steps.OBLIQUE_LANE_WEIGHT` head-on ones)."""
    return _run(list(jobs), None, meter)


class _Prepared:
    """A job's lanes broadcast and checked, its results (``out``) filled as its lanes run."""

    def __init__(self, job: ObliqueJob, progress):
        check_integrator(job.integrator)
        check_contact_end(job.contact_end)
        check_count("max_steps", job.max_steps)
        given = [
            np.asarray(x, dtype=float)
            for x in (job.velocity, job.angle, job.dt, job.onset_phase, job.tangential.friction, job.spin_a, job.spin_b)
        ]
        shape = np.broadcast_shapes(*(x.shape for x in given))
        for k, name, limit in ((0, "velocity", None), (2, "dt", None), (3, "onset_phase", None), (1, "angle", None),
                               (4, "friction", None), (5, "spin_a", "spin"), (6, "spin_b", "spin")):  # fmt: skip
            check(name, given[k] if given[k].ndim else float(given[k]), limit)  # (a single value checked once)
        n = math.prod(shape)
        v, theta, dt, phase, mu, wa0, wb0 = (
            np.full(n, float(x)) if x.ndim == 0
            else x.reshape(-1).copy() if x.shape == shape else np.array(np.broadcast_to(x, shape)).reshape(-1)
            for x in given
        )  # fmt: skip
        self.job = job
        rad = np.radians(theta)
        vn0, vt0 = v * np.cos(rad), v * np.sin(rad)
        if job.pair.b_is_fixed:
            wb0 = np.zeros(n)
        self.vn0, self.vt0, self.dt, self.phase, self.mu, self.wa0, self.wb0 = vn0, vt0, dt, phase, mu, wa0, wb0
        self.rows_out, out = _result_rows(n)  # (the rows a call of lanes fills, as one block: _scatter)
        out.update((name, np.empty(n)) for name in ("restitution_sim", "alpha", "tangential_impulse"))
        self.out = out
        head_on = (mu == 0.0) | ((theta == 0.0) & (wa0 == 0.0) & (wb0 == 0.0))
        lanes = np.flatnonzero(head_on)
        if lanes.size:  # no tangential force: the head-on engine, to the last digit
            result = collide(
                job.law,
                vn0[lanes],
                dt[lanes],
                integrator=job.integrator,
                onset_phase=phase[lanes],
                contact_end=job.contact_end,
                max_steps=job.max_steps,
                progress=progress if head_on.all() else None,
                peaks=True,
            )
            out["normal_after"][lanes] = result.velocity_after
            out["tangential_after"][lanes] = vt0[lanes]
            out["spin_a"][lanes] = wa0[lanes]
            out["spin_b"][lanes] = wb0[lanes]
            out["restitution_sim"][lanes] = result.restitution_sim
            out["alpha"][lanes] = result.alpha
            out["tangential_impulse"][lanes] = 0.0
            out["steps_in_contact"][lanes] = result.steps_in_contact
            out["contact_duration"][lanes] = result.contact_duration
            out["separation_x"][lanes] = np.nan  # the head-on engine integrates the overlap only
            out["separation_y"][lanes] = np.nan
            out["stuck"][lanes] = 0.0  # (the head-on engine stops a whole call that sticks)
            out["peak_overlap"][lanes] = result.peak_overlap
            out["peak_normal_force"][lanes] = result.peak_normal_force
        self.lanes = np.flatnonzero(~head_on)
        self.rows = _rows(self.lanes, n)
        if self.lanes.size:
            check_force_end(job.law, job.contact_end)
            with np.errstate(all="ignore"):
                self.steps_needed = job.law.duration(vn0[self.rows]) / dt[self.rows] + 2
            worst = float(np.max(self.steps_needed))
            if worst > job.max_steps:
                raise StepBudgetExceeded(worst, job.max_steps)
            self.kind = _lanes_kind(job)

    def results(self) -> ObliqueCollisions:
        """The job's results, its oblique lanes' outcome turned into restitution, α and J_t."""
        out, rows, law = self.out, self.rows, self.job.law
        if self.lanes.size:
            zeta = np.asarray(np.nan if law.restitution is None else law.restitution, dtype=float)
            rest = -out["normal_after"][rows] / self.vn0[rows]
            out["restitution_sim"][rows] = rest
            out["alpha"][rows] = np.abs(zeta - rest) / zeta * 100.0  # eq 20
            out["tangential_impulse"][rows] = float(law.effective_mass) * (
                out["tangential_after"][rows] - self.vt0[rows]
            )
        return ObliqueCollisions(**{**out, "stuck": out["stuck"] != 0.0})


def _lanes_kind(job):
    """(the lanes class, what its lanes must share to run together): a law whose force needs the law
    object itself (a callback) shares its lanes with no other job."""
    law, tangential, pair, contact_end = job.law, job.tangential, job.pair, job.contact_end
    common = (job.integrator, contact_end, job.max_steps)
    if PairHertzMindlinLanes.fits(law, tangential, pair, contact_end):
        return PairHertzMindlinLanes, common
    if WallHertzMindlinLanes.fits(law, tangential, pair, contact_end):
        return WallHertzMindlinLanes, common
    if ObliqueLanes.poolable(law, tangential, contact_end):
        power = law.power_form
        return ObliqueLanes, (*common, float(power[1]), float(power[3]), float(tangential.stiffness_exponent),
                              float(tangential.damping_exponent), float(law.end_overlap), pair.is_wall,
                              tangential.sliding)  # fmt: skip
    return ObliqueLanes, (*common, id(job))


def _run(jobs, progress, meter=None) -> list[ObliqueCollisions]:
    prepared = [_Prepared(job, progress if len(jobs) == 1 else None) for job in jobs]
    groups: dict[tuple, list[_Prepared]] = {}
    for p in prepared:
        if p.lanes.size:
            groups.setdefault(p.kind, []).append(p)
    calls = []
    for kind, members in groups.items():
        if progress is not None:  # one call, so that one bar runs from 0 to 1
            calls.append((kind, [_Slice(p, p.rows, p.steps_needed) for p in members]))
        else:
            calls.extend((kind, chunk) for chunk in _chunks(members))
    done = _in_workers(calls, meter) if progress is None else [(kind[0], members, None) for kind, members in calls]
    for cls, members, results in done:
        here = progress if meter is None else meter.part(OBLIQUE_LANE_WEIGHT)
        _scatter(members, _drive(cls, members, here) if results is None else results)
    return [p.results() for p in prepared]


__all__ = [
    "COMPACT_FROM",
    "LAMMPS_EPSILON",
    "MAX_LANES",
    "PARALLEL_FROM",
    "ObliqueCollisions",
    "ObliqueJob",
    "ObliqueLanes",
    "PairHertzMindlinLanes",
    "WallHertzMindlinLanes",
    "collide_oblique",
    "collide_oblique_many",
]
