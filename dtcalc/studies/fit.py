"""fit: the paper's method, α against C_ΔT fitted with a straight line."""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Pair
from ..errors import InvalidInput
from ..limits import check, check_count
from ..relations import (
    paper_error,
    paper_fit,
)
from ..sim.headon import DEFAULT_MAX_STEPS, collide
from .settings import (
    FIT_C_MAX,
    FIT_C_MIN,
    FIT_POINTS,
    FIT_R2_WARNING,
    VERIFY_INTEGRATOR,
    Simulation,
    onset_phase_values,
    simulation_of,
)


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
    model: str | None = None,
    pair: Pair | None = None,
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
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    simulation: Simulation | None = None,
) -> Fit:
    """The paper's method: simulate ``points`` values of C_ΔT evenly from ``c_min`` to ``c_max`` (one
    batch of collisions, touching start) and fit α = a·C_ΔT + b by least squares.

    ``onset_phases`` N (default: the touching start only) takes each point's α as the mean over
    the onsets k/N; ``paper_setting`` simulates the paper's presumed collision
    (:func:`paper_setting_law`) at the free pair's C_ΔT. ``simulation`` may give the collision's settings
    at once (its onset phases those averaged), in the place of ``model``, ``pair`` and the settings above
    but the sweep's ``c_min``, ``c_max`` and ``points``."""
    from scipy.stats import linregress

    sim = simulation_of(
        fit, simulation, lambda: np.zeros(1) if onset_phases is None else onset_phase_values(onset_phases),
        model=model, pair=pair, velocity=velocity, restitution=restitution, integrator=integrator,
        contact_end=contact_end, stiffness=stiffness, onset_phases=onset_phases, paper_setting=paper_setting,
        max_steps=max_steps, progress=progress,
    )  # fmt: skip
    paper = sim.paper
    check("c_min", c_min, "c_dt")
    check("c_max", c_max, "c_dt")
    if c_max <= c_min:
        raise InvalidInput("c_max", c_max, f"it must be larger than the smallest C_dt of the sweep ({c_min:g})")
    check_count("points", points)
    c_dt = np.linspace(c_min, c_max, points)
    phases = sim.phases
    result = collide(
        sim.law,
        sim.normal_speed,
        np.repeat(c_dt * paper.contact_time, phases.size),
        integrator=sim.integrator,
        onset_phase=np.tile(phases, c_dt.size),
        contact_end=sim.contact_end,
        max_steps=sim.max_steps,
        progress=sim.progress,
    )
    alpha = result.alpha.reshape(c_dt.size, phases.size).mean(axis=1)
    line = linregress(c_dt, alpha)
    return Fit(
        sim.model,
        sim.integrator,
        c_dt,
        alpha,
        float(line.slope),
        float(line.intercept),
        float(line.rvalue**2),
        paper,
        sim.contact_end,
        sim.paper_setting,
    )
