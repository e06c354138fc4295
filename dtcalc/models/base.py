"""What a contact law is made of, and the law the engines run.

A contact is composed of parts, as LAMMPS' ``pair_style granular`` (src/GRANULAR) and
LIGGGHTS' ``pair_style gran`` (normal_model_*.h, cohesion_model_*.h, tangential_model_*.h)
compose theirs:

- a **normal part** (:class:`Normal`): the elastic force Fⁿₑ(δ) of the overlap δ, the exponent
  with which it grows, the "stiffness factor" its damping scales with, its touch and pull-off
  rule (the overlap at which contact ends: 0, or below 0 for JKR's neck), the undamped peak
  overlap of an impact (the paper's fit, eqs 22/23, is attached to the linear and Hertz parts
  by :mod:`dtcalc.relations`, which imports the models; the models know no paper);
- a **damping part** (:mod:`dtcalc.models.damping`): the dashpot Cⁿ(δ)·δ̇;
- optionally a **cohesion part** (:mod:`dtcalc.models.sjkr`): an attractive force of the overlap.

The engines know no model: they ask the :class:`Law` for its force, its end of contact, its
time scales and, where the force is a sum of powers k·δ^p + c·δ^q·δ̇, for those powers, which
they evaluate with a few in-place numpy operations.
"""

from __future__ import annotations

import math

import numpy as np

from .._record import Record
from ..contact import critical_step
from ..errors import InvalidInput

HERTZ_DURATION_FACTOR = 2.9432  # t_c = 2.9432·δ_max/v for an undamped Hertz impact


def _array(x):
    return np.asarray(x, dtype=float)


class Normal(Record):
    """The elastic part of the normal force, a power law Fⁿₑ = ``stiffness``·δ^p.

    Subclasses set ``name``, ``exponent`` p and may add a term (``extra_force``) or their own
    force (:class:`dtcalc.models.jkr.JKR`). ``stiffness`` may be a per-lane array.
    """

    _fields = ("stiffness", "effective_radius")
    __slots__ = _fields
    name = "normal"
    exponent = 1.0
    cohesive = False  # whether the part attracts (contact may pull)
    has_power_form = True  # Fⁿₑ = k·δ^p exactly, the engines' fast path
    end_overlap = 0.0  # contact ends at δ ≤ end_overlap (JKR: the negative pull-off distance)
    paper_fitted = False  # whether the paper fitted a step to this part (eqs 22/23): linear and hertz
    needs_velocity = True  # whether its contact time depends on the impact speed

    @property
    def stiffness_option(self):
        """The stiffness as ``--stiffness`` takes it: Kⁿ (N/m) of a linear spring; LAMMPS' kn (Pa) of a
        Hertzian part, k = kn·√R*."""
        if self.exponent == 1.0:
            return self.stiffness
        return self.stiffness / self.effective_radius**0.5

    def elastic_force(self, delta):
        """Fⁿₑ(δ), N, for δ > 0 (arrays)."""
        return self.stiffness * np.maximum(delta, 0.0) ** self.exponent

    def stiffness_factor(self, delta):
        """What LAMMPS' damping models scale with (``knfac``): Fⁿₑ/δ for a power law, N/m."""
        return self.stiffness * np.maximum(delta, 0.0) ** (self.exponent - 1.0)

    def contact_radius(self, delta):
        """The radius a of the contact area, m: √(R*·δ) (Hertz; LAMMPS uses it for every power law)."""
        return np.sqrt(self.effective_radius * np.maximum(delta, 0.0))

    def extra_force(self, delta):
        """A force added to the power law while in contact (DMT's pull), N; None for none."""
        return None

    @property
    def coulomb_offset(self):
        """What LAMMPS adds to Fⁿₑ for the Coulomb limit of an adhesive part (2·F_pull-off), N; None
        where the limit is μ·|Fⁿ| of the whole normal force."""
        return None

    def tangent_stiffness(self, delta):
        """dFⁿₑ/dδ, N/m."""
        return self.exponent * self.stiffness * np.maximum(delta, 0.0) ** (self.exponent - 1.0)

    def peak_overlap(self, effective_mass, velocity):
        """The peak overlap of an undamped impact at ``velocity`` (m): k·δ^{p+1}/(p+1) = m*v²/2."""
        p = self.exponent
        return (0.5 * (p + 1.0) * effective_mass * velocity**2 / self.stiffness) ** (1.0 / (p + 1.0))

    def duration(self, effective_mass, velocity):
        """The undamped contact duration (s): π/ω₀ for the linear spring, 2.9432·δ_max/v for Hertz."""
        if self.exponent == 1.0:
            return math.pi / np.sqrt(self.stiffness / effective_mass)
        return HERTZ_DURATION_FACTOR * self.peak_overlap(effective_mass, velocity) / velocity

    def restitution_damping(self, effective_mass, damping_ratio):
        """(c, q) of the damping that gives the restitution of ``damping_ratio`` exactly (the paper's
        eq 9 or 14); None where the part has none."""
        return None


class Law(Record):
    """A normal contact law: the normal part, its damping, an optional cohesion part, the effective
    mass m* (kg) and the restitution the law is built to give (``restitution``: ζ, exactly, for the
    paper's restitution damping; None where the restitution is an output of the coefficients).

    ``damping`` is (c, q): the dashpot force c·δ^q·δ̇ (c may be per lane). ``name`` names the law
    in the output. ``damping_model`` names the damping part, ``damping_factor`` its coefficient η.
    """

    _fields = ("name", "normal", "damping_coefficient", "damping_exponent", "effective_mass", "restitution",
               "cohesion", "damping_model", "damping_factor")  # fmt: skip
    __slots__ = _fields
    _defaults = {"cohesion": None, "damping_model": "restitution", "damping_factor": None}  # noqa: RUF012

    # --- what the older two-model code read, kept as names a physicist reads

    @property
    def model(self) -> str:
        return self.name

    @property
    def stiffness(self):
        return self.normal.stiffness

    @property
    def damping(self):
        return self.damping_coefficient

    @property
    def restitution_exact(self) -> bool:
        """Whether the law gives its ``restitution`` by construction (the paper's two models)."""
        return self.restitution is not None and self.damping_model == "restitution"

    @property
    def cohesive(self) -> bool:
        return self.normal.cohesive or self.cohesion is not None

    @property
    def power_form(self):
        """(k, p, c, q) where Fⁿ = k·δ^p + c·δ^q·δ̇ exactly (the engines' fast path), else None."""
        if self.cohesion is not None or not self.normal.has_power_form or self.normal.cohesive:
            return None
        return self.normal.stiffness, self.normal.exponent, self.damping_coefficient, self.damping_exponent

    @property
    def end_overlap(self) -> float:
        return self.normal.end_overlap

    @property
    def coulomb_offset(self):
        return self.normal.coulomb_offset

    def force(self, delta, rate, *, touched=True, clamp=False):
        """The normal force Fⁿ(δ, δ̇) (N, positive apart) of the lanes; zero out of contact.

        ``rate`` is δ̇ (positive while approaching). A contact exists where δ > 0 and, once the
        surfaces have ``touched``, down to :attr:`end_overlap` (JKR's neck holds below δ = 0). With
        ``clamp`` the elastic and damping force is kept ≥ 0 before the cohesion part is added
        (LIGGGHTS' ``limitForce``, normal_model_hertz.h, ahead of cohesion_model_sjkr.h).
        """
        delta = _array(delta)
        fe = self.normal.elastic_force(delta)
        extra = self.normal.extra_force(delta)
        if extra is not None:
            fe = fe + extra
        force = fe + self.damping_force_coefficient(delta) * rate
        if clamp:
            force = np.maximum(force, 0.0)
        if self.cohesion is not None:
            force = force + self.cohesion.force(delta)
        return np.where(delta > (self.end_overlap if touched else 0.0), force, 0.0)

    def damping_force_coefficient(self, delta):
        """Cⁿ(δ) = c·δ^q (N·s/m), or the damping model's own where it follows the normal part (JKR)."""
        if self.normal.has_power_form:
            q = self.damping_exponent
            pos = np.maximum(_array(delta), 0.0)
            return self.damping_coefficient * (pos**q if q else (pos > 0.0))
        from .damping import coefficient_of

        return coefficient_of(self, delta)

    # --- time scales

    def duration(self, velocity):
        """An estimate (s) of the contact duration, for the step budget and progress: the damped half
        period π/√(k/m* − (c/2m*)²) of a linear spring with a constant dashpot, else the undamped
        duration of the normal part (doubled for a cohesive law, whose neck holds on)."""
        m = _array(self.effective_mass)
        d = self.normal.duration(m, _array(velocity))
        if self.normal.exponent == 1.0 and self.damping_exponent == 0.0 and self.power_form is not None:
            k, c = _array(self.normal.stiffness), _array(self.damping_coefficient)
            with np.errstate(all="ignore"):
                omega2 = k / m - (c / (2.0 * m)) ** 2
                return np.where(omega2 > 0, math.pi / np.sqrt(np.where(omega2 > 0, omega2, 1.0)), 10.0 * d)
        if self.cohesive:
            return 2.0 * d
        return d

    def stability_limit(self, velocity):
        """The largest stable step (s) of velocity Verlet (and symplectic Euler) for this contact:
        Δt_crit = (2/ω)(√(1 + ξ²) − ξ) with the stiffest the contact gets, the tangent stiffness at
        the peak overlap of an undamped impact at ``velocity``, and the damping ratio there."""
        m = _array(self.effective_mass)
        with np.errstate(all="ignore"):
            peak = self.normal.peak_overlap(m, _array(velocity))
            k = self.normal.tangent_stiffness(peak)
            c = self.damping_force_coefficient(peak)
            xi = c / (2.0 * np.sqrt(k * m))
            return critical_step(np.sqrt(k / m), xi)


def power_law(model: str, stiffness, damping, effective_mass, restitution) -> Law:
    """The paper's law of ``model`` ("linear" or "hertz") from its coefficients: Fⁿ = k·δ^p + c·δ^q·δ̇
    with the exponents of eq 6 (1, 0) or eqs 13–14 (3/2, 1/4); fields may be per-lane arrays."""
    from . import NORMAL_MODELS

    normal = NORMAL_MODELS[model](stiffness, None)
    q = normal.restitution_damping(1.0, 1.0)[1]
    return Law(model, normal, damping, q, effective_mass, restitution)


def check_force_end(law: Law, contact_end: str) -> None:
    """The force end (no attraction) contradicts a normal part built to attract (DMT, JKR; LAMMPS refuses
    limit_damping there too). With a cohesion part it is LIGGGHTS' ``limitForce``: the normal part's
    force is kept ≥ 0 and the cohesion added after (:meth:`Law.force`)."""
    if contact_end == "force" and law.normal.cohesive:
        raise InvalidInput(
            "contact_end", contact_end, f"the {law.name} law attracts by design; only the overlap end applies"
        )
