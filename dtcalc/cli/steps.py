"""``dtcalc linear`` and ``dtcalc hertz``: the paper's steps (eqs 22 and 23).

Also what every command with a recommended step shares: ``--step`` (which step ``--format value`` and
``lammps`` print) and the warning when the step handed out is above 0.4 × the Rayleigh time.
"""

from __future__ import annotations

import click

from ..limits import RAYLEIGH_WARNING
from ..output import render
from ..output.registry import STEPS, step_of
from ..relations import (
    LINEAR_DEFAULT_VELOCITY,
    StepResult,
    check_overlap,
    hertz_step,
    linear_step,
    out_of_study_warnings,
)
from . import Command
from .console import alert, emit, quiet_option, warn, warn_all
from .params import (
    Quantity,
    body_options,
    error_option,
    format_option,
    pair_from,
    rayleigh_limit_option,
    rayleigh_limit_value,
    stiffness_option,
    velocity_option,
)

STEP_FORMATS = ("value", "lammps", "liggghts")  # the formats that print one step

step_option = click.option(
    "--step",
    type=click.Choice(STEPS),
    default="recommended",
    show_default=True,
    help="The step --format value, lammps and liggghts print: the recommended one, min(accuracy step, F × the "
    "Rayleigh time, the stability limit), or the accuracy step alone (the study's answer, as the table and JSON "
    "show it).",
)


def check_speed(model: str, pair, velocity) -> None:
    """Refuse a --velocity whose Hertzian impact (every normal model but the linear spring) overlaps past the
    limit of the table of limits (:func:`dtcalc.relations.check_overlap`): where the answer is Hertz' small-
    overlap theory (hertz, compare, fit). A simulation (verify, solve, oblique) runs the law as an engine does
    wherever it goes, as check hands it a deck's own soft laws and speeds (LAMMPS' pour.drum: 3 R*)."""
    if model != "linear" and velocity is not None:
        check_overlap(pair, velocity)


def handed_out(result, fmt: str, step: str):
    """The step a reader of ``fmt`` takes away: the one ``value`` and ``lammps`` print, else the recommended."""
    return step_of(result, step) if fmt in STEP_FORMATS else result.dt_recommended


def warn_rayleigh(result, fmt: str, step: str, advice: str | None = None) -> None:
    """The step handed out above 0.4 × T_R: a warning no --quiet silences. The accuracy step above it, the
    recommended step below: a note (``advice`` says what to run)."""
    rayleigh = result.rayleigh_time
    if result.dt is None or not rayleigh:
        return
    shown = handed_out(result, fmt, step)
    if shown is not None and shown > RAYLEIGH_WARNING * rayleigh:
        if step == "accuracy" and fmt in STEP_FORMATS:
            why = "the accuracy step, as --step accuracy asks"
        elif result.rayleigh_limit is None:
            why = "uncapped: --rayleigh-limit none"
        else:
            why = f"capped at {result.rayleigh_limit:g} × T_R by --rayleigh-limit"
        alert(
            f"the step printed, {shown:.6g} s ({why}), is {shown / rayleigh:.3g} × the Rayleigh time, above "
            f"{RAYLEIGH_WARNING:g}: in a packed bed (many contacts at once) it may not be stable"
        )
    elif advice is not None and result.dt > RAYLEIGH_WARNING * rayleigh:
        warn(advice)


@click.command(cls=Command)
@body_options
@error_option()
@click.option(
    "--velocity",
    "-v",
    type=Quantity("velocity"),
    default=LINEAR_DEFAULT_VELOCITY,
    show_default=True,
    help="Impact speed (m/s): accepted so that linear and hertz take the same options; the linear step "
    "does not depend on it.",
)
@stiffness_option
@rayleigh_limit_option("0.4")
@format_option(StepResult)
@step_option
@quiet_option
def linear(fmt, step, velocity, error, stiffness, restitution, rayleigh_limit, **opts):
    """The linear spring–dashpot step of eq 22 for an accepted error.

    Δt = πR√(ρ/G)·(0.3776 + α) / ((0.1631ν + 0.8766)·841.25): the Rayleigh time of eq 12
    times C_ΔT = (0.3776 + α)/841.25. For unequal bodies the smaller Rayleigh time governs.
    With --stiffness the contact time is that spring's damped half period instead.
    The table shows beside it the recommended step min(Δt, F × the Rayleigh time, the stability
    limit), which --format value, lammps and liggghts print (--step accuracy: eq 22's step).
    """
    result = linear_step(
        pair_from(opts), error, restitution, stiffness=stiffness, rayleigh_limit=rayleigh_limit_value(rayleigh_limit)
    )
    warn_all(out_of_study_warnings(result))
    warn_rayleigh(result, fmt, step)
    emit(render(result, fmt, step, speed=velocity))


@click.command(cls=Command)
@body_options
@error_option()
@velocity_option(required=True)
@rayleigh_limit_option("0.4")
@format_option(StepResult)
@step_option
@quiet_option
def hertz(fmt, step, velocity, error, restitution, rayleigh_limit, **opts):
    """The Hertz–Mindlin step of eq 23 for an accepted error.

    Δt = B·(0.3854 + α)/142.049 with B = (25γm²/(64·V_rel))^(1/5) (eqs 17–18, the fifth root);
    for unequal bodies and walls B = ((225/512)·m*²/(R*·E*²·v))^(1/5). The contact time shown is
    the paper's eq 17, ΔT = 2.9432·B, which is 2^(-1/5) of the textbook Hertz time.
    The table shows beside it the recommended step min(Δt, F × the Rayleigh time, the stability
    limit), which --format value, lammps and liggghts print (--step accuracy: eq 23's step).
    """
    pair = pair_from(opts)
    check_speed("hertz", pair, velocity)
    result = hertz_step(pair, velocity, error, restitution, rayleigh_limit=rayleigh_limit_value(rayleigh_limit))
    warn_all(out_of_study_warnings(result))
    warn_rayleigh(result, fmt, step)
    emit(render(result, fmt, step))
