"""``dtcalc batch``: steps for a CSV of particle classes, and the one that governs.

stdout carries the result alone (CSV, JSON or a table); everything for stderr — the notes, the warnings
and the summary — is written after stdout is complete and flushed, so that the two never interleave, not
even where both go to one pipe (``2>&1``).
"""

from __future__ import annotations

import sys

import click

from ..errors import BadInputFile, ExitStatus
from ..files import write_atomically
from ..output.batch import BATCH_FORMATS, batch_notes, render_batch, summary
from ..studies.batch import WALLS, compute, read_classes
from ..studies.settings import SOLVE_INTEGRATOR, SOLVE_PHASES
from . import Command
from .console import Progress, alert, command_path, emit, quiet_option, warn_all
from .params import (
    MODEL,
    InputPath,
    OutputPath,
    cannot_read,
    contact_end_option,
    error_option,
    integrator_option,
    max_steps_option,
    onset_phases_option,
    rayleigh_limit_option,
    rayleigh_limit_value,
)

BATCH_INTEGRATOR = SOLVE_INTEGRATOR  # the step is solved for the codes people run, as solve's


@click.command(cls=Command)
@click.argument("file", type=InputPath(), metavar="FILE|-")
@click.option(
    "--output",
    "-o",
    type=OutputPath(),
    default=None,
    help="Write the output here (whole or not at all); default: stdout.",
)
@click.option(
    "--format",
    "-f",
    "fmt",
    type=click.Choice(BATCH_FORMATS),
    default="csv",
    show_default=True,
    help="csv: every input column plus the steps; json: one object per class; table: for reading.",
)
@click.option(
    "--model",
    "-m",
    type=MODEL,
    default=None,
    help="Contact model for every row (overrides a model column; default per row: hertz).",
)
@error_option()
@integrator_option(
    BATCH_INTEGRATOR,
    "The integrator your code runs, whose accuracy step dt is solved: euler (the paper's scheme), "
    "symplectic-euler, or verlet (velocity Verlet, as LAMMPS/LIGGGHTS fix nve/sphere).",
)
@onset_phases_option(
    SOLVE_PHASES, "Onset phases φ = k/N whose worst error must stay within the target (1: touching start only)."
)
@contact_end_option()
@max_steps_option()
@rayleigh_limit_option("0.4")
@click.option(
    "--wall",
    type=click.Choice(WALLS),
    default=None,
    help="Also each class against a flat wall, rigid or of the class's own material: adds "
    "contact_time_wall,dt_wall,dt_paper_wall,dt_recommended_wall,limit_wall, and the governing row is the "
    "smallest recommended step of either.",
)
@click.option(
    "--fixed-b",
    is_flag=True,
    help="Each class against a fixed ball of its own size and material (m* = m) instead of a free one.",
)
@click.option(
    "--verify",
    "verify_rows",
    is_flag=True,
    help="Add alpha_verified: each row's own collision simulated at its step dt, worst over the onset phases "
    "(a check of the shared solve; a lane per row and phase).",
)
@quiet_option
def batch(file, output, fmt, model, error, integrator, onset_phases, contact_end, max_steps, rayleigh_limit, wall,
          fixed_b, verify_rows):  # fmt: skip
    """Steps for a CSV of particle classes, and the one that governs.

    Columns: radius,velocity (required); density,youngs,poisson,restitution,model (optional; Table 1
    defaults, model hertz), in any case; blank lines and a UTF-8 byte-order mark are skipped. Values
    may have unit suffixes. Each class gets the paper's step dt_paper (eq 22/23, fitted to explicit
    Euler), its accuracy step dt for --integrator, solved as solve solves it (the classes of one model
    and restitution share one solve: C_ΔT does not depend on the rest), and the recommended step
    dt_recommended = min(dt, F × the Rayleigh time, the stability limit) with F = --rayleigh-limit, and
    limit, what governs it. The CSV has every input column (in SI) plus
    contact_time,dt,c_dt,dt_paper,alpha_sim,dt_recommended,limit (JSON: the Rayleigh time and more). After the
    output, stderr names the governing row (the smallest recommended step). A malformed row or an
    unknown column fails the whole run with its file and line number, and nothing is written. Exit 1
    when a class has no step.
    """
    source = "<stdin>" if file == "-" else file
    try:
        if file == "-":
            text = sys.stdin.read()
        else:
            with open(file, encoding="utf-8", newline="") as handle:
                text = handle.read()
    except UnicodeDecodeError:
        raise BadInputFile(source, 1, "the file is not UTF-8 text") from None
    except OSError as exc:
        raise click.BadParameter(cannot_read(file, exc), param_hint="'FILE|-'") from None
    classes = read_classes(text, model=model, source=source)
    with Progress("solving the classes") as bar:
        result = compute(
            classes, error=error, integrator=integrator, onset_phases=onset_phases, contact_end=contact_end,
            max_steps=max_steps, rayleigh_limit=rayleigh_limit_value(rayleigh_limit), verify=verify_rows,
            wall=wall, fixed_b=fixed_b, progress=bar,
        )  # fmt: skip
    _write(result, fmt, output)
    alerts, notes = batch_notes(result)
    warn_all(result.warnings())
    warn_all(notes)
    for message in alerts:
        alert(message)
    click.echo(f"{command_path()}: {summary(result)}", err=True)  # a result, not a warning: --quiet keeps it
    return ExitStatus.SUCCESS if result.found else ExitStatus.CHECK_FAILED


def _write(result, fmt: str, output) -> None:
    """The result to ``output`` (whole or not at all) or to stdout, flushed before anything goes to stderr."""
    try:
        if fmt == "csv":
            if output is not None:
                write_atomically(output, writer=result.write_csv, binary=True)
                return
            buffer = getattr(sys.stdout, "buffer", None)
            if buffer is None:  # a text-only stdout (captured in Python)
                emit(result.csv_text())
            else:
                sys.stdout.flush()
                result.write_csv(buffer)
                buffer.flush()
        else:
            text = render_batch(result, fmt)
            if output is not None:
                write_atomically(output, text)
                return
            emit(text)
        sys.stdout.flush()
    except BrokenPipeError:  # `| head`: the reader has what it wanted; the summary still goes to stderr
        from . import _silence_stdout

        _silence_stdout()
