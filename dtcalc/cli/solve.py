"""``dtcalc solve``: the largest step whose simulated error stays within the target."""

from __future__ import annotations

import click

from ..errors import ExitStatus
from ..output import render
from ..relations import out_of_study_warnings
from ..studies import SOLVE_C_MAX, SOLVE_C_MIN, SOLVE_INTEGRATOR, SOLVE_PHASES, Solution
from ..studies import solve as run_solve
from . import Command
from .console import Progress, alert, emit, quiet_option, warn, warn_all
from .params import (
    LAW_MODEL,
    Quantity,
    body_options,
    error_option,
    format_option,
    law_options,
    oblique_options,
    obliquity_from,
    onset_phases_option,
    pair_from,
    parse_angles,
    parts_from,
    rayleigh_limit_option,
    rayleigh_limit_value,
    simulation_options,
)
from .steps import step_option, warn_rayleigh


@click.command(cls=Command)
@click.argument("model", type=LAW_MODEL)
@body_options
@error_option()
@simulation_options(SOLVE_INTEGRATOR)
@law_options
@onset_phases_option(
    SOLVE_PHASES, "Onset phases φ = k/N whose worst error must stay within the target (1: touching start only)."
)
@click.option(
    "--c-min", type=Quantity("c_min"), default=SOLVE_C_MIN, show_default=True, help="Smallest C_ΔT of the scan."
)
@click.option(
    "--c-max", type=Quantity("c_max"), default=SOLVE_C_MAX, show_default=True, help="Largest C_ΔT of the scan."
)
@oblique_options(angles=True)
@rayleigh_limit_option("0.4")
@format_option(Solution)
@step_option
@quiet_option
def solve(model, fmt, step, restitution, angles, rayleigh_limit, **opts):
    """The largest step whose simulated error stays within --error, for your integrator.

    α(C_ΔT) is rugged (one step more or less in contact changes it abruptly), so C_ΔT is scanned
    upward on a geometric grid 0.5 % apart from --c-min to the first point that exceeds the target,
    and the answer is the grid point before it: the answer and every step of the grid below it
    meet the target (no bisection, which would answer a step above steps never simulated). The
    error is the worst over --onset-phases contact onsets. Prints the step (the accuracy step)
    and, beside it, the recommended step min(Δt, F × the Rayleigh time, the stability limit) with
    F = --rayleigh-limit (default 0.4): --format value, lammps and liggghts print the recommended step
    (--step accuracy: the accuracy step). Exit 1 when even --c-min exceeds the target.

    With --friction μ the step must keep the rebound error ε of the velocity after the collision within
    --error too (--tangential-criterion coulomb: α_t, the tangential impulse's error on the Coulomb scale
    μ·|J_n|): the worst of max(α, ε) over the onset phases and the impact angles (--angles, default
    0,5,…,85) is judged; the governing angle and measure, the normal-only step and the tangential
    spring's stability limit are reported beside it. A locating pass on a 10 % grid finds
    the region; the 0.5 % grid is scanned from a factor 2 below it, and the table says from where
    every grid step is within the target.
    """
    pair = pair_from(opts)
    obliquity = obliquity_from(opts, angle=0.0)
    parts = parts_from(opts)
    with Progress("scanning C_ΔT") as bar:
        result = run_solve(
            model, pair, restitution=restitution, obliquity=obliquity, angles=parse_angles(angles), progress=bar,
            rayleigh_limit=rayleigh_limit_value(rayleigh_limit), parts=parts, **opts,
        )  # fmt: skip
    if result.paper.dt is not None:
        warn_all(out_of_study_warnings(result.paper, step_checks=False))
    tag = f"[{result.integrator}]"
    if not result.found:
        alert(
            f"even the smallest step of the scan (C_dt = {result.c_min:g}, {result.dt_exceeds:.6g} s) gives "
            f"α = {result.alpha_at_dt_exceeds:.4g} % {tag} > {result.error:g} %; lower --c-min"
        )
    elif result.dt_exceeds is None:
        warn(
            f"no step up to C_dt = {result.c_max:g} exceeded {result.error:g} % {tag}; the step shown is the end of "
            "the scan (raise --c-max to look further)"
        )
    if result.found:
        warn_rayleigh(
            result, fmt, step,
            f"the accuracy step {result.dt:.6g} s is {result.rayleigh_fraction:.3g} × the Rayleigh time, above 0.4: "
            f"in a packed bed (many contacts at once) run the recommended step, {result.dt_recommended:.6g} s "
            f"({result.limit})",
        )  # fmt: skip
    if not result.references_converged:
        alert(
            "the converged collision was not found at every angle: the judged error is undefined there and was "
            "not judged (unconverged_angles)"
        )
    emit(render(result, fmt, step))
    return ExitStatus.SUCCESS if result.found else ExitStatus.CHECK_FAILED
