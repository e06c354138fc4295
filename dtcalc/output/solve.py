"""The view of ``dtcalc solve``: the largest step within the target, and the step recommended."""

from __future__ import annotations

from ..studies import Solution
from .fields import SOLVE_ALIASES, table_unit
from .registry import view
from .simulate import NOT_JUDGED
from .steps import liggghts_times
from .tables import PAIR_INPUTS, View, input_rows, number_text, quantity, step_text

US = table_unit("dt")  # the unit tables show steps in


def solve_lammps(result) -> str:
    return (
        f"dtcalc solve {result.paper.model}, {result.integrator}, worst of {result.onset_phases} onset phases, "
        f"error {result.error:g} %"
    )


@view(
    Solution,
    value=lambda r: r.dt_recommended,
    accuracy=lambda r: r.dt,
    lammps=solve_lammps,
    liggghts=lambda r, speed=None: liggghts_times(r.paper.pair, r.velocity),
    aliases=SOLVE_ALIASES,
)
def solve_view(result) -> View:
    tag = f" [{result.integrator}]"
    paper = result.paper
    data = result.as_dict()
    sections = [
        ("Inputs", [*input_rows(PAIR_INPUTS, paper.pair), "error", "integrator", "contact_end", "onset_phases"]),
        ("Contact law", ["stiffness", "hertz_stiffness", "damping", "contact_time", "contact_time_equation"]),
        (
            f"Largest step within {result.error:g} %{tag}",
            [
                quantity("dt", result.dt, tag=tag),
                quantity("alpha_sim", result.alpha_at_dt, "simulated error at Δt, worst phase", tag=tag),
                quantity("c_dt", result.c_dt, "contact time fraction", tag=tag),
                quantity("steps_per_contact", result.steps_per_contact, "steps per contact", tag=tag),
                quantity("dt_exceeds", result.dt_exceeds, "nearest larger step that exceeds", tag=tag),
                quantity("alpha_sim_exceeds", result.alpha_at_dt_exceeds, tag=tag),
                quantity("grid_spacing", None if result.grid_ratio is None else 100 * (result.grid_ratio - 1)),
                quantity("scan_start", result.scan_start),
            ],
        ),
        (
            "Recommended step",
            [
                quantity("dt_recommended", result.dt_recommended),
                ("what governs it", "", result.limit or "—", ""),
                quantity("rayleigh_limit", result.rayleigh_limit, fmt="g", missing="none"),
            ],
        ),
        (
            "Beside other rules",
            ["rayleigh_time", "rayleigh_fraction", "stability_limit", "stability_fraction"],
        ),
        (
            "The paper's step",
            [
                quantity("dt_paper", paper.dt, f"time step ({paper.equation})"),
                quantity("ratio_to_paper", result.ratio_to_paper, tag=tag),
            ],
        ),
    ]
    if result.tangential_judged:
        sections.insert(
            4,
            (
                f"Tangential, judged with μ = {result.friction:g}{tag}",
                [
                    quantity("angles", label="impact angles judged", text=", ".join(f"{a:g}" for a in result.angles)),
                    quantity("governing_angle", result.governing_angle, fmt="g", tag=tag),
                    quantity("governing_measure", result.governing_measure, tag=tag),
                    quantity("tangential_stability_limit", result.tangential_stability_limit),
                    quantity("dt_normal_only", result.dt_normal_only, tag=tag),
                    (
                        f"Δt / normal-only step{tag}",
                        "",
                        number_text(None if result.dt is None else result.dt / result.dt_normal_only),
                        "",
                    ),
                ],
            ),
        )
    notes = [solve_summary(result)] if result.found else []
    if not result.tangential_judged:
        notes.append(NOT_JUDGED)
    return View(
        f"solve {paper.model}: the largest step within {result.error:g} % for {result.integrator}",
        sections,
        data,
        notes,
    )


def solve_summary(result) -> str:
    """One line that puts the solved step beside the Rayleigh rules and the stability limit."""
    return (
        f"Δt = {step_text(result.dt)} {US} is {result.steps_per_contact:.3g} steps per contact, "
        f"{result.rayleigh_fraction:.3g} × the Rayleigh time T_R = {step_text(result.rayleigh_time)} {US} "
        "(EDEM and LIGGGHTS users run 0.1–0.4 × T_R) and "
        f"{result.stability_fraction:.3g} × the stability limit {step_text(result.stability_limit)} {US}; "
        + (
            f"it judges the restitution and the tangential impulse (μ = {result.friction:g}) [{result.integrator}]."
            if result.tangential_judged
            else f"it judges the restitution only [{result.integrator}]."
        )
    )
