"""Derjaguin–Muller–Toporov: Hertz's force less a constant pull, Fⁿₑ = k·δ^{3/2} − 4π·γ·R*, while
δ > 0 (LAMMPS ``pair_style granular … dmt E η ν γ``, src/GRANULAR/pair_granular.cpp:
``Fne -= 4*MY_PI*normal_coeffs[3]*Reff``; contact begins and ends at δ = 0)."""

from __future__ import annotations

import math

from .hertz import Hertz


class DMT(Hertz):
    """Hertz with k = (4/3)·E*·√R*, and the surface energy γ (J/m²) of ``surface_energy``."""

    _fields = ("stiffness", "effective_radius", "surface_energy")
    __slots__ = ("surface_energy",)
    name = "dmt"
    cohesive = True
    paper_fitted = False

    def extra_force(self, delta):
        return -4.0 * math.pi * self.surface_energy * self.effective_radius

    @property
    def coulomb_offset(self):
        """What the Coulomb limit adds to the Hertz part k·δ^{3/2}: pair_granular.cpp's Fncrit = |Fne + 2·F_pulloff|,
        F_pulloff = 4π·γ·R*, with its Fne already less 4π·γ·R*, is |k·δ^{3/2} + 4π·γ·R*|."""
        return 4.0 * math.pi * self.surface_energy * self.effective_radius

    def restitution_damping(self, effective_mass, damping_ratio):
        return None  # the restitution of a cohesive contact is an output
