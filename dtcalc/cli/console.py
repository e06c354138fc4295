"""What the command line writes: results to stdout, warnings to stderr, progress bars.

The rule of ``--quiet``/``-q`` (or the environment variable ``DTCALC_QUIET=1``): it silences notes
(:func:`warn`: inputs outside what the paper studied, a plain number that looks like a forgotten unit,
a fit that is not a straight line), never what a script must not miss (:func:`alert`: the step handed
out is above 0.4 × the Rayleigh time, a verdict that did not converge or is numerical noise, no step to
recommend). Errors are never silenced either.
"""

from __future__ import annotations

import os
import sys

import click

PROG = "dtcalc"
_quiet = False
_deferred: list[str] = []  # warnings about options, printed once the command has succeeded
_lj = False  # --units lj: the numbers are a deck's own lj units, SI's plausible ranges do not apply


def _set_quiet(ctx, param, value):
    global _quiet
    if value:
        _quiet = True


quiet_option = click.option(
    "--quiet",
    "-q",
    is_flag=True,
    expose_value=False,
    is_eager=True,  # before the other options, so that it silences their warnings too
    callback=_set_quiet,
    help="Silence notes (also: environment variable DTCALC_QUIET=1); a warning a script must not miss (the "
    "step printed above 0.4 × the Rayleigh time, an unconverged verdict, no step to recommend) is never silenced.",
)


def _set_units(ctx, param, value):
    global _lj
    _lj = value == "lj"
    return value


units_option = click.option(
    "--units",
    type=click.Choice(["si", "lj"]),
    default="si",
    show_default=True,
    is_eager=True,  # before the quantities, so that their plausibility notes know the units
    callback=_set_units,
    help="The units of the numbers: si, or lj (a deck's own dimensionless units, as check's verify commands of an "
    "lj deck carry: the same collision in any consistent units; no SI plausibility notes, the table's SI unit "
    "names do not apply).",
)


def lj_units() -> bool:
    return _lj


def quiet() -> bool:
    return _quiet or os.environ.get("DTCALC_QUIET", "") not in ("", "0")


def reset() -> None:
    """Forget ``--quiet`` and deferred warnings (each in-process call of :func:`dtcalc.cli.main` starts afresh)."""
    global _quiet, _lj
    _quiet = False
    _lj = False
    _deferred.clear()


def defer_warning(message: str) -> None:
    """A warning about an option, kept until the command has run: an input the command then
    refuses gets one line on stderr, its error, not a warning too."""
    _deferred.append(message)


def flush_deferred() -> None:
    for message in _deferred:
        warn(message)
    _deferred.clear()


def command_path() -> str:
    ctx = click.get_current_context(silent=True)
    return ctx.command_path if ctx is not None else PROG


def warn(message: str) -> None:
    """A note: one line on stderr naming the command, unless quiet."""
    if not quiet():
        alert(message)


def alert(message: str) -> None:
    """A warning a script must not miss: one line on stderr naming the command, quiet or not."""
    click.echo(f"{command_path()}: warning: {message}", err=True)


def warn_all(messages) -> None:
    for message in messages:
        if message:
            warn(message)


def emit(text: str) -> None:
    """Results, to stdout as they are."""
    click.echo(text, nl=False)


class Progress:
    """A rich progress bar on stderr for the core's ``progress(fraction, lane_steps)`` callback:
    shown only when stderr is a terminal and the run is estimated to take over a second."""

    def __init__(self, description: str):
        self.description = description
        self._bar = None
        self._task = None
        self._decided = False

    def __call__(self, fraction: float, lane_steps: float) -> None:
        from ..studies.settings import LANE_STEPS_PER_SECOND

        if not self._decided:
            self._decided = True
            if sys.stderr.isatty() and lane_steps / LANE_STEPS_PER_SECOND > 1.0:
                from rich.console import Console
                from rich.progress import Progress as Bar

                self._bar = Bar(console=Console(stderr=True), transient=True)
                self._bar.start()
                self._task = self._bar.add_task(self.description, total=1.0)
        if self._bar is not None:
            self._bar.update(self._task, completed=fraction)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._bar is not None:
            self._bar.stop()
        return False
