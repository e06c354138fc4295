"""The linear spring: Fⁿₑ = Kⁿ·δ (eq 6; LAMMPS ``hooke``, ``gran/hooke``, ``gran/hooke/history``;
LIGGGHTS ``hooke``)."""

from __future__ import annotations

from ..contact import linear_stiffness_for_contact_time
from .base import Normal


class Linear(Normal):
    """Kⁿ = ``stiffness`` (N/m, the effective stiffness of eq 8)."""

    __slots__ = ()
    name = "linear"
    exponent = 1.0
    paper_fitted = True
    needs_velocity = False

    def restitution_damping(self, effective_mass, damping_ratio):
        """Cⁿ = 2ξ√(m*·Kⁿ) (eq 9): the restitution ζ exactly."""
        return 2.0 * damping_ratio * (effective_mass * self.stiffness) ** 0.5, 0.0

    @classmethod
    def for_contact_time(cls, effective_mass, contact_time, restitution, effective_radius):
        """The spring whose damped contact lasts ``contact_time`` (s): Kⁿ = m*·(π² + ln²ζ)/ΔT²."""
        return cls(linear_stiffness_for_contact_time(effective_mass, contact_time, restitution), effective_radius)
