"""``dtcalc verify`` and ``dtcalc solve``: the collision simulated at a step, and the step solved."""

from __future__ import annotations

import click

from ..errors import ExitStatus
from ..limits import LIMITS
from ..output import render
from ..relations import few_steps_warning, out_of_study_warnings
from ..studies import (
    DEFAULT_RAYLEIGH_LIMIT,
    DEFAULT_TOLERANCE,
    RAYLEIGH_WARNING,
    SOLVE_C_MAX,
    SOLVE_C_MIN,
    SOLVE_INTEGRATOR,
    SOLVE_PHASES,
    VERIFY_INTEGRATOR,
    Solution,
    Verification,
)
from ..studies import solve as run_solve
from ..studies import verify as run_verify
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
    rayleigh_limit_option,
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
@format_option(Verification)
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
    if not result.reference_converged:
        warn(
            "the converged collision was not found (the tangential reference changes by "
            f"{100 * result.oblique.reference.agreement:.3g} % of μ·|J_n| between its last halvings): α_t is undefined"
        )
    emit(render(result, fmt))
    if not result.reference_converged:
        return ExitStatus.SIMULATION_FAILED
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
@rayleigh_limit_option("0.4")
@format_option(Solution)
@quiet_option
def solve(model, fmt, restitution, angles, rayleigh_limit, **opts):
    """The largest step whose simulated error stays within --error, for your integrator.

    α(C_ΔT) is rugged (one step more or less in contact changes it abruptly), so C_ΔT is scanned
    upward on a geometric grid 0.5 % apart from --c-min to the first point that exceeds the target,
    and the answer is the grid point before it: the answer and every step of the grid below it
    meet the target (no bisection, which would answer a step above steps never simulated). The
    error is the worst over --onset-phases contact onsets. Prints the step (the accuracy step)
    and, beside it, the recommended step min(Δt, F × the Rayleigh time, the stability limit) with
    F = --rayleigh-limit (default 0.4). Exit 1 when even --c-min exceeds the target.

    With --friction μ the step must keep the tangential error α_t (the error of the tangential
    impulse on the Coulomb scale μ·|J_n|) within --error too: the worst of max(α, α_t) over the
    onset phases and the impact angles (--angles, default 0,5,…,85) is judged; the governing
    angle and the normal-only step are reported beside it. A locating pass on a 10 % grid finds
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
        warn(
            f"even the smallest step of the scan (C_dt = {result.c_min:g}, {result.dt_exceeds:.6g} s) gives "
            f"α = {result.alpha_at_dt_exceeds:.4g} % {tag} > {result.error:g} %; lower --c-min"
        )
    elif result.dt_exceeds is None:
        warn(
            f"no step up to C_dt = {result.c_max:g} exceeded {result.error:g} % {tag}; the step shown is the end of "
            "the scan (raise --c-max to look further)"
        )
    if result.found and result.rayleigh_time and result.dt > RAYLEIGH_WARNING * result.rayleigh_time:
        advice = (
            f"run the recommended step, {result.dt_recommended:.6g} s ({result.limit})"
            if result.rayleigh_limit is not None
            else "--rayleigh-limit none leaves it uncapped"
        )
        warn(
            f"the accuracy step {result.dt:.6g} s is {result.rayleigh_fraction:.3g} × the Rayleigh time, above 0.4: "
            f"in a packed bed (many contacts at once) {advice}"
        )
    if not result.references_converged:
        warn("the converged collision was not found at every angle: α_t there is against an unconverged reference")
    emit(render(result, fmt))
    return ExitStatus.SUCCESS if result.found else ExitStatus.CHECK_FAILED


def rayleigh_limit_value(option, deck_fraction=None):
    """The F of ``--rayleigh-limit``: None for 'none', the deck's own fraction or 0.4 by default."""
    if option == "none":
        return None
    if option is None:
        return DEFAULT_RAYLEIGH_LIMIT if deck_fraction is None else deck_fraction
    return option
