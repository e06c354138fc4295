"""``dtcalc verify``: the collision simulated at a step (``dtcalc solve``, the step solved, is cli/solve.py:
verify imports neither it nor its study)."""

from __future__ import annotations

import click

from ..errors import ExitStatus
from ..limits import LIMITS
from ..output import render
from ..relations import few_steps_warning, out_of_study_warnings
from ..studies import DEFAULT_TOLERANCE, VERIFY_INTEGRATOR, Verification
from ..studies import verify as run_verify
from . import Command
from .console import Progress, alert, emit, quiet_option, units_option, warn_all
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
@format_option(Verification)
@units_option
@quiet_option
def verify(model, fmt, restitution, units, **opts):
    """Simulate the collision and check the error of a step.

    Without --dt the step of eq 22/23 for --error is checked against its predicted error; with
    --dt that step is checked against --error. Prints ζ_sim, α_sim, the target, the steps in
    contact and the simulated contact duration for the chosen integrator, and α_sim of all three
    integrators at that step. A step above the stability limit of the contact is reported as
    unstable, not as a restitution. Exit 0 when α_sim ≤ --error for the chosen integrator, 1 when
    not. `--format value` prints α_sim (%) alone (inf when unstable).

    With --friction μ and an oblique impact (--angle θ, or a spin) the whole Hertz–Mindlin contact is
    simulated — friction, rotation, spin — and the rebound error ε of the velocity the bodies leave with
    is judged against the same collision converged in the step; the verdict and --format value use
    max(α, ε) (--tangential-criterion coulomb: max(α, α_t), α_t the tangential impulse's error on the
    Coulomb scale μ·|J_n|, also reported).
    """
    pair = pair_from(opts)
    obliquity = obliquity_from(opts)
    parts = parts_from(opts)
    with Progress("simulating") as bar:
        result = run_verify(
            model, pair, restitution=restitution, obliquity=obliquity, progress=bar, parts=parts, **opts
        )
    if result.paper.dt is not None:
        warn_all(out_of_study_warnings(result.paper, step_checks=not result.dt_given, impact=result.impact,
                                       si=units == "si"))
    if result.dt_given:
        warn_all([few_steps_warning(result.c_dt)])
    if not result.stable:
        time = "τ" if units == "lj" else "s"
        alert(
            f"Δt = {result.dt:.6g} {time} is above the stability limit of this contact ({result.stability_limit:.6g} "
            f"{time}): "
            "the simulated collision is numerical noise, not a restitution"
        )
    if not result.reference_converged:
        rebound = result.oblique.criterion == "rebound"
        reference = result.oblique.reference
        alert(
            "the converged collision was not found (the reference changes by "
            + (f"{100 * reference.rebound_agreement:.3g} % of |v′|" if rebound
               else f"{100 * reference.agreement:.3g} % of μ·|J_n|")
            + f" between its last halvings or onsets): {'ε' if rebound else 'α_t'} is undefined"
        )  # fmt: skip
    emit(render(result, fmt))
    if units == "lj" and fmt == "table":
        emit("lj units: every number above is in the deck's own units (lengths σ, times τ, speeds σ/τ); the SI unit "
             "names of the table do not apply.\n")
    if not result.reference_converged:
        return ExitStatus.SIMULATION_FAILED
    return ExitStatus.SUCCESS if result.passed else ExitStatus.CHECK_FAILED
