"""Studies built on the relations and the engine: verify, solve, fit, scale, figures.

Each takes plain numbers (SI; α in %) and returns a small result object with an
``as_dict()`` of SI values under snake_case keys.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import engine
from .bodies import DEFAULT_RESTITUTION, Pair
from .errors import InvalidInput
from .relations import (
    StepResult,
    hertz_error,
    linear_error,
    pair_fields,
    step,
)
from .units import check_range

DEFAULT_TOLERANCE = 0.5  # percentage points, verify's |α_sim − predicted|
SOLVE_PHASES = 64
SOLVE_GRID_RATIO = 1.01  # geometric grid: 1 % apart
SOLVE_BISECT_TO = 1e-3  # relative width of the final bracket in Δt (0.1 %)
SOLVE_C_MIN = 1e-3
SOLVE_C_MAX = 0.5


def paper_error(model: str, c_dt):
    """The α (%) eq 22 (linear) or eq 23 (hertz) predicts at the fraction C_ΔT."""
    return linear_error(c_dt) if model == "linear" else hertz_error(c_dt)


def onset_phases(count: int) -> np.ndarray:
    """φ = k/N, k = 0 … N−1 (SPEC §2)."""
    if not (isinstance(count, int) and count >= 1):
        raise InvalidInput("onset-phases", count, "it must be a whole number >= 1")
    return np.arange(count) / count


def _phases(onset_phase: float | None, phase_count: int | None) -> np.ndarray:
    if onset_phase is not None and phase_count is not None:
        raise InvalidInput("onset-phase", onset_phase, "give either --onset-phase or --onset-phases, not both")
    if phase_count is not None:
        return onset_phases(phase_count)
    phase = 0.0 if onset_phase is None else onset_phase
    check_range("onset-phase", phase, at_least=0, below=1)
    return np.array([phase])


def _law_fields(law: engine.ContactLaw) -> dict:
    if law.model == "linear":
        return {"stiffness": float(law.stiffness), "damping": float(law.damping)}
    return {"hertz_stiffness": float(law.stiffness), "damping": float(law.damping)}


@dataclass(frozen=True)
class Verification:
    """A simulated check of a step: ``alpha_sim`` is the worst over the onset phases (%)."""

    paper: StepResult
    dt: float
    dt_given: bool
    integrator: str
    contact_end: str
    phases: np.ndarray
    collisions: engine.Collisions
    alpha_target: float
    alpha_predicted: float
    tolerance: float
    alpha_by_integrator: dict
    law: engine.ContactLaw
    velocity: float

    @property
    def worst(self) -> int:
        return int(np.argmax(self.collisions.alpha))

    @property
    def alpha_sim(self) -> float:
        return float(self.collisions.alpha[self.worst])

    @property
    def alpha_sim_mean(self) -> float:
        return float(np.mean(self.collisions.alpha))

    @property
    def passed(self) -> bool:
        return self.alpha_sim <= self.alpha_target

    @property
    def confirmed(self) -> bool:
        return abs(self.alpha_sim - self.alpha_predicted) <= self.tolerance

    def as_dict(self) -> dict:
        c = self.collisions
        w = self.worst
        d = {
            "model": self.paper.model,
            **pair_fields(self.paper.pair),
            "restitution": self.paper.restitution,
            "velocity": self.velocity,
            **_law_fields(self.law),
            "contact_time": self.paper.contact_time,
            "dt": self.dt,
            "dt_paper": self.paper.dt,
            "c_dt": self.dt / self.paper.contact_time,
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "onset_phases": int(self.phases.size),
            "onset_phase": float(self.phases[w]),
            "restitution_sim": float(c.restitution_sim[w]),
            "alpha_sim": self.alpha_sim,
            "alpha_sim_mean": self.alpha_sim_mean,
            "alpha_sim_max": self.alpha_sim,
            "alpha_target": self.alpha_target,
            "alpha_predicted": self.alpha_predicted,
            "tolerance": self.tolerance,
            "steps_in_contact": int(c.steps_in_contact[w]),
            "contact_duration": float(c.contact_duration[w]),
            "passed": self.passed,
            "confirmed": self.confirmed,
            **{f"alpha_{name.replace('-', '_')}": a for name, a in self.alpha_by_integrator.items()},
        }
        return d


def _setup(model, pair, restitution, velocity, stiffness):
    if model not in engine.MODELS:
        raise InvalidInput("model", model, "it must be 'linear' or 'hertz'")
    if velocity is None:
        if model == "hertz":
            raise InvalidInput("velocity", "missing", "the Hertz–Mindlin model needs the impact velocity (> 0 m/s)")
        velocity = 1.0
    check_range("velocity", velocity, above=0, unit="m/s")
    law = engine.contact_law(model, pair, restitution, stiffness=stiffness)
    return law, velocity


def verify(
    model: str,
    pair: Pair,
    *,
    error: float = 5.0,
    dt: float | None = None,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = "euler",
    contact_end: str = "overlap",
    onset_phase: float | None = None,
    phase_count: int | None = None,
    stiffness: float | None = None,
    tolerance: float = DEFAULT_TOLERANCE,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
) -> Verification:
    """Simulate the collision at ``dt`` (default: the eq 22/23 step for ``error``) and
    compare the simulated error with the target ``error`` and with the paper's prediction.

    Without ``dt`` the prediction is ``error`` itself; with ``dt`` it is the α the paper's
    line gives at that C_ΔT.
    """
    law, velocity = _setup(model, pair, restitution, velocity, stiffness)
    paper = step(model, pair, error=error, velocity=velocity, restitution=restitution)
    check_range("tolerance", tolerance, at_least=0, unit="%")
    if dt is None:
        dt_value, predicted, given = paper.dt, error, False
    else:
        check_range("dt", dt, above=0, unit="s")
        dt_value, given = dt, True
        predicted = float(paper_error(model, dt / paper.contact_time))
    phases = _phases(onset_phase, phase_count)
    if integrator not in engine.INTEGRATORS:
        raise InvalidInput("integrator", integrator, f"it must be one of {', '.join(engine.INTEGRATORS)}")
    # The budget is checked for every integrator before any runs.
    by_integrator = {}
    chosen = None
    for scheme in (integrator, *[s for s in engine.INTEGRATORS if s != integrator]):
        result = engine.collide(law, velocity, dt_value, integrator=scheme, onset_phase=phases,
                                contact_end=contact_end, max_steps=max_steps,
                                progress=progress if scheme == integrator else None)
        by_integrator[scheme] = float(np.max(result.alpha))
        if scheme == integrator:
            chosen = result
    by_integrator = {s: by_integrator[s] for s in engine.INTEGRATORS}
    return Verification(paper, dt_value, given, integrator, contact_end, phases, chosen, error, predicted,
                        tolerance, by_integrator, law, velocity=velocity)


@dataclass(frozen=True)
class Solution:
    """The largest step found whose simulated error (worst over onset phases) stays within the target."""

    paper: StepResult
    integrator: str
    contact_end: str
    phase_count: int
    alpha_target: float
    dt: float | None  # None: even the smallest step of the scan exceeds the target
    dt_exceeds: float | None  # None: no step of the scan exceeded the target
    alpha_at_dt: float | None
    alpha_at_dt_exceeds: float | None
    c_min: float
    c_max: float
    grid_points: int
    law: engine.ContactLaw
    velocity: float

    @property
    def found(self) -> bool:
        return self.dt is not None

    @property
    def c_dt(self):
        return None if self.dt is None else self.dt / self.paper.contact_time

    @property
    def ratio_to_paper(self):
        return None if self.dt is None else self.dt / self.paper.dt

    def as_dict(self) -> dict:
        return {
            "model": self.paper.model,
            **pair_fields(self.paper.pair),
            "restitution": self.paper.restitution,
            "velocity": self.velocity,
            **_law_fields(self.law),
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "onset_phases": self.phase_count,
            "alpha_target": self.alpha_target,
            "contact_time": self.paper.contact_time,
            "dt": self.dt,
            "dt_exceeds": self.dt_exceeds,
            "c_dt": self.c_dt,
            "alpha_sim": self.alpha_at_dt,
            "alpha_sim_exceeds": self.alpha_at_dt_exceeds,
            "dt_paper": self.paper.dt,
            "equation": self.paper.equation,
            "ratio_to_paper": self.ratio_to_paper,
            "c_min": self.c_min,
            "c_max": self.c_max,
            "grid_points": self.grid_points,
        }


def solve(
    model: str,
    pair: Pair,
    *,
    error: float = 5.0,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = "verlet",
    contact_end: str = "overlap",
    phase_count: int = SOLVE_PHASES,
    stiffness: float | None = None,
    c_min: float = SOLVE_C_MIN,
    c_max: float = SOLVE_C_MAX,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
) -> Solution:
    """The largest Δt whose simulated α (worst over ``phase_count`` onset phases) is ≤ ``error``.

    α(C_ΔT) is rugged, so no smooth root finder is used: C_ΔT is scanned upward on a
    geometric grid 1 % apart from ``c_min`` to the first point exceeding the target (the
    whole grid as one batch of collisions), then that bracket is bisected to 0.1 % in Δt.
    """
    law, velocity = _setup(model, pair, restitution, velocity, stiffness)
    check_range("error", error, above=0, unit="%")
    check_range("c-min", c_min, above=0, below=1)
    check_range("c-max", c_max, above=c_min, at_most=2)
    paper = step(model, pair, error=error, velocity=velocity, restitution=restitution)
    phases = onset_phases(phase_count)
    contact_time = paper.contact_time

    count = int(math.ceil(math.log(c_max / c_min) / math.log(SOLVE_GRID_RATIO))) + 1
    grid = c_min * SOLVE_GRID_RATIO ** np.arange(count)
    grid[-1] = min(grid[-1], c_max)

    def worst(dts: np.ndarray, report=None) -> np.ndarray:
        lanes_dt = np.repeat(dts, phases.size)
        lanes_phase = np.tile(phases, dts.size)
        result = engine.collide(law, velocity, lanes_dt, integrator=integrator, onset_phase=lanes_phase,
                                contact_end=contact_end, max_steps=max_steps, progress=report)
        return result.alpha.reshape(dts.size, phases.size).max(axis=1)

    alphas = worst(grid * contact_time, progress)
    over = np.flatnonzero(alphas > error)
    common = dict(paper=paper, integrator=integrator, contact_end=contact_end, phase_count=phase_count,
                  alpha_target=error, c_min=c_min, c_max=c_max, grid_points=count, law=law, velocity=velocity)
    if over.size and over[0] == 0:
        return Solution(dt=None, dt_exceeds=float(grid[0] * contact_time), alpha_at_dt=None,
                        alpha_at_dt_exceeds=float(alphas[0]), **common)
    if not over.size:
        return Solution(dt=float(grid[-1] * contact_time), dt_exceeds=None, alpha_at_dt=float(alphas[-1]),
                        alpha_at_dt_exceeds=None, **common)
    i = int(over[0])
    lo, hi = grid[i - 1] * contact_time, grid[i] * contact_time
    alpha_lo, alpha_hi = float(alphas[i - 1]), float(alphas[i])
    while hi / lo - 1 > SOLVE_BISECT_TO:
        mid = math.sqrt(lo * hi)
        alpha_mid = float(worst(np.array([mid]))[0])
        if alpha_mid <= error:
            lo, alpha_lo = mid, alpha_mid
        else:
            hi, alpha_hi = mid, alpha_mid
    return Solution(dt=float(lo), dt_exceeds=float(hi), alpha_at_dt=alpha_lo, alpha_at_dt_exceeds=alpha_hi,
                    **common)


def solve_work(model, pair, *, velocity=None, restitution=DEFAULT_RESTITUTION, stiffness=None,
               phase_count=SOLVE_PHASES, c_min=SOLVE_C_MIN, c_max=SOLVE_C_MAX) -> float:
    """Lane-steps the scan of :func:`solve` will take (for deciding on a progress bar)."""
    count = int(math.ceil(math.log(c_max / c_min) / math.log(SOLVE_GRID_RATIO))) + 1
    grid = c_min * SOLVE_GRID_RATIO ** np.arange(count)
    return float(np.sum(1.2 / grid)) * phase_count


__all__ = [
    "Solution",
    "Verification",
    "onset_phases",
    "paper_error",
    "solve",
    "verify",
]
