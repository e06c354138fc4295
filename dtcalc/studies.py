"""Studies built on the relations and the engine: verify, solve, fit, compare, scale, figures.

Each takes plain numbers (SI; ``error`` is α in %) and returns a small result record
with an ``as_dict()`` of SI values under snake_case keys; none prints or reads options.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from . import engine
from ._record import Record
from .bodies import DEFAULT_RESTITUTION, Body, Impact, Pair
from .errors import InvalidInput
from .limits import check, check_count
from .models import NORMAL_MODELS
from .models import check_model as check_law_model
from .relations import (
    DEFAULT_ERROR,
    FITTED_C_DT,
    LINEAR_DEFAULT_VELOCITY,
    check_model,
    pair_rayleigh_time,
    paper_error,
    paper_fit,
    step,
)

DEFAULT_TOLERANCE = 0.5  # percentage points, verify's |α_sim − predicted|
VERIFY_INTEGRATOR = "euler"  # verify checks the paper, whose scheme this is
SOLVE_INTEGRATOR = "verlet"  # solve finds the step for the codes people run
SOLVE_PHASES = 64
SOLVE_GRID_RATIO = 1.005  # geometric grid: 0.5 % apart (the promise: every grid step below the answer passes)
SCAN_BATCH = 64  # grid points simulated at once while scanning upward to the first miss
LOCATE_RATIO = 1.1  # the friction solve's locating pass: 10 % apart …
LOCATE_PHASES = 8  # … with every 8th onset phase
SAFE_BELOW = 2.0  # the friction solve's fine scan starts this factor below the located miss
OBLIQUE_LANE_COST = 10.0  # an oblique lane step costs about ten head-on ones (for progress estimates)
STEP_OVERHEAD = 500.0  # one engine step, whatever its lanes, costs about this many head-on lane steps
DEFAULT_RAYLEIGH_LIMIT = 0.4  # the recommended step's cap, a fraction of the Rayleigh time
RAYLEIGH_WARNING = 0.4  # an answer above this fraction of T_R is warned about
SOLVE_C_MIN = 1e-3
SOLVE_C_MAX = 0.5
FIT_C_MIN, FIT_C_MAX = FITTED_C_DT
FIT_POINTS = 25
FIT_R2_WARNING = 0.95


def onset_phase_values(count: int) -> np.ndarray:
    """φ = k/N, k = 0 … N−1: contacts that begin at N evenly spaced instants within a step."""
    check_count("onset_phases", count)
    return np.arange(count) / count


def _phases(onset_phase: float | None, count: int | None) -> np.ndarray:
    if onset_phase is not None and count is not None:
        raise InvalidInput("onset_phase", onset_phase, "give either one onset phase or a number of them, not both")
    if count is not None:
        return onset_phase_values(count)
    phase = 0.0 if onset_phase is None else onset_phase
    check("onset_phase", phase)
    return np.array([phase])


def impact_velocity(model: str, velocity: float | None) -> float:
    """The impact speed of the simulation: required where the contact time depends on it (Hertz–Mindlin
    and the other non-linear laws); for the linear model, whose error does not depend on it, 1 m/s
    unless given."""
    if velocity is None:
        if NORMAL_MODELS[check_law_model(model)].needs_velocity:
            raise InvalidInput("velocity", "missing", f"the {model} model needs the impact velocity (> 0 m/s)")
        return LINEAR_DEFAULT_VELOCITY
    return check("velocity", velocity)


def _law_fields(law) -> dict:
    """The law's coefficients under the keys of the paper's models (stiffness: N/m of a linear spring;
    hertz_stiffness: k of k·δ^{3/2}), and its parts."""
    key = "stiffness" if law.normal.exponent == 1.0 else "hertz_stiffness"
    out = {key: float(law.stiffness), "damping": None if law.damping is None else float(law.damping)}
    if not law.restitution_exact:
        out.update(
            law=law.name,
            damping_model=law.damping_model,
            damping_coefficient=None if law.damping_factor is None else float(law.damping_factor),
            damping_exponent=law.damping_exponent,
            surface_energy=getattr(law.normal, "surface_energy", None),
            cohesion=None if law.cohesion is None else law.cohesion.name,
            cohesion_energy_density=None if law.cohesion is None else law.cohesion.energy_density,
        )
        out = {k: v for k, v in out.items() if v is not None or k in ("stiffness", "hertz_stiffness", "damping")}
    return out


class LawTimes(Record):
    """The time scale of a law the paper did not fit, in the place of its step (:class:`StepResult`):
    ``contact_time`` the law's own (undamped) contact duration at ``velocity``, no step of the paper
    (``dt`` None), and ``restitution`` the converged collision's, which α is judged against
    (``restitution_given``: the ζ or e asked for, or None; ``restitution_agreement``: how closely two
    halvings of the reference step agree)."""

    _fields = ("model", "pair", "error", "contact_time", "velocity", "restitution", "restitution_given",
               "restitution_agreement")  # fmt: skip
    __slots__ = _fields
    dt = None
    stiffness = None
    equation = "none (the paper fitted no step to this law: give --dt, or solve)"
    contact_time_equation = "the law's undamped contact duration"
    c_dt = None
    fitted = False


REFERENCE_STEPS = 4000  # the converged restitution of a law: its contact in 4000 and in 8000 steps


def converged_restitution(law, velocity: float, max_steps: int = engine.DEFAULT_MAX_STEPS) -> tuple[float, float]:
    """(ζ, agreement): the restitution of the head-on collision converged in the step (velocity Verlet at
    the contact duration over 8000), and its difference from the same at twice the step."""
    time = float(law.duration(velocity))
    runs = engine.collide(
        law, velocity, np.array([time / REFERENCE_STEPS, time / (2 * REFERENCE_STEPS)]), integrator="verlet",
        max_steps=max(max_steps, 40 * REFERENCE_STEPS), target_restitution=1.0,
    )  # fmt: skip
    coarse, fine = (float(x) for x in runs.restitution_sim)
    return fine, abs(fine - coarse)


def paper_setting_law(model: str, pair: Pair, restitution) -> engine.ContactLaw:
    """The collision the paper presumably simulated (reading notes §14): its masses mixed as its printed
    formulas suggest, eq 17 being written with the particle mass m.

    Hertz–Mindlin: one ball against a fixed ball, m* = m_a, with R* and E* of the pair. Linear: the
    stiffness from the eq 12 time with the full mass, Kⁿ = m_a·(π² + ln²ζ)/T_R² (so the contact
    lasts T_R/√2), the collision with the pair's m* and its damping (eq 9).
    """
    from .models import make_law

    check_model(model)
    check("restitution", restitution)
    mass = pair.a.mass
    if NORMAL_MODELS[model].needs_velocity:  # Hertz–Mindlin: one ball against a fixed one
        return make_law(model, pair, restitution=restitution, effective_mass=mass)
    law = make_law(model, pair, restitution=restitution, effective_mass=mass, contact_time=pair_rayleigh_time(pair))
    return make_law(model, pair, restitution=restitution, stiffness=law.stiffness)  # the pair's m*, eq 9


def _setup(model, pair, restitution, velocity, stiffness, error, paper_setting=False, parts=None):
    """The contact law, the impact speed and the paper's step: the common start of every study.

    With a linear ``stiffness`` the contact time is that spring's damped half period, for
    the step, C_ΔT, the steps per contact and solve's scan alike. With ``paper_setting`` the
    step and C_ΔT are the free pair's, the collision the paper's presumed one. With ``parts`` that
    make another law than the paper's (:class:`dtcalc.models.Parts`) the step's place is taken by
    the law's :class:`LawTimes`."""
    velocity = impact_velocity(model, velocity)
    if parts is not None and not parts.are_the_papers(model, stiffness):
        if paper_setting:
            raise InvalidInput("paper_setting", True, "the paper's setting is that of its two laws")
        law = parts.law(model, pair, restitution, stiffness=stiffness)
        reference, agreement = converged_restitution(law, velocity)
        return law, velocity, LawTimes(
            law.name, pair, error, float(law.duration(velocity)), velocity, reference, restitution, agreement
        )
    check_model(model)
    if paper_setting:
        if stiffness is not None:
            raise InvalidInput("stiffness", stiffness, "the paper's setting takes its stiffness from eq 12")
        law = paper_setting_law(model, pair, restitution)
    else:
        law = engine.contact_law(model, pair, restitution, stiffness=stiffness)
    paper = step(model, pair, error=error, velocity=velocity, restitution=restitution, stiffness=stiffness)
    return law, velocity, paper


def _pair_and_law(paper, law, velocity) -> dict:
    from .fields import pair_fields

    return {
        "model": paper.model,
        **pair_fields(paper.pair),
        **(
            {
                "restitution": paper.restitution_given,  # what was asked for (tsuji's e), or None
                "restitution_converged": paper.restitution,  # what α is judged against
                "restitution_agreement": paper.restitution_agreement,
            }
            if isinstance(paper, LawTimes)
            else {"restitution": paper.restitution}
        ),
        "velocity": velocity,
        **_law_fields(law),
    }


class Verification(Record):
    """A simulated check of a step: ``alpha_sim`` is the worst over the onset phases (%).

    ``stability_limit`` (s) is the largest stable step of the contact
    (:func:`dtcalc.engine.stability_limit`); above it the simulated collision is numerical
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
    model: str,
    pair: Pair,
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
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
    parts=None,
) -> Verification:
    """Simulate the collision at a step and compare its error with the target and the paper.

    Parameters
    ----------
    model : {"linear", "hertz"}
        The contact model.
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
        See :func:`dtcalc.engine.collide`.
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
        is max(α, α_t) (:mod:`dtcalc.oblique_study`).
    max_steps : int
        The step budget of one collision.
    parts : dtcalc.models.Parts, optional
        The damping, cohesion and surface energy of another law than the paper's (LAMMPS' and
        LIGGGHTS'): α is then judged against that law's converged restitution, and ``dt`` is required.

    Returns
    -------
    Verification
        ``alpha_sim`` (worst phase, %), ``passed``, ``confirmed``, ``stable``,
        ``alpha_by_integrator``.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 19–23.
    """
    speed = impact_velocity(model, velocity)  # the relative speed; its normal part drives the normal law
    law, velocity, paper = _setup(
        model, pair, restitution, _normal_speed(speed, obliquity), stiffness, error, paper_setting, parts
    )
    check("tolerance", tolerance)
    if dt is None:
        if paper.dt is None:
            raise InvalidInput(
                "dt", "missing", f"the paper fitted no step to the {law.name} law: give the step to check, or solve"
            )
        dt_value, predicted, given = paper.dt, error, False
    else:
        dt_value, given = check("dt", dt), True
        predicted = None if paper.dt is None else float(paper_error(model, dt / paper.contact_time))
        if predicted is not None and predicted < 0:  # below the fitted range the line gives no error at all
            predicted = None
    phases = _phases(onset_phase, onset_phases)
    engine.check_integrator(integrator)
    limit = float(engine.stability_limit(law, velocity))
    # the work of one scheme, in lane steps: the lanes' steps plus each step's own overhead (one lane at a fine
    # step costs far more than its lane steps: verify at 0.25 ns runs 700,000 steps of one lane)
    with np.errstate(all="ignore"):  # extreme inputs: the engine's own budget check reports them
        per_lane = float(engine.estimated_duration(law, velocity)) / dt_value
    if not math.isfinite(per_lane):
        per_lane = 0.0
    steps = per_lane * (phases.size + STEP_OVERHEAD)
    if obliquity is not None and obliquity.judged:
        return _verify_oblique(
            paper, law, pair, obliquity, dt_value, given, integrator, contact_end, phases, error, predicted,
            tolerance, speed, limit, paper_setting, max_steps, progress, steps,
        )  # fmt: skip
    # The chosen integrator first, then the other two at the same step: one progress bar over all three.
    work = _Work(progress, len(engine.INTEGRATORS) * steps)
    by_integrator = {}
    chosen = None
    for scheme in (integrator, *[s for s in engine.INTEGRATORS if s != integrator]):
        result = engine.collide(
            law,
            velocity,
            dt_value,
            integrator=scheme,
            onset_phase=phases,
            contact_end=contact_end,
            max_steps=max_steps,
            progress=work.stage(steps),
            target_restitution=paper.restitution,
        )
        by_integrator[scheme] = float(np.max(result.alpha)) if dt_value <= limit else None
        if scheme == integrator:
            chosen = result
    work.done()
    by_integrator = {s: by_integrator[s] for s in engine.INTEGRATORS}
    return Verification(
        paper,
        dt_value,
        given,
        integrator,
        contact_end,
        phases,
        chosen,
        error,
        predicted,
        tolerance,
        by_integrator,
        law,
        velocity,
        limit,
        paper_setting,
        None if obliquity is None else obliquity.impact(speed),
    )


class Obliquity(Record):
    """How a collision is oblique and frictional: ``angle`` θ (degrees from the normal), ``friction`` μ,
    initial spins (rad/s), the tangential law's ``sliding`` rule and optional ``stiffness``/``damping``.
    The impact speed is split into v_n = v·cos θ (which every Hertz–Mindlin quantity uses) and
    v_t = v·sin θ; without friction only v_n matters and nothing tangential is judged."""

    _fields = ("angle", "friction", "spin_a", "spin_b", "sliding", "stiffness", "damping")
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "angle": 0.0,
        "friction": 0.0,
        "spin_a": 0.0,
        "spin_b": 0.0,
        "sliding": "liggghts",
        "stiffness": None,
        "damping": None,
    }

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        check("angle", self.angle)
        check("friction", self.friction)
        check("spin_a", self.spin_a, "spin")
        check("spin_b", self.spin_b, "spin")

    @property
    def judged(self) -> bool:
        """Whether there is a tangential response to judge (friction, and obliquity or spin)."""
        return self.friction > 0 and (self.angle > 0 or self.spin_a != 0 or self.spin_b != 0)

    def impact(self, velocity: float):
        """The :class:`~dtcalc.oblique_study.Impact` of relative speed ``velocity`` (m/s)."""
        return Impact(velocity, self.angle, self.spin_a, self.spin_b)

    def law(self, law, pair):
        from .oblique import tangential_law

        return tangential_law(
            law, pair, self.friction, sliding=self.sliding, stiffness=self.stiffness, damping=self.damping
        )


def _normal_speed(velocity, obliquity):
    if obliquity is None or obliquity.angle == 0:
        return velocity
    return velocity * math.cos(math.radians(obliquity.angle))


def _verify_oblique(
    paper, law, pair, obliquity, dt, given, integrator, contact_end, phases, error, predicted, tolerance, speed,
    limit, paper_setting, max_steps, progress=None, steps=0.0,
):  # fmt: skip
    """verify for a frictional oblique impact: the chosen integrator and the others at the same step,
    each judged by max(α, α_t), against one converged reference."""
    from .oblique_study import check as check_impact
    from .oblique_study import reference

    tangential = obliquity.law(law, pair)
    impact = obliquity.impact(speed)
    # progress in stages: the reference (ΔT/1000 … ΔT/8000), then each integrator (the oblique engine's lane
    # steps counted as OBLIQUE_LANE_COST head-on ones)
    ref_steps = 15000.0 * (4 + STEP_OVERHEAD) * OBLIQUE_LANE_COST
    work = _Work(progress, ref_steps + len(engine.INTEGRATORS) * steps * OBLIQUE_LANE_COST)
    stage = work.stage(ref_steps)
    (ref,) = reference(law, tangential, pair, [impact], paper.contact_time, contact_end=contact_end)
    if stage is not None:
        stage(1.0)
    checks = {}
    for scheme in engine.INTEGRATORS:
        stage = work.stage(steps * OBLIQUE_LANE_COST)
        checks[scheme] = check_impact(
            law, tangential, pair, impact, dt, phases, paper.contact_time, integrator=scheme,
            contact_end=contact_end, max_steps=max_steps, ref=ref,
        )  # fmt: skip
        if stage is not None:
            stage(1.0)
    work.done()
    stable = dt <= limit
    by_integrator = {s: (c.alpha if stable else None) for s, c in checks.items()}
    chosen = checks[integrator]
    return Verification(
        paper, dt, given, integrator, contact_end, phases, chosen.collisions, error, predicted, tolerance,
        by_integrator, law, impact.normal, limit, paper_setting, impact, chosen,
        {s: (c.alpha_tangential if stable else None) for s, c in checks.items()},
    )  # fmt: skip


class Solution(Record):
    """The largest step found whose simulated error (worst over onset phases) stays within the target.

    Beside it, for judging it: the Rayleigh time of the particles (eq 12) and the stability
    limit of the contact (s).
    """

    _fields = (
        "paper",
        "integrator",
        "contact_end",
        "onset_phases",
        "error",
        "dt",
        "dt_exceeds",
        "alpha_at_dt",
        "alpha_at_dt_exceeds",
        "c_min",
        "c_max",
        "grid_points",
        "law",
        "velocity",
        "rayleigh_time",
        "stability_limit",
        "friction",
        "angles",
        "governing_angle",
        "dt_normal_only",
        "grid_ratio",
        "scan_start",
        "rayleigh_limit",
        "references_converged",
        "unconverged_angles",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "friction": 0.0,
        "angles": None,
        "governing_angle": None,
        "dt_normal_only": None,
        "grid_ratio": None,
        "scan_start": None,
        "rayleigh_limit": DEFAULT_RAYLEIGH_LIMIT,
        "references_converged": True,
        "unconverged_angles": (),
    }

    @property
    def dt_accuracy(self):
        """The answer: the largest step of the scan within the target (s), uncapped."""
        return self.dt

    @property
    def limits(self) -> dict:
        """The candidates of the recommended step by what sets them (s)."""
        out = {"accuracy": self.dt, "stability": self.stability_limit}
        if self.rayleigh_limit is not None and self.rayleigh_time:
            out["rayleigh"] = self.rayleigh_limit * self.rayleigh_time
        return out

    @property
    def limit(self):
        """What governs the recommended step: "accuracy", "rayleigh" or "stability"."""
        if self.dt is None:
            return None
        limits = self.limits
        return min(limits, key=lambda k: (limits[k], k != "accuracy"))

    @property
    def dt_recommended(self):
        """min(accuracy step, F·T_R, stability limit) (s)."""
        return None if self.dt is None else self.limits[self.limit]

    @property
    def tangential_judged(self) -> bool:
        return self.angles is not None

    @property
    def found(self) -> bool:
        return self.dt is not None

    @property
    def c_dt(self):
        return None if self.dt is None else self.dt / self.paper.contact_time

    @property
    def steps_per_contact(self):
        return None if self.dt is None else self.paper.contact_time / self.dt

    @property
    def ratio_to_paper(self):
        return None if self.dt is None or self.paper.dt is None else self.dt / self.paper.dt

    @property
    def rayleigh_fraction(self):
        return None if self.dt is None else self.dt / self.rayleigh_time

    @property
    def stability_fraction(self):
        return None if self.dt is None else self.dt / self.stability_limit

    def as_dict(self) -> dict:
        return {
            **_pair_and_law(self.paper, self.law, self.velocity),
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "onset_phases": self.onset_phases,
            "error": self.error,
            "contact_time": self.paper.contact_time,
            "contact_time_equation": self.paper.contact_time_equation,
            "dt": self.dt,
            "dt_exceeds": self.dt_exceeds,
            "c_dt": self.c_dt,
            "steps_per_contact": self.steps_per_contact,
            "alpha_sim": self.alpha_at_dt,
            "alpha_sim_exceeds": self.alpha_at_dt_exceeds,
            "dt_paper": self.paper.dt,
            "equation": self.paper.equation,
            "ratio_to_paper": self.ratio_to_paper,
            "rayleigh_time": self.rayleigh_time,
            "rayleigh_fraction": self.rayleigh_fraction,
            "stability_limit": self.stability_limit,
            "stability_fraction": self.stability_fraction,
            "c_min": self.c_min,
            "c_max": self.c_max,
            "grid_points": self.grid_points,
            "grid_ratio": self.grid_ratio,
            "scan_start": self.scan_start,
            "dt_accuracy": self.dt_accuracy,
            "dt_recommended": self.dt_recommended,
            "rayleigh_limit": self.rayleigh_limit,
            "limit": self.limit,
            "friction": self.friction,
            "tangential_judged": self.tangential_judged,
            **(
                {
                    "angles": list(self.angles),
                    "governing_angle": self.governing_angle,
                    "dt_normal_only": self.dt_normal_only,
                    "references_converged": self.references_converged,
                    "unconverged_angles": list(self.unconverged_angles),
                }
                if self.tangential_judged
                else {}
            ),
        }


def solve(
    model: str,
    pair: Pair,
    *,
    error: float = DEFAULT_ERROR,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = SOLVE_INTEGRATOR,
    contact_end: str = "overlap",
    onset_phases: int = SOLVE_PHASES,
    stiffness: float | None = None,
    c_min: float = SOLVE_C_MIN,
    c_max: float = SOLVE_C_MAX,
    obliquity: Obliquity | None = None,
    angles=None,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
    rayleigh_limit: float | None = DEFAULT_RAYLEIGH_LIMIT,
    oblique_normal: bool = True,
    judge=None,
    safe_below: float | None = None,
    parts=None,
) -> Solution:
    """The largest Δt whose simulated α, worst over ``onset_phases`` onset phases, is ≤ ``error``,
    with every step of the scan below it within ``error`` too.

    α(C_ΔT) is rugged, so no smooth root finder is used: C_ΔT is scanned upward on a geometric
    grid 0.5 % apart from ``c_min`` to the first point exceeding the target (in batches of
    collisions), and the answer is the grid point before it. There is no bisection afterwards: a
    step bisected inside the last bracket would be an answer above steps never simulated, and the
    promise is that the answer and every step of the grid below it meet the target.

    Parameters
    ----------
    model : {"linear", "hertz"}
        The contact model.
    pair : Pair
        The colliding bodies.
    error : float
        The error target α, %.
    velocity : float, optional
        The relative impact velocity, m/s (required for ``hertz``).
    restitution : float
        ζ, in (0, 1].
    integrator : {"euler", "symplectic-euler", "verlet"}
        The integrator your code runs (default: velocity Verlet).
    onset_phases : int
        N: the contact onsets φ = k/N whose worst error must stay within the target.
    stiffness : float, optional
        Linear model: the effective Kⁿ, N/m; C_ΔT is then relative to its damped half period.
    c_min, c_max : float
        The scanned range of C_ΔT.
    obliquity : Obliquity, optional
        With friction, the step must also keep the tangential error α_t within ``error``: the
        worst of max(α, α_t) over the onset phases and over ``angles`` (degrees; default 0, 5, …,
        85) is judged (:func:`_solve_oblique`). ``oblique_normal=False`` judges α_t alone over the
        angles (``check`` judges the normal half head-on, by the normal-only step).
    rayleigh_limit : float or None
        F of the recommended step min(Δt, F·T_R, stability limit) reported beside the answer
        (None: no Rayleigh cap).

    Returns
    -------
    Solution
        ``dt`` (s; None when even ``c_min`` exceeds the target), ``dt_exceeds``, ``c_dt``,
        ``ratio_to_paper``, ``dt_recommended``, and the Rayleigh time and stability limit beside them.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 19–23 (the error of a step); the scan is dtcalc's.
    """
    law, velocity, paper = _setup(model, pair, restitution, velocity, stiffness, error, parts=parts)
    check("c_min", c_min)
    check("c_max", c_max)
    if c_max <= c_min:
        raise InvalidInput("c_max", c_max, f"it must be larger than the smallest C_dt of the scan ({c_min:g})")
    if rayleigh_limit is not None:
        check("rayleigh_limit", rayleigh_limit)
    phases = onset_phase_values(onset_phases)
    contact_time = paper.contact_time
    grid = solve_grid(c_min, c_max)
    if obliquity is not None and obliquity.friction > 0:
        return _solve_oblique(
            model, pair, law, velocity, paper, obliquity, angles, error, integrator, contact_end, phases, c_min,
            c_max, max_steps, progress, rayleigh_limit, oblique_normal, stiffness, judge, safe_below or SAFE_BELOW,
        )  # fmt: skip

    def worst(dts: np.ndarray, report=None) -> np.ndarray:
        result = engine.collide(
            law,
            velocity,
            np.repeat(dts, phases.size),
            integrator=integrator,
            onset_phase=np.tile(phases, dts.size),
            contact_end=contact_end,
            max_steps=max_steps,
            progress=report,
            target_restitution=paper.restitution,
        )
        return result.alpha.reshape(dts.size, phases.size).max(axis=1)

    cost = phases.size / grid + STEP_OVERHEAD / grid / SCAN_BATCH  # lane steps of each grid point, overhead shared
    work = _Work(progress, float(np.sum(cost)))
    alphas, i = _scan_upward(
        lambda k, dts: (worst(dts, work.stage(float(np.sum(cost[k])))), None), grid * contact_time, error
    )
    work.done()
    common = dict(
        paper=paper,
        integrator=integrator,
        contact_end=contact_end,
        onset_phases=phases.size,
        error=error,
        c_min=c_min,
        c_max=c_max,
        grid_points=alphas.size,
        law=law,
        velocity=velocity,
        rayleigh_time=float(pair_rayleigh_time(pair)),
        stability_limit=float(engine.stability_limit(law, velocity)),
        grid_ratio=SOLVE_GRID_RATIO,
        scan_start=float(grid[0] * contact_time),
        rayleigh_limit=rayleigh_limit,
    )
    return _solution(grid * contact_time, alphas, i, None, common)


def _solution(dts, alphas, i, governing, common) -> Solution:
    """The Solution of an upward scan: ``i`` the index of its first miss (None: no miss up to the end)."""
    pick = (lambda j: None) if governing is None else (lambda j: float(governing[j]))
    if i == 0:
        return Solution(
            dt=None, dt_exceeds=float(dts[0]), alpha_at_dt=None, alpha_at_dt_exceeds=float(alphas[0]),
            governing_angle=pick(0), **common,
        )  # fmt: skip
    if i is None:
        return Solution(
            dt=float(dts[alphas.size - 1]), dt_exceeds=None, alpha_at_dt=float(alphas[-1]), alpha_at_dt_exceeds=None,
            governing_angle=pick(alphas.size - 1), **common,
        )  # fmt: skip
    return Solution(
        dt=float(dts[i - 1]), dt_exceeds=float(dts[i]), alpha_at_dt=float(alphas[i - 1]),
        alpha_at_dt_exceeds=float(alphas[i]), governing_angle=pick(i), **common,
    )  # fmt: skip


class _Work:
    """One progress bar over the stages of a study: ``total`` the estimated work of all of them (in
    head-on engine lane steps, as the bar's estimate of the run's length counts them); each stage
    reports into its share of it."""

    def __init__(self, progress, total: float):
        self.progress = progress
        self.total = max(float(total), 1.0)
        self.before = 0.0
        if progress is not None:
            progress(0.0, self.total)

    def stage(self, share: float):
        """The callback ``(fraction, lane_steps)`` of a stage of estimated work ``share``."""
        if self.progress is None:
            return None
        start = self.before
        self.before += float(share)
        return lambda fraction, _steps=None: self.progress(
            min(1.0, (start + fraction * share) / self.total), self.total
        )

    def done(self):
        if self.progress is not None:
            self.progress(1.0, self.total)


def _scan_upward(evaluate, dts: np.ndarray, error: float, batch: int = SCAN_BATCH):
    """Evaluate ``dts`` upward in batches, ``evaluate(points, dts[points]) -> (alphas, extra)``, until the
    first miss (α > error). Returns the alphas evaluated (up to and including the first miss) and its
    index (None when there is none), and the extras of the batches concatenated if any."""
    alphas = []
    extras = []
    for start in range(0, dts.size, batch):
        points = slice(start, min(start + batch, dts.size))
        a, extra = evaluate(points, dts[points])
        alphas.append(np.asarray(a))
        if extra is not None:
            extras.append(np.asarray(extra))
        over = np.flatnonzero(np.asarray(a) > error)
        if over.size:
            i = start + int(over[0])
            out = np.concatenate(alphas)[: i + 1]
            return (out, i) if not extras else (out, i, np.concatenate(extras)[: i + 1])
    out = np.concatenate(alphas)
    return (out, None) if not extras else (out, None, np.concatenate(extras))


def _solve_oblique(
    model, pair, law, speed, paper, obliquity, angles, error, integrator, contact_end, phases, c_min, c_max,
    max_steps, progress, rayleigh_limit, oblique_normal=True, stiffness=None, judge=None, safe_below=SAFE_BELOW,
):  # fmt: skip
    """solve with friction: the worst max(α, α_t) over onset phases and impact angles.

    A locating pass on a 10 % grid with every 8th onset phase (a subset of the judged ones, so a
    miss there is a miss of the full judgement too) finds the first coarse miss; the 0.5 % grid is
    then scanned with every phase and angle from a factor :data:`SAFE_BELOW` below that miss
    upward to its first miss, and again from further down until the scan starts at least that
    factor below its answer (or at ``c_min``). The answer and every grid step from the scan's
    start up to it meet the target; below the scan's start the steps were judged on the locating
    pass only."""
    from .oblique_study import DEFAULT_ANGLES, AngleJudge

    angles = np.array(DEFAULT_ANGLES if angles is None else angles, dtype=float)
    check("angle", angles)
    tangential = obliquity.law(law, pair)
    contact_time = paper.contact_time
    cost_per_point = angles.size * OBLIQUE_LANE_COST  # head-on lane steps per (grid point, phase), times C_ΔT
    if judge is None:
        judge = AngleJudge(
            law, tangential, pair, speed, angles, contact_time, spin_a=obliquity.spin_a, spin_b=obliquity.spin_b,
            integrator=integrator, contact_end=contact_end, max_steps=max_steps, normal=oblique_normal,
        )  # fmt: skip
    angles = judge.angles
    converged = judge.converged

    def worst(dts, phases, report=None):
        by_dt, governing, _alpha, _alpha_t = judge.judge(dts, phases)
        if report is not None:
            report(1.0)
        return by_dt, governing

    # the locating pass: 10 % apart, every 8th phase (under a second: no bar of its own)
    coarse = c_min * LOCATE_RATIO ** np.arange(math.ceil(math.log(c_max / c_min) / math.log(LOCATE_RATIO)) + 1)
    coarse[-1] = min(coarse[-1], c_max)
    few = phases[:: max(1, phases.size // LOCATE_PHASES)]
    fine_all = solve_grid(c_min, c_max)
    located = _scan_upward(lambda k, dts: worst(dts, few), coarse * contact_time, error, batch=coarse.size)
    miss = None if located[1] is None else float(coarse[located[1]])
    # the fine scan, every phase, from a factor safe_below below the located miss
    start_c = max(c_min, (c_max if miss is None else miss) / safe_below)
    end_c = c_max if miss is None else miss * LOCATE_RATIO
    window = fine_all[(fine_all >= start_c * (1 - 1e-12)) & (fine_all <= end_c)]
    normal_cost = float(np.sum(phases.size / fine_all))
    work = _Work(
        progress, float(np.sum((phases.size * cost_per_point + STEP_OVERHEAD / SCAN_BATCH) / window)) + normal_cost
    )
    while True:
        start = int(np.searchsorted(fine_all, start_c * (1 - 1e-12)))
        fine = fine_all[start:]
        cost = (phases.size * cost_per_point + STEP_OVERHEAD / SCAN_BATCH) / fine
        alphas, i, governing = _scan_upward(
            lambda k, dts, cost=cost: worst(dts, phases, work.stage(float(np.sum(cost[k])))), fine * contact_time, error
        )
        if start == 0:
            break
        if i == 0:  # missed at once: begin further down
            start_c = max(c_min, fine[0] / safe_below)
            continue
        answer = fine[alphas.size - 1 if i is None else i - 1]
        needed = max(c_min, answer / safe_below)  # the promise reaches a factor safe_below below the answer
        if int(np.searchsorted(fine_all, needed * (1 - 1e-12))) < start:
            start_c = needed
            continue
        break
    normal_only = solve(
        model, pair, error=error, velocity=speed, restitution=law.restitution, integrator=integrator,
        contact_end=contact_end, onset_phases=phases.size, c_min=c_min, c_max=c_max, max_steps=max_steps,
        stiffness=stiffness,
        rayleigh_limit=rayleigh_limit, progress=work.stage(normal_cost),
    )  # fmt: skip
    work.done()
    common = dict(
        paper=paper, integrator=integrator, contact_end=contact_end, onset_phases=phases.size, error=error,
        c_min=c_min, c_max=c_max, law=law, velocity=speed, rayleigh_time=float(pair_rayleigh_time(pair)),
        stability_limit=float(engine.stability_limit(law, speed)), friction=float(obliquity.friction),
        angles=tuple(float(a) for a in angles), dt_normal_only=normal_only.dt,
        grid_points=located[0].size + alphas.size, grid_ratio=SOLVE_GRID_RATIO,
        scan_start=float(fine[0] * contact_time), rayleigh_limit=rayleigh_limit, references_converged=converged,
        unconverged_angles=tuple(judge.unconverged_angles),
    )  # fmt: skip
    return _solution(fine * contact_time, alphas, i, governing, common)


def oblique(
    model: str,
    pair: Pair,
    *,
    velocity: float | None = None,
    obliquity: Obliquity,
    angles=None,
    dt: float | None = None,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = SOLVE_INTEGRATOR,
    contact_end: str = "overlap",
    onset_phases: int = 1,
    stiffness: float | None = None,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
):
    """One step judged over impact angles (default 0, 5, …, 85°): e_n, e_t, rebound angle, spin, α and
    α_t beside the converged collision and the rigid-body Coulomb limit
    (:func:`dtcalc.oblique_study.angle_table`). ``dt`` defaults to the paper's step for ``error`` at the
    relative speed ``velocity``."""
    from .oblique_study import DEFAULT_ANGLES, angle_table

    if obliquity.friction <= 0:
        raise InvalidInput("friction", obliquity.friction, "the oblique study needs friction: it must be > 0")
    law, speed, paper = _setup(model, pair, restitution, velocity, stiffness, error)
    step_dt = paper.dt if dt is None else check("dt", dt)
    angles = np.array(DEFAULT_ANGLES if angles is None else angles, dtype=float)
    check("angle", angles)
    engine.check_integrator(integrator)
    return angle_table(
        law, obliquity.law(law, pair), pair, paper, speed, angles, step_dt, onset_phase_values(onset_phases),
        spin_a=obliquity.spin_a, spin_b=obliquity.spin_b, integrator=integrator, contact_end=contact_end,
        max_steps=max_steps, progress=progress,
    )  # fmt: skip


def solve_grid(c_min: float = SOLVE_C_MIN, c_max: float = SOLVE_C_MAX) -> np.ndarray:
    """The C_ΔT values :func:`solve` scans: geometric, 0.5 % apart, from ``c_min`` up to ``c_max``."""
    count = math.ceil(math.log(c_max / c_min) / math.log(SOLVE_GRID_RATIO)) + 1
    grid = c_min * SOLVE_GRID_RATIO ** np.arange(count)
    grid[-1] = min(grid[-1], c_max)
    return grid


# ---------------------------------------------------------------- fit (the paper's method)


class Fit(Record):
    """α = slope·C_ΔT + intercept fitted to simulated points (%), and the Δt(α) relation it gives.

    In the form of eqs 22/23: Δt = base·(offset + α)/divisor with offset = −intercept and
    divisor = slope (linear, base = the eq 12 contact time's numerator over (0.1631ν + 0.8766))
    or slope/2.9432 (Hertz–Mindlin, base = B).
    """

    _fields = (
        "model",
        "integrator",
        "c_dt",
        "alpha",
        "slope",
        "intercept",
        "r2",
        "paper",
        "contact_end",
        "paper_setting",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"contact_end": "overlap", "paper_setting": False}

    @property
    def offset(self) -> float:
        return -self.intercept

    @property
    def divisor(self) -> float:
        return paper_fit(self.model).divisor_of(self.slope)

    @property
    def fits_badly(self) -> bool:
        """R² below 0.95: α is not a straight line in C_ΔT for this integrator."""
        return self.r2 < FIT_R2_WARNING

    @property
    def paper_constants(self) -> tuple[float, float]:
        fit = paper_fit(self.model)
        return fit.offset, fit.slope

    @property
    def paper_slope(self) -> float:
        return paper_fit(self.model).c_dt_slope

    @property
    def paper_intercept(self) -> float:
        return -paper_fit(self.model).offset

    def points(self) -> list[dict]:
        """Each simulated point with the fitted and the paper's α there (%)."""
        return [
            {
                "c_dt": float(c),
                "alpha_sim": float(a),
                "alpha_fit": self.slope * float(c) + self.intercept,
                "alpha_paper": float(paper_error(self.model, c)),
            }
            for c, a in zip(self.c_dt, self.alpha, strict=True)
        ]

    def relation(self) -> str:
        offset = f"{self.offset:.4f}".replace("-", "−")
        fit = paper_fit(self.model)
        return fit.relation(offset, f"{self.divisor:.{2 if fit.time_factor == 1.0 else 3}f}")

    def paper_relation(self) -> str:
        offset, divisor = self.paper_constants
        return paper_fit(self.model).relation(offset, divisor)

    def as_dict(self) -> dict:
        offset, divisor = self.paper_constants
        return {
            "model": self.model,
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "paper_setting": self.paper_setting,
            "slope": self.slope,
            "intercept": self.intercept,
            "r2": self.r2,
            "offset": self.offset,
            "divisor": self.divisor,
            "relation": self.relation(),
            "paper_slope": self.paper_slope,
            "paper_intercept": self.paper_intercept,
            "paper_offset": offset,
            "paper_divisor": divisor,
            "paper_relation": self.paper_relation(),
            "contact_time": self.paper.contact_time,
            "points": [{"c_dt": p["c_dt"], "alpha_sim": p["alpha_sim"]} for p in self.points()],
        }


def fit(
    model: str,
    pair: Pair,
    *,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = VERIFY_INTEGRATOR,
    contact_end: str = "overlap",
    stiffness: float | None = None,
    c_min: float = FIT_C_MIN,
    c_max: float = FIT_C_MAX,
    points: int = FIT_POINTS,
    onset_phases: int | None = None,
    paper_setting: bool = False,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
) -> Fit:
    """The paper's method: simulate ``points`` values of C_ΔT evenly from ``c_min`` to ``c_max`` (one
    batch of collisions, touching start) and fit α = a·C_ΔT + b by least squares.

    ``onset_phases`` N (default: the touching start only) takes each point's α as the mean over
    the onsets k/N; ``paper_setting`` simulates the paper's presumed collision
    (:func:`paper_setting_law`) at the free pair's C_ΔT."""
    from scipy.stats import linregress

    law, velocity, paper = _setup(model, pair, restitution, velocity, stiffness, DEFAULT_ERROR, paper_setting)
    check("c_min", c_min, "c_dt")
    check("c_max", c_max, "c_dt")
    if c_max <= c_min:
        raise InvalidInput("c_max", c_max, f"it must be larger than the smallest C_dt of the sweep ({c_min:g})")
    check_count("points", points)
    c_dt = np.linspace(c_min, c_max, points)
    phases = np.zeros(1) if onset_phases is None else onset_phase_values(onset_phases)
    result = engine.collide(
        law,
        velocity,
        np.repeat(c_dt * paper.contact_time, phases.size),
        integrator=integrator,
        onset_phase=np.tile(phases, c_dt.size),
        contact_end=contact_end,
        max_steps=max_steps,
        progress=progress,
    )
    alpha = result.alpha.reshape(c_dt.size, phases.size).mean(axis=1)
    line = linregress(c_dt, alpha)
    return Fit(
        model,
        integrator,
        c_dt,
        alpha,
        float(line.slope),
        float(line.intercept),
        float(line.rvalue**2),
        paper,
        contact_end,
        paper_setting,
    )


# ---------------------------------------------------------------- compare


class Comparison(Record):
    """Every peer's criterion for the same particles; with a step ``dt``, that step as a fraction of
    each criterion's time and its simulated α (touching start) for each model and integrator."""

    _fields = ("pair", "velocity", "error", "dt", "criteria", "alpha_by_model", "edem_stiffness")
    __slots__ = _fields

    def rows(self) -> list[dict]:
        """One dict per criterion; with ``dt`` also ``dt``, ``dt_fraction_of_time`` and, on the
        paper's rows, ``alpha_sim_<integrator>`` of that row's model."""
        rows = []
        for criterion in self.criteria:
            row = criterion.as_dict()
            if self.dt is not None:
                row["dt"] = self.dt
                row["dt_fraction_of_time"] = self.dt / criterion.time
                if criterion.model is not None:
                    for name, alpha in self.alpha_by_model[criterion.model].items():
                        row[f"alpha_sim_{name.replace('-', '_')}"] = alpha
            rows.append(row)
        return rows

    def as_dict(self) -> list[dict]:  # the JSON of compare is its list of rows
        return self.rows()


def compare(
    pair: Pair,
    velocity: float,
    *,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    stiffness: float | None = None,
    dt: float | None = None,
) -> Comparison:
    """The criteria of :func:`dtcalc.criteria.criteria` and, with ``dt``, its simulated α in both models."""
    from .criteria import criteria, edem_linear_stiffness

    rows = criteria(pair, velocity, error=error, restitution=restitution, stiffness=stiffness)
    alpha_by_model = None
    if dt is not None:
        alpha_by_model = {
            model: verify(
                model,
                pair,
                error=error,
                dt=dt,
                velocity=velocity,
                restitution=restitution,
                stiffness=None if NORMAL_MODELS[model].needs_velocity else stiffness,
            ).alpha_by_integrator
            for model in ("linear", "hertz")
        }
    return Comparison(pair, velocity, error, dt, rows, alpha_by_model, edem_linear_stiffness(pair, velocity))


# ---------------------------------------------------------------- scale


class Scaling(Record):
    """How the step of each model changes from one state of the particles to another."""

    _fields = ("changes", "factors", "exponents", "steps", "error")
    __slots__ = _fields

    def as_dict(self) -> dict:
        return {
            "error": self.error,
            "changes": {q: {"from": a, "to": b} for q, (a, b) in self.changes.items()},
            "models": {
                model: {
                    "factor": self.factors[model],
                    "dt_from": self.steps[model][0],
                    "dt_to": self.steps[model][1],
                    "exponents": self.exponents[model],
                }
                for model in self.factors
            },
        }


# Δt ∝ R (both), ∝ G^{-1/2}·ρ^{1/2} (linear, eq 22), ∝ G^{-2/5}·ρ^{2/5}·v^{-1/5} (Hertz, eq 23)
EXPONENTS = {
    "linear": {"radius": 1.0, "youngs": -0.5, "density": 0.5, "velocity": 0.0},
    "hertz": {"radius": 1.0, "youngs": -0.4, "density": 0.4, "velocity": -0.2},
}


def scale(
    body: Body,
    velocity: float,
    *,
    error: float = DEFAULT_ERROR,
    to_radius=None,
    to_youngs=None,
    to_density=None,
    to_velocity=None,
) -> Scaling:
    """The factors Δt_new/Δt_old for both models when R, E, ρ or v change (equal spheres)."""
    changes = {}
    for name, new in (("radius", to_radius), ("youngs", to_youngs), ("density", to_density), ("velocity", to_velocity)):
        if new is not None:
            old = velocity if name == "velocity" else getattr(body, name)
            changes[name] = (old, new)
    if not changes:
        raise InvalidInput(
            "to_radius", "missing", "give at least one of --to-radius, --to-youngs, --to-density, --to-velocity"
        )
    new_body = Body(
        changes.get("radius", (0, body.radius))[1],
        changes.get("density", (0, body.density))[1],
        changes.get("youngs", (0, body.youngs))[1],
        body.poisson,
    )
    new_velocity = changes.get("velocity", (0, velocity))[1]
    steps = {
        "linear": (step("linear", Pair(body), error=error).dt, step("linear", Pair(new_body), error=error).dt),
        "hertz": (
            step("hertz", Pair(body), error=error, velocity=velocity).dt,
            step("hertz", Pair(new_body), error=error, velocity=new_velocity).dt,
        ),
    }
    factors = {model: new / old for model, (old, new) in steps.items()}
    exponents = {model: {q: EXPONENTS[model][q] for q in changes} for model in steps}
    return Scaling(changes, factors, exponents, steps, error)


# ---------------------------------------------------------------- the paper's figures

FIGURE_NUMBERS = (3, 4, 5, 6, 7, "oblique")
OBLIQUE_FIGURE_FRICTION = 0.3  # the oblique figure: the paper's steel balls with μ = 0.3
FIGURE_COLUMNS = {
    3: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    4: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    5: ("radius", "dt"),
    6: ("velocity", "radius", "dt"),
    7: ("velocity", "ratio"),
    "oblique": ("angle", "alpha", "alpha_tangential", "spin_error", "psi1", "psi2", "psi2_ref", "psi2_rigid"),
}
FIGURE_TITLES = {
    3: "Fig. 3: error against the contact time fraction, linear model",
    4: "Fig. 4: error against the contact time fraction, Hertz–Mindlin",
    5: "Fig. 5: time step against radius, linear model",
    6: "Fig. 6: time step against impact velocity for several radii, Hertz–Mindlin",
    7: "Fig. 7: ratio of the Hertz–Mindlin to the linear step against impact velocity",
    "oblique": "Oblique impacts at the normal-only step of solve (Hertz–Mindlin, verlet, μ = 0.3)",
}
FIGURE5_REAL = tuple(r / 100 for r in range(3, 11))  # 3–10 cm
FIGURE5_SCALED = tuple(r / 10 for r in range(2, 11))  # 20 cm – 1 m
FIGURE6_RADII = (0.03, 0.05, 0.07, 0.1)
PAPER_RADIUS = 0.03  # m: the paper's case (R = 3 cm), where a figure does not vary it
SETTING_COLUMNS = (
    "alpha_sim_paper_setting",
    "alpha_fit_paper_setting",
    "slope",
    "intercept",
    "slope_paper_setting",
    "intercept_paper_setting",
    "slope_paper",
    "intercept_paper",
)
FIGURE_VELOCITIES = tuple(0.5 * k for k in range(1, 21))  # 0.5 … 10 m/s


class FigureData(Record):
    """The data of one of the paper's figures: named columns and rows of floats."""

    _fields = ("number", "columns", "rows", "fit", "error", "setting_fit", "angle_table")
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"fit": None, "error": DEFAULT_ERROR, "setting_fit": None, "angle_table": None}

    def column(self, name: str) -> np.ndarray:
        i = self.columns.index(name)
        return np.array([np.nan if row[i] is None else row[i] for row in self.rows], dtype=float)

    def records(self) -> list[dict]:
        return [dict(zip(self.columns, row, strict=True)) for row in self.rows]


def _oblique_figure(body, error, velocity, restitution) -> FigureData:
    """α and α_t against the impact angle, and the normalised recoil against the normalised incidence,
    at the step today's normal-only solve recommends for ``error`` (Hertz–Mindlin, velocity Verlet)."""
    pair = Pair(body)
    step_found = solve("hertz", pair, error=error, velocity=velocity, restitution=restitution)
    table = oblique(
        "hertz", pair, velocity=velocity, obliquity=Obliquity(friction=OBLIQUE_FIGURE_FRICTION), dt=step_found.dt,
        error=error, restitution=restitution,
    )  # fmt: skip
    columns = FIGURE_COLUMNS["oblique"]
    rows = [tuple(row[c] for c in columns) for row in table.rows()]
    return FigureData("oblique", columns, rows, None, error, None, table)


def figure(
    number: int,
    *,
    body: Body | None = None,
    error: float = DEFAULT_ERROR,
    velocity: float = 0.5,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = VERIFY_INTEGRATOR,
    points: int = FIT_POINTS,
    paper_setting: bool = False,
    progress=None,
) -> FigureData:
    """The data of the paper's figure ``number`` (Table 1 material, R = 3 cm, unless ``body`` is given).

    Figures 3 and 4 with ``paper_setting`` carry three lines: the paper's, the free pair's fit and
    the fit of the paper's presumed collision (:func:`paper_setting_law`), each line's constants in
    columns of their own."""
    if number not in FIGURE_COLUMNS:
        raise InvalidInput("figure", number, "it must be 3, 4, 5, 6, 7 or oblique")
    if number == "oblique":
        return _oblique_figure(body or Body(radius=PAPER_RADIUS), error, velocity, restitution)
    body = body or Body(radius=PAPER_RADIUS)
    columns = FIGURE_COLUMNS[number]
    if number in (3, 4):
        model = "linear" if number == 3 else "hertz"
        runs = [False, True] if paper_setting else [False]
        fits = [
            fit(
                model,
                Pair(body),
                velocity=velocity,
                restitution=restitution,
                integrator=integrator,
                points=points,
                paper_setting=setting,
                progress=progress,
            )
            for setting in runs
        ]
        rows = [tuple(point[c] for c in columns) for point in fits[0].points()]
        if not paper_setting:
            return FigureData(number, columns, rows, fits[0], error)
        free, setting = fits
        constants = (
            free.slope,
            free.intercept,
            setting.slope,
            setting.intercept,
            free.paper_slope,
            free.paper_intercept,
        )
        rows = [
            (*row, p["alpha_sim"], p["alpha_fit"], *constants) for row, p in zip(rows, setting.points(), strict=True)
        ]
        return FigureData(number, columns + SETTING_COLUMNS, rows, free, error, setting)

    def with_radius(r):
        return Body(r, body.density, body.youngs, body.poisson)

    if number == 5:
        rows = [(r, step("linear", Pair(with_radius(r)), error=error).dt) for r in FIGURE5_REAL + FIGURE5_SCALED]
    elif number == 6:
        rows = [
            (v, r, step("hertz", Pair(with_radius(r)), error=error, velocity=v).dt)
            for r in FIGURE6_RADII
            for v in FIGURE_VELOCITIES
        ]
    else:
        pair = Pair(body)
        linear_dt = step("linear", pair, error=error).dt
        rows = [(v, step("hertz", pair, error=error, velocity=v).dt / linear_dt) for v in FIGURE_VELOCITIES]
    return FigureData(number, columns, rows, None, error)


__all__ = [
    "Comparison",
    "FigureData",
    "Fit",
    "Obliquity",
    "Scaling",
    "Solution",
    "Verification",
    "compare",
    "figure",
    "fit",
    "impact_velocity",
    "oblique",
    "onset_phase_values",
    "scale",
    "solve",
    "verify",
]
