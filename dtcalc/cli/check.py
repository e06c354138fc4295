"""``dtcalc check DECK|-``: judge the time step of a LIGGGHTS or LAMMPS input deck."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from ..check import DECK_FRACTION, DeckCheck, check_deck
from ..decks import deck_text, read_deck
from ..errors import ExitStatus
from ..limits import RAYLEIGH_WARNING
from ..output import render
from . import Command
from .console import Progress, alert, emit, quiet_option, warn_all
from .params import (
    InputPath,
    Quantity,
    cannot_read,
    error_option,
    format_option,
    max_steps_option,
    parse_angles,
    rayleigh_limit_option,
    rayleigh_limit_value,
    tangential_criterion_option,
)


@click.command(cls=Command)
@click.argument("deck", type=InputPath(), metavar="DECK|-")
@click.option(
    "--velocity",
    "-v",
    type=Quantity("velocity"),
    default=None,
    help="Impact speed (m/s; an lj deck's in σ/τ); default: the deck's particle and wall speeds and "
    "a free fall over its domain height.",
)
@error_option()
@click.option(
    "--friction/--no-friction",
    "friction",
    default=True,
    show_default=True,
    help="Judge the tangential response with the deck's friction (the rebound error ε; --tangential-criterion), "
    "over impact angles 5–85° (--angles), wherever the deck gives a friction coefficient (--no-friction: the "
    "normal half alone).",
)
@tangential_criterion_option()
@click.option(
    "--angles",
    default=None,
    metavar="LIST",
    help="Impact angles (degrees from the normal) at which friction is judged, comma-separated; default 5,10,…,85.",
)
@click.option(
    "--pair",
    default=None,
    metavar="A-B",
    help="Also list this pair's verdict angle by angle (its label as the table prints it, e.g. 1-2 or 1-wall): "
    "head-on α, then ε, α_t and α at each impact angle, at the deck's step and at the recommended one.",
)
@click.option(
    "--friction-from-deck",
    is_flag=True,
    hidden=True,
    expose_value=False,
    help="Accepted for old scripts and ignored: friction is judged by default.",
)
@click.option(
    "--share-sizes",
    is_flag=True,
    help="Pairs of one law and material pair share one tangential collision whatever their sizes and masses: "
    "on a deck of many sizes much faster, α_t within about 0.4 points of each pair's own (default: pairs share "
    "only the same collision to a scale).",
)
@rayleigh_limit_option("the deck's own check/timestep/gran fraction, else 0.4")
@max_steps_option()
@click.option(
    "--exit-zero",
    is_flag=True,
    help="Exit 0 whenever the deck was judged, within --error or not (bad input still exits 2): "
    "for `set -e` scripts that write the new timestep line.",
)
@click.option(
    "--var",
    "variables",
    type=(str, str),
    multiple=True,
    metavar="NAME VALUE",
    help="Define a variable of the deck, as lmp -var / liggghts -var (kept over the deck's own; repeatable).",
)
@click.option(
    "--strict",
    is_flag=True,
    default=False,
    help="Refuse a command or fix dtcalc does not know, instead of warning about it.",
)
@format_option(DeckCheck)
@quiet_option
def check(
    deck, velocity, error, friction, tangential_criterion, angles, pair, share_sizes, rayleigh_limit, max_steps,
    exit_zero, variables, strict, fmt,
):  # fmt: skip
    """Judge the time step of a LIGGGHTS or LAMMPS input deck, for every pair of particle classes and walls.

    Reads the deck (and its includes): units, variables, the step, materials per type and type pair,
    particle templates, distributions and pours, the pair style and the walls. For every pair: the
    Rayleigh time and the deck's step as its fraction, the contact time of the deck's law and the steps
    per contact, α simulated at the deck's step with velocity Verlet (the worst of 16 contact onsets),
    with the deck's friction the rebound error ε of the velocity after the collision over impact angles
    5–85° (α_t with --tangential-criterion coulomb; pairs that are the same collision to a scale share one
    simulation; --share-sizes: one per law and material pair), LIGGGHTS
    check/timestep/gran's own fractions, and solve's accuracy step for --error (friction-aware); then the
    pair that governs and the recommended step: the smallest accuracy step, capped at F × the Rayleigh
    time (--rayleigh-limit), the pairs' stability limits (normal and tangential spring) and the neighbour
    skin test, and checked again —
    every pair passes at it.
    Physics that cannot be judged (non-spherical particles, sizes that change) is refused with its
    file and line; a command dtcalc does not know is warned about (--strict: refused). lj decks are
    judged in their own units: every time and step in τ, lengths in σ, speeds in σ/τ. A cohesive
    pair whose collision sticks at grazing angles is judged by the outcome there (the step under test
    must stick too). Exit 0 when every pair is within --error, 1 when not (0 with --exit-zero, unless
    no pair has a step within --error at all), 3 when a pair's verdict is undefined (no converged
    collision at more than a quarter of its angles). --format lammps prints the timestep line to use,
    --format liggghts that line and a fix check/timestep/gran line at the recommended step's own
    fractions, --format value the recommended step alone (in s; an lj deck's in τ).
    """
    if deck == "-":
        data = sys.stdin.buffer.read()
        path = None
    else:
        try:
            data = Path(deck).read_bytes()
        except OSError as exc:
            raise click.BadParameter(cannot_read(deck, exc), param_hint="'DECK|-'") from None
        path = deck
    text = deck_text(data, path or "<stdin>")  # a non-UTF-8 byte in a comment is a comment, elsewhere refused
    parsed = read_deck(text, path, variables=dict(variables), strict=strict)
    with Progress("judging the pairs") as bar:
        result = check_deck(
            parsed, velocity=velocity, error=error, friction=friction, progress=bar, share_sizes=share_sizes,
            tangential_criterion=tangential_criterion, pair=pair, max_steps=max_steps,
            **({} if angles is None else {"angles": tuple(parse_angles(angles))}),
            rayleigh_limit=DECK_FRACTION if rayleigh_limit is None else rayleigh_limit_value(rayleigh_limit),
        )  # fmt: skip
    warn_all(parsed.notes)
    warn_all(parsed.warnings)
    warn_all(result.warnings)
    if result.packed_bed_fraction is not None:
        alert(
            f"the recommended step {result.recommended_dt:.6g} s is {result.packed_bed_fraction:.3g} × the "
            f"smallest Rayleigh time, above {RAYLEIGH_WARNING:g}: in a packed bed (many contacts at once) it may not "
            "be safe"
        )
    if result.recheck["passed"] is False:
        alert(f"no step found at which every pair is within {error:g} %: the recommended step is the lowest tried")
    unconverged = [row.label for row in result.rows if row.unconverged_angles]
    if unconverged:
        alert(
            f"the converged collision was not found at some impact angles of {', '.join(unconverged)}: the judged "
            "error is undefined there and was not judged"
        )
    emit(render(result, fmt))
    if result.undefined:  # an angle left out is not a pass: no verdict (exit 3, --exit-zero too)
        alert(
            f"the verdict of {', '.join(result.undefined)} is undefined: the converged collision was not found at "
            "more than a quarter of its impact angles"
        )
        return ExitStatus.SIMULATION_FAILED
    if result.recommended_dt is None:  # nothing to write into a deck: a script must not go on (--exit-zero too)
        alert(
            f"no timestep to recommend: {'; '.join(result.unsolved)} stay above {result.error:g} % at every step "
            f"scanned, down to 1e-4 of the contact time (solve found none), so no step keeps every pair within it"
        )
        return ExitStatus.CHECK_FAILED
    return ExitStatus.SUCCESS if result.passed or exit_zero else ExitStatus.CHECK_FAILED
