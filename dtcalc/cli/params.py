"""Parameter types and option bundles: every range and unit read from :mod:`dtcalc.limits`."""

from __future__ import annotations

import os

import click

from ..bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_RESTITUTION, DEFAULT_YOUNGS, make_pair
from ..errors import ConflictingInputs, InvalidInput
from ..limits import COHESION_MODEL_NAMES, DAMPING_MODEL_NAMES, LIMITS, NORMAL_MODEL_NAMES, TANGENTIAL_MODEL_NAMES
from ..relations import DEFAULT_ERROR, MODELS
from ..units import as_text, parse_quantity
from .console import defer_warning, lj_units, quiet_option


class Quantity(click.ParamType):
    """A number with an optional unit suffix, checked against its limit at parse time.

    The value is a :class:`dtcalc.units.Given` (a float that remembers the text typed), so
    later messages echo the user's own text. A plain number below the quantity's plausible
    range (a modulus of 63, an error of 0.05) is accepted with a warning.
    """

    def __init__(self, limit: str):
        self.limit = LIMITS[limit]
        self.name = self.limit.kind

    def convert(self, value, param, ctx):
        if isinstance(value, float):  # a default
            return value
        try:
            number = parse_quantity(value, self.limit.kind, param.name if param else None)
        except InvalidInput as exc:
            self.fail(f"{exc.value} is not a valid {self.limit.kind}; {exc.allowed}", param, ctx)
        if not self.limit.allows(number):
            self.fail(f"{as_text(number, self.limit.unit)} is not allowed; {self.limit.allowed()}", param, ctx)
        if self.limit.implausible(number) and not (lj_units() and self.limit.kind != "percent"):
            opt = param.opts[0] if param else self.name
            defer_warning(f"{opt}: " + self.limit.hint.format(text=as_text(number)))
        return number

    def get_metavar(self, param, ctx=None):
        return self.limit.kind.upper()


def count(limit: str) -> click.IntRange:
    """A whole number in the range of ``LIMITS[limit]``."""
    lim = LIMITS[limit]
    return click.IntRange(min=lim.at_least, max=lim.at_most)


class OutputPath(click.Path):
    """A file to write: its folder must exist and be writable, checked before anything is computed."""

    def __init__(self):
        super().__init__(dir_okay=False, writable=True, allow_dash=False)

    def convert(self, value, param, ctx):
        path = super().convert(value, param, ctx)
        folder = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(folder):
            self.fail(f"cannot write {value}: the folder {folder} does not exist", param, ctx)
        if not os.access(folder, os.W_OK):
            self.fail(f"cannot write {value}: the folder {folder} is not writable", param, ctx)
        return path


class InputPath(click.ParamType):
    """A file to read, or ``-`` for stdin: one that cannot be opened is refused before anything is computed,
    in the wording of every file error, ``cannot read PATH: why`` (as ``cannot write PATH: why``)."""

    name = "file"

    def convert(self, value, param, ctx):
        if value == "-":
            return value
        try:
            with open(value, "rb"):
                pass
        except OSError as exc:
            self.fail(cannot_read(value, exc), param, ctx)
        return value


def cannot_read(path, exc: OSError) -> str:
    """The one wording of a file that cannot be read."""
    return f"cannot read {path}: {exc.strerror or exc}"


MODEL = click.Choice(MODELS)
LAW_MODEL = click.Choice(NORMAL_MODEL_NAMES)  # verify and solve run every law; the paper fitted two

LAW_PARTS = ("damping", "damping_coefficient", "surface_energy", "cohesion", "cohesion_energy_density")


def law_options(f):
    """The parts of a contact law besides its normal model (the engines' names and coefficients)."""
    return options(
        click.option(
            "--damping",
            type=click.Choice(DAMPING_MODEL_NAMES),
            default=None,
            help="The normal dashpot: restitution (the paper's eqs 9/14, default for linear and hertz), or "
            "LAMMPS granular's velocity, mass_velocity (gran/hooke*), viscoelastic (gran/hertz/history; "
            "LAMMPS' default), tsuji (from --restitution).",
        ),
        click.option(
            "--damping-coefficient",
            type=Quantity("damping_coefficient"),
            default=None,
            help="η of velocity (N·s/m), mass_velocity (γn, 1/s) or viscoelastic (γn, 1/(m·s)) damping.",
        ),
        click.option(
            "--surface-energy",
            type=Quantity("surface_energy"),
            default=None,
            help="γ of the dmt and jkr models (J/m²; LAMMPS granular's cohesion coefficient).",
        ),
        click.option(
            "--cohesion",
            type=click.Choice(COHESION_MODEL_NAMES),
            default=None,
            help="A cohesion part: sjkr (LIGGGHTS' simplified JKR, with --cohesion-energy-density).",
        ),
        click.option(
            "--cohesion-energy-density",
            type=Quantity("cohesion_energy_density"),
            default=None,
            help="k of sjkr cohesion (J/m³; LIGGGHTS' cohesionEnergyDensity).",
        ),
        click.option(
            "--judge-against",
            type=click.Choice(["restitution", "converged"]),
            default="restitution",
            show_default=True,
            help="What α is judged against: --restitution ζ (the paper's laws), or the restitution of the same "
            "collision converged in the step (as check judges a law that changes its rebound: another damping, "
            "cohesion, the force end of LIGGGHTS' limitForce).",
        ),
    )(f)


def parts_from(opts: dict):
    """The :class:`dtcalc.models.Parts` of the law options (removed from ``opts``); with ``--judge-against
    converged`` parts that never make the paper's law, so α is judged against the converged restitution."""
    values = {name: opts.pop(name) for name in LAW_PARTS}
    converged = opts.pop("judge_against") == "converged"
    if not converged and not any(v is not None for v in values.values()):
        return None
    from ..models import Parts

    if converged:

        class ConvergedParts(Parts):
            __slots__ = ()

            def are_the_papers(self, model, stiffness=None) -> bool:
                return False

        return ConvergedParts(**values)
    return Parts(**values)


def options(*decorators):
    """The decorators as one, applied in the order written."""

    def apply(f):
        for d in reversed(decorators):
            f = d(f)
        return f

    return apply


body_options = options(
    click.option(
        "--radius", "-r", type=Quantity("radius"), required=True, help="Radius R of body a (m; e.g. 0.03, 3cm, 30mm)."
    ),
    click.option(
        "--density",
        type=Quantity("density"),
        default=DEFAULT_DENSITY,
        show_default=True,
        help="Density ρ (kg/m3; e.g. 7.8g/cm3).",
    ),
    click.option(
        "--youngs",
        type=Quantity("youngs"),
        default=DEFAULT_YOUNGS,
        show_default=True,
        help="Young's modulus E (Pa; e.g. 210GPa).",
    ),
    click.option(
        "--poisson",
        type=Quantity("poisson"),
        default=DEFAULT_POISSON,
        show_default=True,
        help=f"Poisson's ratio ν, {LIMITS['poisson'].describe()}.",
    ),
    click.option(
        "--restitution",
        type=Quantity("restitution"),
        default=DEFAULT_RESTITUTION,
        show_default=True,
        help=f"Coefficient of restitution ζ, {LIMITS['restitution'].describe()}.",
    ),
    click.option(
        "--radius-b", type=Quantity("radius_b"), default=None, help="Radius of body b (m); default: --radius."
    ),
    click.option(
        "--density-b", type=Quantity("density_b"), default=None, help="Density of body b (kg/m3); default: --density."
    ),
    click.option(
        "--youngs-b",
        type=Quantity("youngs_b"),
        default=None,
        help="Young's modulus of body b (Pa); default: --youngs (with --wall: rigid).",
    ),
    click.option(
        "--poisson-b", type=Quantity("poisson_b"), default=None, help="Poisson's ratio of body b; default: --poisson."
    ),
    click.option(
        "--wall", is_flag=True, help="Body b is a flat wall (infinite radius and mass; rigid unless --youngs-b)."
    ),
    click.option(
        "--wall-radius",
        type=Quantity("wall_radius"),
        default=None,
        help="With --wall: the wall is curved, of this radius of curvature at the contact (m; negative: concave, "
        "the particle inside it), and R* = R·R_w/(R + R_w). LAMMPS' region walls pass −2r inside a cylinder "
        "of radius r, +2r outside it, −r or +r for a sphere (check's verify commands carry it).",
    ),
    click.option(
        "--fixed-b",
        is_flag=True,
        help="Body b is a sphere held fixed: its own radius and material, infinite mass (m* = m of body a).",
    ),
)

PAIR_OPTIONS = (
    "radius",
    "density",
    "youngs",
    "poisson",
    "radius_b",
    "density_b",
    "youngs_b",
    "poisson_b",
    "wall",
    "fixed_b",
    "wall_radius",
)


def pair_from(opts: dict):
    """The pair of the body options (removed from ``opts``); the rules are :func:`dtcalc.bodies.make_pair`'s."""
    return make_pair(**{name: opts.pop(name) for name in PAIR_OPTIONS})


def error_option(help_text: str = "Accepted error α in the restitution, percent (5 or 5%)."):
    return click.option("--error", type=Quantity("error"), default=DEFAULT_ERROR, show_default=True, help=help_text)


class RayleighLimit(click.ParamType):
    """``--rayleigh-limit F``: a fraction of the Rayleigh time > 0, or ``none``."""

    name = "fraction"

    def convert(self, value, param, ctx):
        if value is None or isinstance(value, float):
            return value
        if str(value).strip().lower() == "none":
            return "none"
        try:
            number = float(value)
        except ValueError:
            self.fail(f"{value!r} is not a number or 'none'", param, ctx)
        if not LIMITS["rayleigh_limit"].allows(number):
            self.fail(f"{value} is not allowed; it must be {LIMITS['rayleigh_limit'].describe()} or 'none'", param, ctx)
        return number

    def get_metavar(self, param, ctx=None):
        return "F|none"


def rayleigh_limit_option(default_text: str):
    """``--rayleigh-limit``: the cap F·T_R of the recommended step (None: the command's default)."""
    return click.option(
        "--rayleigh-limit",
        type=RayleighLimit(),
        default=None,
        help=f"Cap the recommended step at F × the Rayleigh time; default {default_text}; 'none': no cap.",
    )


def rayleigh_limit_value(option, deck_fraction=None):
    """The F of ``--rayleigh-limit``: None for 'none', the deck's own fraction or 0.4 by default."""
    if option == "none":
        return None
    if option is None:
        from ..limits import DEFAULT_RAYLEIGH_LIMIT

        return DEFAULT_RAYLEIGH_LIMIT if deck_fraction is None else deck_fraction
    return option


def format_option(record_class: type):
    """``--format`` with the formats :mod:`dtcalc.output` can render a ``record_class`` record in."""
    from ..output import formats_of

    return click.option(
        "--format",
        "-f",
        "fmt",
        type=click.Choice(formats_of(record_class)),
        default="table",
        show_default=True,
        help="Output format.",
    )


def velocity_option(required: bool = False, help_text: str | None = None):
    # no default at all when required: click takes an explicit default=None as given
    default = {} if required else {"default": None}
    return click.option(
        "--velocity",
        "-v",
        type=Quantity("velocity"),
        required=required,
        help=help_text or "Relative impact velocity V_rel (m/s; e.g. 0.5, 50cm/s).",
        **default,
    )


stiffness_option = click.option(
    "--stiffness",
    "-k",
    type=Quantity("stiffness"),
    default=None,
    help="Linear model: your effective normal stiffness Kⁿ (N/m, eq 8; e.g. LAMMPS hooke's kn). The contact "
    "time is then its damped half period; default: eq 12's Rayleigh time.",
)


INTEGRATOR_HELP = (
    "Integrator of the simulation: euler (the paper's scheme), symplectic-euler, or verlet "
    "(velocity Verlet, as LAMMPS/LIGGGHTS fix nve/sphere)."
)


def integrator_option(default: str, help_text: str = INTEGRATOR_HELP):
    """``--integrator`` (imports the engine, hence numpy: for the commands that simulate)."""
    from ..sim.integrators import INTEGRATORS

    return click.option(
        "--integrator", "-i", type=click.Choice(INTEGRATORS), default=default, show_default=True, help=help_text
    )


def onset_phases_option(default, help_text: str):
    """``--onset-phases N``: the contact onsets φ = k/N a command simulates (a default of None: one run)."""
    return click.option(
        "--onset-phases",
        type=count("onset_phases"),
        default=default,
        show_default=default is not None,
        help=help_text,
    )


paper_setting_option = click.option(
    "--paper-setting",
    is_flag=True,
    help="Simulate the collision the paper presumably did, at the free pair's step: Hertz–Mindlin one ball "
    "against a fixed ball (m* = m), linear with Kⁿ from the eq 12 time and the full mass.",
)


def oblique_options(angles: bool = False):
    """The options of a frictional oblique impact (verify: --angle; solve: --angles)."""
    angle = (
        click.option(
            "--angles",
            default=None,
            metavar="LIST",
            help="Impact angles (degrees from the normal) judged with --friction, comma-separated; default 0,5,…,85.",
        )
        if angles
        else click.option(
            "--angle",
            type=Quantity("angle"),
            default=0.0,
            show_default=True,
            help=f"Impact angle θ from the normal, degrees {LIMITS['angle'].describe()}; the normal speed is v·cos θ.",
        )
    )
    return options(
        angle,
        click.option(
            "--friction",
            type=Quantity("friction"),
            default=0.0,
            show_default=True,
            help="Coulomb friction μ of the contact; with μ > 0 the tangential response (spin) is judged too.",
        ),
        click.option(
            "--spin-a", type=Quantity("spin"), default=0.0, show_default=True, help="Spin of body a before (rad/s)."
        ),
        click.option(
            "--spin-b", type=Quantity("spin"), default=0.0, show_default=True, help="Spin of body b before (rad/s)."
        ),
        click.option(
            "--tangential",
            type=click.Choice(TANGENTIAL_MODEL_NAMES),
            default="history",
            show_default=True,
            help="The tangential part: LIGGGHTS' tangential history (EDEM's no-slip, k_t and γ_t of the normal "
            "model), or LAMMPS' linear_history, mindlin, linear_nohistory with their kt "
            "(--tangential-stiffness) and xγt (--tangential-damping-ratio).",
        ),
        click.option(
            "--sliding",
            type=click.Choice(["liggghts", "lammps", "gran"]),
            default=None,
            help="The Coulomb cut: LIGGGHTS' (the spring cut at μ|Fⁿ|; default with --tangential history), "
            "LAMMPS pair granular's (the damped force cut at μ|Fⁿ|; default with LAMMPS' parts), or LAMMPS "
            "gran/hooke/history's and gran/hertz/history's (gran).",
        ),
        click.option(
            "--tangential-stiffness",
            type=Quantity("tangential_stiffness"),
            default=None,
            help="history: k_t of a linear model (N/m; default (2/7)·Kⁿ), or k_t/√δ of Hertz–Mindlin "
            "(default 8·G*·√R*). LAMMPS' parts: kt (N/m; mindlin: Pa, k_t = kt·a).",
        ),
        click.option(
            "--tangential-damping",
            type=Quantity("tangential_damping"),
            default=None,
            help="history: γ_t of a linear model (N·s/m; default Cⁿ/2).",
        ),
        click.option(
            "--tangential-damping-ratio",
            type=Quantity("tangential_damping"),
            default=None,
            help="LAMMPS' parts: xγt, γ_t as a multiple of the normal dashpot (default 0).",
        ),
        tangential_criterion_option(),
    )


def tangential_criterion_option():
    """--tangential-criterion: what judges the tangential response beside α."""
    return click.option(
        "--tangential-criterion",
        type=click.Choice(["rebound", "coulomb"]),
        default="rebound",
        show_default=True,
        help="With friction, judge the rebound error ε = |Δv′|/|v′| (the velocity a collision hands back to the "
        "flow), or coulomb: the tangential impulse's error on the Coulomb scale, α_t = |ΔJ_t|/(μ|J_n|), for "
        "grazing hits where wear is the question.",
    )


def parse_angles(text: str | None):
    """``--angles 0,10,20`` as floats (degrees), each checked; None for the default."""
    if text is None:
        return None
    values = []
    for part in text.split(","):
        try:
            values.append(float(part))
        except ValueError:
            raise click.BadParameter(f"{part.strip()!r} is not a number of degrees", param_hint="'--angles'") from None
        if not LIMITS["angle"].allows(values[-1]):
            raise click.BadParameter(
                f"{part.strip()} is not allowed; every angle must be {LIMITS['angle'].describe()}",
                param_hint="'--angles'",
            )
    return values


def obliquity_from(opts: dict, angle=None):
    """The :class:`dtcalc.studies.Obliquity` of the oblique options (removed from ``opts``); with one of
    LAMMPS' tangential parts (``--tangential``), one whose tangential law is that part
    (:func:`dtcalc.decks.models.obliquity_of`)."""
    from ..decks.models import obliquity_of

    model, ratio = opts.pop("tangential"), opts.pop("tangential_damping_ratio")
    values = dict(
        angle=opts.pop("angle", 0.0) if angle is None else angle,
        friction=opts.pop("friction"),
        spin_a=opts.pop("spin_a"),
        spin_b=opts.pop("spin_b"),
        sliding=opts.pop("sliding"),
        stiffness=opts.pop("tangential_stiffness"),
        damping=opts.pop("tangential_damping"),
        criterion=opts.pop("tangential_criterion"),
    )
    try:
        return obliquity_of(model, ratio, **values)
    except ConflictingInputs as exc:
        raise click.BadParameter(exc.allowed, param_hint=f"'--{exc.quantity.replace('_', '-')}'") from None


def simulation_options(default_integrator: str):
    """Options shared by the commands that run the collision engine."""
    from ..relations import LINEAR_DEFAULT_VELOCITY

    return options(
        velocity_option(
            help_text=f"Relative impact velocity (m/s); required for hertz, default {LINEAR_DEFAULT_VELOCITY:g} m/s "
            "for linear (whose error does not depend on it)."
        ),
        integrator_option(default_integrator),
        contact_end_option(),
        stiffness_option,
        max_steps_option(),
    )


def contact_end_option():
    """``--contact-end``: when a contact ends (the overlap's zero, or LIGGGHTS' limitForce)."""
    from ..sim.headon import CONTACT_ENDS

    return click.option(
        "--contact-end",
        type=click.Choice(CONTACT_ENDS),
        default="overlap",
        show_default=True,
        help="End of contact: when the overlap returns to 0 (the paper), or as soon as the normal "
        "force would be attractive (LIGGGHTS limitForce).",
    )


def max_steps_option():
    """``--max-steps``: the step budget of one collision."""
    from ..sim.headon import DEFAULT_MAX_STEPS

    return click.option(
        "--max-steps",
        type=count("max_steps"),
        default=DEFAULT_MAX_STEPS,
        show_default=True,
        help="Budget of steps per collision; refused up front when the contact would need more.",
    )


__all__ = [
    "LAW_MODEL",
    "MODEL",
    "OutputPath",
    "Quantity",
    "body_options",
    "contact_end_option",
    "count",
    "error_option",
    "format_option",
    "integrator_option",
    "law_options",
    "max_steps_option",
    "oblique_options",
    "obliquity_from",
    "onset_phases_option",
    "options",
    "pair_from",
    "paper_setting_option",
    "parse_angles",
    "parts_from",
    "quiet_option",
    "simulation_options",
    "stiffness_option",
    "tangential_criterion_option",
    "velocity_option",
]
