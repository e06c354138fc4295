"""The paper's studies redone: ``fit``, ``compare``, ``scale`` and ``figure``."""

from __future__ import annotations

import click

from ..bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_YOUNGS, Body
from ..files import write_atomically
from ..output import render
from ..studies import (
    FIGURE_NUMBERS,
    FIT_C_MAX,
    FIT_C_MIN,
    FIT_POINTS,
    PAPER_RADIUS,
    VERIFY_INTEGRATOR,
    Comparison,
    Fit,
    Scaling,
)
from ..studies import compare as run_compare
from ..studies import figure as figure_data
from ..studies import fit as run_fit
from ..studies import oblique as run_oblique
from ..studies import scale as run_scale
from ..studies.tangential import AngleTable
from . import Command
from .console import Progress, emit, quiet_option, warn
from .params import (
    MODEL,
    OutputPath,
    Quantity,
    body_options,
    count,
    error_option,
    format_option,
    integrator_option,
    oblique_options,
    obliquity_from,
    onset_phases_option,
    pair_from,
    paper_setting_option,
    parse_angles,
    simulation_options,
    stiffness_option,
    velocity_option,
)
from .steps import check_speed

PLOT_HINT = (
    "--png needs matplotlib, the plot extra: pip install 'dtcalc[plot]' "
    "(or, from a clone of dtcalc, pip install '.[plot]')"
)


@click.command(cls=Command)
@click.argument("model", type=MODEL)
@body_options
@simulation_options(VERIFY_INTEGRATOR)
@click.option(
    "--c-min", type=Quantity("c_dt"), default=FIT_C_MIN, show_default=True, help="Smallest C_ΔT of the sweep."
)
@click.option("--c-max", type=Quantity("c_dt"), default=FIT_C_MAX, show_default=True, help="Largest C_ΔT of the sweep.")
@click.option(
    "--points",
    type=count("points"),
    default=FIT_POINTS,
    show_default=True,
    help="Number of C_ΔT values, evenly spaced.",
)
@onset_phases_option(
    None, "Take each point's α as the mean over N contact onsets (default: the touching start, as the paper)."
)
@paper_setting_option
@format_option(Fit)
@quiet_option
def fit(model, fmt, restitution, **opts):
    """Redo the paper's fit: sweep C_ΔT, simulate, fit α = a·C_ΔT + b.

    The sweep runs as one batch of collisions (touching start). Prints a, b, R², the resulting
    Δt(α) relation in the form of eq 22 (linear) or eq 23 (Hertz–Mindlin) and the paper's constants
    beside it. Warns when the straight line fits badly (R² < 0.95): velocity Verlet's α is not a
    straight line in C_ΔT. `--format csv` prints the simulated points.
    """
    pair = pair_from(opts)
    check_speed(model, pair, opts.get("velocity"))
    with Progress("simulating the sweep") as bar:
        result = run_fit(model, pair, restitution=restitution, progress=bar, **opts)
    if result.fits_badly:
        warn(
            f"the straight line fits badly (R² = {result.r2:.3f} < 0.95) [{result.integrator}]: α is not "
            "linear in C_dt for this integrator; use `dtcalc solve` for the step"
        )
    emit(render(result, fmt))


@click.command(cls=Command)
@click.argument("number", type=click.Choice([str(n) for n in FIGURE_NUMBERS]), metavar="{3|4|5|6|7|oblique}")
@click.option("--csv", "csv_path", type=OutputPath(), default=None, help="Write the figure's data to this CSV file.")
@click.option(
    "--png",
    "png_path",
    type=OutputPath(),
    default=None,
    help="Draw the figure to this PNG file (needs the plot extra: pip install 'dtcalc[plot]', or "
    "pip install '.[plot]' from a clone).",
)
@error_option("Accepted error α for the step figures 5–7 (%).")
@integrator_option(VERIFY_INTEGRATOR, "Integrator of the simulated points of figures 3 and 4.")
@click.option(
    "--points", type=count("points"), default=FIT_POINTS, show_default=True, help="Simulated points of figures 3 and 4."
)
@paper_setting_option
@quiet_option
def figure(number, csv_path, png_path, error, integrator, points, paper_setting):
    """The data of the paper's figure 3, 4, 5, 6 or 7, as CSV and as a PNG.

    3 and 4: α against C_ΔT (linear, Hertz–Mindlin; simulated, fitted and the paper's line; with
    --paper-setting also the paper's presumed collision, simulated and fitted: three lines); 5: Δt
    against R (linear; 3–10 cm real and 20 cm–1 m scaled); 6: Δt against v for several R
    (Hertz–Mindlin, 0.5–10 m/s); 7: the ratio of the Hertz–Mindlin to the linear step against v;
    oblique: at the step the normal-only solve gives for --error (μ = 0.3), α and α_t against the
    impact angle, and the normalised recoil Ψ₂ against the normalised incidence Ψ₁ (simulated,
    converged and rigid), as in the oblique-impact benchmarks.
    Table 1 material, R = 3 cm, v = 0.5 m/s where not varied. Without --csv or --png the CSV goes
    to stdout. Files are written whole or not at all.
    """
    if png_path is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise click.UsageError(PLOT_HINT) from None
    if paper_setting and number not in ("3", "4"):
        raise click.UsageError("--paper-setting applies to figures 3 and 4 (the simulated ones)")
    which = number if number == "oblique" else int(number)
    data = figure_data(which, error=error, integrator=integrator, points=points, paper_setting=paper_setting)
    text = render(data, "csv")
    if png_path is not None:
        import io

        from ..plotting import draw_figure

        buf = io.BytesIO()
        draw_figure(data).savefig(buf, format="png", dpi=150)
        write_atomically(png_path, buf.getvalue())
    if csv_path is not None:
        write_atomically(csv_path, text)
    if csv_path is None and png_path is None:
        emit(text)


@click.command(cls=Command)
@body_options
@error_option()
@velocity_option(required=True)
@click.option(
    "--dt",
    type=Quantity("dt"),
    default=None,
    help="A step (s) to judge: its fraction of every criterion's time and its simulated α.",
)
@stiffness_option
@format_option(Comparison)
@quiet_option
def compare(fmt, velocity, error, dt, stiffness, restitution, **opts):
    """Every time-step criterion of the DEM codes for the same particles, side by side.

    The paper's eq 22 and 23 steps, the Rayleigh time and the fractions of it that EDEM, LIGGGHTS,
    Lethe, MUSEN and COMSOL users apply, the textbook Hertz time (and LIGGGHTS' as coded: the full
    particle mass and v = 2·v_max make it 4^(1/5) = 1.32 × the textbook value for equal spheres),
    Yade's P-wave and global-stiffness steps, MercuryDPM's and MFiX's t_c/50, Kratos', PyGran's, and
    the stability limit of the damped linear spring. With --dt: that step as a fraction of each
    criterion's time, and its simulated α for each integrator and both models.
    """
    pair = pair_from(opts)
    check_speed("hertz", pair, velocity)  # compare judges the Hertz–Mindlin step too
    result = run_compare(pair, velocity, error=error, restitution=restitution, stiffness=stiffness, dt=dt)
    emit(render(result, fmt))


@click.command(cls=Command)
@click.option(
    "--radius", "-r", type=Quantity("radius"), default=None, help="Radius now (m); needed with --to-radius only."
)
@click.option("--to-radius", type=Quantity("radius"), default=None, help="Radius after scaling (m).")
@click.option(
    "--youngs", type=Quantity("youngs"), default=DEFAULT_YOUNGS, show_default=True, help="Young's modulus now (Pa)."
)
@click.option("--to-youngs", type=Quantity("youngs"), default=None, help="Young's modulus after (Pa).")
@click.option(
    "--density", type=Quantity("density"), default=DEFAULT_DENSITY, show_default=True, help="Density now (kg/m3)."
)
@click.option("--to-density", type=Quantity("density"), default=None, help="Density after (kg/m3).")
@click.option(
    "--velocity", "-v", type=Quantity("velocity"), default=0.5, show_default=True, help="Impact velocity now (m/s)."
)
@click.option("--to-velocity", type=Quantity("velocity"), default=None, help="Impact velocity after (m/s).")
@click.option(
    "--poisson", type=Quantity("poisson"), default=DEFAULT_POISSON, show_default=True, help="Poisson's ratio ν."
)
@error_option()
@format_option(Scaling)
@quiet_option
def scale(fmt, radius, youngs, density, velocity, poisson, error, **targets):
    """How much larger the step becomes when R, E, ρ or v change, for both models.

    Δt ∝ R for both models; ∝ E^(-1/2)·ρ^(1/2) for the linear model (eq 22); ∝ E^(-2/5)·ρ^(2/5)·v^(-1/5)
    for Hertz–Mindlin (eq 23). The paper's cases: R 5 cm → 1 m ×20, 3 cm → 1 m ×33.3; E 210 GPa →
    2.1 MPa ×316.2 (linear) and ×100 (Hertz–Mindlin).
    """
    if radius is None:
        if targets["to_radius"] is not None:
            raise click.UsageError("--to-radius needs --radius (the radius now)")
        radius = PAPER_RADIUS  # the factors of E, ρ and v do not depend on R (Δt ∝ R)
    result = run_scale(Body(radius, density, youngs, poisson), velocity, error=error, **targets)
    emit(render(result, fmt))


@click.command(cls=Command)
@click.argument("model", type=MODEL)
@body_options
@error_option("Accepted error α: the step judged is the paper's for it, unless --dt.")
@click.option("--dt", type=Quantity("dt"), default=None, help="The step to judge (s); default: eq 22/23's for --error.")
@simulation_options("verlet")
@onset_phases_option(1, "Judge the worst of N contact onsets at each angle (1: the touching start).")
@oblique_options(angles=True)
@format_option(AngleTable)
@quiet_option
def oblique(model, fmt, restitution, angles, **opts):
    """The whole contact at one step, over impact angles: friction, rotation, spin.

    A table over impact angles (default 0, 5, …, 85° from the normal) of the normal and tangential
    restitution, the rebound angle, the spin of body a after, the normal error α and the tangential
    error α_t of the step (the error of the tangential impulse as a fraction of μ·|J_n|), each beside
    the collision converged in the step and the rigid-body Coulomb limit (solid spheres: the slip
    stopped, or μ(1 + e)·v_n of sliding). Needs --friction.
    `--format value` prints the worst judged error max(α, α_t) over the angles (%) alone.
    """
    from .console import Progress

    pair = pair_from(opts)
    obliquity = obliquity_from(opts, angle=0.0)
    with Progress("simulating the angles") as bar:
        result = run_oblique(
            model, pair, restitution=restitution, obliquity=obliquity, angles=parse_angles(angles), progress=bar,
            **opts,
        )  # fmt: skip
    emit(render(result, fmt))
