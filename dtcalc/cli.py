"""The ``dtcalc`` command line: parses options, calls the core, formats results.

The only module that imports click. Errors become one line on stderr and the
exit status of :class:`dtcalc.errors.ExitStatus`; results go to stdout.
"""

from __future__ import annotations

import math
import os
import sys

import click

from . import __version__
from .bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_RESTITUTION, DEFAULT_YOUNGS, Body, Pair
from .errors import DtcalcError, ExitStatus, InvalidInput, OutOfNumericRange
from .units import SI_UNIT, check_range, parse_quantity

PROG = "dtcalc"


# ---------------------------------------------------------------- parameter types


class Quantity(click.ParamType):
    """A number with an optional unit suffix, checked against its allowed range at parse time."""

    def __init__(self, kind: str, **bounds):
        self.kind = kind
        self.bounds = bounds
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
        click.option(
            "--radius", "-r", type=LENGTH, required=True, help="Radius R of body a (m; e.g. 0.03, 3cm, 30mm)."
        ),
        click.option(
            "--density",
            type=DENSITY,
            default=DEFAULT_DENSITY,
            show_default=True,
            help="Density ρ (kg/m3; e.g. 7.8g/cm3).",
        ),
        click.option(
            "--youngs",
            type=MODULUS,
            default=DEFAULT_YOUNGS,
            show_default=True,
            help="Young's modulus E (Pa; e.g. 210GPa).",
        ),
        click.option(
            "--poisson",
            type=POISSON,
            default=DEFAULT_POISSON,
            show_default=True,
            help="Poisson's ratio ν, in (-1, 0.5).",
        ),
        click.option(
            "--restitution",
            type=RESTITUTION,
            default=DEFAULT_RESTITUTION,
            show_default=True,
            help="Coefficient of restitution ζ, in (0, 1].",
        ),
    )(f)


def second_body_options(f):
    return _options(
        click.option("--radius-b", type=LENGTH, default=None, help="Radius of body b (m); default: --radius."),
        click.option("--density-b", type=DENSITY, default=None, help="Density of body b (kg/m3); default: --density."),
        click.option(
            "--youngs-b",
            type=MODULUS,
            default=None,
            help="Young's modulus of body b (Pa); default: --youngs (with --wall: rigid).",
        ),
        click.option("--poisson-b", type=POISSON, default=None, help="Poisson's ratio of body b; default: --poisson."),
        click.option(
            "--wall", is_flag=True, help="Body b is a flat wall (infinite radius and mass; rigid unless --youngs-b)."
        ),
    )(f)


def error_option(f):
    return click.option(
        "--error",
        "-e",
        type=ERROR,
        default=5.0,
        show_default=True,
        help="Accepted error α in the restitution, percent (5 or 5%).",
    )(f)


def format_option(formats=("table", "json", "csv", "value", "lammps")):
    return click.option(
        "--format", "-f", "fmt", type=click.Choice(formats), default="table", show_default=True, help="Output format."
    )


def make_pair(opts: dict) -> Pair:
    """The pair from the body options (SPEC §3: each b option defaults to a's; --wall)."""
    a = Body(opts["radius"], opts["density"], opts["youngs"], opts["poisson"])
    if opts.get("wall"):
        for name in ("radius_b", "density_b"):
            if opts.get(name) is not None:
                raise click.UsageError(
                    f"--{name.replace('_', '-')} cannot be used with --wall (a wall has no size or mass)"
                )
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


def _print_version(ctx, param, value):
    # click.version_option looks up gettext catalogues at import time (2 ms of every start-up)
    if value and not ctx.resilient_parsing:
        click.echo(f"{PROG}, version {__version__}")
        ctx.exit(0)


class Group(click.Group):
    def list_commands(self, ctx):
        order = ["linear", "hertz", "verify", "solve", "fit", "compare", "scale", "figure", "batch"]
        names = super().list_commands(ctx)
        return [n for n in order if n in names] + [n for n in names if n not in order]


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.option(
    "--version",
    "-V",
    is_flag=True,
    expose_value=False,
    is_eager=True,
    callback=_print_version,
    help="Show the version and exit.",
)
def cli():
    """Time steps for DEM simulations, from the accepted error in the coefficient of restitution.

    Implements Ghasemi, Mousavi and Banisi, "Effect of the time step on the accuracy of DEM
    simulations": the contact times of the linear and Hertz–Mindlin models and the fitted steps
    Δt(α) of eqs 22 and 23; `verify` and `solve` check them by simulating the collision.
    Numbers are SI; unit suffixes are accepted (3cm, 210GPa, 7.8g/cm3, 500us, 5%).
    """


# fmt: off
PAIR_INPUTS = ["model", "radius", "density", "youngs", "poisson", "wall", "radius_b", "density_b", "youngs_b",
               "poisson_b", "restitution", "velocity"]
# fmt: on

STEP_SECTIONS = [
    (
        "Inputs",
        [
            *PAIR_INPUTS,
            "error",
        ],
    ),
    ("Derived", ["shear_modulus", "mass", "effective_mass", "effective_radius", "effective_modulus", "damping_ratio"]),
    ("Result", ["contact_time", "contact_time_equation", "c_dt", "steps_per_contact", "dt", "equation"]),
]


B_KEYS = ("radius_b", "density_b", "youngs_b", "poisson_b")


def input_rows(keys, pair: Pair) -> list:
    """The input keys for a table; body b's rows collapse to one when it is a copy of body a."""
    if pair.b is not pair.a:
        return list(keys)
    rows = []
    for key in keys:
        if key in B_KEYS:
            if key == "radius_b":
                rows.append(("body b", "", "same as body a", ""))
            continue
        rows.append(key)
    return rows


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
        title = (
            "Linear spring–dashpot time step (eq 22)" if result.model == "linear" else "Hertz–Mindlin time step (eq 23)"
        )
        sections = [(STEP_SECTIONS[0][0], input_rows(STEP_SECTIONS[0][1], result.pair)), *STEP_SECTIONS[1:]]
        emit(table_text(title, sections, data))


def _warn_step(result, step_checks: bool = True) -> None:
    from .relations import out_of_study_warnings

    for message in out_of_study_warnings(result, step_checks=step_checks):
        warn(message)


@cli.command()
@material_options
@second_body_options
@error_option
@click.option(
    "--velocity",
    "-v",
    type=VELOCITY,
    default=1.0,
    show_default=True,
    help="Impact speed (m/s); the linear step does not depend on it (used by the simulation only).",
)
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
@click.option(
    "--velocity", "-v", type=VELOCITY, required=True, help="Relative impact velocity V_rel (m/s; e.g. 0.5, 50cm/s)."
)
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


# ---------------------------------------------------------------- simulation commands

MODEL = click.Choice(["linear", "hertz"])
INTEGRATOR = click.Choice(["euler", "symplectic-euler", "verlet"])


def simulation_options(default_integrator: str, phases: bool = True):
    """Options shared by the commands that run the collision engine."""

    decorators = [
        click.option(
            "--velocity",
            "-v",
            type=VELOCITY,
            default=None,
            help="Relative impact velocity (m/s); required for hertz, default 1 m/s for linear.",
        ),
        click.option(
            "--integrator",
            "-i",
            type=INTEGRATOR,
            default=default_integrator,
            show_default=True,
            help="Integrator of the simulation: euler (the paper's scheme), symplectic-euler, or verlet "
            "(velocity Verlet, as LAMMPS/LIGGGHTS fix nve/sphere).",
        ),
        click.option(
            "--contact-end",
            type=click.Choice(["overlap", "force"]),
            default="overlap",
            show_default=True,
            help="End of contact: when the overlap returns to 0 (the paper), or as soon as the normal "
            "force would be attractive (LIGGGHTS limitForce).",
        ),
        click.option(
            "--stiffness",
            "-k",
            type=STIFFNESS,
            default=None,
            help="Linear model only: effective normal stiffness Kⁿ (N/m, eq 8); default: the stiffness "
            "whose damped contact lasts the eq 12 contact time.",
        ),
        click.option(
            "--max-steps",
            type=click.IntRange(min=1),
            default=1_000_000,
            show_default=True,
            help="Budget of steps per collision; refused up front when the contact would need more.",
        ),
    ]
    return _options(*decorators)


def _simulation(opts: dict, velocity, integrator, contact_end, stiffness, max_steps, bar) -> dict:
    """The keyword arguments every engine-backed study takes, from the shared options."""
    return {
        "velocity": velocity,
        "restitution": opts["restitution"],
        "integrator": integrator,
        "contact_end": contact_end,
        "stiffness": stiffness,
        "max_steps": max_steps,
        "progress": bar.callback,
    }


def _velocity_for(model: str, velocity):
    if velocity is None:
        if model == "hertz":
            raise click.UsageError(
                "Missing option '--velocity' / '-v' (the Hertz–Mindlin model needs the impact velocity, > 0 m/s)."
            )
        return 1.0
    return velocity


class _ProgressBar:
    """A rich progress bar on stderr, shown only when stderr is a terminal and the run is long."""

    LANE_STEPS_PER_SECOND = 5e7  # a rough rate of the engine on one core

    def __init__(self, description: str, lane_steps: float):
        self.enabled = sys.stderr.isatty() and lane_steps / self.LANE_STEPS_PER_SECOND > 1.0
        self.description = description
        self._progress = None

    def __enter__(self):
        if self.enabled:
            from rich.console import Console
            from rich.progress import Progress

            self._progress = Progress(console=Console(stderr=True), transient=True)
            self._progress.start()
            self._task = self._progress.add_task(self.description, total=1.0)
        return self

    def __call__(self, fraction: float) -> None:
        if self._progress is not None:
            self._progress.update(self._task, completed=fraction)

    @property
    def callback(self):
        return self if self.enabled else None

    def __exit__(self, *exc):
        if self._progress is not None:
            self._progress.stop()
        return False


def _integrator_rows(result: dict, integrator: str):
    from .output import field_rows

    tag = f" [{integrator}]"
    return field_rows(
        ["restitution_sim", "alpha_sim", "alpha_sim_mean", "steps_in_contact", "contact_duration"], result, suffix=tag
    )


@cli.command()
@click.argument("model", type=MODEL)
@material_options
@second_body_options
@error_option
@click.option(
    "--dt", type=TIME, default=None, help="The step to check (s; e.g. 2.3us); default: the eq 22/23 step for --error."
)
@simulation_options("euler")
@click.option(
    "--onset-phase",
    type=Quantity("number", at_least=0, below=1),
    default=None,
    help="Start the bodies a gap φ·v·Δt apart, φ in [0, 1) (default 0: touching).",
)
@click.option(
    "--onset-phases",
    type=click.IntRange(min=1, max=100_000),
    default=None,
    help="Run φ = k/N, k = 0…N−1, at once; report the mean and the worst α (the verdict uses the worst).",
)
@click.option(
    "--tolerance",
    type=TOLERANCE,
    default=0.5,
    show_default=True,
    help="The prediction is confirmed when |α_sim − predicted| ≤ T (percentage points).",
)
@format_option(("table", "json", "csv", "value"))
def verify(
    model,
    fmt,
    error,
    dt,
    velocity,
    integrator,
    contact_end,
    stiffness,
    max_steps,
    onset_phase,
    onset_phases,
    tolerance,
    **opts,
):
    """Simulate the collision and check the error of a step.

    Without --dt the step of eq 22/23 for --error is checked against its predicted error; with
    --dt that step is checked against --error. Prints ζ_sim, α_sim, the target, the steps in
    contact and the simulated contact duration for the chosen integrator, and α_sim of all three
    integrators at that step. Exit 0 when α_sim ≤ --error for the chosen integrator, 1 when not.
    `--format value` prints α_sim (%) alone.
    """
    from .output import csv_text, table_text, to_json
    from .studies import verify as run_verify

    if onset_phase is not None and onset_phases is not None:
        raise click.UsageError("--onset-phase and --onset-phases cannot be used together")
    velocity = _velocity_for(model, velocity)
    pair = make_pair(opts)
    with _ProgressBar("simulating", (onset_phases or 1) * 3 * 2000) as bar:
        result = run_verify(
            model,
            pair,
            error=error,
            dt=dt,
            onset_phase=onset_phase,
            phase_count=onset_phases,
            tolerance=tolerance,
            **_simulation(opts, velocity, integrator, contact_end, stiffness, max_steps, bar),
        )
    data = result.as_dict()
    _warn_step(result.paper, step_checks=not result.dt_given)
    if result.dt_given and data["c_dt"] >= 0.2:
        warn(f"C_dt = {data['c_dt']:.3g} >= 0.2: fewer than 5 steps per contact")
    if fmt == "value":
        emit(f"{result.alpha_sim!r}\n")
    elif fmt == "json":
        emit(to_json(data))
    elif fmt == "csv":
        emit(csv_text([data]))
    else:
        tag = f" [{integrator}]"
        source = "given (--dt)" if result.dt_given else f"the paper's {result.paper.equation} for α = {error:g} %"
        sections = [
            (
                "Inputs",
                [
                    *input_rows(PAIR_INPUTS, pair),
                    ("time step", "Δt", f"{result.dt * 1e6:.6g}", "µs"),
                    ("time step from", "", source, ""),
                ],
            ),
            (
                "Contact law",
                [
                    "stiffness",
                    "hertz_stiffness",
                    "damping",
                    "contact_time",
                    "c_dt",
                    ("steps per contact ΔT/Δt", "", f"{1 / data['c_dt']:.6g}", ""),
                    "contact_end",
                    "onset_phases",
                ],
            ),
            (f"Simulation, {integrator}", _integrator_rows(data, integrator)),
            (
                "All integrators at this step (worst phase)",
                [
                    (f"simulated error [{name}]", "α_sim", f"{data['alpha_' + name.replace('-', '_')]:.6g}", "%")
                    for name in ("euler", "symplectic-euler", "verlet")
                ],
            ),
            (
                "Verdict",
                [
                    ("error target", "α", f"{error:g}", "%"),
                    ("error the paper predicts at this step", "", f"{result.alpha_predicted:.6g}", "%"),
                    (f"α_sim within the target{tag}", "", "yes" if result.passed else "NO", ""),
                    (
                        f"prediction confirmed |α_sim − predicted| ≤ {tolerance:g}{tag}",
                        "",
                        "yes" if result.confirmed else "NO",
                        "",
                    ),
                ],
            ),
        ]
        notes = []
        if integrator == "euler":
            notes.append(
                "The paper's steps were fitted with explicit Euler. Codes that use velocity Verlet "
                "(LAMMPS, LIGGGHTS, MercuryDPM) have errors "
                f"{result.alpha_by_integrator['verlet']:.3g} % here; `dtcalc solve` finds the largest "
                "step for the integrator you run."
            )
        emit(table_text(f"verify {model}: is the error of this step within {error:g} %?", sections, data, notes))
    return ExitStatus.SUCCESS if result.passed else ExitStatus.CHECK_FAILED


@cli.command()
@click.argument("model", type=MODEL)
@material_options
@second_body_options
@error_option
@simulation_options("verlet")
@click.option(
    "--onset-phases",
    type=click.IntRange(min=1, max=4096),
    default=64,
    show_default=True,
    help="Onset phases φ = k/N whose worst error must stay within the target (1: touching start only).",
)
@click.option(
    "--c-min",
    type=Quantity("number", above=0, below=1),
    default=1e-3,
    show_default=True,
    help="Smallest C_ΔT of the scan.",
)
@click.option(
    "--c-max",
    type=Quantity("number", above=0, at_most=2),
    default=0.5,
    show_default=True,
    help="Largest C_ΔT of the scan.",
)
@format_option()
def solve(
    model, fmt, error, velocity, integrator, contact_end, stiffness, max_steps, onset_phases, c_min, c_max, **opts
):
    """The largest step whose simulated error stays within --error, for your integrator.

    α(C_ΔT) is rugged (one step more or less in contact changes it abruptly), so C_ΔT is scanned
    upward on a geometric grid 1 % apart from --c-min to the first point that exceeds the target,
    every point below staying within it, and that bracket is bisected to 0.1 % in Δt. The error is
    the worst over --onset-phases contact onsets. Exit 1 when even --c-min exceeds the target.
    """
    from .output import csv_text, lammps_text, table_text, to_json, value_text
    from .studies import solve as run_solve
    from .studies import solve_work

    if c_max <= c_min:
        raise click.UsageError(f"--c-max ({c_max:g}) must be larger than --c-min ({c_min:g})")
    velocity = _velocity_for(model, velocity)
    pair = make_pair(opts)
    work = solve_work(phase_count=onset_phases, c_min=c_min, c_max=c_max)
    with _ProgressBar("scanning C_ΔT", work) as bar:
        result = run_solve(
            model,
            pair,
            error=error,
            phase_count=onset_phases,
            c_min=c_min,
            c_max=c_max,
            **_simulation(opts, velocity, integrator, contact_end, stiffness, max_steps, bar),
        )
    data = result.as_dict()
    _warn_step(result.paper, step_checks=False)
    if not result.found:
        warn(
            f"even the smallest step of the scan (C_dt = {c_min:g}, {result.dt_exceeds:.6g} s) gives "
            f"α = {result.alpha_at_dt_exceeds:.4g} % [{integrator}] > {error:g} %; lower --c-min"
        )
    elif result.dt_exceeds is None:
        warn(
            f"no step up to C_dt = {c_max:g} exceeded {error:g} % [{integrator}]; the step shown is the end of "
            "the scan (raise --c-max to look further)"
        )
    if fmt == "value":
        if result.found:
            emit(value_text(result.dt))
    elif fmt == "lammps":
        if result.found:
            emit(
                lammps_text(
                    result.dt,
                    f"dtcalc solve {model}, {integrator}, worst of {onset_phases} onset phases, error {error:g} %",
                )
            )
    elif fmt == "json":
        emit(to_json(data))
    elif fmt == "csv":
        emit(csv_text([data]))
    else:
        tag = f" [{integrator}]"

        def us(x):
            return "—" if x is None else f"{x * 1e6:.6g}"

        def pct(x):
            return "—" if x is None else f"{x:.6g}"

        sections = [
            ("Inputs", [*input_rows(PAIR_INPUTS, pair), "alpha_target", "integrator", "contact_end", "onset_phases"]),
            ("Contact law", ["stiffness", "hertz_stiffness", "damping", "contact_time"]),
            (
                f"Largest step within {error:g} %{tag}",
                [
                    (f"time step{tag}", "Δt", us(result.dt), "µs"),
                    (f"simulated error at Δt, worst phase{tag}", "α_sim", pct(result.alpha_at_dt), "%"),
                    (f"contact time fraction{tag}", "C_ΔT", pct(result.c_dt), ""),
                    (f"steps per contact{tag}", "", pct(None if result.c_dt is None else 1 / result.c_dt), ""),
                    (f"nearest larger step that exceeds{tag}", "", us(result.dt_exceeds), "µs"),
                    (f"simulated error there{tag}", "", pct(result.alpha_at_dt_exceeds), "%"),
                ],
            ),
            (
                "The paper's step",
                [
                    (f"time step ({result.paper.equation})", "", us(result.paper.dt), "µs"),
                    (f"Δt / paper's step{tag}", "", pct(result.ratio_to_paper), ""),
                ],
            ),
        ]
        emit(table_text(f"solve {model}: the largest step within {error:g} % for {integrator}", sections, data))
    return ExitStatus.SUCCESS if result.found else ExitStatus.CHECK_FAILED


# ---------------------------------------------------------------- studies


def _us(x) -> str:
    return "—" if x is None else f"{x * 1e6:.6g}"


def _num(x, fmt=".6g") -> str:
    return "—" if x is None else format(x, fmt)


@cli.command()
@click.argument("model", type=MODEL)
@material_options
@second_body_options
@simulation_options("euler")
@click.option(
    "--c-min", type=Quantity("number", above=0), default=0.001, show_default=True, help="Smallest C_ΔT of the sweep."
)
@click.option(
    "--c-max", type=Quantity("number", above=0), default=0.05, show_default=True, help="Largest C_ΔT of the sweep."
)
@click.option(
    "--points",
    type=click.IntRange(min=3, max=100_000),
    default=25,
    show_default=True,
    help="Number of C_ΔT values, evenly spaced.",
)
@format_option(("table", "json", "csv"))
def fit(model, fmt, velocity, integrator, contact_end, stiffness, max_steps, c_min, c_max, points, **opts):
    """Redo the paper's fit: sweep C_ΔT, simulate, fit α = a·C_ΔT + b.

    The sweep runs as one batch of collisions (touching start). Prints a, b, R², the resulting
    Δt(α) relation in the form of eq 22 (linear) or eq 23 (Hertz–Mindlin) and the paper's constants
    beside it. Warns when the straight line fits badly (R² < 0.95): velocity Verlet's α is not a
    straight line in C_ΔT. `--format csv` prints the simulated points.
    """
    from .output import csv_text, rows_table_text, table_text, to_json
    from .studies import FIT_R2_WARNING, paper_error
    from .studies import fit as run_fit

    if c_max <= c_min:
        raise click.UsageError(f"--c-max ({c_max:g}) must be larger than --c-min ({c_min:g})")
    velocity = _velocity_for(model, velocity)
    pair = make_pair(opts)
    with _ProgressBar("simulating the sweep", points * 1.2 / c_min) as bar:
        result = run_fit(
            model,
            pair,
            c_min=c_min,
            c_max=c_max,
            points=points,
            **_simulation(opts, velocity, integrator, contact_end, stiffness, max_steps, bar),
        )
    if result.r2 < FIT_R2_WARNING:
        warn(
            f"the straight line fits badly (R² = {result.r2:.3f} < {FIT_R2_WARNING}) [{integrator}]: α is not "
            "linear in C_dt for this integrator; use `dtcalc solve` for the step"
        )
    data = result.as_dict()
    if fmt == "json":
        emit(to_json(data))
        return ExitStatus.SUCCESS
    points_rows = [
        {
            "c_dt": float(c),
            "alpha_sim": float(a),
            "alpha_fit": result.slope * float(c) + result.intercept,
            "alpha_paper": float(paper_error(model, c)),
        }
        for c, a in zip(result.c_dt, result.alpha, strict=True)
    ]
    if fmt == "csv":
        emit(csv_text(points_rows))
        return ExitStatus.SUCCESS
    tag = f" [{integrator}]"
    offset, divisor = result.paper_constants
    sections = [
        (
            "Sweep",
            [
                ("contact model", "", model, ""),
                ("integrator", "", integrator, ""),
                ("contact end", "", contact_end, ""),
                ("C_ΔT range", "", f"{c_min:g} – {c_max:g}", ""),
                ("points", "", str(points), ""),
            ],
        ),
        (
            f"Least squares α = a·C_ΔT + b{tag}",
            [
                (f"slope{tag}", "a", f"{result.slope:.6g}", "%"),
                (f"intercept{tag}", "b", f"{result.intercept:.6g}", "%"),
                (f"coefficient of determination{tag}", "R²", f"{result.r2:.6f}", ""),
                (f"relation{tag}", "", result.relation(), ""),
            ],
        ),
        (
            "The paper",
            [
                ("slope", "a", f"{result.paper_slope:.6g}", "%"),
                ("intercept", "b", f"{result.paper_intercept:.6g}", "%"),
                ("relation", "", result.paper_relation(), ""),
                ("constants (offset, divisor)", "", f"{offset}, {divisor}", ""),
            ],
        ),
    ]
    emit(table_text(f"fit {model}: the paper's method with {integrator}", sections))
    emit(
        rows_table_text(
            f"Simulated points{tag}",
            [("C_ΔT", "right"), (f"α_sim{tag} (%)", "right"), ("α_fit (%)", "right"), ("α_paper (%)", "right")],
            [
                [f"{r['c_dt']:.6g}", f"{r['alpha_sim']:.6g}", f"{r['alpha_fit']:.6g}", f"{r['alpha_paper']:.6g}"]
                for r in points_rows
            ],
        )
    )
    return ExitStatus.SUCCESS


@cli.command()
@click.argument("number", type=click.IntRange(3, 7), metavar="{3|4|5|6|7}")
@click.option(
    "--csv",
    "csv_path",
    type=click.Path(dir_okay=False, writable=True),
    default=None,
    help="Write the figure's data to this CSV file.",
)
@click.option(
    "--png",
    "png_path",
    type=click.Path(dir_okay=False, writable=True),
    default=None,
    help="Draw the figure to this PNG file (needs the plot extra: pip install 'dtcalc[plot]').",
)
@click.option(
    "--error", "-e", type=ERROR, default=5.0, show_default=True, help="Accepted error α for the step figures 5–7 (%)."
)
@click.option(
    "--integrator",
    "-i",
    type=INTEGRATOR,
    default="euler",
    show_default=True,
    help="Integrator of the simulated points of figures 3 and 4.",
)
@click.option(
    "--points",
    type=click.IntRange(min=3, max=10_000),
    default=25,
    show_default=True,
    help="Simulated points of figures 3 and 4.",
)
def figure(number, csv_path, png_path, error, integrator, points):
    """The data of the paper's figure 3, 4, 5, 6 or 7, as CSV and as a PNG.

    3 and 4: α against C_ΔT (linear, Hertz–Mindlin; simulated, fitted and the paper's line); 5: Δt
    against R (linear; 3–10 cm real and 20 cm–1 m scaled); 6: Δt against v for several R
    (Hertz–Mindlin, 0.5–10 m/s); 7: the ratio of the Hertz–Mindlin to the linear step against v.
    Table 1 material, R = 3 cm, v = 0.5 m/s where not varied. Without --csv or --png the CSV goes
    to stdout. Files are written whole or not at all.
    """
    from .files import write_atomically
    from .output import csv_text
    from .studies import figure as figure_data

    if png_path is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise click.UsageError("--png needs matplotlib: pip install 'dtcalc[plot]'") from None
    data = figure_data(number, error=error, integrator=integrator, points=points)
    text = csv_text([dict(zip(data.columns, row, strict=True)) for row in data.rows], list(data.columns))
    if png_path is not None:
        from .plotting import draw_figure

        fig = draw_figure(data)
        import io

        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=150)
        write_atomically(png_path, buf.getvalue())
    if csv_path is not None:
        write_atomically(csv_path, text)
    if csv_path is None and png_path is None:
        emit(text)
    return ExitStatus.SUCCESS


@cli.command()
@material_options
@second_body_options
@error_option
@click.option("--velocity", "-v", type=VELOCITY, required=True, help="Relative impact velocity (m/s).")
@click.option(
    "--dt",
    type=TIME,
    default=None,
    help="A step (s) to judge: its fraction of every criterion's time and its simulated α.",
)
@click.option(
    "--stiffness",
    "-k",
    type=STIFFNESS,
    default=None,
    help="Linear normal stiffness Kⁿ (N/m) for the criteria that need one; default: the one whose "
    "damped contact lasts the eq 12 time.",
)
@format_option(("table", "json", "csv"))
def compare(fmt, velocity, error, dt, stiffness, **opts):
    """Every time-step criterion of the DEM codes for the same particles, side by side.

    The paper's eq 22 and 23 steps, the Rayleigh time and the fractions of it that EDEM, LIGGGHTS,
    Lethe, MUSEN and COMSOL users apply, the textbook Hertz time (and LIGGGHTS' as coded: the full
    particle mass and v = 2·v_max make it 4^(1/5) = 1.32 × the textbook value for equal spheres),
    Yade's P-wave and global-stiffness steps, MercuryDPM's and MFiX's t_c/50, Kratos', PyGran's, and
    the stability limit of the damped linear spring. With --dt: that step as a fraction of each
    criterion's time, and its simulated α for each integrator and both models.
    """
    from .output import csv_text, rows_table_text, to_json
    from .relations import criteria, edem_linear_stiffness

    pair = make_pair(opts)
    rows = [
        r.as_dict() for r in criteria(pair, velocity, error=error, restitution=opts["restitution"], stiffness=stiffness)
    ]
    k_edem = edem_linear_stiffness(pair, velocity)
    alphas = None
    if dt is not None:
        from .studies import verify as run_verify

        alphas = {}
        for model in ("linear", "hertz"):
            check = run_verify(
                model,
                pair,
                error=error,
                dt=dt,
                velocity=velocity,
                restitution=opts["restitution"],
                stiffness=stiffness if model == "linear" else None,
            )
            alphas[model] = check.alpha_by_integrator
        for row in rows:
            row["dt"] = dt
            row["dt_fraction_of_time"] = dt / row["time"]
            model = {"paper, linear (eq 22)": "linear", "paper, Hertz–Mindlin (eq 23)": "hertz"}.get(row["criterion"])
            if model is not None:  # the paper's rows carry the simulated α of --dt in their model
                for name, alpha in alphas[model].items():
                    row[f"alpha_sim_{name.replace('-', '_')}"] = alpha
    if fmt == "json":
        emit(to_json(rows))
    elif fmt == "csv":
        emit(csv_text(rows))
    else:
        columns = [
            ("criterion", "left"),
            ("formula", "left"),
            ("time (µs)", "right"),
            ("fraction", "right"),
            ("step (µs)", "right"),
        ]
        if dt is not None:
            columns.append(("--dt / time", "right"))
        columns.append(("source", "left"))
        table_rows = []
        for r in rows:
            cells = [r["criterion"], r["formula"], _us(r["time"]), _num(r["fraction"], ".4g"), _us(r["step"])]
            if dt is not None:
                cells.append(f"{r['dt_fraction_of_time']:.4g}")
            cells.append(r["source"])
            table_rows.append(cells)
        notes = [
            f"EDEM's equivalent linear stiffness (16/15)√R*·E*·(15m*V²/(16√R*E*))^(1/5) = {k_edem:.4g} N/m.",
            "The paper's Hertz time (eq 17) is 2^(-1/5) = 0.871 of the textbook time: eq 18 uses R where "
            "Hertz theory uses R* = R/2.",
        ]
        emit(
            rows_table_text(
                f"compare: time-step criteria for R = {pair.a.radius:g} m, v = {velocity:g} m/s, α = {error:g} %",
                columns,
                table_rows,
                notes,
            )
        )
        if alphas is not None:
            emit(
                rows_table_text(
                    f"Simulated error at --dt = {dt * 1e6:.6g} µs (touching start)",
                    [("integrator", "left"), ("α_sim linear (%)", "right"), ("α_sim Hertz–Mindlin (%)", "right")],
                    [
                        [name, f"{alphas['linear'][name]:.6g}", f"{alphas['hertz'][name]:.6g}"]
                        for name in ("euler", "symplectic-euler", "verlet")
                    ],
                )
            )
    return ExitStatus.SUCCESS


@cli.command()
@click.option("--radius", "-r", type=LENGTH, required=True, help="Radius now (m).")
@click.option("--to-radius", type=LENGTH, default=None, help="Radius after scaling (m).")
@click.option("--youngs", type=MODULUS, default=DEFAULT_YOUNGS, show_default=True, help="Young's modulus now (Pa).")
@click.option("--to-youngs", type=MODULUS, default=None, help="Young's modulus after (Pa).")
@click.option("--density", type=DENSITY, default=DEFAULT_DENSITY, show_default=True, help="Density now (kg/m3).")
@click.option("--to-density", type=DENSITY, default=None, help="Density after (kg/m3).")
@click.option("--velocity", "-v", type=VELOCITY, default=0.5, show_default=True, help="Impact velocity now (m/s).")
@click.option("--to-velocity", type=VELOCITY, default=None, help="Impact velocity after (m/s).")
@click.option("--poisson", type=POISSON, default=DEFAULT_POISSON, show_default=True, help="Poisson's ratio ν.")
@error_option
@format_option(("table", "json"))
def scale(fmt, radius, to_radius, youngs, to_youngs, density, to_density, velocity, to_velocity, poisson, error):
    """How much larger the step becomes when R, E, ρ or v change, for both models.

    Δt ∝ R for both models; ∝ E^(-1/2)·ρ^(1/2) for the linear model (eq 22); ∝ E^(-2/5)·ρ^(2/5)·v^(-1/5)
    for Hertz–Mindlin (eq 23). The paper's cases: R 5 cm → 1 m ×20, 3 cm → 1 m ×33.3; E 210 GPa →
    2.1 MPa ×316.2 (linear) and ×100 (Hertz–Mindlin).
    """
    from .output import rows_table_text, to_json
    from .studies import scale as run_scale

    if all(x is None for x in (to_radius, to_youngs, to_density, to_velocity)):
        raise click.UsageError("give at least one of --to-radius, --to-youngs, --to-density, --to-velocity")
    body = Body(radius, density, youngs, poisson)
    result = run_scale(
        body,
        velocity,
        error=error,
        to_radius=to_radius,
        to_youngs=to_youngs,
        to_density=to_density,
        to_velocity=to_velocity,
    )
    if fmt == "json":
        emit(to_json(result.as_dict()))
        return ExitStatus.SUCCESS
    units = {"radius": "m", "youngs": "Pa", "density": "kg/m3", "velocity": "m/s"}
    change = ", ".join(f"{q} {a:g} → {b:g} {units[q]}" for q, (a, b) in result.changes.items())
    rows = []
    for model, label in (("linear", "linear (eq 22)"), ("hertz", "Hertz–Mindlin (eq 23)")):
        old, new = result.steps[model]
        exps = ", ".join(f"{q}^{e:g}" for q, e in result.exponents[model].items())
        rows.append([label, _us(old), _us(new), f"×{result.factors[model]:.6g}", f"Δt ∝ {exps}"])
    emit(
        rows_table_text(
            f"scale: {change} (α = {error:g} %)",
            [
                ("model", "left"),
                ("Δt before (µs)", "right"),
                ("Δt after (µs)", "right"),
                ("factor", "right"),
                ("exponents", "left"),
            ],
            rows,
        )
    )
    return ExitStatus.SUCCESS


@cli.command()
@click.argument("file", type=click.Path(allow_dash=True, dir_okay=False), metavar="FILE|-")
@click.option(
    "--output",
    "-o",
    type=click.Path(dir_okay=False, writable=True),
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
@error_option
@click.option(
    "--verify",
    "verify_rows",
    is_flag=True,
    help="Add alpha_sim: the simulated error of each row at its step (one batch of collisions).",
)
@click.option(
    "--integrator", "-i", type=INTEGRATOR, default="euler", show_default=True, help="Integrator for --verify."
)
def batch(file, output, model, error, verify_rows, integrator):
    """Steps for a CSV of particle classes, and the one that governs.

    Columns: radius,velocity (required); density,youngs,poisson,restitution,model (optional; Table 1
    defaults, model hertz). Values may have unit suffixes. The output has every input column plus
    contact_time,dt,c_dt (SI); a summary on stderr names the governing row (the smallest Δt). A
    malformed row or an unknown column fails the whole run with its line number (the header is
    line 1), and nothing is written.
    """
    from .batch import compute, read_classes
    from .files import write_atomically

    source = "stdin" if file == "-" else file
    try:
        if file == "-":
            text = sys.stdin.read()
        else:
            with open(file, encoding="utf-8", newline="") as handle:
                text = handle.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise click.BadParameter(
            f"cannot read {file}: {getattr(exc, 'strerror', None) or exc}", param_hint="FILE"
        ) from None
    classes = read_classes(text, model=model, source=source)
    with _ProgressBar("simulating the classes", len(classes) * 100 if verify_rows else 0) as bar:
        result = compute(classes, error=error, verify=verify_rows, integrator=integrator, progress=bar.callback)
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
    g = result.governing
    row = classes.rows_text[g] if classes.rows_text is not None else ",".join(classes.quoted_rows[g])
    model_name = "hertz" if classes.is_hertz[g] else "linear"
    click.echo(
        f"{PROG}: {len(classes):,} classes; the smallest step is dt = {float(result.dt[g])!r} s "
        f"({result.dt[g] * 1e6:.6g} µs, {model_name}) at line {result.governing_line}: {row}",
        err=True,
    )
    return ExitStatus.SUCCESS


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
        return ExitStatus.INTERRUPTED
    except click.UsageError as exc:
        where = exc.ctx.command_path if exc.ctx is not None else PROG
        click.echo(f"{where}: error: {_one_line(exc.format_message())}", err=True)
        return ExitStatus.BAD_INPUT
    except DtcalcError as exc:
        name = getattr(exc, "quantity", None)
        prefix = f"--{name.replace('_', '-')}: " if isinstance(exc, InvalidInput) and name else ""
        text = str(exc)
        if prefix and text.startswith(f"{name}: "):
            text = text[len(name) + 2 :]
        click.echo(f"{PROG}: error: {prefix}{_one_line(text)}", err=True)
        return exc.exit_status
    except ArithmeticError:  # a last resort: extreme inputs in a quantity derived from the step
        click.echo(f"{PROG}: error: {OutOfNumericRange('a derived quantity')}", err=True)
        return ExitStatus.BAD_INPUT
    except KeyboardInterrupt:
        click.echo(f"{PROG}: interrupted", err=True)
        return ExitStatus.INTERRUPTED
    except BrokenPipeError:
        return 0
    return int(rv or 0)


def run() -> None:
    """Console-script entry point.

    After flushing its output the process ends at once (os._exit): tearing down numpy and
    click costs 10 ms or more, which a shell loop calling dtcalc pays every time. Every file
    dtcalc writes is closed (and renamed into place) before this point.
    """
    code = main()
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        pass
    try:
        sys.stderr.flush()
    except BrokenPipeError:
        pass
    os._exit(int(code))
