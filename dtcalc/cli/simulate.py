"""``dtcalc verify`` and ``dtcalc solve``: the collision simulated at a step, and the step solved."""

from __future__ import annotations

import click

from ..errors import ExitStatus
from ..limits import LIMITS
from ..relations import few_steps_warning, out_of_study_warnings
from ..studies import DEFAULT_TOLERANCE, SOLVE_C_MAX, SOLVE_C_MIN, SOLVE_INTEGRATOR, SOLVE_PHASES, VERIFY_INTEGRATOR
from ..studies import solve as run_solve
from ..studies import verify as run_verify
from ..views import render
from . import Command
from .console import Progress, emit, quiet_option, warn, warn_all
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
    paper_setting_option,
    parse_angles,
    parts_from,
    simulation_options,
)


@click.command(cls=Command)
@click.argument("model", type=LAW_MODEL)
@body_options
@error_option()
@click.option(
    "--dt",
    type=Quantity("dt"),
    default=None,
    help="The step to check (s; e.g. 2.3us); default: the eq 22/23 step for --error.",
)
@simulation_options(VERIFY_INTEGRATOR)
@law_options
@click.option(
    "--onset-phase",
    type=Quantity("onset_phase"),
    default=None,
    help=f"Start the bodies a gap φ·v·Δt apart, φ {LIMITS['onset_phase'].describe()} (default 0: touching).",
)
@onset_phases_option(
    None, "Run φ = k/N, k = 0…N−1, at once; report the mean and the worst α (the verdict uses the worst)."
)
@click.option(
    "--tolerance",
    type=Quantity("tolerance"),
    default=DEFAULT_TOLERANCE,
    show_default=True,
    help="The prediction is confirmed when |α_sim − predicted| ≤ T (percentage points).",
)
@paper_setting_option
@oblique_options()
@format_option("Verification")
@quiet_option
def verify(model, fmt, restitution, **opts):
    """Simulate the collision and check the error of a step.

    Without --dt the step of eq 22/23 for --error is checked against its predicted error; with
    --dt that step is checked against --error. Prints ζ_sim, α_sim, the target, the steps in
    contact and the simulated contact duration for the chosen integrator, and α_sim of all three
    integrators at that step. A step above the stability limit of the contact is reported as
    unstable, not as a restitution. Exit 0 when α_sim ≤ --error for the chosen integrator, 1 when
    not. `--format value` prints α_sim (%) alone (inf when unstable).

    With --friction μ and an oblique impact (--angle θ, or a spin) the whole Hertz–Mindlin contact is
    simulated — friction, rotation, spin — and the tangential error α_t of the impulse (the spin each
    body leaves with) is judged against the same collision converged in the step; the verdict and
    --format value use max(α, α_t).
    """
    pair = pair_from(opts)
    obliquity = obliquity_from(opts)
    parts = parts_from(opts)
    with Progress("simulating") as bar:
        result = run_verify(
            model, pair, restitution=restitution, obliquity=obliquity, progress=bar, parts=parts, **opts
        )
    if result.paper.dt is not None:
        warn_all(out_of_study_warnings(result.paper, step_checks=not result.dt_given, impact=result.impact))
    if result.dt_given:
        warn_all([few_steps_warning(result.c_dt)])
    if not result.stable:
        warn(
            f"Δt = {result.dt:.6g} s is above the stability limit of this contact ({result.stability_limit:.6g} s): "
            "the simulated collision is numerical noise, not a restitution"
        )
    emit(render(result, fmt))
    return ExitStatus.SUCCESS if result.passed else ExitStatus.CHECK_FAILED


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
@format_option("Solution")
@quiet_option
def solve(model, fmt, restitution, angles, **opts):
    """The largest step whose simulated error stays within --error, for your integrator.

    α(C_ΔT) is rugged (one step more or less in contact changes it abruptly), so C_ΔT is scanned
    upward on a geometric grid 1 % apart from --c-min to the first point that exceeds the target,
    every point below staying within it, and that bracket is bisected to 0.1 % in Δt. The error is
    the worst over --onset-phases contact onsets. Prints the step beside the Rayleigh time and the
    stability limit of the contact. Exit 1 when even --c-min exceeds the target.

    With --friction μ the step must keep the tangential error α_t (the spin a collision gives)
    within --error too: the worst of max(α, α_t) over the onset phases and the impact angles
    (--angles, default 0,5,…,85) is judged; the governing angle and the normal-only step are
    reported beside it.
    """
    pair = pair_from(opts)
    obliquity = obliquity_from(opts, angle=0.0)
    parts = parts_from(opts)
    with Progress("scanning C_ΔT") as bar:
        result = run_solve(
            model, pair, restitution=restitution, obliquity=obliquity, angles=parse_angles(angles), progress=bar,
            parts=parts, **opts,
        )  # fmt: skip
    if result.paper.dt is not None:
        warn_all(out_of_study_warnings(result.paper, step_checks=False))
    tag = f"[{result.integrator}]"
    if not result.found:
        warn(
            f"even the smallest step of the scan (C_dt = {result.c_min:g}, {result.dt_exceeds:.6g} s) gives "
            f"α = {result.alpha_at_dt_exceeds:.4g} % {tag} > {result.error:g} %; lower --c-min"
        )
    elif result.dt_exceeds is None:
        warn(
            f"no step up to C_dt = {result.c_max:g} exceeded {result.error:g} % {tag}; the step shown is the end of "
            "the scan (raise --c-max to look further)"
        )
    emit(render(result, fmt))
    return ExitStatus.SUCCESS if result.found else ExitStatus.CHECK_FAILED
