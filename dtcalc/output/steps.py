"""The view of ``dtcalc linear`` and ``dtcalc hertz``: the paper's step (eqs 22 and 23)."""

from __future__ import annotations

from ..relations import LINEAR_DEFAULT_VELOCITY, StepResult, paper_fit
from .registry import view
from .tables import PAIR_INPUTS, View, input_rows, quantity


def step_lammps(result) -> str:
    return (
        f"dtcalc {result.model}, {result.equation}, error {result.error:g} % (explicit Euler's; "
        f"velocity Verlet: dtcalc solve {result.model})"
    )


def liggghts_times(pair, velocity) -> tuple:
    """(Rayleigh time, LIGGGHTS' Hertz time, v_max) of a pair at the relative speed ``velocity``: a particle
    meets another at v/2 each way, a wall at v (the fix takes v_max, the fastest particle's speed)."""
    from ..criteria import liggghts_hertz_time
    from ..relations import pair_rayleigh_time

    vmax = velocity if pair.is_wall else velocity / 2
    return pair_rayleigh_time(pair), liggghts_hertz_time(pair, 2 * vmax), vmax


@view(
    StepResult,
    value=lambda r: r.dt_recommended,
    accuracy=lambda r: r.dt,
    lammps=step_lammps,
    liggghts=lambda r, speed=None: liggghts_times(r.pair, r.velocity or speed or LINEAR_DEFAULT_VELOCITY),
)
def step_view(result) -> View:
    title = paper_fit(result.model).title
    return View(
        title,
        [
            ("Inputs", [*input_rows(PAIR_INPUTS, result.pair), "stiffness", "error"]),
            (
                "Derived",
                ["shear_modulus", "mass", "effective_mass", "effective_radius", "effective_modulus", "damping_ratio"],
            ),
            ("Result", ["contact_time", "contact_time_equation", "c_dt", "steps_per_contact", "dt", "equation"]),
            (
                "Recommended step",
                [
                    quantity("dt_recommended", result.dt_recommended, "min(Δt, F·T_R, stability limit)"),
                    ("what governs it", "", result.limit, ""),
                    quantity("rayleigh_limit", result.rayleigh_limit, fmt="g", missing="none"),
                    "rayleigh_time",
                    quantity("stability_limit", result.stability_limit, symbol=""),
                ],
            ),
        ],
        result.as_dict(),
        [euler_note(result.model)],
    )


def euler_note(model: str) -> str:
    """One line under the paper's step: whose step it is, and which command answers for Verlet."""
    equation = paper_fit(model).equation.capitalize()
    return f"{equation} was fitted with explicit Euler; for velocity Verlet: dtcalc solve {model} …"
