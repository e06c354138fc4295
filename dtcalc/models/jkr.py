"""Johnson–Kendall–Roberts: the adhesive elastic contact, with a neck that holds below δ = 0 down to
the pull-off distance (LAMMPS ``pair_style granular … jkr E η ν γ``, 29 Sep 2021,
src/GRANULAR/pair_granular.cpp: the contact radius a from the overlap, ``Fne = knfac*a2/Reff -
MY_2PI*a2*sqrt(4*coh*E/(MY_PI*a))`` with ``knfac = (4/3)E*·a``; a contact, once touched, lasts
while δ > δ_pull-off = a₀²/R* − 2√(π·γ·a₀/E*), a₀ = (9π·γ·R*²/(4E*))^{1/3})."""

from __future__ import annotations

import math

import numpy as np

from .hertz import Hertz

# the constants of pair_granular.cpp, as written there
PI27SQ = 266.47931882941264802866  # 27·π²
THREEROOT3 = 5.19615242270663202362  # 3·√3
SIXROOT6 = 14.69693845669906728801  # 6·√6
INVROOT6 = 0.40824829046386307274  # 1/√6


class JKR(Hertz):
    """``stiffness`` = (4/3)·E* (Pa), LAMMPS' first JKR coefficient after mixing; ``surface_energy``
    γ (J/m²). Not a power law: the engines evaluate :meth:`elastic_force` itself."""

    _fields = ("stiffness", "effective_radius", "surface_energy")
    __slots__ = ("surface_energy",)
    name = "jkr"
    cohesive = True
    paper_fitted = False
    has_power_form = False

    @property
    def stiffness_option(self):
        """(4/3)·E* (Pa), as ``--stiffness`` takes it for jkr."""
        return self.stiffness

    @property
    def effective_modulus(self):
        return 0.75 * self.stiffness

    @property
    def end_overlap(self) -> float:
        """δ at pull-off (negative, m): the neck breaks below it."""
        e, r, coh = self.effective_modulus, self.effective_radius, self.surface_energy
        a = math.cbrt(9.0 * math.pi * coh * r * r / (4.0 * e))
        return a * a / r - 2.0 * math.sqrt(math.pi * coh * a / e)

    def contact_radius(self, delta):
        """a(δ), m: the root of JKR's relation between overlap and contact radius, as LAMMPS computes it."""
        e, r, coh = self.effective_modulus, self.effective_radius, self.surface_energy
        d_r = np.asarray(delta, dtype=float) * r
        r2 = r * r
        d_r2 = d_r * d_r
        t0 = coh * coh * r2 * r2 * e
        t1 = PI27SQ * t0
        t2 = 8.0 * d_r * d_r2 * e * e * e
        t3 = 4.0 * d_r2 * e
        sqrt1 = np.maximum(0.0, t0 * (t1 + 2.0 * t2))
        t4 = np.cbrt(t1 + t2 + THREEROOT3 * math.pi * np.sqrt(sqrt1))
        t5 = t3 / t4 + t4 / e
        t6 = np.sqrt(np.maximum(0.0, 2.0 * d_r + t5))
        sqrt3 = np.maximum(0.0, 4.0 * d_r - t5 + SIXROOT6 * coh * math.pi * r2 / (e * t6))
        return INVROOT6 * (t6 + np.sqrt(sqrt3))

    def elastic_force(self, delta):
        a = self.contact_radius(delta)
        a2 = a * a
        knfac = self.stiffness * a
        e, coh = self.effective_modulus, self.surface_energy
        return knfac * a2 / self.effective_radius - 2.0 * math.pi * a2 * np.sqrt(4.0 * coh * e / (math.pi * a))

    def stiffness_factor(self, delta):
        return self.stiffness * self.contact_radius(delta)

    # The time scales: those of Hertz's contact of the same modulus (k = (4/3)·E*·√R*), which JKR's
    # approaches under load; the neck lengthens the contact, which the budget allows for.

    @property
    def hertz_stiffness(self):
        return self.stiffness * self.effective_radius**0.5

    def peak_overlap(self, effective_mass, velocity):
        return (1.25 * effective_mass * velocity**2 / self.hertz_stiffness) ** 0.4

    def tangent_stiffness(self, delta):
        """dFⁿₑ/dδ, N/m, by a central difference of the force (JKR's has no closed form in δ)."""
        delta = np.asarray(delta, dtype=float)
        h = 1e-6 * np.maximum(np.abs(delta), 1e-12)
        return (self.elastic_force(delta + h) - self.elastic_force(delta - h)) / (2.0 * h)

    def pulloff_force(self):
        """3π·γ·R* (N): the force that breaks the neck under load control."""
        return 3.0 * math.pi * self.surface_energy * self.effective_radius

    @property
    def coulomb_offset(self):
        """2·F_pull-off (pair_granular.cpp: Fncrit = |Fne + 2·F_pulloff|)."""
        return 2.0 * self.pulloff_force()

    def restitution_damping(self, effective_mass, damping_ratio):
        return None
