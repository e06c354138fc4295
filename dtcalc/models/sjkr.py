"""LIGGGHTS' simplified JKR cohesion (``cohesion sjkr``, src/cohesion_model_sjkr.h): an attraction
equal to the cohesion energy density k (J/m³) times the contact area of the overlapping spheres,

    pair: A = −(π/4)·(d − rᵢ − rⱼ)(d + rᵢ − rⱼ)(d − rᵢ + rⱼ)(d + rᵢ + rⱼ)/d²,  d = rᵢ + rⱼ − δ;
    wall: A = π·(rᵢ² − d²),  d = rᵢ − δ,

added to the normal force while the spheres overlap (δ > 0)."""

from __future__ import annotations

import math

from .._record import Record


class SJKR(Record):
    """``energy_density`` k (J/m³); the radii of the two spheres (``radius_b`` None for a wall)."""

    _fields = ("energy_density", "radius_a", "radius_b")
    __slots__ = _fields
    name = "sjkr"

    def area(self, delta):
        ri = self.radius_a
        if self.radius_b is None:
            d = ri - delta
            return (ri * ri - d * d) * math.pi
        rj = self.radius_b
        d = ri + rj - delta
        return -math.pi / 4.0 * ((d - ri - rj) * (d + ri - rj) * (d - ri + rj) * (d + ri + rj)) / (d * d)

    def force(self, delta):
        """−k·A(δ), N (attractive)."""
        return -self.energy_density * self.area(delta)
