"""Bodies, a flat wall, and the effective quantities of a colliding pair (eqs 11, 15, 16).

Everything is SI: radius in m, density in kg/m³, Young's modulus in Pa.
The functions work on floats and on numpy arrays alike (batch mode passes
arrays); :class:`Body` checks its inputs only when they are plain numbers.

>>> pair = Pair(Body(radius=0.03))
>>> round(pair.effective_radius, 6)
0.015
>>> Pair.with_wall(Body(radius=0.03)).effective_radius
0.03
>>> make_pair(0.03, radius_b=0.01).b.radius
0.01
"""

from __future__ import annotations

import math

from ._record import Record
from .errors import InvalidInput
from .limits import check
from .units import as_text

# Table 1 of the paper: the defaults.
DEFAULT_DENSITY = 8000.0  # kg/m³
DEFAULT_YOUNGS = 210e9  # Pa
DEFAULT_POISSON = 0.3
DEFAULT_RESTITUTION = 0.75


def shear_modulus(youngs, poisson):
    """G = E / (2(1 + ν)), Pa."""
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
    """A solid sphere.

    Parameters
    ----------
    radius : float
        R, m.
    density : float
        ρ, kg/m³ (Table 1: 8000).
    youngs : float
        Young's modulus E, Pa (Table 1: 210e9).
    poisson : float
        Poisson's ratio ν, in (−1, 0.5] (Table 1: 0.3; 0.5 an incompressible solid).
    """

    __slots__ = ("density", "poisson", "radius", "youngs")
    _fields = ("radius", "density", "youngs", "poisson")

    def __init__(self, radius, density=DEFAULT_DENSITY, youngs=DEFAULT_YOUNGS, poisson=DEFAULT_POISSON):
        self._init(radius=radius, density=density, youngs=youngs, poisson=poisson)
        for name in self._fields:
            value = getattr(self, name)
            if _is_number(value):
                check(name, value)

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


class FixedBody(Body):
    """A sphere held fixed: its own radius and material, but infinite mass and inertia (it neither
    moves nor turns). Against it the effective mass is body a's own, m* = m_a (eq 11)."""

    __slots__ = ()
    mass = math.inf


class Wall(Record):
    """A wall: infinite mass; flat (infinite radius) unless ``radius`` is given; rigid unless ``youngs``
    (Pa) is given.

    With ``youngs`` and ``poisson`` the wall deforms, and its K = E/(1−ν²) enters E* (eq 15).

    ``radius`` is a curved wall's radius of curvature at the contact as LAMMPS' region walls pass it
    into the law (src/GRANULAR/fix_wall_gran.cpp: R* = R·R_w/(R + R_w)), negative for a concave
    surface (the particle inside it): R* grows above the particle's own R there. It enters R* and
    nothing else: the wall's lever arm stays zero and the particle's own radius is its lever arm.

    >>> round(Pair.with_wall(Body(0.5), radius=-30.0).effective_radius, 6)
    0.508475
    """

    __slots__ = ("poisson", "radius", "youngs")
    _fields = ("youngs", "poisson", "radius")
    _defaults = {"radius": math.inf}  # noqa: RUF012
    mass = math.inf

    def __init__(self, youngs=math.inf, poisson=DEFAULT_POISSON, radius=math.inf):
        self._init(youngs=youngs, poisson=poisson, radius=radius)
        if _is_number(self.youngs) and not self.is_rigid:
            check("youngs_b", self.youngs)
        if _is_number(self.poisson):
            check("poisson_b", self.poisson)
        if _is_number(self.radius) and not math.isinf(self.radius):
            check("wall_radius", self.radius)
            if self.radius == 0:
                raise InvalidInput("wall_radius", "0 m", "a flat wall has no radius: leave it out")

    @property
    def is_flat(self) -> bool:
        return _is_number(self.radius) and math.isinf(self.radius)

    @property
    def is_rigid(self) -> bool:
        return _is_number(self.youngs) and math.isinf(self.youngs)

    @property
    def plane_strain_modulus(self):
        if self.is_rigid:
            return math.inf
        return plane_strain_modulus(self.youngs, self.poisson)


class Pair(Record):
    """Two colliding bodies ``a`` and ``b``; ``b`` defaults to ``a`` (two equal spheres)."""

    __slots__ = ("a", "b")
    _fields = ("a", "b")

    def __init__(self, a: Body, b: Body | Wall | None = None):
        self._init(a=a, b=a if b is None else b)

    @classmethod
    def with_wall(
        cls, a: Body, youngs: float = math.inf, poisson: float = DEFAULT_POISSON, radius: float = math.inf
    ) -> Pair:
        """A sphere against a wall: flat unless ``radius`` (a curved wall's signed radius of curvature,
        :class:`Wall`), rigid unless ``youngs`` is given."""
        return cls(a, Wall(youngs=youngs, poisson=poisson, radius=radius))

    @property
    def is_wall(self) -> bool:
        return isinstance(self.b, Wall)

    @property
    def b_is_fixed(self) -> bool:
        """Body b does not move: a wall or a fixed sphere."""
        return self.is_wall or isinstance(self.b, FixedBody)

    @property
    def is_equal(self) -> bool:
        """Body b is body a itself (two equal spheres)."""
        return self.b is self.a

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


def _finite_or_none(x):
    return None if isinstance(x, float) and math.isinf(x) else x


def pair_fields(pair: Pair) -> dict:
    """The input quantities of a pair, keyed as the options are (``None`` for a rigid wall's modulus)."""
    a, b = pair.a, pair.b
    fields = {"radius": a.radius, "density": a.density, "youngs": a.youngs, "poisson": a.poisson}
    if pair.is_wall:
        fields.update(wall=True, youngs_b=_finite_or_none(b.youngs), poisson_b=b.poisson)
    else:
        fields.update(wall=False, radius_b=b.radius, density_b=b.density, youngs_b=b.youngs, poisson_b=b.poisson)
        fields["fixed_b"] = pair.b_is_fixed
    return fields


class Impact(Record):
    """An oblique impact: relative speed ``velocity`` (m/s) at ``angle`` (degrees from the normal),
    initial spins ``spin_a``, ``spin_b`` (rad/s, about z = n₀ × t₀)."""

    _fields = ("velocity", "angle", "spin_a", "spin_b")
    __slots__ = _fields

    @property
    def normal(self) -> float:
        return self.velocity * math.cos(math.radians(self.angle))

    @property
    def tangential(self) -> float:
        return self.velocity * math.sin(math.radians(self.angle))


def make_pair(
    radius,
    density=DEFAULT_DENSITY,
    youngs=DEFAULT_YOUNGS,
    poisson=DEFAULT_POISSON,
    *,
    radius_b=None,
    density_b=None,
    youngs_b=None,
    poisson_b=None,
    wall: bool = False,
    fixed_b: bool = False,
    wall_radius=None,
) -> Pair:
    """The pair from the quantities of body a and, optionally, body b.

    Each quantity of body b defaults to body a's; with none given, b *is* a (two equal
    spheres). ``wall=True`` makes b a flat wall: rigid unless ``youngs_b`` is given, of
    Poisson's ratio ``poisson_b`` (default: a's); a wall has no radius or density, so
    ``radius_b`` and ``density_b`` are refused with it. ``fixed_b=True`` holds sphere b fixed
    (:class:`FixedBody`: its own radius and material, infinite mass). ``wall_radius`` (with ``wall``
    only) curves the wall: its signed radius of curvature at the contact, negative for a concave
    surface, as LAMMPS' region walls pass it (:class:`Wall`); its magnitude must exceed ``radius``.
    """
    a = Body(radius, density, youngs, poisson)
    given_b = {"radius_b": radius_b, "density_b": density_b, "youngs_b": youngs_b, "poisson_b": poisson_b}
    for name, value in given_b.items():
        if value is not None:
            check(name, value)
    if wall and fixed_b:
        raise InvalidInput("fixed_b", "given with --wall", "a wall is fixed already: give --wall or --fixed-b")
    if wall_radius is not None:
        if not wall:
            raise InvalidInput("wall_radius", as_text(wall_radius), "a sphere's curvature is its radius: give --wall")
        if _is_number(wall_radius) and _is_number(radius) and wall_radius < 0 and -wall_radius <= radius:
            raise InvalidInput("wall_radius", as_text(wall_radius), f"a concave wall must be wider than the particle: "
                               f"|R_w| > R = {as_text(radius)}")  # fmt: skip
    if wall:
        for name in ("radius_b", "density_b"):
            if given_b[name] is not None:
                raise InvalidInput(name, as_text(given_b[name]), "a wall has no size or mass: leave it out with --wall")
        return Pair.with_wall(
            a,
            youngs=math.inf if youngs_b is None else youngs_b,
            poisson=poisson if poisson_b is None else poisson_b,
            radius=math.inf if wall_radius is None else wall_radius,
        )
    if all(value is None for value in given_b.values()) and not fixed_b:
        return Pair(a)
    b = (FixedBody if fixed_b else Body)(
        radius if radius_b is None else radius_b,
        density if density_b is None else density_b,
        youngs if youngs_b is None else youngs_b,
        poisson if poisson_b is None else poisson_b,
    )
    return Pair(a, b)
