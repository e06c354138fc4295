"""Contact times and error-targeted time steps of the paper (eqs 12, 17–23).

All times are in seconds; ``error`` is α in percent (5 means 5 %).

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
from .bodies import DEFAULT_RESTITUTION, Body, Pair, shear_modulus
from .contact import damping_ratio
from .errors import InvalidInput, OutOfNumericRange
from .units import check_range

# Fitted constants of eqs 22 and 23: α = slope·C_ΔT − offset, read off eqs 22/23.
LINEAR_FIT = (841.25, 0.3776)  # eq 22: C_ΔT = (0.3776 + α)/841.25
HERTZ_FIT = (142.049, 0.3854)  # eq 23: Δt = B·(0.3854 + α)/142.049
HERTZ_TIME_FACTOR = 2.9432  # eq 17: ΔT = 2.9432·B
# The ranges the paper studied (SPEC §4): warn outside them.
STUDIED_RADIUS = (0.03, 1.0)  # m
STUDIED_VELOCITY = (0.5, 10.0)  # m/s
FITTED_C_DT = (0.001, 0.05)  # the C_ΔT sweep of the fit (`fit` defaults)


def rayleigh_time(radius, density, youngs, poisson):
    """T_R = πR√(ρ/G)/(0.1631ν + 0.8766), s (eq 12): the linear model's contact time."""
    g = shear_modulus(youngs, poisson)
    return math.pi * radius * (density / g) ** 0.5 / (0.1631 * poisson + 0.8766)  # eq 12


def body_rayleigh_time(body: Body):
    """Eq 12 for one body."""
    return rayleigh_time(body.radius, body.density, body.youngs, body.poisson)


def pair_rayleigh_time(pair: Pair):
    """Eq 12 for a pair: the smaller of the two particles' values (a wall: body a only)."""
    t_a = body_rayleigh_time(pair.a)
    if pair.is_wall or pair.b is pair.a:
        return t_a
    return min(t_a, body_rayleigh_time(pair.b))


def hertz_base(effective_mass, effective_radius, effective_modulus, velocity):
    """B = ((225/512)·m*²/(R*·E*²·v))^{1/5}, s (SPEC §1 reading notes).

    For two equal spheres B equals the paper's (25γm²/(64·V_rel))^{1/5} (eqs 17, 18).
    """
    return (225.0 / 512.0 * effective_mass**2 / (effective_radius * effective_modulus**2 * velocity)) ** 0.2


def paper_hertz_base(radius, density, youngs, poisson, velocity):
    """(25γm²/(64·V_rel))^{1/5} as printed (eqs 17, 18), two equal spheres, s.

    γ = 9/(16R)·((1 − ν)/G)² (eq 18); the fifth root, not the printed √ (SPEC §1).
    """
    g = shear_modulus(youngs, poisson)
    gamma = 9.0 / (16.0 * radius) * ((1.0 - poisson) / g) ** 2  # eq 18
    mass = 4.0 / 3.0 * math.pi * radius**3 * density
    return (25.0 * gamma * mass**2 / (64.0 * velocity)) ** 0.2  # eq 17 (fifth root)


def pair_hertz_base(pair: Pair, velocity):
    return hertz_base(pair.effective_mass, pair.effective_radius, pair.effective_modulus, velocity)


def hertz_contact_time(pair: Pair, velocity):
    """ΔT = 2.9432·B, s (eq 17 as published; 2^{-1/5} shorter than the textbook time)."""
    return HERTZ_TIME_FACTOR * pair_hertz_base(pair, velocity)  # eq 17


def hertz_max_overlap(effective_mass, effective_radius, effective_modulus, velocity):
    """δ_max = (15 m* v²/(16 E* √R*))^{2/5}, m: the peak overlap of an undamped Hertz contact."""
    return (15.0 * effective_mass * velocity**2 / (16.0 * effective_modulus * effective_radius**0.5)) ** 0.4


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


def hertz_dt(base, error):
    """Δt = B·(0.3854 + α)/142.049, s (eq 23), from the base B (s) of :func:`hertz_base`."""
    slope, offset = HERTZ_FIT
    return base * (offset + error) / slope  # eq 23


def linear_dt(contact_time, error):
    """Δt = T_R·(0.3776 + α)/841.25, s (eq 22), from the eq 12 contact time T_R (s)."""
    return contact_time * linear_c_dt(error)  # eq 22


def linear_error(c_dt):
    """α (%) that eq 22 predicts at the fraction C_ΔT: 841.25·C_ΔT − 0.3776."""
    slope, offset = LINEAR_FIT
    return slope * c_dt - offset


def hertz_error(c_dt):
    """α (%) that eq 23 predicts at the fraction C_ΔT: 142.049·2.9432·C_ΔT − 0.3854."""
    slope, offset = HERTZ_FIT
    return slope * HERTZ_TIME_FACTOR * c_dt - offset


class StepResult(Record):
    """The step the paper gives for a pair, a model and an accepted error.

    ``model`` "linear" or "hertz"; ``dt`` and ``contact_time`` in s; ``error`` α in %;
    ``velocity`` m/s (None for linear); ``c_dt`` = Δt/ΔT (eq 21); ``equation`` and
    ``contact_time_equation`` name the paper's equations used.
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
    )
    __slots__ = _fields

    @property
    def c_dt(self) -> float:
        """C_ΔT = Δt/ΔT (eq 21): the constant of eq 22 or 23 for the error, exactly."""
        return linear_c_dt(self.error) if self.model == "linear" else hertz_c_dt(self.error)

    @property
    def steps_per_contact(self) -> float:
        return self.contact_time / self.dt

    @property
    def damping_ratio(self) -> float:
        return damping_ratio(self.restitution)

    def quantities(self) -> list[tuple[str, str, object, str]]:
        """Every field as (key, what it is, value, SI unit), e.g. ("dt", "time step", 2.34e-06, "s")."""
        from .fields import label, si_unit

        return [(key, label(key), value, si_unit(key)) for key, value in self.as_dict().items()]

    def as_dict(self) -> dict:
        """Every field, SI units, snake_case keys (``None`` for an infinite wall quantity)."""
        return {
            "model": self.model,
            **pair_fields(self.pair),
            "restitution": self.restitution,
            "velocity": self.velocity,
            "error": self.error,
            "shear_modulus": self.pair.a.shear_modulus,
            "mass": self.pair.a.mass,
            "effective_mass": self.pair.effective_mass,
            "effective_radius": self.pair.effective_radius,
            "effective_modulus": self.pair.effective_modulus,
            "damping_ratio": self.damping_ratio,
            "contact_time": self.contact_time,
            "contact_time_equation": self.contact_time_equation,
            "c_dt": self.c_dt,
            "steps_per_contact": self.steps_per_contact,
            "dt": self.dt,
            "equation": self.equation,
        }


def _finite_or_none(x):
    return None if isinstance(x, float) and math.isinf(x) else x


def pair_fields(pair: Pair) -> dict:
    """The input quantities of a pair, keyed as the CLI options are."""
    a, b = pair.a, pair.b
    fields = {"radius": a.radius, "density": a.density, "youngs": a.youngs, "poisson": a.poisson}
    if pair.is_wall:
        fields.update(wall=True, youngs_b=_finite_or_none(b.youngs), poisson_b=b.poisson)
    else:
        fields.update(wall=False, radius_b=b.radius, density_b=b.density, youngs_b=b.youngs, poisson_b=b.poisson)
    return fields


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


def _check_common(error, restitution):
    check_range("error", error, above=0, unit="%")
    check_range("restitution", restitution, above=0, at_most=1)


def linear_step(pair: Pair, error: float = 5.0, restitution: float = DEFAULT_RESTITUTION) -> StepResult:
    """Δt = πR√(ρ/G)·(0.3776 + α)/((0.1631ν + 0.8766)·841.25) (eq 22), for ``pair``.

    The contact time is eq 12 (the smaller particle's for an unequal pair).
    """
    _check_common(error, restitution)
    try:
        contact_time = pair_rayleigh_time(pair)
        dt = linear_dt(contact_time, error)  # eq 22
    except ArithmeticError:
        raise OutOfNumericRange("the contact time") from None
    return _checked(StepResult("linear", pair, error, contact_time, dt, restitution, None, "eq 22", "eq 12"))


def hertz_step(pair: Pair, velocity: float, error: float = 5.0, restitution: float = DEFAULT_RESTITUTION) -> StepResult:
    """Δt = B·(0.3854 + α)/142.049 (eq 23), B = (25γm²/(64·V_rel))^{1/5}, for ``pair``.

    The contact time is eq 17, ΔT = 2.9432·B.
    """
    _check_common(error, restitution)
    check_range("velocity", velocity, above=0, unit="m/s")
    try:
        base = pair_hertz_base(pair, velocity)
        dt = hertz_dt(base, error)  # eq 23
        contact_time = HERTZ_TIME_FACTOR * base  # eq 17
    except ArithmeticError:
        raise OutOfNumericRange("the Hertz base B") from None
    return _checked(StepResult("hertz", pair, error, contact_time, dt, restitution, velocity, "eq 23", "eq 17"))


def step(model: str, pair: Pair, *, error=5.0, velocity=None, restitution=DEFAULT_RESTITUTION) -> StepResult:
    """The paper's step for ``model`` ("linear" or "hertz")."""
    if model == "linear":
        return linear_step(pair, error, restitution)
    if model == "hertz":
        if velocity is None:
            raise InvalidInput("velocity", "missing", "the Hertz–Mindlin step needs the impact velocity (> 0 m/s)")
        return hertz_step(pair, velocity, error, restitution)
    raise InvalidInput("model", model, "it must be 'linear' or 'hertz'")


def out_of_study_warnings(result: StepResult, *, step_checks: bool = True) -> list[str]:
    """Warnings for inputs outside what the paper studied (SPEC §4); ``step_checks`` adds those
    about the error (C_ΔT outside the fitted range, C_ΔT ≥ 0.2)."""
    warnings = []
    r = result.pair.a.radius
    lo, hi = STUDIED_RADIUS
    if not lo <= r <= hi:
        warnings.append(f"radius {r:g} m is outside the range the paper studied ({lo:g}–{hi:g} m)")
    v = result.velocity
    lo, hi = STUDIED_VELOCITY
    if v is not None and not lo <= v <= hi:
        warnings.append(f"velocity {v:g} m/s is outside the range the paper studied ({lo:g}–{hi:g} m/s)")
    if not step_checks:
        return warnings
    c = result.c_dt
    lo, hi = FITTED_C_DT
    if not lo <= c <= hi:
        warnings.append(
            f"error {result.error:g} % gives C_dt = {c:.4g}, outside the fitted range "
            f"C_dt {lo:g}–{hi:g}; the {result.equation} line is extrapolated"
        )
    if c >= 0.2:
        warnings.append(f"C_dt = {c:.3g} >= 0.2: fewer than 5 steps per contact")
    return warnings


# ---------------------------------------------------------------- the peers' criteria (SPEC §5)


class Criterion(Record):
    """One time-step criterion: ``time`` (s) is what it is based on, ``fraction`` the share of it
    users apply (None where the criterion is a time, not a step), ``step`` = fraction·time (s)."""

    _fields = ("criterion", "formula", "time", "fraction", "step", "source", "stiffness")
    __slots__ = _fields

    def __init__(self, criterion, formula, time, fraction, source, stiffness=None):
        step = None if fraction is None else fraction * time
        self._init(
            criterion=criterion,
            formula=formula,
            time=time,
            fraction=fraction,
            step=step,
            source=source,
            stiffness=stiffness,
        )

    def as_dict(self) -> dict:
        """The fields; ``stiffness`` (N/m) only on the rows that derive one."""
        return {name: getattr(self, name) for name in self._fields if name != "stiffness" or self.stiffness}


def p_wave_time(radius, density, youngs):
    """Yade's PWaveTimeStep for one sphere: R/√(E/ρ), s."""
    return radius / math.sqrt(youngs / density)


def liggghts_hertz_time(pair: Pair, velocity):
    """LIGGGHTS fix check/timestep/gran's Hertz time as coded: 2.87·(m_eff²/(r_eff·Y_eff²·v))^{0.2} with
    m_eff the FULL particle mass and v = 2·v_max (v_max = v/2 for a head-on pair at relative speed v)."""
    m_full = pair.a.mass
    return 2.87 * (m_full**2 / (pair.effective_radius * pair.effective_modulus**2 * velocity)) ** 0.2


def edem_linear_stiffness(pair: Pair, velocity):
    """EDEM's equivalent linear spring: k = (16/15)·√R*·E*·(15m*V²/(16√R*·E*))^{1/5}, N/m."""
    m, r, e = pair.effective_mass, pair.effective_radius, pair.effective_modulus
    return 16.0 / 15.0 * math.sqrt(r) * e * (15.0 * m * velocity**2 / (16.0 * math.sqrt(r) * e)) ** 0.2


def damped_spring_critical_step(stiffness, effective_mass, restitution):
    """Stability limit of central differences / velocity Verlet for a damped linear spring, s:
    Δt_crit = (2/ω₀)(√(1 + ξ²) − ξ), ω₀ = √(Kⁿ/m*)."""
    xi = damping_ratio(restitution)
    omega = math.sqrt(stiffness / effective_mass)
    return 2.0 / omega * (math.sqrt(1.0 + xi * xi) - xi)


def criteria(pair: Pair, velocity, error=5.0, restitution=DEFAULT_RESTITUTION, stiffness=None) -> list[Criterion]:
    """Every criterion of SPEC §5 for the same particles, in one list.

    ``stiffness`` is the linear Kⁿ (N/m); default: the one whose damped contact lasts the eq 12 time.
    """
    from .contact import linear_contact_duration, linear_stiffness_for_contact_time

    lin = linear_step(pair, error, restitution)
    hz = hertz_step(pair, velocity, error, restitution)
    t_r = lin.contact_time
    t_textbook = textbook_hertz_contact_time(pair, velocity)
    m, r, e = pair.effective_mass, pair.effective_radius, pair.effective_modulus
    k = linear_stiffness_for_contact_time(m, t_r, restitution) if stiffness is None else stiffness
    t_c = linear_contact_duration(k, m, restitution)
    k_h = 4.0 / 3.0 * e * math.sqrt(r)
    t_mfix_hertz = 3.21 * (m / k_h) ** 0.4 * velocity**-0.2
    bodies = [pair.a] if pair.is_wall or pair.b is pair.a else [pair.a, pair.b]
    t_p = min(p_wave_time(b.radius, b.density, b.youngs) for b in bodies)
    m_particle = min(b.mass for b in bodies)
    edem_hertz = 2.87 * (m**2 / (r * e**2 * velocity)) ** 0.2
    k_edem = edem_linear_stiffness(pair, velocity)
    return [
        Criterion("paper, linear (eq 22)", "T_R·(0.3776 + α)/841.25", t_r, lin.c_dt, "Ghasemi et al., eq 22"),
        Criterion(
            "paper, Hertz–Mindlin (eq 23)",
            "B·(0.3854 + α)/142.049; ΔT = 2.9432·B",
            hz.contact_time,
            hz.c_dt,
            "Ghasemi et al., eq 23",
        ),
        Criterion(
            "Rayleigh time (eq 12)",
            "πR√(ρ/G)/(0.1631ν + 0.8766), min over particles",
            t_r,
            None,
            "Ghasemi et al., eq 12",
        ),
        Criterion("EDEM, 20 % Rayleigh (auto; coordination ≥ 4)", "0.2·T_R", t_r, 0.2, "EDEM manual"),
        Criterion("EDEM, 40 % Rayleigh (coordination < 4)", "0.4·T_R", t_r, 0.4, "EDEM manual"),
        Criterion("EDEM, 10 % Rayleigh (cautious end)", "0.1·T_R", t_r, 0.1, "EDEM manual"),
        Criterion("EDEM Hertz time", "2.87·(m*²/(R*E*²v))^{1/5}", edem_hertz, None, "EDEM manual"),
        Criterion(
            "EDEM linear spring, its collision time",
            "t_c with k = (16/15)√R*·E*·(15m*V²/(16√R*E*))^{1/5}",
            linear_contact_duration(k_edem, m, restitution),
            None,
            "EDEM manual",
            stiffness=k_edem,
        ),
        Criterion(
            "textbook Hertz contact time",
            "2.9432·δ_max/v = 2.8683·(m*²/(R*E*²v))^{1/5}",
            t_textbook,
            None,
            "Hertz theory (the paper's eq 17 is 2^{-1/5} of it)",
        ),
        Criterion(
            "LIGGGHTS check/timestep/gran, Rayleigh",
            "0.1·T_R per particle",
            t_r,
            0.1,
            "LIGGGHTS fix_check_timestep_gran.cpp",
        ),
        Criterion(
            "LIGGGHTS check/timestep/gran, Hertz (as coded)",
            "0.1·2.87(m²/(R*E*²·2v_max))^{0.2}, m the full mass: 4^{0.2} × textbook",
            liggghts_hertz_time(pair, velocity),
            0.1,
            "LIGGGHTS fix_check_timestep_gran.cpp",
        ),
        Criterion("Lethe", "0.15·T_R, min over particle types", t_r, 0.15, "Lethe DEM docs"),
        Criterion("MUSEN", "0.1·T_R", t_r, 0.1, "MUSEN docs"),
        Criterion("COMSOL granular", "0.2·T_R", t_r, 0.2, "COMSOL Particle Tracing docs"),
        Criterion("Yade PWaveTimeStep", "min R/√(E/ρ); examples 0.5×", t_p, 0.5, "Yade utils.PWaveTimeStep"),
        Criterion(
            "Yade GlobalStiffnessTimeStepper",
            "0.8·1.41044·√(m/Kⁿ)",
            1.41044 * math.sqrt(m_particle / k),
            0.8,
            "Yade GlobalStiffnessTimeStepper",
        ),
        Criterion("MercuryDPM", "t_c/50, t_c = π/√(k/m* − (γ/2m*)²)", t_c, 1 / 50, "MercuryDPM helpers"),
        Criterion("MFiX-DEM, linear", "t_c/50 (refuses > t_c/10)", t_c, 1 / 50, "MFiX-DEM docs"),
        Criterion("MFiX-DEM, Hertz", "3.21(m*/k_H)^{0.4}v^{-0.2}/50", t_mfix_hertz, 1 / 50, "MFiX-DEM docs"),
        Criterion("Kratos DEM", "0.03·π/√(k/m)", math.pi / math.sqrt(k / m_particle), 0.03, "Kratos DEMApplication"),
        Criterion(
            "PyGran",
            "0.25·√(m*(π² + ln²e)/kₙ)",
            math.sqrt(m * (math.pi**2 + math.log(restitution) ** 2) / k),
            0.25,
            "PyGran",
        ),
        Criterion(
            "stability of the damped linear spring",
            "(2/ω₀)(√(1+ξ²) − ξ), ω₀ = √(Kⁿ/m*); must not be exceeded",
            damped_spring_critical_step(k, m, restitution),
            1.0,
            "central difference / Verlet stability",
        ),
    ]
