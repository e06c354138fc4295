"""Bodies, a rigid flat wall, and the effective quantities of a colliding pair.

Everything is SI: radius in m, density in kg/m³, Young's modulus in Pa.
The functions work on floats and on numpy arrays alike (batch mode passes
arrays); :class:`Body` checks its inputs only when they are plain numbers.

>>> pair = Pair(Body(radius=0.03))
>>> round(pair.effective_radius, 6)
0.015
>>> Pair.with_wall(Body(radius=0.03)).effective_radius
0.03
"""

from __future__ import annotations

import math

from ._record import Record
from .units import check_range

# Table 1 of the paper: the defaults.
DEFAULT_DENSITY = 8000.0  # kg/m³
DEFAULT_YOUNGS = 210e9  # Pa
DEFAULT_POISSON = 0.3
DEFAULT_RESTITUTION = 0.75


def shear_modulus(youngs, poisson):
    """G = E / (2(1 + ν)), Pa (SPEC §1 symbols)."""
    return youngs / (2.0 * (1.0 + poisson))


def sphere_mass(radius, density):
    """m = (4/3)·π·R³·ρ, kg."""
    return 4.0 / 3.0 * math.pi * radius**3 * density


def plane_strain_modulus(youngs, poisson):
    """K_i = E_i / (1 − ν_i²), Pa (eq 15)."""
    return youngs / (1.0 - poisson * poisson)


def series(x, y):
    """x·y/(x + y): the combination rule of eqs 8, 11, 15 and 16.

    ``y = math.inf`` (a wall's radius, mass or a rigid wall's modulus) gives ``x``
    exactly.
    """
    if isinstance(y, float) and math.isinf(y):
        return x
    return x * y / (x + y)


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


class Body(Record):
    """A sphere: radius R (m), density ρ (kg/m³), Young's modulus E (Pa), Poisson's ratio ν."""

    __slots__ = ("density", "poisson", "radius", "youngs")
    _fields = ("radius", "density", "youngs", "poisson")

    def __init__(self, radius, density=DEFAULT_DENSITY, youngs=DEFAULT_YOUNGS, poisson=DEFAULT_POISSON):
        self._init(radius=radius, density=density, youngs=youngs, poisson=poisson)
        if _is_number(self.radius):
            check_range("radius", self.radius, above=0, unit="m")
        if _is_number(self.density):
            check_range("density", self.density, above=0, unit="kg/m3")
        if _is_number(self.youngs):
            check_range("youngs", self.youngs, above=0, unit="Pa")
        if _is_number(self.poisson):
            check_range("poisson", self.poisson, above=-1, below=0.5)

    @property
    def mass(self):
        """m = (4/3)πR³ρ, kg."""
        return sphere_mass(self.radius, self.density)

    @property
    def shear_modulus(self):
        """G = E/(2(1+ν)), Pa."""
        return shear_modulus(self.youngs, self.poisson)

    @property
    def plane_strain_modulus(self):
        """K = E/(1−ν²), Pa (eq 15)."""
        return plane_strain_modulus(self.youngs, self.poisson)


class Wall(Record):
    """A flat wall: infinite radius and mass; rigid unless ``youngs`` is given.

    With ``youngs`` (Pa) and ``poisson`` the wall deforms, and its K = E/(1−ν²)
    enters E* (eq 15).
    """

    __slots__ = ("poisson", "youngs")
    _fields = ("youngs", "poisson")
    radius = math.inf
    mass = math.inf

    def __init__(self, youngs=math.inf, poisson=DEFAULT_POISSON):
        self._init(youngs=youngs, poisson=poisson)
        if not math.isinf(self.youngs):
            check_range("youngs-b", self.youngs, above=0, unit="Pa")
        check_range("poisson-b", self.poisson, above=-1, below=0.5)

    @property
    def plane_strain_modulus(self):
        if math.isinf(self.youngs):
            return math.inf
        return plane_strain_modulus(self.youngs, self.poisson)


class Pair(Record):
    """Two colliding bodies ``a`` and ``b``; ``b`` defaults to ``a`` (two equal spheres)."""

    __slots__ = ("a", "b")
    _fields = ("a", "b")

    def __init__(self, a: Body, b: Body | Wall | None = None):
        self._init(a=a, b=a if b is None else b)

    @classmethod
    def with_wall(cls, a: Body, youngs: float = math.inf, poisson: float = DEFAULT_POISSON) -> Pair:
        """A sphere against a flat wall (rigid unless ``youngs`` is given)."""
        return cls(a, Wall(youngs=youngs, poisson=poisson))

    @property
    def is_wall(self) -> bool:
        return isinstance(self.b, Wall)

    @property
    def effective_mass(self):
        """m* = m_a m_b/(m_a + m_b), kg (eq 11)."""
        return series(self.a.mass, self.b.mass)

    @property
    def effective_radius(self):
        """R* = R_a R_b/(R_a + R_b), m (eq 16)."""
        return series(self.a.radius, self.b.radius)

    @property
    def effective_modulus(self):
        """E* = K* = K_a K_b/(K_a + K_b) with K_i = E_i/(1 − ν_i²), Pa (eq 15)."""
        return series(self.a.plane_strain_modulus, self.b.plane_strain_modulus)
