"""``dtcalc batch``: steps for a CSV of particle classes, and the one that governs."""

from __future__ import annotations

import sys

import click

from ..errors import BadInputFile
from ..files import write_atomically
from ..relations import MODELS
from ..studies.batch import WALLS, compute, read_classes
from . import Command
from .console import Progress, command_path, emit, quiet_option, warn_all
from .params import MODEL, InputPath, OutputPath, cannot_read, error_option, integrator_option

# verify's default, the paper's scheme (dtcalc.studies.VERIFY_INTEGRATOR; batch does not import the simulation settings)
BATCH_INTEGRATOR = "euler"


@click.command(cls=Command)
@click.argument("file", type=InputPath(), metavar="FILE|-")
@click.option(
    "--output",
    "-o",
    type=OutputPath(),
    default=None,
    help="Write the CSV here (whole or not at all); default: stdout.",
)
@click.option(
    "--model",
    "-m",
    type=MODEL,
    default=None,
    help="Contact model for every row (overrides a model column; default per row: hertz).",
)
@error_option()
@click.option(
    "--wall",
    type=click.Choice(WALLS),
    default=None,
    help="Also each class against a flat wall, rigid or of the class's own material: adds "
    "contact_time_wall,dt_wall, and the governing row is the smallest step of either.",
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
    help="Add alpha_sim: the simulated error of each row at its step (one batch of collisions).",
)
@integrator_option(BATCH_INTEGRATOR, "Integrator for --verify.")
@quiet_option
def batch(file, output, model, error, wall, fixed_b, verify_rows, integrator):
    """Steps for a CSV of particle classes, and the one that governs.

    Columns: radius,velocity (required); density,youngs,poisson,restitution,model (optional; Table 1
    defaults, model hertz), in any case; blank lines and a UTF-8 byte-order mark are skipped. Values
    may have unit suffixes. The output has every input column (in SI) plus contact_time,dt,c_dt; a
    summary on stderr names the governing row (the smallest Δt). A malformed row or an unknown
    column fails the whole run with its file and line number, and nothing is written.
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
    with Progress("simulating the classes") as bar:
        result = compute(
            classes, error=error, verify=verify_rows, integrator=integrator, wall=wall, fixed_b=fixed_b, progress=bar
        )
    warn_all(result.warnings())
    try:
        if output is None:
            buffer = getattr(sys.stdout, "buffer", None)
            if buffer is None:  # a text-only stdout (captured in Python)
                emit(result.csv_text())
            else:
                sys.stdout.flush()
                result.write_csv(buffer)
                buffer.flush()
        else:
            write_atomically(output, writer=result.write_csv, binary=True)
    except BrokenPipeError:  # `| head`: the reader has what it wanted; the summary still goes to stderr
        from . import _silence_stdout

        _silence_stdout()
    g = result.governing
    n = len(classes)
    against = " against the wall" if result.governed_by_wall else ""
    model_name = MODELS[classes.models[g]]
    click.echo(  # the summary is a result, not a warning: --quiet keeps it
        f"{command_path()}: {n:,} {'class' if n == 1 else 'classes'}; "
        f"the smallest step is dt = {result.governing_dt!r} s "
        f"({result.governing_dt * 1e6:.6g} µs, {model_name}{against}) at line {result.governing_line}: "
        f"{classes.row_as_written(g)}",
        err=True,
    )
