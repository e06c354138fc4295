"""The head-on two-body collision the paper's formulas were fitted to: the public names of the
engine (:mod:`dtcalc.sim.headon`), the paper's contact law (:func:`contact_law`) and the time scales
of a law."""

from __future__ import annotations

from .bodies import Pair
from .models import MODELS, Law, power_law
from .sim.headon import CONTACT_ENDS, DEFAULT_MAX_STEPS, Collisions, body_velocities_after, check_contact_end, collide
from .sim.integrators import INTEGRATORS, check_integrator

LANE_STEPS_PER_SECOND = 5e7  # a rough rate of the engine on one core, for work estimates


def ContactLaw(model: str, stiffness, damping, effective_mass, restitution) -> Law:
    """The paper's law from its coefficients: Fⁿ = stiffness·δ^p + damping·δ^q·u with p = 1, q = 0
    (linear) or p = 3/2, q = 1/4 (Hertz); fields may be per-lane arrays
    (:func:`dtcalc.models.power_law`)."""
    return power_law(model, stiffness, damping, effective_mass, restitution)


def contact_law(model: str, pair: Pair, restitution, *, stiffness=None) -> Law:
    """The paper's contact law of ``model`` for ``pair``; floats, or arrays (one value per lane) in the
    bodies, ``restitution`` and ``stiffness``.

    Linear: ``stiffness`` is the effective Kⁿ (N/m, eq 8) if given, else the Kⁿ whose
    damped contact lasts the eq 12 contact time (reading notes); damping eq 9.
    Hertz–Mindlin: eqs 13 and 14.
    """
    from .relations import paper_law

    return paper_law(model, pair, restitution, stiffness=stiffness)


def estimated_duration(law: Law, velocity):
    """An estimate (s) of the contact duration, for the step budget and progress."""
    return law.duration(velocity)


def stability_limit(law: Law, velocity):
    """The largest stable step (s) of the contact for velocity Verlet (and symplectic Euler).

    Δt_crit = (2/ω)(√(1 + ξ²) − ξ) with the stiffest the contact gets, the tangent stiffness at the
    peak overlap of an undamped impact at ``velocity``, and the damping ratio there: for the linear
    model ω₀ = √(Kⁿ/m*) and ξ; for Hertz–Mindlin (3/2)·k·√δ_max and ξ·√(5/6). Explicit Euler is less
    stable still: above this step no integrator gives a meaningful collision.
    """
    return law.stability_limit(velocity)


__all__ = [
    "CONTACT_ENDS",
    "DEFAULT_MAX_STEPS",
    "INTEGRATORS",
    "MODELS",
    "Collisions",
    "ContactLaw",
    "body_velocities_after",
    "check_contact_end",
    "check_integrator",
    "collide",
    "contact_law",
    "estimated_duration",
    "stability_limit",
]
