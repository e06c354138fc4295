"""The ``dtcalc`` command line: parses options, calls the core, formats results.

The only module that imports click. Errors become one line on stderr and the
exit status of :class:`dtcalc.errors.ExitStatus`; results go to stdout.
"""

from __future__ import annotations

import math
import sys

import click

from . import __version__
from .bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_RESTITUTION, DEFAULT_YOUNGS, Body, Pair
from .errors import DtcalcError, ExitStatus, InvalidInput
from .units import check_range, parse_quantity

PROG = "dtcalc"


# ---------------------------------------------------------------- parameter types


class Quantity(click.ParamType):
    """A number with an optional unit suffix, checked against its allowed range at parse time."""

    def __init__(self, kind: str, **bounds):
        self.kind = kind
        self.bounds = bounds
        from .units import SI_UNIT

        self.unit = SI_UNIT[kind]
        self.name = kind

    def convert(self, value, param, ctx):
        if isinstance(value, float):
            number = value
        else:
            try:
                number = parse_quantity(value, self.kind, param.name if param else None)
            except InvalidInput as exc:
                self.fail(f"{exc.value} is not a valid {self.kind}; {exc.allowed}", param, ctx)
        try:
            return check_range(param.name if param else self.kind, number, unit=self.unit, **self.bounds)
        except InvalidInput as exc:
            self.fail(f"{exc.value} is not allowed; {exc.allowed}", param, ctx)

    def get_metavar(self, param, ctx=None):
        return self.kind.upper()


LENGTH = Quantity("length", above=0)
DENSITY = Quantity("density", above=0)
MODULUS = Quantity("pressure", above=0)
POISSON = Quantity("number", above=-1, below=0.5)
RESTITUTION = Quantity("number", above=0, at_most=1)
VELOCITY = Quantity("velocity", above=0)
ERROR = Quantity("percent", above=0)
TIME = Quantity("time", above=0)
STIFFNESS = Quantity("stiffness", above=0)
TOLERANCE = Quantity("percent", at_least=0)


# ---------------------------------------------------------------- shared options


def _options(*decorators):
    def apply(f):
        for d in reversed(decorators):
            f = d(f)
        return f

    return apply


def material_options(f):
    return _options(
        click.option("--radius", "-r", type=LENGTH, required=True, help="Radius R of body a (m; e.g. 0.03, 3cm, 30mm)."),
        click.option("--density", type=DENSITY, default=DEFAULT_DENSITY, show_default=True,
                     help="Density ρ (kg/m3; e.g. 7.8g/cm3)."),
        click.option("--youngs", type=MODULUS, default=DEFAULT_YOUNGS, show_default=True,
                     help="Young's modulus E (Pa; e.g. 210GPa)."),
        click.option("--poisson", type=POISSON, default=DEFAULT_POISSON, show_default=True,
                     help="Poisson's ratio ν, in (-1, 0.5)."),
        click.option("--restitution", type=RESTITUTION, default=DEFAULT_RESTITUTION, show_default=True,
                     help="Coefficient of restitution ζ, in (0, 1]."),
    )(f)


def second_body_options(f):
    return _options(
        click.option("--radius-b", type=LENGTH, default=None, help="Radius of body b (m); default: --radius."),
        click.option("--density-b", type=DENSITY, default=None, help="Density of body b (kg/m3); default: --density."),
        click.option("--youngs-b", type=MODULUS, default=None,
                     help="Young's modulus of body b (Pa); default: --youngs (with --wall: rigid)."),
        click.option("--poisson-b", type=POISSON, default=None, help="Poisson's ratio of body b; default: --poisson."),
        click.option("--wall", is_flag=True, help="Body b is a flat wall (infinite radius and mass; rigid unless --youngs-b)."),
    )(f)


def error_option(f):
    return click.option("--error", "-e", type=ERROR, default=5.0, show_default=True,
                        help="Accepted error α in the restitution, percent (5 or 5%).")(f)


def format_option(formats=("table", "json", "csv", "value", "lammps")):
    return click.option("--format", "-f", "fmt", type=click.Choice(formats), default="table", show_default=True,
                        help="Output format.")


def make_pair(opts: dict) -> Pair:
    """The pair from the body options (SPEC §3: each b option defaults to a's; --wall)."""
    a = Body(opts["radius"], opts["density"], opts["youngs"], opts["poisson"])
    if opts.get("wall"):
        for name in ("radius_b", "density_b"):
            if opts.get(name) is not None:
                raise click.UsageError(f"--{name.replace('_', '-')} cannot be used with --wall (a wall has no size or mass)")
        youngs = opts.get("youngs_b")
        return Pair.with_wall(
            a,
            youngs=math.inf if youngs is None else youngs,
            poisson=opts["poisson"] if opts.get("poisson_b") is None else opts["poisson_b"],
        )
    b_given = any(opts.get(k) is not None for k in ("radius_b", "density_b", "youngs_b", "poisson_b"))
    if not b_given:
        return Pair(a)
    b = Body(
        opts["radius"] if opts.get("radius_b") is None else opts["radius_b"],
        opts["density"] if opts.get("density_b") is None else opts["density_b"],
        opts["youngs"] if opts.get("youngs_b") is None else opts["youngs_b"],
        opts["poisson"] if opts.get("poisson_b") is None else opts["poisson_b"],
    )
    return Pair(a, b)


def warn(message: str) -> None:
    click.echo(f"{PROG}: warning: {message}", err=True)


def emit(text: str) -> None:
    click.echo(text, nl=False)


# ---------------------------------------------------------------- the group


class Group(click.Group):
    def list_commands(self, ctx):
        order = ["linear", "hertz", "verify", "solve", "fit", "compare", "scale", "figure", "batch"]
        names = super().list_commands(ctx)
        return [n for n in order if n in names] + [n for n in names if n not in order]


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(__version__, "--version", "-V", prog_name=PROG)
def cli():
    """Time steps for DEM simulations, from the accepted error in the coefficient of restitution.

    Implements Ghasemi, Mousavi and Banisi, "Effect of the time step on the accuracy of DEM
    simulations": the contact times of the linear and Hertz–Mindlin models and the fitted steps
    Δt(α) of eqs 22 and 23; `verify` and `solve` check them by simulating the collision.
    Numbers are SI; unit suffixes are accepted (3cm, 210GPa, 7.8g/cm3, 500us, 5%).
    """


STEP_SECTIONS = [
    ("Inputs", ["model", "radius", "density", "youngs", "poisson", "wall", "radius_b", "density_b", "youngs_b",
                "poisson_b", "restitution", "velocity", "error"]),
    ("Derived", ["shear_modulus", "mass", "effective_mass", "effective_radius", "effective_modulus", "damping_ratio"]),
    ("Result", ["contact_time", "contact_time_equation", "c_dt", "steps_per_contact", "dt", "equation"]),
]


def _show_step(result, fmt: str) -> None:
    from .output import csv_text, lammps_text, table_text, to_json, value_text

    data = result.as_dict()
    if fmt == "value":
        emit(value_text(result.dt))
    elif fmt == "lammps":
        emit(lammps_text(result.dt, f"dtcalc {result.model}, {result.equation}, error {result.error:g} %"))
    elif fmt == "json":
        emit(to_json(data))
    elif fmt == "csv":
        emit(csv_text([data]))
    else:
        title = "Linear spring–dashpot time step (eq 22)" if result.model == "linear" else \
            "Hertz–Mindlin time step (eq 23)"
        emit(table_text(title, STEP_SECTIONS, data))


def _warn_step(result) -> None:
    from .relations import out_of_study_warnings

    for message in out_of_study_warnings(result):
        warn(message)


@cli.command()
@material_options
@second_body_options
@error_option
@click.option("--velocity", "-v", type=VELOCITY, default=1.0, show_default=True,
              help="Impact speed (m/s); the linear step does not depend on it (used by the simulation only).")
@format_option()
def linear(fmt, velocity, error, **opts):
    """The linear spring–dashpot step of eq 22 for an accepted error.

    Δt = πR√(ρ/G)·(0.3776 + α) / ((0.1631ν + 0.8766)·841.25): the Rayleigh time of eq 12
    times C_ΔT = (0.3776 + α)/841.25. For unequal bodies the smaller Rayleigh time governs.
    """
    from .relations import linear_step

    result = linear_step(make_pair(opts), error=error, restitution=opts["restitution"])
    _warn_step(result)
    _show_step(result, fmt)


@cli.command()
@material_options
@second_body_options
@error_option
@click.option("--velocity", "-v", type=VELOCITY, required=True, help="Relative impact velocity V_rel (m/s; e.g. 0.5, 50cm/s).")
@format_option()
def hertz(fmt, velocity, error, **opts):
    """The Hertz–Mindlin step of eq 23 for an accepted error.

    Δt = B·(0.3854 + α)/142.049 with B = (25γm²/(64·V_rel))^(1/5) (eqs 17–18, the fifth root);
    for unequal bodies and walls B = ((225/512)·m*²/(R*·E*²·v))^(1/5). The contact time shown is
    the paper's eq 17, ΔT = 2.9432·B, which is 2^(-1/5) of the textbook Hertz time.
    """
    from .relations import hertz_step

    result = hertz_step(make_pair(opts), velocity=velocity, error=error, restitution=opts["restitution"])
    _warn_step(result)
    _show_step(result, fmt)


# ---------------------------------------------------------------- entry point


def _one_line(text: str) -> str:
    return " ".join(part.strip() for part in str(text).splitlines() if part.strip())


def main(argv=None) -> int:
    """Run the CLI; every error becomes one line on stderr and an exit status."""
    args = sys.argv[1:] if argv is None else list(argv)
    try:
        rv = cli.main(args=args, prog_name=PROG, standalone_mode=False)
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.exceptions.Abort:
        click.echo(f"{PROG}: aborted", err=True)
        return 130
    except click.UsageError as exc:
        where = exc.ctx.command_path if exc.ctx is not None else PROG
        click.echo(f"{where}: error: {_one_line(exc.format_message())}", err=True)
        return ExitStatus.BAD_INPUT
    except DtcalcError as exc:
        name = getattr(exc, "quantity", None)
        prefix = f"--{name.replace('_', '-')}: " if isinstance(exc, InvalidInput) and name else ""
        text = str(exc)
        if prefix and text.startswith(f"{name}: "):
            text = text[len(name) + 2:]
        click.echo(f"{PROG}: error: {prefix}{_one_line(text)}", err=True)
        return exc.exit_status
    except KeyboardInterrupt:
        click.echo(f"{PROG}: interrupted", err=True)
        return 130
    except BrokenPipeError:
        return 0
    return int(rv or 0)


def run() -> None:
    """Console-script entry point."""
    sys.exit(main())
