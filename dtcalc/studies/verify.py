"""verify: the collision simulated at a step, its error beside the target and the paper's."""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Pair
from ..errors import InvalidInput
from ..limits import check
from ..relations import (
    DEFAULT_ERROR,
    paper_error,
)
from ..sim.headon import DEFAULT_MAX_STEPS, collide
from ..sim.integrators import INTEGRATORS
from .peak import peak_fields
from .settings import (
    DEFAULT_TOLERANCE,
    OBLIQUE_LANE_COST,
    STEP_OVERHEAD,
    VERIFY_INTEGRATOR,
    Obliquity,
    Simulation,
    _pair_and_law,
    _phases,
    _Work,
    simulation_of,
)


class Verification(Record):
    """A simulated check of a step: ``alpha_sim`` is the worst over the onset phases (%).

    ``stability_limit`` (s) is the largest stable step of the contact
    (:meth:`dtcalc.models.Law.stability_limit`); above it the simulated collision is numerical
    noise and is reported as unstable, not as a restitution. ``alpha_predicted`` is None
    where the paper's line gives no error (a negative α below its fitted range).
    """

    _fields = (
        "paper",
        "dt",
        "dt_given",
        "integrator",
        "contact_end",
        "phases",
        "collisions",
        "error",
        "alpha_predicted",
        "tolerance",
        "alpha_by_integrator",
        "law",
        "velocity",
        "stability_limit",
        "paper_setting",
        "impact",
        "oblique",
        "alpha_tangential_by_integrator",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "paper_setting": False,
        "impact": None,
        "oblique": None,
        "alpha_tangential_by_integrator": None,
    }

    @property
    def tangential_judged(self) -> bool:
        return self.oblique is not None and self.oblique.alpha_tangential_by_lane is not None

    @property
    def reference_converged(self) -> bool:
        """False when the tangential reference did not converge (α_t is then undefined: exit 3)."""
        return not self.tangential_judged or self.oblique.reference_converged

    @property
    def alpha_tangential(self) -> float | None:
        return self.oblique.alpha_tangential if self.tangential_judged and self.stable else None

    @property
    def stable(self) -> bool:
        return self.dt <= self.stability_limit

    @property
    def c_dt(self) -> float:
        return self.dt / self.paper.contact_time

    @property
    def worst(self) -> int:
        return int(np.argmax(self.collisions.alpha))

    @property
    def alpha_sim(self) -> float | None:
        return float(self.collisions.alpha[self.worst]) if self.stable else None

    @property
    def alpha_sim_mean(self) -> float | None:
        return float(np.mean(self.collisions.alpha)) if self.stable else None

    @property
    def alpha_judged(self) -> float | None:
        """max(α, α_t) of the worst phase: the verdict's number (%)."""
        if not self.stable or not self.reference_converged:
            return None
        if self.tangential_judged:
            return self.oblique.alpha_judged
        return self.alpha_sim

    @property
    def passed(self) -> bool:
        return self.stable and self.reference_converged and self.alpha_judged <= self.error

    @property
    def peak_overlap(self) -> float | None:
        """The largest overlap of the simulated collision at the step, largest over the onset phases (m);
        None where the step is unstable."""
        return float(np.max(self.collisions.peak_overlap)) if self.stable else None

    @property
    def peak_normal_force(self) -> float | None:
        """The largest normal force of the simulated collision at the step, over the onset phases (N)."""
        return float(np.max(self.collisions.peak_normal_force)) if self.stable else None

    @property
    def confirmed(self) -> bool | None:
        if self.alpha_predicted is None or not self.stable:
            return None
        return abs(self.alpha_sim - self.alpha_predicted) <= self.tolerance

    def as_dict(self) -> dict:
        c = self.collisions
        w = self.worst
        stable = self.stable
        fields = _pair_and_law(self.paper, self.law, self.velocity)
        if self.impact is not None:  # the relative speed as given; its normal part drives the normal law
            fields["velocity"] = self.impact.velocity
        return {
            **fields,
            "velocity_normal": self.velocity,
            "contact_time": self.paper.contact_time,
            "contact_time_equation": self.paper.contact_time_equation,
            "dt": self.dt,
            "dt_paper": self.paper.dt,
            "c_dt": self.c_dt,
            "steps_per_contact": 1 / self.c_dt,
            "stability_limit": self.stability_limit,
            "stable": stable,
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "paper_setting": self.paper_setting,
            "onset_phases": int(self.phases.size),
            "onset_phase": float(self.phases[w]),
            "restitution_sim": float(c.restitution_sim[w]) if stable else None,
            "alpha_sim": self.alpha_sim,
            "alpha_sim_mean": self.alpha_sim_mean,
            "error": self.error,
            "alpha_predicted": self.alpha_predicted,
            "tolerance": self.tolerance,
            "steps_in_contact": int(c.steps_in_contact[w]),
            "contact_duration": float(c.contact_duration[w]),
            **peak_fields(self.peak_overlap, self.peak_normal_force, self.paper.pair.effective_radius),
            "passed": self.passed,
            "confirmed": self.confirmed,
            **{f"alpha_{name.replace('-', '_')}": a for name, a in self.alpha_by_integrator.items()},
            **self._oblique_fields(),
        }

    def _oblique_fields(self) -> dict:
        if self.impact is None:
            return {}
        out = {"angle": self.impact.angle, "tangential_judged": self.tangential_judged}
        if self.oblique is None:
            out["friction"] = 0.0
            return out
        out.update(self.oblique.fields())
        if not self.stable:
            out["alpha_tangential"] = out["alpha_tangential_mean"] = None
        out["alpha_judged"] = self.alpha_judged
        for name, a in self.alpha_tangential_by_integrator.items():
            out[f"alpha_tangential_{name.replace('-', '_')}"] = a
        return out


def verify(
    model: str | None = None,
    pair: Pair | None = None,
    *,
    error: float = DEFAULT_ERROR,
    dt: float | None = None,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = VERIFY_INTEGRATOR,
    contact_end: str = "overlap",
    onset_phase: float | None = None,
    onset_phases: int | None = None,
    stiffness: float | None = None,
    tolerance: float = DEFAULT_TOLERANCE,
    paper_setting: bool = False,
    obliquity: Obliquity | None = None,
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    parts=None,
    simulation: Simulation | None = None,
) -> Verification:
    """Simulate the collision at a step and compare its error with the target and the paper.

    Parameters
    ----------
    model : {"linear", "hertz", "dmt", "jkr"}
        The normal part of the contact law (the paper fitted its steps to linear and hertz).
    pair : Pair
        The colliding bodies.
    error : float
        The error target α, %. Without ``dt`` the step checked is eq 22/23's for it.
    dt : float, optional
        The step to check, s; the prediction is then the α the paper's line gives at its C_ΔT.
    velocity : float, optional
        The relative impact velocity, m/s (required for ``hertz``; 1 m/s for ``linear``).
    restitution : float
        ζ, in (0, 1].
    integrator : {"euler", "symplectic-euler", "verlet"}
        The integrator judged (default: the paper's explicit Euler); all three are simulated.
    contact_end : {"overlap", "force"}
        See :func:`dtcalc.sim.headon.collide`.
    onset_phase, onset_phases : float or int, optional
        One onset phase φ in [0, 1), or the number N of phases k/N judged by the worst.
    stiffness : float, optional
        Linear model: the effective Kⁿ, N/m; the contact time is then its damped half period.
    tolerance : float
        The prediction is confirmed when |α_sim − predicted| ≤ tolerance (percentage points).
    paper_setting : bool
        Simulate the paper's presumed collision (:func:`paper_setting_law`) at the free pair's step.
    obliquity : Obliquity, optional
        An oblique, frictional impact: the angle, friction, spins and tangential law. ``velocity`` is
        then the relative speed, of which v_n = v·cos θ is the normal part; with friction the verdict
        is max(α, α_t) (:mod:`dtcalc.studies.tangential`).
    max_steps : int
        The step budget of one collision.
    parts : dtcalc.models.Parts, optional
        The damping, cohesion and surface energy of another law than the paper's (LAMMPS' and
        LIGGGHTS'): α is then judged against that law's converged restitution, and ``dt`` is required.
    simulation : Simulation, optional
        All the settings of the collision at once, in the place of ``model``, ``pair`` and the
        settings above but ``error``'s step ``dt`` and ``tolerance`` (giving both is a TypeError).

    Returns
    -------
    Verification
        ``alpha_sim`` (worst phase, %), ``passed``, ``confirmed``, ``stable``, ``alpha_by_integrator``.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 19–23.
    """
    sim = simulation_of(
        verify, simulation, lambda: _phases(onset_phase, onset_phases), model=model, pair=pair, error=error,
        velocity=velocity, restitution=restitution, integrator=integrator, contact_end=contact_end,
        onset_phase=onset_phase, onset_phases=onset_phases, stiffness=stiffness, paper_setting=paper_setting,
        obliquity=obliquity, max_steps=max_steps, progress=progress, parts=parts,
    )  # fmt: skip
    return _verify_at(sim, dt, tolerance)


def _verify_at(sim: Simulation, dt: float | None, tolerance: float) -> Verification:
    """:func:`verify` of the settings ``sim`` at ``dt`` (None: the paper's step for the error target)."""
    paper = sim.paper
    check("tolerance", tolerance)
    if dt is None:
        if paper.dt is None:
            raise InvalidInput(
                "dt", "missing", f"the paper fitted no step to the {sim.law.name} law: give the step to check, or solve"
            )
        dt_value, predicted, given = paper.dt, sim.error, False
    else:
        dt_value, given = check("dt", dt), True
        predicted = None if paper.dt is None else float(paper_error(sim.model, dt / paper.contact_time))
        if predicted is not None and predicted < 0:  # below the fitted range the line gives no error at all
            predicted = None
    if sim.obliquity is not None and sim.obliquity.judged:
        return _verify_oblique(sim, dt_value, given, predicted, tolerance)
    return _verify_head_on(sim, dt_value, given, predicted, tolerance)


def _lane_steps(sim: Simulation, dt: float) -> float:
    """The work of one scheme at ``dt``, in lane steps: the lanes' steps plus each step's own overhead (one
    lane at a fine step costs far more than its lane steps: verify at 0.25 ns runs 700,000 steps of one lane)."""
    with np.errstate(all="ignore"):  # extreme inputs: the engine's own budget check reports them
        per_lane = float(sim.law.duration(sim.normal_speed)) / dt
    if not math.isfinite(per_lane):
        per_lane = 0.0
    return per_lane * (sim.phases.size + STEP_OVERHEAD)


def _verify_head_on(sim: Simulation, dt, given, predicted, tolerance) -> Verification:
    """verify head-on (or oblique without friction): the chosen integrator first, then the other two at the
    same step, one progress bar over all three."""
    law, velocity, paper = sim.law, sim.normal_speed, sim.paper
    limit = float(law.stability_limit(velocity))
    steps = _lane_steps(sim, dt)
    work = _Work(sim.progress, len(INTEGRATORS) * steps)
    by_integrator = {}
    chosen = None
    for scheme in (sim.integrator, *[s for s in INTEGRATORS if s != sim.integrator]):
        result = collide(
            law,
            velocity,
            dt,
            integrator=scheme,
            onset_phase=sim.phases,
            contact_end=sim.contact_end,
            max_steps=sim.max_steps,
            progress=work.stage(steps),
            target_restitution=paper.restitution,
            peaks=True,
        )
        by_integrator[scheme] = float(np.max(result.alpha)) if dt <= limit else None
        if scheme == sim.integrator:
            chosen = result
    work.done()
    by_integrator = {s: by_integrator[s] for s in INTEGRATORS}
    return Verification(
        paper,
        dt,
        given,
        sim.integrator,
        sim.contact_end,
        sim.phases,
        chosen,
        sim.error,
        predicted,
        tolerance,
        by_integrator,
        law,
        velocity,
        limit,
        sim.paper_setting,
        None if sim.obliquity is None else sim.obliquity.impact(sim.velocity),
    )


def _verify_oblique(sim: Simulation, dt, given, predicted, tolerance) -> Verification:
    """verify for a frictional oblique impact: the chosen integrator and the others at the same step,
    each judged by max(α, α_t), against one converged reference."""
    from .tangential import check as check_impact
    from .tangential import reference

    law, paper = sim.law, sim.paper
    limit = float(law.stability_limit(sim.normal_speed))
    steps = _lane_steps(sim, dt)
    impact = sim.obliquity.impact(sim.velocity)
    # progress in stages: the reference (ΔT/1000 … ΔT/8000), then each integrator (the oblique engine's lane
    # steps counted as OBLIQUE_LANE_COST head-on ones)
    ref_steps = 15000.0 * (4 + STEP_OVERHEAD) * OBLIQUE_LANE_COST
    work = _Work(sim.progress, ref_steps + len(INTEGRATORS) * steps * OBLIQUE_LANE_COST)
    stage = work.stage(ref_steps)
    (ref,) = reference(law, sim.tangential, sim.pair, [impact], paper.contact_time, contact_end=sim.contact_end)
    if stage is not None:
        stage(1.0)
    checks = {}
    for scheme in INTEGRATORS:
        stage = work.stage(steps * OBLIQUE_LANE_COST)
        checks[scheme] = check_impact(sim.replace(integrator=scheme), impact, dt, ref=ref)
        if stage is not None:
            stage(1.0)
    work.done()
    stable = dt <= limit
    by_integrator = {s: (c.alpha if stable else None) for s, c in checks.items()}
    chosen = checks[sim.integrator]
    return Verification(
        paper, dt, given, sim.integrator, sim.contact_end, sim.phases, chosen.collisions, sim.error, predicted,
        tolerance, by_integrator, law, impact.normal, limit, sim.paper_setting, impact, chosen,
        {s: (c.alpha_tangential if stable else None) for s, c in checks.items()},
    )  # fmt: skip
