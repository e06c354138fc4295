"""The time-step criteria of other DEM codes, for ``compare`` (and the docs).

Each is read from its code's source or manual; a :class:`Criterion` says what it is
based on, the fraction of that time its users apply, and where it comes from.
"""

from __future__ import annotations

import math

from ._record import Record
from .bodies import DEFAULT_RESTITUTION, Pair
from .contact import damped_spring_critical_step, linear_contact_duration, linear_stiffness_for_contact_time
from .relations import DEFAULT_ERROR, hertz_step, linear_step, textbook_hertz_contact_time


class Criterion(Record):
    """One time-step criterion: ``time`` (s) is what it is based on, ``fraction`` the share of it
    users apply (None where the criterion is a time, not a step), ``step`` = fraction·time (s);
    ``model`` the paper's model where the row is the paper's own step, else None."""

    _fields = ("criterion", "formula", "time", "fraction", "step", "source", "stiffness", "model")
    __slots__ = _fields

    def __init__(self, criterion, formula, time, fraction, source, stiffness=None, model=None):
        step = None if fraction is None else fraction * time
        self._init(
            criterion=criterion,
            formula=formula,
            time=time,
            fraction=fraction,
            step=step,
            source=source,
            stiffness=stiffness,
            model=model,
        )

    def as_dict(self) -> dict:
        """The fields; ``stiffness`` (N/m) only on the rows that derive one, ``model`` only on the paper's."""
        skip = {"stiffness": self.stiffness is None, "model": self.model is None}
        return {name: getattr(self, name) for name in self._fields if not skip.get(name)}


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


def criteria(
    pair: Pair, velocity, error=DEFAULT_ERROR, restitution=DEFAULT_RESTITUTION, stiffness=None
) -> list[Criterion]:
    """Every criterion of the peers for the same particles, in one list.

    ``stiffness`` is the linear Kⁿ (N/m); default: the one whose damped contact lasts the eq 12 time.
    """
    lin = linear_step(pair, error, restitution)
    t_r = lin.contact_time
    m = pair.effective_mass
    k = linear_stiffness_for_contact_time(m, t_r, restitution) if stiffness is None else stiffness
    return [
        *_papers_and_edem(pair, velocity, error, restitution, lin),
        *_rayleigh_fractions(pair, velocity, t_r),
        *_spring_criteria(pair, velocity, restitution, k),
    ]


def _papers_and_edem(pair: Pair, velocity, error, restitution, lin) -> list[Criterion]:
    """The paper's two steps, the Rayleigh time, EDEM's criteria and the textbook Hertz contact time."""
    hz = hertz_step(pair, velocity, error, restitution)
    t_r = lin.contact_time
    t_textbook = textbook_hertz_contact_time(pair, velocity)
    m, r, e = pair.effective_mass, pair.effective_radius, pair.effective_modulus
    edem_hertz = 2.87 * (m**2 / (r * e**2 * velocity)) ** 0.2
    k_edem = edem_linear_stiffness(pair, velocity)
    paper = "Ghasemi et al."
    return [
        Criterion("paper, linear (eq 22)", "T_R·(0.3776 + α)/841.25", t_r, lin.c_dt, f"{paper}, eq 22", model="linear"),
        Criterion(
            "paper, Hertz–Mindlin (eq 23)",
            "B·(0.3854 + α)/142.049; ΔT = 2.9432·B",
            hz.contact_time,
            hz.c_dt,
            f"{paper}, eq 23",
            model="hertz",
        ),
        Criterion(
            "Rayleigh time (eq 12)", "πR√(ρ/G)/(0.1631ν + 0.8766), min over particles", t_r, None, f"{paper}, eq 12"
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
    ]


def _rayleigh_fractions(pair: Pair, velocity, t_r) -> list[Criterion]:
    """LIGGGHTS check/timestep/gran's two fractions and the codes that take a fraction of T_R."""
    return [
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
    ]


def _spring_criteria(pair: Pair, velocity, restitution, k) -> list[Criterion]:
    """The criteria of the codes that take the step from a sphere's wave time or from the spring Kⁿ = ``k``."""
    m, r, e = pair.effective_mass, pair.effective_radius, pair.effective_modulus
    t_c = linear_contact_duration(k, m, restitution)
    k_h = 4.0 / 3.0 * e * math.sqrt(r)
    t_mfix_hertz = 3.21 * (m / k_h) ** 0.4 * velocity**-0.2
    bodies = [pair.a] if pair.is_wall or pair.is_equal else [pair.a, pair.b]
    t_p = min(p_wave_time(b.radius, b.density, b.youngs) for b in bodies)
    m_particle = min(b.mass for b in bodies)
    return [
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
