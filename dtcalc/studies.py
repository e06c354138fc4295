"""Studies built on the relations and the engine: verify, solve, fit, scale, figures.

Each takes plain numbers (SI; α in %) and returns a small result object with an
``as_dict()`` of SI values under snake_case keys.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from . import engine
from ._record import Record
from .bodies import DEFAULT_RESTITUTION, Body, Pair
from .errors import InvalidInput
from .relations import (
    HERTZ_FIT,
    HERTZ_TIME_FACTOR,
    LINEAR_FIT,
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


class Verification(Record):
    """A simulated check of a step: ``alpha_sim`` is the worst over the onset phases (%)."""

    _fields = (
        "paper",
        "dt",
        "dt_given",
        "integrator",
        "contact_end",
        "phases",
        "collisions",
        "alpha_target",
        "alpha_predicted",
        "tolerance",
        "alpha_by_integrator",
        "law",
        "velocity",
    )
    __slots__ = _fields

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
    # The chosen integrator first (with the progress bar), then the other two at the same step.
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
            progress=progress if scheme == integrator else None,
        )
        by_integrator[scheme] = float(np.max(result.alpha))
        if scheme == integrator:
            chosen = result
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
        velocity=velocity,
    )


class Solution(Record):
    """The largest step found whose simulated error (worst over onset phases) stays within the target."""

    _fields = (
        "paper",
        "integrator",
        "contact_end",
        "phase_count",
        "alpha_target",
        "dt",
        "dt_exceeds",
        "alpha_at_dt",
        "alpha_at_dt_exceeds",
        "c_min",
        "c_max",
        "grid_points",
        "law",
        "velocity",
    )
    __slots__ = _fields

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

    grid = solve_grid(c_min, c_max)
    count = grid.size

    def worst(dts: np.ndarray, report=None) -> np.ndarray:
        lanes_dt = np.repeat(dts, phases.size)
        lanes_phase = np.tile(phases, dts.size)
        result = engine.collide(
            law,
            velocity,
            lanes_dt,
            integrator=integrator,
            onset_phase=lanes_phase,
            contact_end=contact_end,
            max_steps=max_steps,
            progress=report,
        )
        return result.alpha.reshape(dts.size, phases.size).max(axis=1)

    alphas = worst(grid * contact_time, progress)
    over = np.flatnonzero(alphas > error)
    common = dict(
        paper=paper,
        integrator=integrator,
        contact_end=contact_end,
        phase_count=phase_count,
        alpha_target=error,
        c_min=c_min,
        c_max=c_max,
        grid_points=count,
        law=law,
        velocity=velocity,
    )
    if over.size and over[0] == 0:
        return Solution(
            dt=None,
            dt_exceeds=float(grid[0] * contact_time),
            alpha_at_dt=None,
            alpha_at_dt_exceeds=float(alphas[0]),
            **common,
        )
    if not over.size:
        return Solution(
            dt=float(grid[-1] * contact_time),
            dt_exceeds=None,
            alpha_at_dt=float(alphas[-1]),
            alpha_at_dt_exceeds=None,
            **common,
        )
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
    return Solution(dt=float(lo), dt_exceeds=float(hi), alpha_at_dt=alpha_lo, alpha_at_dt_exceeds=alpha_hi, **common)


def solve_grid(c_min: float = SOLVE_C_MIN, c_max: float = SOLVE_C_MAX) -> np.ndarray:
    """The C_ΔT values :func:`solve` scans: geometric, 1 % apart, from ``c_min`` up to ``c_max``."""
    count = math.ceil(math.log(c_max / c_min) / math.log(SOLVE_GRID_RATIO)) + 1
    grid = c_min * SOLVE_GRID_RATIO ** np.arange(count)
    grid[-1] = min(grid[-1], c_max)
    return grid


def solve_work(phase_count=SOLVE_PHASES, c_min=SOLVE_C_MIN, c_max=SOLVE_C_MAX) -> float:
    """About how many lane-steps the scan of :func:`solve` takes (for deciding on a progress bar)."""
    return float(np.sum(1.2 / solve_grid(c_min, c_max))) * phase_count


# ---------------------------------------------------------------- fit (the paper's method)

FIT_C_MIN, FIT_C_MAX, FIT_POINTS = 0.001, 0.05, 25
FIT_R2_WARNING = 0.95


class Fit(Record):
    """α = slope·C_ΔT + intercept fitted to simulated points (%), and the Δt(α) relation it gives.

    In the form of eqs 22/23: Δt = base·(offset + α)/divisor with offset = −intercept and
    divisor = slope (linear, base = the eq 12 contact time's numerator over (0.1631ν + 0.8766))
    or slope/2.9432 (Hertz–Mindlin, base = B).
    """

    _fields = ("model", "integrator", "c_dt", "alpha", "slope", "intercept", "r2", "paper")
    __slots__ = _fields

    @property
    def offset(self) -> float:
        return -self.intercept

    @property
    def divisor(self) -> float:
        return self.slope if self.model == "linear" else self.slope / HERTZ_TIME_FACTOR

    @property
    def paper_constants(self) -> tuple[float, float]:
        slope, offset = LINEAR_FIT if self.model == "linear" else HERTZ_FIT
        return offset, slope

    @property
    def paper_slope(self) -> float:
        return LINEAR_FIT[0] if self.model == "linear" else HERTZ_FIT[0] * HERTZ_TIME_FACTOR

    @property
    def paper_intercept(self) -> float:
        return -(LINEAR_FIT[1] if self.model == "linear" else HERTZ_FIT[1])

    def relation(self) -> str:
        if self.model == "linear":
            return f"Δt = πR√(ρ/G)·({self.offset:+.4f} + α)/((0.1631ν + 0.8766)·{self.divisor:.2f})".replace(
                "(+", "("
            ).replace("(-", "(−")
        return f"Δt = B·({self.offset:+.4f} + α)/{self.divisor:.3f}".replace("(+", "(").replace("(-", "(−")

    def paper_relation(self) -> str:
        offset, divisor = self.paper_constants
        if self.model == "linear":
            return f"Δt = πR√(ρ/G)·({offset} + α)/((0.1631ν + 0.8766)·{divisor})"
        return f"Δt = B·({offset} + α)/{divisor}"

    def as_dict(self) -> dict:
        offset, divisor = self.paper_constants
        return {
            "model": self.model,
            "integrator": self.integrator,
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
            "points": [{"c_dt": float(c), "alpha_sim": float(a)} for c, a in zip(self.c_dt, self.alpha, strict=True)],
        }


def fit(
    model: str,
    pair: Pair,
    *,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = "euler",
    contact_end: str = "overlap",
    stiffness: float | None = None,
    c_min: float = FIT_C_MIN,
    c_max: float = FIT_C_MAX,
    points: int = FIT_POINTS,
    max_steps: int = engine.DEFAULT_MAX_STEPS,
    progress=None,
) -> Fit:
    """The paper's method: simulate ``points`` values of C_ΔT evenly from ``c_min`` to ``c_max`` (one
    batch of collisions, touching start) and fit α = a·C_ΔT + b by least squares."""
    from scipy.stats import linregress

    law, velocity = _setup(model, pair, restitution, velocity, stiffness)
    check_range("c-min", c_min, above=0)
    check_range("c-max", c_max, above=c_min)
    if not (isinstance(points, int) and points >= 3):
        raise InvalidInput("points", points, "it must be a whole number >= 3")
    paper = step(model, pair, velocity=velocity, restitution=restitution)
    c_dt = np.linspace(c_min, c_max, points)
    result = engine.collide(
        law,
        velocity,
        c_dt * paper.contact_time,
        integrator=integrator,
        contact_end=contact_end,
        max_steps=max_steps,
        progress=progress,
    )
    line = linregress(c_dt, result.alpha)
    return Fit(
        model, integrator, c_dt, result.alpha, float(line.slope), float(line.intercept), float(line.rvalue**2), paper
    )


# ---------------------------------------------------------------- scale


class Scaling(Record):
    """How the step of each model changes from one state of the particles to another."""

    _fields = ("changes", "factors", "exponents", "steps")
    __slots__ = _fields

    def as_dict(self) -> dict:
        return {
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


# Δt ∝ R (both), ∝ G^{-1/2} (linear, eq 22), ∝ G^{-2/5}·v^{-1/5}·ρ^{2/5} (Hertz, eq 23), ρ^{1/2} (linear)
EXPONENTS = {
    "linear": {"radius": 1.0, "youngs": -0.5, "density": 0.5, "velocity": 0.0},
    "hertz": {"radius": 1.0, "youngs": -0.4, "density": 0.4, "velocity": -0.2},
}


def scale(
    body: Body,
    velocity: float,
    *,
    error: float = 5.0,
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
            "to-radius", "missing", "give at least one of --to-radius, --to-youngs, --to-density, --to-velocity"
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
    return Scaling(changes, factors, exponents, steps)


# ---------------------------------------------------------------- the paper's figures

FIGURE_COLUMNS = {
    3: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    4: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    5: ("radius", "dt"),
    6: ("velocity", "radius", "dt"),
    7: ("velocity", "ratio"),
}
FIGURE_TITLES = {
    3: "Fig. 3: error against the contact time fraction, linear model",
    4: "Fig. 4: error against the contact time fraction, Hertz–Mindlin",
    5: "Fig. 5: time step against radius, linear model",
    6: "Fig. 6: time step against impact velocity for several radii, Hertz–Mindlin",
    7: "Fig. 7: ratio of the Hertz–Mindlin to the linear step against impact velocity",
}
FIGURE5_REAL = tuple(r / 100 for r in range(3, 11))  # 3–10 cm
FIGURE5_SCALED = tuple(r / 10 for r in range(2, 11))  # 20 cm – 1 m
FIGURE6_RADII = (0.03, 0.05, 0.07, 0.1)
FIGURE_VELOCITIES = tuple(0.5 * k for k in range(1, 21))  # 0.5 … 10 m/s


class FigureData(Record):
    """The data of one of the paper's figures: named columns and rows of floats."""

    _fields = ("number", "columns", "rows", "fit", "error")
    __slots__ = _fields
    _defaults: ClassVar[dict] = {"fit": None, "error": 5.0}

    def column(self, name: str) -> np.ndarray:
        i = self.columns.index(name)
        return np.array([row[i] for row in self.rows])


def figure(
    number: int,
    *,
    body: Body | None = None,
    error: float = 5.0,
    velocity: float = 0.5,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = "euler",
    points: int = FIT_POINTS,
    progress=None,
) -> FigureData:
    """The data of the paper's figure ``number`` (Table 1 material unless ``body`` is given)."""
    if number not in FIGURE_COLUMNS:
        raise InvalidInput("figure", number, "it must be 3, 4, 5, 6 or 7")
    body = body or Body(radius=0.03)
    columns = FIGURE_COLUMNS[number]
    if number in (3, 4):
        model = "linear" if number == 3 else "hertz"
        result = fit(
            model,
            Pair(body),
            velocity=velocity,
            restitution=restitution,
            integrator=integrator,
            points=points,
            progress=progress,
        )
        rows = [
            (float(c), float(a), result.slope * float(c) + result.intercept, float(paper_error(model, c)))
            for c, a in zip(result.c_dt, result.alpha, strict=True)
        ]
        return FigureData(number, columns, rows, result, error)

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
    "FigureData",
    "Fit",
    "Scaling",
    "Solution",
    "Verification",
    "figure",
    "fit",
    "onset_phases",
    "paper_error",
    "scale",
    "solve",
    "verify",
]
