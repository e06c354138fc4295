"""The data of the paper's figures 3–7 and of the oblique figure."""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Body, Pair
from ..errors import InvalidInput
from ..relations import (
    DEFAULT_ERROR,
    step,
)
from .fit import (
    fit,
)
from .settings import (
    FIT_POINTS,
    SOLVE_INTEGRATOR,
    SOLVE_PHASES,
    VERIFY_INTEGRATOR,
    Obliquity,
    Simulation,
    onset_phase_values,
)
from .solve import (
    oblique,
    solve,
)

FIGURE_NUMBERS = (3, 4, 5, 6, 7, "oblique")
OBLIQUE_FIGURE_FRICTION = 0.3  # the oblique figure: the paper's steel balls with μ = 0.3
FIGURE_COLUMNS = {
    3: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    4: ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper"),
    5: ("radius", "dt"),
    6: ("velocity", "radius", "dt"),
    7: ("velocity", "ratio"),
    # (rebound_error, the judged measure, last: the columns before it keep their places)
    "oblique": ("angle", "alpha", "alpha_tangential", "spin_error", "psi1", "psi2", "psi2_ref", "psi2_rigid",
                "rebound_error"),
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


def _oblique_figure(sim: Simulation) -> FigureData:
    """α and α_t against the impact angle, and the normalised recoil against the normalised incidence,
    at the step today's normal-only solve recommends for the simulation's error target (Hertz–Mindlin,
    velocity Verlet): one collision's settings for both, the solve's with its onset phases."""
    step_found = solve(simulation=sim.replace(phases=onset_phase_values(SOLVE_PHASES)))
    table = oblique(simulation=sim.replace(obliquity=Obliquity(friction=OBLIQUE_FIGURE_FRICTION)), dt=step_found.dt)
    columns = FIGURE_COLUMNS["oblique"]
    rows = [tuple(row[c] for c in columns) for row in table.rows()]
    return FigureData("oblique", columns, rows, None, sim.error, None, table)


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
    body = body or Body(radius=PAPER_RADIUS)
    if number == "oblique":
        return _oblique_figure(
            Simulation("hertz", Pair(body), SOLVE_INTEGRATOR, velocity=velocity, restitution=restitution, error=error)
        )
    columns = FIGURE_COLUMNS[number]
    if number in (3, 4):
        model = "linear" if number == 3 else "hertz"
        runs = [False, True] if paper_setting else [False]
        sim = Simulation(model, Pair(body), integrator, velocity=velocity, restitution=restitution, progress=progress)
        fits = [fit(simulation=sim.replace(paper_setting=setting), points=points) for setting in runs]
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
