"""``dtcalc linear`` and ``dtcalc hertz``: the paper's steps (eqs 22 and 23)."""

from __future__ import annotations

import click

from ..output import render
from ..relations import LINEAR_DEFAULT_VELOCITY, StepResult, hertz_step, linear_step, out_of_study_warnings
from . import Command
from .console import emit, quiet_option, warn_all
from .params import Quantity, body_options, error_option, format_option, pair_from, stiffness_option, velocity_option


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
@format_option(StepResult)
@quiet_option
def linear(fmt, velocity, error, stiffness, restitution, **opts):
    """The linear spring–dashpot step of eq 22 for an accepted error.

    Δt = πR√(ρ/G)·(0.3776 + α) / ((0.1631ν + 0.8766)·841.25): the Rayleigh time of eq 12
    times C_ΔT = (0.3776 + α)/841.25. For unequal bodies the smaller Rayleigh time governs.
    With --stiffness the contact time is that spring's damped half period instead.
    """
    result = linear_step(pair_from(opts), error, restitution, stiffness=stiffness)
    warn_all(out_of_study_warnings(result))
    emit(render(result, fmt))


@click.command(cls=Command)
@body_options
@error_option()
@velocity_option(required=True)
@format_option(StepResult)
@quiet_option
def hertz(fmt, velocity, error, restitution, **opts):
    """The Hertz–Mindlin step of eq 23 for an accepted error.

    Δt = B·(0.3854 + α)/142.049 with B = (25γm²/(64·V_rel))^(1/5) (eqs 17–18, the fifth root);
    for unequal bodies and walls B = ((225/512)·m*²/(R*·E*²·v))^(1/5). The contact time shown is
    the paper's eq 17, ΔT = 2.9432·B, which is 2^(-1/5) of the textbook Hertz time.
    """
    result = hertz_step(pair_from(opts), velocity, error, restitution)
    warn_all(out_of_study_warnings(result))
    emit(render(result, fmt))
