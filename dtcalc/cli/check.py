"""``dtcalc check DECK|-``: judge the time step of a LIGGGHTS or LAMMPS input deck."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from ..check import check_deck
from ..decks import read_deck
from ..errors import BadInputFile, ExitStatus
from ..views import render
from . import Command
from .console import emit, quiet_option, warn, warn_all
from .params import Quantity, error_option, format_option


@click.command(cls=Command)
@click.argument("deck", type=click.Path(allow_dash=True, dir_okay=False), metavar="DECK|-")
@click.option(
    "--velocity",
    "-v",
    type=Quantity("velocity"),
    default=None,
    help="Impact speed (m/s; an lj deck's own units for it); default: the deck's particle and wall speeds and "
    "a free fall over its domain height.",
)
@error_option()
@click.option(
    "--friction-from-deck/--no-friction",
    "friction",
    default=False,
    show_default=True,
    help="Judge the tangential error α_t too, with the deck's friction, over impact angles 5–85° "
    "(slower: the whole contact is simulated for every pair).",
)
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
@format_option("DeckCheck")
@quiet_option
def check(deck, velocity, error, friction, exit_zero, variables, strict, fmt):
    """Judge the time step of a LIGGGHTS or LAMMPS input deck, for every pair of particle classes and walls.

    Reads the deck (and its includes): units, variables, the step, materials per type and type pair,
    particle templates, distributions and pours, the pair style and the walls. For every pair: the
    Rayleigh time and the deck's step as its fraction, the contact time of the deck's law and the steps
    per contact, α simulated at the deck's step with velocity Verlet (the worst of 16 contact onsets),
    LIGGGHTS check/timestep/gran's own fractions, and solve's step for --error; then the pair that
    governs and the step to use. Physics that cannot be judged (non-spherical particles, sizes that
    change, laws not yet judged) is refused with its file and line; a command dtcalc does not know is
    warned about (--strict: refused). lj decks are judged in their own units. Exit 0 when every pair
    is within --error, 1 when not (0 with --exit-zero, unless no pair has a step within --error at
    all). --format lammps prints the timestep line to use, --format value the recommended step in
    seconds alone.
    """
    if deck == "-":
        data = sys.stdin.buffer.read()
        path = None
    else:
        try:
            data = Path(deck).read_bytes()
        except OSError as exc:
            raise click.BadParameter(f"cannot read {deck}: {exc.strerror or exc}", param_hint="DECK") from None
        path = deck
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise BadInputFile(path or "<stdin>", 1, "the file is not UTF-8 text: not an input deck") from None
    parsed = read_deck(text, path, variables=dict(variables), strict=strict)
    result = check_deck(parsed, velocity=velocity, error=error, friction=friction)
    warn_all(parsed.notes)
    warn_all(parsed.warnings)
    warn_all(result.warnings)
    emit(render(result, fmt))
    if result.recommended_dt is None:  # nothing to write into a deck: a script must not go on (--exit-zero too)
        warn(f"no pair has a step within {result.error:g} %: no timestep to recommend")
        return ExitStatus.CHECK_FAILED
    return ExitStatus.SUCCESS if result.passed or exit_zero else ExitStatus.CHECK_FAILED
