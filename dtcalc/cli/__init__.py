"""The ``dtcalc`` command line: click only, it translates.

Options in, one call of the core, a view out. Each command family lives in its own
module and is imported only when that command runs (``dtcalc hertz`` never imports
numpy or rich). Errors are translated here, once: every :class:`~dtcalc.errors.DtcalcError`
and click usage error becomes one line on stderr naming the command, and the exit
status of :class:`~dtcalc.errors.ExitStatus`.
"""

from __future__ import annotations

import importlib
import os
import sys

import click

from .. import __version__
from ..errors import DtcalcError, ExitStatus, InvalidInput, OutOfNumericRange
from ..paper import AUTHORS_SHORT
from .console import PROG, flush_deferred, quiet_option
from .console import reset as reset_console

# command -> the module of dtcalc.cli that defines it, in the order --help lists them
COMMANDS = {
    "linear": "steps",
    "hertz": "steps",
    "verify": "simulate",
    "solve": "solve",
    "fit": "studies",
    "compare": "studies",
    "scale": "studies",
    "oblique": "studies",
    "figure": "studies",
    "batch": "batch",
    "check": "check",
}


def _show_help(ctx, param, value):
    if value and not ctx.resilient_parsing:
        click.echo(ctx.get_help(), color=ctx.color)
        ctx.exit()


def _short_options_first(parser, ctx) -> None:
    """Let ``parser`` match a short option (``-r``) as one at once.

    click tries every option as a long one first and catches the NoSuchOption that ``-r`` raises; that
    exception's "did you mean" imports difflib, on every command line written with short options. A
    word that is no long option and does not start with ``--`` is what click then matches as short
    options (click/parser.py, ``_process_opts``): this does that without the exception. A click whose
    parser lacks these parts parses as it always does."""
    process = getattr(parser, "_process_opts", None)
    match_short = getattr(parser, "_match_short_opt", None)
    long_options = getattr(parser, "_long_opt", None)
    prefixes = getattr(parser, "_opt_prefixes", None)
    if None in (process, match_short, long_options, prefixes) or ctx.token_normalize_func is not None:
        return

    def process_options(arg, state):
        if arg[:2] not in prefixes and arg.split("=", 1)[0] not in long_options:
            match_short(arg, state)
        else:
            process(arg, state)

    parser._process_opts = process_options


class Parsing:
    """How dtcalc's commands parse: short options without an exception, and a ``--help`` whose text is
    not looked up in gettext's catalogues (the lookup, 1 ms at every start-up, finds none: click's
    own messages are English)."""

    _dtcalc_help = None

    def get_help_option(self, ctx):
        names = self.get_help_option_names(ctx)
        if not names or not self.add_help_option:
            return None
        if self._dtcalc_help is None:  # one object per command: click orders the eager options by identity
            self._dtcalc_help = click.Option(
                names, is_flag=True, expose_value=False, is_eager=True, callback=_show_help,
                help="Show this message and exit.",
            )  # fmt: skip
        return self._dtcalc_help

    def make_parser(self, ctx):
        parser = super().make_parser(ctx)
        _short_options_first(parser, ctx)
        return parser


class LazyGroup(Parsing, click.Group):
    """A group whose commands are imported from their module on first use."""

    def list_commands(self, ctx):
        return list(COMMANDS)

    def get_command(self, ctx, name):
        module = COMMANDS.get(name)
        if module is None:
            return None
        return getattr(importlib.import_module(f"{__name__}.{module}"), name)


def all_commands() -> dict[str, click.Command]:
    """Every command, imported (for the man page generator and the tests)."""
    return {name: cli.get_command(None, name) for name in COMMANDS}


def _print_version(ctx, param, value):
    # click.version_option looks up gettext catalogues at import time (2 ms of every start-up)
    if value and not ctx.resilient_parsing:
        click.echo(f"{PROG}, version {__version__}")
        ctx.exit(0)


HELP = f"""Time steps for DEM simulations, from the accepted error in the coefficient of restitution.

    Implements {AUTHORS_SHORT}: the contact times of the linear and Hertz–Mindlin models and the
    fitted steps Δt(α) of their eqs 22 and 23; `verify` and `solve` check them by simulating the
    collision. Numbers are SI; unit suffixes are accepted (3cm, 210GPa, 7.8g/cm3, 500us, 5%).
    """


@click.group(
    cls=LazyGroup,
    help=HELP,
    invoke_without_command=True,
    no_args_is_help=False,
    subcommand_metavar="COMMAND [ARGS]...",  # the same usage line under every click version
    context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100},
)
@click.option(
    "--version",
    "-V",
    is_flag=True,
    expose_value=False,
    is_eager=True,
    callback=_print_version,
    help="Show the version and exit.",
)
@quiet_option
@click.pass_context
def cli(ctx):
    if ctx.invoked_subcommand is None:  # `dtcalc` alone: the help, as `dtcalc --help` prints it
        click.echo(ctx.get_help())
        ctx.exit(0)


# ---------------------------------------------------------------- errors, translated once


def _option_name(ctx: click.Context | None, quantity: str) -> str:
    """The option of the running command that sets ``quantity`` (``--radius-b``), else the name itself."""
    if ctx is not None:
        for param in ctx.command.params:
            if param.name == quantity:
                long = [opt for opt in param.opts if opt.startswith("--")]
                return (long or param.opts)[0]
    return quantity.replace("_", "-")


def _message(exc: DtcalcError, ctx) -> str:
    if isinstance(exc, InvalidInput):
        return exc.message(_option_name(ctx, exc.quantity))
    return str(exc)


def _one_line(text: str) -> str:
    return " ".join(part.strip() for part in str(text).splitlines() if part.strip())


class _DefaultWithUnit(click.Option):
    """An option of a quantity whose help shows its default as it may be typed (``_shown_default``)."""

    _shown_default = ""

    def get_help_extra(self, ctx):
        extra = super().get_help_extra(ctx)
        if "default" in extra:
            extra["default"] = self._shown_default
        return extra


def _defaults_with_units(params) -> None:
    """Show each quantity's default with its unit (``210GPa``, not ``210000000000.0``); a click without
    ``get_help_extra`` shows the number as it is."""
    from ..units import quantity_text

    for param in params:
        limit = getattr(param.type, "limit", None)  # a dtcalc.cli.params.Quantity
        if (
            limit is not None and type(param) is click.Option and isinstance(param.default, float)
            and hasattr(click.Option, "get_help_extra")
        ):  # fmt: skip
            param.__class__ = _DefaultWithUnit
            param._shown_default = quantity_text(param.default, limit.kind)


class Command(Parsing, click.Command):
    """A command whose core errors carry its context (the command path, its options) to :func:`main`;
    its help shows defaults with their units."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        _defaults_with_units(self.params)

    def invoke(self, ctx):
        try:
            status = super().invoke(ctx)
        except DtcalcError as exc:
            exc.context = ctx
            raise
        flush_deferred()
        return status


# numpy's BLAS (OpenBLAS) starts a thread per core when numpy is imported. dtcalc's arrays are
# elementwise and its matrix solves tiny, so the command line asks for one thread: that makes numpy's
# import, which is most of what `verify` costs over `hertz`, markedly cheaper, above all on a busy
# machine. A value the user set is kept; set before any command imports numpy (BLAS reads it once).
BLAS_THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def main(argv=None) -> int:
    """Run the CLI; every error becomes one line on stderr and an exit status."""
    for name in BLAS_THREAD_VARIABLES:
        os.environ.setdefault(name, "1")
    args = sys.argv[1:] if argv is None else list(argv)
    reset_console()
    try:
        rv = cli.main(args=args, prog_name=PROG, standalone_mode=False)
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.exceptions.Abort:
        click.echo(f"{PROG}: interrupted", err=True)
        return ExitStatus.INTERRUPTED
    except click.UsageError as exc:
        where = exc.ctx.command_path if exc.ctx is not None else PROG
        click.echo(f"{where}: error: {_one_line(exc.format_message())}", err=True)
        return ExitStatus.BAD_INPUT
    except DtcalcError as exc:
        ctx = getattr(exc, "context", None)
        where = ctx.command_path if ctx is not None else PROG
        click.echo(f"{where}: error: {_one_line(_message(exc, ctx))}", err=True)
        return exc.exit_status
    except ArithmeticError:  # a last resort: extreme inputs in a quantity derived from the step
        click.echo(f"{PROG}: error: {OutOfNumericRange('a derived quantity')}", err=True)
        return ExitStatus.BAD_INPUT
    except KeyboardInterrupt:
        click.echo(f"{PROG}: interrupted", err=True)
        return ExitStatus.INTERRUPTED
    except BrokenPipeError:  # the reader of stdout went away (`| head -1`): not a failed check
        _silence_stdout()
        return ExitStatus.SUCCESS
    return int(rv or 0)


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the final flush of a closed pipe raises nothing."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # no real stdout (captured in Python)
        pass


def run() -> None:
    """Console-script entry point.

    After flushing its output the process ends at once (os._exit): tearing down numpy and click
    costs 10 ms or more, which a shell loop calling dtcalc pays every time. Every file dtcalc writes
    is closed (and renamed into place) before this point; worker processes, where any ran, are ended
    first (and where they were spawned the process exits normally, which releases what they held).
    """
    code = main()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except BrokenPipeError:
            if stream is sys.stdout:
                _silence_stdout()
    processes = sys.modules.get("dtcalc.sim.processes")
    if processes is not None and processes.started() and processes.shutdown():  # (spawned workers' semaphores
        sys.exit(int(code))  # are released by a normal exit only)
    os._exit(int(code))


__all__ = ["COMMANDS", "Command", "all_commands", "cli", "main", "run"]
