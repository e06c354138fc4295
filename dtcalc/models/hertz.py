"""Hertz's elastic sphere: Fⁿₑ = k·δ^{3/2} with k = (4/3)·E*·√R* (eq 13; LIGGGHTS ``hertz``;
LAMMPS ``hertz/material``), or k = kn·√R* for a given kn (LAMMPS ``hertz kn``, ``gran/hertz/history``:
src/GRANULAR/pair_granular.cpp, ``Fne = knfac*delta`` with ``knfac = kn*a``, a = √(R*·δ))."""

from __future__ import annotations

from .base import Normal


class Hertz(Normal):
    """k = ``stiffness`` in N/m^{3/2}: Fⁿₑ = k·δ^{3/2}."""

    __slots__ = ()
    name = "hertz"
    exponent = 1.5
    paper_fitted = True

    @classmethod
    def from_modulus(cls, effective_modulus, effective_radius):
        """k = (4/3)·E*·√R* (eq 13)."""
        return cls(4.0 / 3.0 * effective_modulus * effective_radius**0.5, effective_radius)

    @classmethod
    def from_kn(cls, kn, effective_radius):
        """k = kn·√R*: LAMMPS' ``hertz kn`` and ``gran/hertz/history kn`` (kn in Pa)."""
        return cls(kn * effective_radius**0.5, effective_radius)

    def restitution_damping(self, effective_mass, damping_ratio):
        """Cⁿ = ξ·√(5·m*·k)·δ^{1/4} (eq 14; EDEM's and LIGGGHTS' 2√(5/6)·β·√(Sₙm*)): ζ exactly."""
        return damping_ratio * (5.0 * effective_mass * self.stiffness) ** 0.5, 0.25
