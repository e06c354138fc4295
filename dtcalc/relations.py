"""The paper: contact times and error-targeted time steps (eqs 12, 17–23).

All times are in seconds; ``error`` is α in percent (5 means 5 %). Where dtcalc reads
the paper in a way the printed text does not spell out, a comment says so; the reasons
are in the project's reading notes (docs/reading-notes.md).

>>> from dtcalc.bodies import Body, Pair
>>> pair = Pair(Body(radius=0.03))
>>> f"{hertz_step(pair, velocity=0.5, error=5).dt:.5g}"
'2.3426e-06'
>>> f"{linear_step(pair, error=5).dt:.5g}"
'2.0486e-07'
"""

from __future__ import annotations

import math

from ._record import Record
from .bodies import DEFAULT_RESTITUTION, Body, Pair, pair_fields, shear_modulus
from .contact import (
    critical_step,
    damped_spring_critical_step,
    damping_ratio,
    hertz_coefficients,
    linear_contact_duration,
    linear_stiffness_for_contact_time,
)
from .errors import InvalidInput, OutOfNumericRange
from .limits import DEFAULT_RAYLEIGH_LIMIT, LIMITS, check
from .units import as_text

MODELS = ("linear", "hertz")
DEFAULT_ERROR = 5.0  # %, the error α when none is given
LINEAR_DEFAULT_VELOCITY = 1.0  # m/s: the linear step does not depend on it; it sets the simulated impact only

# Fitted constants of eqs 22 and 23: α = slope·C_ΔT − offset, read off eqs 22/23.
LINEAR_FIT = (841.25, 0.3776)  # eq 22: C_ΔT = (0.3776 + α)/841.25
HERTZ_FIT = (142.049, 0.3854)  # eq 23: Δt = B·(0.3854 + α)/142.049
HERTZ_TIME_FACTOR = 2.9432  # eq 17: ΔT = 2.9432·B
# The ranges the paper studied: inputs outside them are warned about.
STUDIED_RADIUS = (0.03, 1.0)  # m
STUDIED_VELOCITY = (0.5, 10.0)  # m/s
FITTED_C_DT = (0.001, 0.05)  # the C_ΔT sweep of the paper's fit (and of `fit`'s defaults)
FEW_STEPS_C_DT = 0.2  # C_ΔT at and above which a contact has fewer than 5 steps: warned about


def rayleigh_time(radius, density, youngs, poisson):
    """T_R = πR√(ρ/G)/(0.1631ν + 0.8766), s (eq 12): the linear model's contact time."""
    g = shear_modulus(youngs, poisson)
    return math.pi * radius * (density / g) ** 0.5 / (0.1631 * poisson + 0.8766)  # eq 12


def body_rayleigh_time(body: Body):
    """Eq 12 for one body."""
    return rayleigh_time(body.radius, body.density, body.youngs, body.poisson)


def pair_rayleigh_time(pair: Pair):
    """Eq 12 for a pair: the smaller of the two particles' values (a wall: body a only).

    Eq 12 depends on one particle; for an unequal pair the smaller value governs, as
    EDEM and LIGGGHTS take it (reading notes).
    """
    t_a = body_rayleigh_time(pair.a)
    if pair.is_wall or pair.is_equal:
        return t_a
    t_b = body_rayleigh_time(pair.b)
    try:
        return min(t_a, t_b)
    except ValueError:  # arrays (batch): elementwise
        import numpy

        return numpy.minimum(t_a, t_b)


def hertz_base(effective_mass, effective_radius, effective_modulus, velocity):
    """B = ((225/512)·m*²/(R*·E*²·v))^{1/5}, s.

    For two equal spheres B equals the paper's (25γm²/(64·V_rel))^{1/5} (eqs 17, 18);
    written with effective quantities it serves unequal pairs and walls (reading notes).
    """
    return (225.0 / 512.0 * effective_mass**2 / (effective_radius * effective_modulus**2 * velocity)) ** 0.2


def paper_hertz_base(radius, density, youngs, poisson, velocity):
    """(25γm²/(64·V_rel))^{1/5} as printed (eqs 17, 18), two equal spheres, s.

    γ = 9/(16R)·((1 − ν)/G)² (eq 18); the fifth root, where the text prints √ (reading notes).
    """
    g = shear_modulus(youngs, poisson)
    gamma = 9.0 / (16.0 * radius) * ((1.0 - poisson) / g) ** 2  # eq 18
    mass = 4.0 / 3.0 * math.pi * radius**3 * density
    return (25.0 * gamma * mass**2 / (64.0 * velocity)) ** 0.2  # eq 17 (fifth root)


def pair_hertz_base(pair: Pair, velocity):
    """B of :func:`hertz_base` for ``pair`` at the impact speed ``velocity`` (m/s), s."""
    return hertz_base(pair.effective_mass, pair.effective_radius, pair.effective_modulus, velocity)


def hertz_contact_time(pair: Pair, velocity):
    """ΔT = 2.9432·B, s (eq 17 as published; 2^{-1/5} shorter than the textbook time)."""
    return HERTZ_TIME_FACTOR * pair_hertz_base(pair, velocity)  # eq 17


def hertz_max_overlap(effective_mass, effective_radius, effective_modulus, velocity):
    """δ_max = (15 m* v²/(16 E* √R*))^{2/5}, m: the peak overlap of an undamped Hertz contact."""
    return (15.0 * effective_mass * velocity**2 / (16.0 * effective_modulus * effective_radius**0.5)) ** 0.4


def check_overlap(pair: Pair, velocity, name: str = "velocity"):
    """``velocity`` if the peak overlap of the pair's Hertz impact at that speed, δ_max (above), is within
    the limit of ``LIMITS["overlap_fraction"]`` of R*; else :class:`InvalidInput` naming ``name``.

    The limit of a speed typed for a Hertz impact (the commands check it); the paper's relations and a
    deck's judging take what they are given."""
    limit = LIMITS["overlap_fraction"]
    try:
        overlap = hertz_max_overlap(pair.effective_mass, pair.effective_radius, pair.effective_modulus, velocity)
        fraction = overlap / pair.effective_radius
    except ArithmeticError:
        overlap = fraction = math.inf
    if limit.allows(fraction):
        return velocity
    raise InvalidInput(
        name,
        as_text(velocity, "m/s"),
        f"the peak overlap of the impact, δ_max = (15m*v²/(16E*√R*))^(2/5) = {overlap:.3g} m, is {fraction:.3g} × R*; "
        f"it must be <= {limit.at_most:g} × R*: {limit.reason}",
    )


def textbook_hertz_contact_time(pair: Pair, velocity):
    """2.9432·δ_max/v = 2.8683·(m*²/(R*·E*²·v))^{1/5}, s: the textbook Hertz contact time."""
    d = hertz_max_overlap(pair.effective_mass, pair.effective_radius, pair.effective_modulus, velocity)
    return HERTZ_TIME_FACTOR * d / velocity


def linear_c_dt(error):
    """C_ΔT of eq 22 for the error α (%): (0.3776 + α)/841.25."""
    slope, offset = LINEAR_FIT
    return (offset + error) / slope  # eq 22 / eq 21


def hertz_c_dt(error):
    """C_ΔT of eq 23 for the error α (%): (0.3854 + α)/(142.049·2.9432)."""
    slope, offset = HERTZ_FIT
    return (offset + error) / (slope * HERTZ_TIME_FACTOR)  # eq 23 / eq 21


def c_dt_for(model: str, error):
    """C_ΔT of eq 22 (linear) or eq 23 (hertz) for the error α (%)."""
    return paper_fit(model).c_dt(error)


def hertz_dt(base, error):
    """Δt = B·(0.3854 + α)/142.049, s (eq 23), from the base B (s) of :func:`hertz_base`."""
    slope, offset = HERTZ_FIT
    return base * (offset + error) / slope  # eq 23


def linear_dt(contact_time, error):
    """Δt = T_R·(0.3776 + α)/841.25, s (eq 22), from the eq 12 contact time T_R (s)."""
    return contact_time * linear_c_dt(error)  # eq 22


def paper_error(model: str, c_dt):
    """The α (%) eq 22 (linear) or eq 23 (hertz) predicts at the fraction C_ΔT."""
    return paper_fit(model).error(c_dt)


class PaperFit(Record):
    """The paper's fit attached to one of its two contact models: α = slope·(time_factor·C_ΔT) − offset,
    read off eq 22 (linear: time_factor 1, C_ΔT of the eq 12 time) or eq 23 (Hertz–Mindlin: the slope
    of Δt/B, time_factor 2.9432 = ΔT/B of eq 17). ``equation`` names it, ``title`` heads its table,
    ``relation`` writes Δt(α) with an offset and divisor filled in."""

    _fields = ("model", "slope", "offset", "time_factor", "equation", "title", "relation_form")
    __slots__ = _fields

    def c_dt(self, error):
        """C_ΔT for the error α (%) (eq 22 or 23 with eq 21)."""
        return (self.offset + error) / (self.slope * self.time_factor)

    def error(self, c_dt):
        """α (%) the line predicts at C_ΔT."""
        return self.slope * self.time_factor * c_dt - self.offset

    @property
    def c_dt_slope(self) -> float:
        """dα/dC_ΔT of the paper's line (%)."""
        return self.slope * self.time_factor

    def divisor_of(self, c_dt_slope: float) -> float:
        """The divisor of the Δt(α) relation of a line of slope ``c_dt_slope`` in C_ΔT."""
        return c_dt_slope / self.time_factor

    def relation(self, offset, divisor) -> str:
        return self.relation_form.format(offset=offset, divisor=divisor)

    def times(self, pair: Pair, velocity, error):
        """(contact time, step) in s, as :func:`linear_step` and :func:`hertz_step` compute them (floats or
        arrays): eq 12 and eq 22, or eq 17 and eq 23."""
        if self.time_factor == 1.0:
            contact_time = pair_rayleigh_time(pair)
            return contact_time, linear_dt(contact_time, error)
        base = pair_hertz_base(pair, velocity)
        return HERTZ_TIME_FACTOR * base, hertz_dt(base, error)


PAPER_FITS = {
    "linear": PaperFit(
        "linear", *LINEAR_FIT, 1.0, "eq 22", "Linear spring–dashpot time step (eq 22)",
        "Δt = πR√(ρ/G)·({offset} + α)/((0.1631ν + 0.8766)·{divisor})",
    ),
    "hertz": PaperFit(
        "hertz", *HERTZ_FIT, HERTZ_TIME_FACTOR, "eq 23", "Hertz–Mindlin time step (eq 23)",
        "Δt = B·({offset} + α)/{divisor}",
    ),
}  # fmt: skip


def paper_fit(model: str) -> PaperFit:
    """The paper's fit of ``model`` ("linear" or "hertz")."""
    return PAPER_FITS[check_model(model)]


class StepResult(Record):
    """The step the paper gives for a pair, a model and an accepted error.

    ``model`` "linear" or "hertz"; ``dt`` and ``contact_time`` in s; ``error`` α in %;
    ``velocity`` m/s (None for linear); ``stiffness`` the linear Kⁿ (N/m) the contact time
    was taken from, or None (eq 12); ``equation`` and ``contact_time_equation`` name the
    relations used.
    """

    _fields = (
        "model",
        "pair",
        "error",
        "contact_time",
        "dt",
        "restitution",
        "velocity",
        "equation",
        "contact_time_equation",
        "stiffness",
        "rayleigh_limit",
    )
    __slots__ = _fields
    _defaults = {"stiffness": None, "rayleigh_limit": DEFAULT_RAYLEIGH_LIMIT}  # noqa: RUF012

    @property
    def dt_accuracy(self) -> float:
        """The paper's step for the error (eq 22 or 23), s: what the study answers."""
        return self.dt

    @property
    def rayleigh_time(self) -> float:
        return pair_rayleigh_time(self.pair)

    @property
    def stability_limit(self) -> float:
        """The largest stable step of the paper's contact law (s); see :func:`paper_stability_limit`."""
        return paper_stability_limit(self.model, self.pair, self.restitution, self.velocity, self.stiffness)

    @property
    def limits(self) -> dict:
        """The candidates of the recommended step by what sets them (s)."""
        out = {"accuracy": self.dt, "stability": self.stability_limit}
        if self.rayleigh_limit is not None:
            out["rayleigh"] = self.rayleigh_limit * self.rayleigh_time
        return out

    @property
    def limit(self) -> str:
        """What governs the recommended step: "accuracy", "rayleigh" or "stability"."""
        limits = self.limits
        return min(limits, key=lambda k: (limits[k], k != "accuracy"))

    @property
    def dt_recommended(self) -> float:
        """min(the paper's step, F·T_R, the stability limit), s: the step to run in a packed bed."""
        return self.limits[self.limit]

    @property
    def c_dt(self) -> float:
        """C_ΔT = Δt/ΔT (eq 21): the constant of eq 22 or 23 for the error, exactly."""
        return c_dt_for(self.model, self.error)

    @property
    def steps_per_contact(self) -> float:
        return self.contact_time / self.dt

    @property
    def damping_ratio(self) -> float:
        return damping_ratio(self.restitution)

    def as_dict(self) -> dict:
        """Every field, SI units, snake_case keys (``None`` for an infinite wall quantity)."""
        pair = self.pair
        fields = {
            "model": self.model,
            **pair_fields(pair),
            "restitution": self.restitution,
            "velocity": self.velocity,
            "error": self.error,
            "shear_modulus": pair.a.shear_modulus,
            "mass": pair.a.mass,
            "effective_mass": pair.effective_mass,
            "effective_radius": pair.effective_radius,
            "effective_modulus": pair.effective_modulus,
            "damping_ratio": self.damping_ratio,
        }
        if self.stiffness is not None:
            fields["stiffness"] = self.stiffness
        fields.update(
            contact_time=self.contact_time,
            contact_time_equation=self.contact_time_equation,
            c_dt=self.c_dt,
            steps_per_contact=self.steps_per_contact,
            dt=self.dt,
            equation=self.equation,
            rayleigh_time=self.rayleigh_time,
            stability_limit=self.stability_limit,
            dt_accuracy=self.dt_accuracy,
            dt_recommended=self.dt_recommended,
            rayleigh_limit=self.rayleigh_limit,
            limit=self.limit,
        )
        return fields


def paper_stability_limit(model: str, pair: Pair, restitution, velocity=None, stiffness=None) -> float:
    """The largest stable step (s) of velocity Verlet (and symplectic Euler) for the paper's law of ``model``.

    (2/ω)(√(1 + ξ²) − ξ) with the stiffest the contact gets: for the linear model the spring Kⁿ (``stiffness``,
    else the one whose damped contact lasts eq 12's time) and ξ of eq 10; for Hertz–Mindlin the tangent
    stiffness (3/2)·k·√δ_max at the peak overlap of an undamped impact at ``velocity`` and the damping ratio
    there. The numbers of :meth:`dtcalc.models.Law.stability_limit`, without numpy (``hertz --format value``
    imports neither it nor the engine).
    """
    mass = pair.effective_mass
    if model == "linear":
        if stiffness is None:
            stiffness = linear_stiffness_for_contact_time(mass, pair_rayleigh_time(pair), restitution)
        return damped_spring_critical_step(stiffness, mass, restitution)
    k, c = hertz_coefficients(pair.effective_modulus, pair.effective_radius, mass, restitution)
    peak = hertz_max_overlap(mass, pair.effective_radius, pair.effective_modulus, velocity)
    tangent = 1.5 * k * peak**0.5
    return critical_step((tangent / mass) ** 0.5, c * peak**0.25 / (2.0 * (tangent * mass) ** 0.5))


def _checked(result: StepResult) -> StepResult:
    """The result if its step and contact time are positive finite numbers (else the inputs were too
    extreme for double precision)."""
    for name, what in (("dt", "the time step"), ("contact_time", "the contact time")):
        value = getattr(result, name)
        if not (0.0 < value < math.inf):
            raise OutOfNumericRange(f"{what} ({value!r} s)")
    pair = result.pair
    try:
        derived = {
            "mass": pair.a.mass,
            "effective mass": pair.effective_mass,
            "effective radius": pair.effective_radius,
            "effective modulus": pair.effective_modulus,
            "shear modulus": pair.a.shear_modulus,
        }
    except ArithmeticError:
        raise OutOfNumericRange("a derived quantity (mass, effective mass or modulus)") from None
    for what, value in derived.items():
        if not (0.0 < value < math.inf):
            raise OutOfNumericRange(f"the {what} ({value!r})")
    return result


def linear_step(
    pair: Pair,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    *,
    stiffness: float | None = None,
    rayleigh_limit: float | None = DEFAULT_RAYLEIGH_LIMIT,
) -> StepResult:
    """The linear spring–dashpot step for an accepted error (eq 22).

    Δt = C_ΔT·ΔT with C_ΔT = (0.3776 + α)/841.25.

    Parameters
    ----------
    pair : Pair
        The colliding bodies (:func:`dtcalc.bodies.make_pair`).
    error : float
        The accepted error α in the coefficient of restitution, % (5 means 5 %).
    restitution : float
        The coefficient of restitution ζ, in (0, 1].
    stiffness : float, optional
        Your effective normal stiffness Kⁿ, N/m (eq 8; LAMMPS ``hooke`` users have their
        own kn). The contact time is then that spring's damped half period
        π/√(Kⁿ/m* − (Cⁿ/2m*)²) instead of eq 12's Rayleigh time.
    rayleigh_limit : float or None
        F of the recommended step's cap F·T_R (None: no cap).

    Returns
    -------
    StepResult
        ``dt`` and ``contact_time`` in s, ``c_dt``, ``steps_per_contact``.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 12, 21, 22 (see :mod:`dtcalc.paper`).
    """
    check("error", error)
    check("restitution", restitution)
    try:
        if stiffness is None:
            contact_time, source = pair_rayleigh_time(pair), "eq 12"
        else:
            check("stiffness", stiffness)
            contact_time, source = linear_contact_duration(stiffness, pair.effective_mass, restitution), "t_c of Kⁿ"
        dt = contact_time * linear_c_dt(error)  # eq 21, 22
    except ArithmeticError:
        raise OutOfNumericRange("the contact time") from None
    result = StepResult(
        "linear", pair, error, contact_time, dt, restitution, None, "eq 22", source,
        stiffness=stiffness, rayleigh_limit=rayleigh_limit,
    )  # fmt: skip
    return _checked(result)


def hertz_step(
    pair: Pair,
    velocity: float,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    *,
    rayleigh_limit: float | None = DEFAULT_RAYLEIGH_LIMIT,
) -> StepResult:
    """The Hertz–Mindlin step for an accepted error (eq 23).

    Δt = B·(0.3854 + α)/142.049 with B = (25γm²/(64·V_rel))^{1/5}; the contact time is
    eq 17, ΔT = 2.9432·B.

    Parameters
    ----------
    pair : Pair
        The colliding bodies.
    velocity : float
        The relative impact velocity V_rel, m/s.
    error : float
        The accepted error α in the coefficient of restitution, %.
    restitution : float
        The coefficient of restitution ζ, in (0, 1].
    rayleigh_limit : float or None
        F of the recommended step's cap F·T_R (None: no cap).

    Returns
    -------
    StepResult
        ``dt`` and ``contact_time`` in s, ``c_dt``, ``steps_per_contact``.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 17, 18, 21, 23 (see :mod:`dtcalc.paper`); B for
    unequal pairs and walls: the reading notes (docs/reading-notes.md).
    """
    check("error", error)
    check("restitution", restitution)
    check("velocity", velocity)
    try:
        base = pair_hertz_base(pair, velocity)
        dt = hertz_dt(base, error)  # eq 23
        contact_time = HERTZ_TIME_FACTOR * base  # eq 17
    except ArithmeticError:
        raise OutOfNumericRange("the Hertz base B") from None
    result = StepResult(
        "hertz", pair, error, contact_time, dt, restitution, velocity, "eq 23", "eq 17", rayleigh_limit=rayleigh_limit
    )
    return _checked(result)


def check_model(model: str) -> str:
    if model not in MODELS:
        raise InvalidInput("model", model, "it must be 'linear' or 'hertz'")
    return model


def paper_law(model: str, pair: Pair, restitution, *, stiffness=None):
    """The paper's contact law of ``model`` ("linear" or "hertz") for ``pair`` (floats, or per-lane arrays).

    Linear: ``stiffness`` is the effective Kⁿ (N/m, eq 8) if given, else the Kⁿ whose damped
    contact lasts the eq 12 contact time (reading notes); damping eq 9. Hertz–Mindlin: eqs 13, 14.
    """
    from .models import NORMAL_MODELS, make_law

    check_model(model)
    check("restitution", restitution)
    linear = not NORMAL_MODELS[model].needs_velocity  # eq 12's time is the linear spring's
    if not linear and stiffness is not None:
        raise InvalidInput("stiffness", stiffness, "it applies to the linear model only")
    time = pair_rayleigh_time(pair) if linear and stiffness is None else None
    return make_law(model, pair, restitution=restitution, stiffness=stiffness, contact_time=time)


def step(
    model: str,
    pair: Pair,
    *,
    error=DEFAULT_ERROR,
    velocity=None,
    restitution=DEFAULT_RESTITUTION,
    stiffness=None,
) -> StepResult:
    """The paper's step for ``model`` ("linear" or "hertz"); ``stiffness`` is the linear model's only."""
    if paper_fit(model) is PAPER_FITS["linear"]:
        return linear_step(pair, error, restitution, stiffness=stiffness)
    if stiffness is not None:
        raise InvalidInput("stiffness", stiffness, "it applies to the linear model only")
    if velocity is None:
        raise InvalidInput("velocity", "missing", "the Hertz–Mindlin step needs the impact velocity (> 0 m/s)")
    return hertz_step(pair, velocity, error, restitution)


def few_steps_warning(c_dt: float) -> str | None:
    """The warning for a step of C_ΔT ≥ 0.2 (fewer than 5 steps per contact), else None."""
    if c_dt >= FEW_STEPS_C_DT:
        return f"C_dt = {c_dt:.3g} >= {FEW_STEPS_C_DT:g}: fewer than {1 / FEW_STEPS_C_DT:g} steps per contact"
    return None


def out_of_study_warnings(result: StepResult, *, step_checks: bool = True, impact=None, si: bool = True) -> list[str]:
    """Warnings for inputs outside what the paper studied; ``step_checks`` adds those about the
    error (C_ΔT outside the fitted range, C_ΔT ≥ 0.2). With an oblique ``impact`` (its ``velocity``
    and ``angle``), the step's velocity is the normal part of the speed given, and is named so. Not ``si``
    (a deck's lj units): the paper's radii and speeds, in SI, are no range to compare with."""
    warnings = []
    r = result.pair.a.radius
    lo, hi = STUDIED_RADIUS
    if si and not lo <= r <= hi:
        warnings.append(f"radius {r:g} m is outside the range the paper studied ({lo:g}–{hi:g} m)")
    v = result.velocity
    lo, hi = STUDIED_VELOCITY
    if si and v is not None and not lo <= v <= hi:
        what = f"velocity {v:g} m/s"
        if impact is not None and impact.angle:
            what = f"normal velocity v·cos θ = {v:g} m/s ({impact.velocity:g} m/s at {impact.angle:g}°)"
        warnings.append(f"{what} is outside the range the paper studied ({lo:g}–{hi:g} m/s)")
    if not step_checks:
        return warnings
    c = result.c_dt
    lo, hi = FITTED_C_DT
    if not lo <= c <= hi:
        warnings.append(
            f"error {result.error:g} % gives C_dt = {c:.4g}, outside the fitted range "
            f"C_dt {lo:g}–{hi:g}; the {result.equation} line is extrapolated"
        )
    few = few_steps_warning(c)
    if few:
        warnings.append(few)
    return warnings
