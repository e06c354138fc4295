"""The settings every study shares: its constants, an impact's obliquity and the :class:`Simulation`
record (the contact law, the impact speed, the integrator, the contact end, the onset phases, the step
budget) with the law and the paper's step (or a law's own time scale) every study starts from."""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Impact, Pair, pair_fields
from ..errors import BodiesStick, InvalidInput
from ..limits import DEFAULT_RAYLEIGH_LIMIT, RAYLEIGH_WARNING, check, check_count  # noqa: F401 (the studies' names)
from ..models import NORMAL_MODELS, Law
from ..models import check_model as check_law_model
from ..relations import (
    DEFAULT_ERROR,
    FITTED_C_DT,
    LINEAR_DEFAULT_VELOCITY,
    check_model,
    pair_rayleigh_time,
    paper_law,
    step,
)
from ..sim.headon import DEFAULT_MAX_STEPS, check_contact_end, collide
from ..sim.integrators import check_integrator

DEFAULT_TOLERANCE = 0.5  # percentage points, verify's |α_sim − predicted|
VERIFY_INTEGRATOR = "euler"  # verify checks the paper, whose scheme this is
SOLVE_INTEGRATOR = "verlet"  # solve finds the step for the codes people run
SOLVE_PHASES = 64
SOLVE_GRID_RATIO = 1.005  # geometric grid: 0.5 % apart (the promise: every grid step below the answer passes)
SCAN_BATCH = 64  # grid points simulated at once while scanning upward to the first miss
LOCATE_RATIO = 1.1  # the friction solve's locating pass: 10 % apart …
LOCATE_PHASES = 8  # … with every 8th onset phase, …
LOCATE_START = 4e-3  # … from this C_ΔT up (the points below it too only where it misses), …
LOCATE_BATCH = 16  # … 16 points at a time (a factor 4.6 in the step), up to the first miss
SAFE_BELOW = 2.0  # the friction solve's fine scan starts this factor below the located miss
OBLIQUE_LANE_COST = 10.0  # an oblique lane step costs about ten head-on ones (for progress estimates)
LANE_STEPS_PER_SECOND = 5e7  # a rough rate of the head-on engine on one core, for work estimates
STEP_OVERHEAD = 500.0  # one engine step, whatever its lanes, costs about this many head-on lane steps
SOLVE_C_MIN = 1e-3
SOLVE_C_FLOOR = 1e-4  # where the scan's first step misses already, it is scanned again from here up to it
SOLVE_C_MAX = 0.5
FIT_C_MIN, FIT_C_MAX = FITTED_C_DT
FIT_POINTS = 25
FIT_R2_WARNING = 0.95


def onset_phase_values(count: int) -> np.ndarray:
    """φ = k/N, k = 0 … N−1: contacts that begin at N evenly spaced instants within a step."""
    check_count("onset_phases", count)
    return np.arange(count) / count


def _phases(onset_phase: float | None, count: int | None) -> np.ndarray:
    if onset_phase is not None and count is not None:
        raise InvalidInput("onset_phase", onset_phase, "give either one onset phase or a number of them, not both")
    if count is not None:
        return onset_phase_values(count)
    phase = 0.0 if onset_phase is None else onset_phase
    check("onset_phase", phase)
    return np.array([phase])


def impact_velocity(model: str, velocity: float | None) -> float:
    """The impact speed of the simulation: required where the contact time depends on it (Hertz–Mindlin
    and the other non-linear laws); for the linear model, whose error does not depend on it, 1 m/s
    unless given."""
    if velocity is None:
        if NORMAL_MODELS[check_law_model(model)].needs_velocity:
            raise InvalidInput("velocity", "missing", f"the {model} model needs the impact velocity (> 0 m/s)")
        return LINEAR_DEFAULT_VELOCITY
    return check("velocity", velocity)


def _law_fields(law) -> dict:
    """The law's coefficients under the keys of the paper's models (stiffness: N/m of a linear spring;
    hertz_stiffness: k of k·δ^{3/2}), and its parts."""
    key = "stiffness" if law.normal.exponent == 1.0 else "hertz_stiffness"
    out = {key: float(law.stiffness), "damping": None if law.damping is None else float(law.damping)}
    if not law.restitution_exact:
        out.update(
            law=law.name,
            damping_model=law.damping_model,
            damping_coefficient=None if law.damping_factor is None else float(law.damping_factor),
            damping_exponent=law.damping_exponent,
            surface_energy=getattr(law.normal, "surface_energy", None),
            cohesion=None if law.cohesion is None else law.cohesion.name,
            cohesion_energy_density=None if law.cohesion is None else law.cohesion.energy_density,
        )
        out = {k: v for k, v in out.items() if v is not None or k in ("stiffness", "hertz_stiffness", "damping")}
    return out


class LawTimes(Record):
    """The time scale of a law the paper did not fit, in the place of its step (:class:`StepResult`):
    ``contact_time`` the law's own (undamped) contact duration at ``velocity``, no step of the paper
    (``dt`` None), and ``restitution`` the converged collision's, which α is judged against
    (``restitution_given``: the ζ or e asked for, or None; ``restitution_agreement``: how closely two
    halvings of the reference step agree)."""

    _fields = ("model", "pair", "error", "contact_time", "velocity", "restitution", "restitution_given",
               "restitution_agreement")  # fmt: skip
    __slots__ = _fields
    dt = None
    stiffness = None
    equation = "none (the paper fitted no step to this law: give --dt, or solve)"
    contact_time_equation = "the law's undamped contact duration"
    c_dt = None
    fitted = False


REFERENCE_STEPS = 4000  # the converged restitution of a law: its contact in 4000 and in 8000 steps


def converged_restitution(
    law, velocity: float, max_steps: int = DEFAULT_MAX_STEPS, contact_end: str = "overlap"
) -> tuple[float, float]:
    """(ζ, agreement): the restitution of the head-on collision converged in the step (velocity Verlet at
    the contact duration over 8000, with the same contact end), and its difference from the same at twice
    the step."""
    time = float(law.duration(velocity))
    runs = collide(
        law, velocity, np.array([time / REFERENCE_STEPS, time / (2 * REFERENCE_STEPS)]), integrator="verlet",
        max_steps=max(max_steps, 40 * REFERENCE_STEPS), target_restitution=1.0, contact_end=contact_end,
    )  # fmt: skip
    coarse, fine = (float(x) for x in runs.restitution_sim)
    return fine, abs(fine - coarse)


def paper_setting_law(model: str, pair: Pair, restitution) -> Law:
    """The collision the paper presumably simulated (reading notes §14): its masses mixed as its printed
    formulas suggest, eq 17 being written with the particle mass m.

    Hertz–Mindlin: one ball against a fixed ball, m* = m_a, with R* and E* of the pair. Linear: the
    stiffness from the eq 12 time with the full mass, Kⁿ = m_a·(π² + ln²ζ)/T_R² (so the contact
    lasts T_R/√2), the collision with the pair's m* and its damping (eq 9).
    """
    from ..models import make_law

    check_model(model)
    check("restitution", restitution)
    mass = pair.a.mass
    if NORMAL_MODELS[model].needs_velocity:  # Hertz–Mindlin: one ball against a fixed one
        return make_law(model, pair, restitution=restitution, effective_mass=mass)
    law = make_law(model, pair, restitution=restitution, effective_mass=mass, contact_time=pair_rayleigh_time(pair))
    return make_law(model, pair, restitution=restitution, stiffness=law.stiffness)  # the pair's m*, eq 9


def _pair_and_law(paper, law, velocity) -> dict:
    return {
        "model": paper.model,
        **pair_fields(paper.pair),
        **(
            {
                "restitution": paper.restitution_given,  # what was asked for (tsuji's e), or None
                "restitution_converged": paper.restitution,  # what α is judged against
                "restitution_agreement": paper.restitution_agreement,
            }
            if isinstance(paper, LawTimes)
            else {"restitution": paper.restitution}
        ),
        "velocity": velocity,
        **_law_fields(law),
    }


TANGENTIAL_CRITERIA = ("rebound", "coulomb")  # what judges the tangential response: ε (the default), or α_t


class Obliquity(Record):
    """How a collision is oblique and frictional: ``angle`` θ (degrees from the normal), ``friction`` μ,
    initial spins (rad/s), the tangential law's ``sliding`` rule and optional ``stiffness``/``damping``, and
    the ``criterion`` the tangential response is judged by: ``rebound`` (ε, the rebound error; the default)
    or ``coulomb`` (α_t, the Coulomb-scaled error of the tangential impulse).
    The impact speed is split into v_n = v·cos θ (which every Hertz–Mindlin quantity uses) and
    v_t = v·sin θ; without friction only v_n matters and nothing tangential is judged."""

    _fields = ("angle", "friction", "spin_a", "spin_b", "sliding", "stiffness", "damping", "criterion")
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "angle": 0.0,
        "friction": 0.0,
        "spin_a": 0.0,
        "spin_b": 0.0,
        "sliding": "liggghts",
        "stiffness": None,
        "damping": None,
        "criterion": "rebound",
    }

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if self.criterion not in TANGENTIAL_CRITERIA:
            raise InvalidInput("tangential_criterion", self.criterion, f"one of {', '.join(TANGENTIAL_CRITERIA)}")
        check("angle", self.angle)
        check("friction", self.friction)
        check("spin_a", self.spin_a, "spin")
        check("spin_b", self.spin_b, "spin")

    @property
    def judged(self) -> bool:
        """Whether there is a tangential response to judge (friction, and obliquity or spin)."""
        return self.friction > 0 and (self.angle > 0 or self.spin_a != 0 or self.spin_b != 0)

    def impact(self, velocity: float):
        """The :class:`~dtcalc.bodies.Impact` of relative speed ``velocity`` (m/s)."""
        return Impact(velocity, self.angle, self.spin_a, self.spin_b)

    def at_angle(self, angle: float) -> Obliquity:
        """The same friction, spins and tangential law at the impact angle ``angle`` (degrees)."""
        return Obliquity(angle, self.friction, self.spin_a, self.spin_b, self.sliding, self.stiffness, self.damping,
                         self.criterion)  # fmt: skip

    def law(self, law, pair):
        from ..models.tangential import tangential_law

        return tangential_law(
            law, pair, self.friction, sliding=self.sliding, stiffness=self.stiffness, damping=self.damping
        )


def _normal_speed(velocity, obliquity):
    if obliquity is None or obliquity.angle == 0:
        return velocity
    return velocity * math.cos(math.radians(obliquity.angle))


class Simulation(Record):
    """The settings of a simulated study, validated once: the collision (``model``, ``pair``,
    ``restitution``, relative impact ``velocity`` in m/s, linear ``stiffness`` Kⁿ in N/m, ``parts`` of
    another law than the paper's or that law already built, ``given_law``, ``paper_setting``), the error
    target ``error`` (α, %) whose paper's step the study starts from, and how it is simulated
    (``integrator``, ``contact_end``, onset ``phases``, the step budget ``max_steps`` of one collision,
    the ``progress`` callback).

    ``velocity`` None is resolved here (:func:`impact_velocity`); ``obliquity`` makes the impact
    oblique and frictional, its normal part v·cos θ driving the normal law (solve and the oblique
    study, which scan their own angles, hold it at θ = 0). The contact law, the normal speed and the
    paper's step (or the law's :class:`LawTimes`) are worked out once, on first use: :attr:`law`,
    :attr:`normal_speed`, :attr:`paper`."""

    _fields = ("model", "pair", "integrator", "restitution", "velocity", "stiffness", "error", "contact_end",
               "phases", "max_steps", "obliquity", "parts", "given_law", "paper_setting", "progress")  # fmt: skip
    __slots__ = (*_fields, "_contact", "_tangential")
    _defaults: ClassVar[dict] = {
        "restitution": DEFAULT_RESTITUTION,
        "velocity": None,
        "stiffness": None,
        "error": DEFAULT_ERROR,
        "contact_end": "overlap",
        "phases": (0.0,),
        "max_steps": DEFAULT_MAX_STEPS,
        "obliquity": None,
        "parts": None,
        "given_law": None,
        "paper_setting": False,
        "progress": None,
    }
    _LAW_FREE = frozenset(("integrator", "phases", "max_steps", "progress"))  # what the law does not depend on

    def _init(self, **values) -> None:
        if values["model"] is None or values["pair"] is None:
            raise TypeError("a simulation needs the model and the pair")
        values["velocity"] = impact_velocity(values["model"], values["velocity"])
        check_integrator(values["integrator"])
        check_contact_end(values["contact_end"])
        phases = np.array(values["phases"], dtype=float).ravel()
        if phases.size == 0:
            raise InvalidInput("onset_phase", "none", "give at least one onset phase")
        check("onset_phase", phases)
        phases.flags.writeable = False
        values["phases"] = phases
        super()._init(**values)
        object.__setattr__(self, "_contact", None)
        object.__setattr__(self, "_tangential", None)

    def _key(self) -> tuple:
        return tuple(tuple(self.phases.tolist()) if name == "phases" else getattr(self, name) for name in self._fields)

    def __eq__(self, other) -> bool:
        if type(self) is not type(other):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self) -> int:
        return hash((type(self), *self._key()))

    def replace(self, **changes) -> Simulation:
        """A copy with ``changes``; the law worked out already is kept where they cannot change it."""
        copy = Simulation(**{name: changes.get(name, getattr(self, name)) for name in self._fields})
        if self._LAW_FREE.issuperset(changes):
            object.__setattr__(copy, "_contact", self._contact)
            object.__setattr__(copy, "_tangential", self._tangential)
        return copy

    @property
    def normal_speed(self) -> float:
        """v_n = v·cos θ (m/s): the speed the normal law sees."""
        return _normal_speed(self.velocity, self.obliquity)

    @property
    def law(self):
        """The contact law of the collision (:class:`dtcalc.models.Law`: the paper's or a composed one)."""
        return self._contact_and_paper()[0]

    @property
    def paper(self):
        """The paper's step at the normal speed (:func:`dtcalc.relations.step`), or the law's
        :class:`LawTimes` where the paper fitted none to it."""
        return self._contact_and_paper()[1]

    @property
    def tangential(self):
        """The tangential law of :attr:`obliquity` on :attr:`law`."""
        if self._tangential is None:
            object.__setattr__(self, "_tangential", self.obliquity.law(self.law, self.pair))
        return self._tangential

    def _contact_and_paper(self):
        """The contact law and the paper's step: the common start of every study.

        With a linear ``stiffness`` the contact time is that spring's damped half period, for
        the step, C_ΔT, the steps per contact and solve's scan alike. With ``paper_setting`` the
        step and C_ΔT are the free pair's, the collision the paper's presumed one. With ``parts`` that
        make another law than the paper's (:class:`dtcalc.models.Parts`), or with that law already built
        (``given_law``: a deck's), the step's place is taken by the law's :class:`LawTimes`."""
        if self._contact is None:
            object.__setattr__(self, "_contact", self._work_out())
        return self._contact

    def _work_out(self):
        model, pair, restitution, stiffness, parts = self.model, self.pair, self.restitution, self.stiffness, self.parts
        velocity = self.normal_speed
        law = self.given_law
        if law is not None or (parts is not None and not parts.are_the_papers(model, stiffness)):
            if self.paper_setting:
                raise InvalidInput("paper_setting", True, "the paper's setting is that of its two laws")
            if law is None:
                law = parts.law(model, pair, restitution, stiffness=stiffness)
            try:
                reference, agreement = converged_restitution(law, velocity, contact_end=self.contact_end)
            except BodiesStick:
                if self.obliquity is None or not self.obliquity.judged:
                    raise
                # a cohesive law whose head-on collision at the normal speed sticks: an oblique impact (its
                # tangential motion carries the bodies apart) is judged against its own converged collision
                reference, agreement = None, None
            duration = float(law.duration(velocity))
            times = LawTimes(law.name, pair, self.error, duration, velocity, reference, restitution, agreement)
            return law, times
        check_model(model)
        if self.paper_setting:
            if stiffness is not None:
                raise InvalidInput("stiffness", stiffness, "the paper's setting takes its stiffness from eq 12")
            law = paper_setting_law(model, pair, restitution)
        else:
            law = paper_law(model, pair, restitution, stiffness=stiffness)
        return law, step(model, pair, error=self.error, velocity=velocity, restitution=restitution, stiffness=stiffness)


def simulation_of(study, simulation: Simulation | None, phases, **settings) -> Simulation:
    """The :class:`Simulation` of a study called as ``study(model, pair, **settings)``: ``simulation``
    itself when given (then no setting may be given one by one besides it: one that differs from the
    study's default is a TypeError), else the one the settings make with the onset phases ``phases()``."""
    onsets = {name: settings.pop(name) for name in ("onset_phase", "onset_phases") if name in settings}
    if simulation is None:
        if settings["model"] is None or settings["pair"] is None:
            raise TypeError(f"{study.__name__}() needs the model and the pair, or simulation=")
        return Simulation(phases=phases(), **settings)
    defaults = {"model": None, "pair": None, **study.__kwdefaults__}
    given = {**settings, **onsets}
    clash = [name for name, value in given.items() if not _is_default(value, defaults[name])]
    if clash:
        names = ", ".join(clash)
        raise TypeError(f"{study.__name__}(): give simulation= or the settings one by one, not both ({names})")
    return simulation


def _is_default(value, default) -> bool:
    return value is default or (type(value) is type(default) and value == default)


class _Work:
    """One progress bar over the stages of a study: ``total`` the estimated work of all of them (in
    head-on engine lane steps, as the bar's estimate of the run's length counts them); each stage
    reports into its share of it."""

    def __init__(self, progress, total: float):
        self.progress = progress
        self.total = max(float(total), 1.0)
        self.before = 0.0
        if progress is not None:
            progress(0.0, self.total)

    def stage(self, share: float):
        """The callback ``(fraction, lane_steps)`` of a stage of estimated work ``share``."""
        if self.progress is None:
            return None
        start = self.before
        self.before += float(share)
        return lambda fraction, _steps=None: self.progress(
            min(1.0, (start + fraction * share) / self.total), self.total
        )

    def done(self):
        if self.progress is not None:
            self.progress(1.0, self.total)
