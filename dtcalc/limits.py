"""The allowed range and unit of every input quantity, defined once.

The command line's parameter types, :class:`~dtcalc.bodies.Body` and
:class:`~dtcalc.bodies.Wall`, the studies, ``batch``'s columns and every message read
this table, so a range is written in one place and described the same way everywhere:

>>> LIMITS["poisson"].describe()
'in (-1, 0.5]'
>>> check("radius", -1.0)
Traceback (most recent call last):
...
dtcalc.errors.InvalidInput: radius: -1 m is not allowed; it must be > 0 m
"""

from __future__ import annotations

import math

from ._record import Record
from .errors import InvalidInput
from .units import SI_UNIT, as_text

# The recommended step (min(accuracy step, F·T_R, stability limit)): F by default, and the fraction of the
# Rayleigh time above which a step a script is handed is warned about whatever --quiet says.
DEFAULT_RAYLEIGH_LIMIT = 0.4
RAYLEIGH_WARNING = 0.4
# Limits that are physics: the accepted error α (%) and the peak overlap of a Hertz impact as a fraction of R*.
MAX_ERROR = 50.0
# Half of R*, not less: the paper's own softest case (E = 2.1 MPa, 3 cm, 0.5 m/s; its ×100) reaches 0.24 R*.
MAX_OVERLAP_FRACTION = 0.5


class Limit(Record):
    """The allowed range of one quantity: ``kind`` of :data:`dtcalc.units.UNITS`; bounds
    ``above`` / ``at_least`` (lower, exclusive / inclusive) and ``below`` / ``at_most`` (upper);
    ``plausible`` the smallest value a plain number is expected to have, ``hint`` what a
    warning says below it; ``reason`` why a bound is there where it is physics, not arithmetic
    (said when a value beyond it is refused)."""

    _fields = ("kind", "above", "at_least", "below", "at_most", "plausible", "hint", "reason")
    __slots__ = _fields
    _defaults = {  # noqa: RUF012
        "above": None, "at_least": None, "below": None, "at_most": None, "plausible": None, "hint": "", "reason": "",
    }  # fmt: skip

    @property
    def unit(self) -> str:
        return SI_UNIT[self.kind]

    def allows(self, value):
        """Whether ``value`` (a float, or elementwise for an array) lies in the range."""
        ok = value == value  # False for NaN
        ok = ok & (abs(value) < math.inf)
        if self.above is not None:
            ok = ok & (value > self.above)
        if self.at_least is not None:
            ok = ok & (value >= self.at_least)
        if self.below is not None:
            ok = ok & (value < self.below)
        if self.at_most is not None:
            ok = ok & (value <= self.at_most)
        return ok

    def describe(self) -> str:
        """The range in words with its unit: ``> 0 m``, ``in (0, 1]``, ``>= 1``."""
        u = f" {self.unit}" if self.unit else ""
        lower = self.above if self.above is not None else self.at_least
        upper = self.below if self.below is not None else self.at_most
        if lower is not None and upper is not None:
            lo = "(" if self.above is not None else "["
            hi = ")" if self.below is not None else "]"
            return f"in {lo}{lower:g}, {upper:g}{hi}{u}"
        if lower is not None:
            return f"{'>' if self.above is not None else '>='} {lower:g}{u}"
        if upper is not None:
            return f"{'<' if self.below is not None else '<='} {upper:g}{u}"
        return "finite"

    def allowed(self) -> str:
        """What a refusal says is allowed: the range, and why where the bound is physics."""
        return f"it must be {self.describe()}" + (f": {self.reason}" if self.reason else "")

    def check(self, name: str, value):
        """``value`` (a float or an array) if it is allowed, else :class:`InvalidInput` naming ``name``
        and the range."""
        if value is None:
            raise InvalidInput(name, "missing", f"it must be {self.describe()}")
        if getattr(value, "ndim", 0) and value.size:  # an array within the range where its extremes are (a NaN
            if self.allows(float(value.min())) and self.allows(float(value.max())):  # is its min and max)
                return value
        ok = self.allows(value)
        if getattr(ok, "ndim", 0):  # an array: every element, naming the first that is not
            if ok.all():
                return value
            value = float(value[~ok].flat[0])
        elif ok:
            return value
        raise InvalidInput(name, as_text(value, self.unit), self.allowed())

    def implausible(self, value) -> bool:
        """A plain number (no unit written) below the plausible range: probably a unit forgotten."""
        return self.plausible is not None and not getattr(value, "had_unit", False) and value < self.plausible


_LENGTH = Limit("length", above=0)
_DENSITY = Limit(
    "density",
    above=0,
    plausible=100,
    hint="a density below 100 kg/m³ is unusual for a DEM material; did you forget the unit? "
    "{text} is {text} kg/m3, write e.g. {text}g/cm3",
)
_MODULUS = Limit(
    "pressure",
    above=0,
    plausible=1e5,
    hint="a Young's modulus below 100 kPa is unusual for a DEM material; did you forget the unit? "
    "{text} is {text} Pa, write e.g. {text}GPa",
)
_POISSON = Limit("number", above=-1, at_most=0.5)  # 0.5: incompressible (hydrogels)

LIMITS: dict[str, Limit] = {
    "radius": _LENGTH,
    "radius_b": _LENGTH,
    "wall_radius": Limit("length"),  # a curved wall's signed radius of curvature: any finite length but 0
    "density": _DENSITY,
    "density_b": _DENSITY,
    "youngs": _MODULUS,
    "youngs_b": _MODULUS,
    "poisson": _POISSON,
    "poisson_b": _POISSON,
    "restitution": Limit("number", above=0, at_most=1),
    "velocity": Limit("velocity", above=0),
    "error": Limit(
        "percent",
        above=0,
        at_most=MAX_ERROR,
        plausible=0.1,
        hint="an error of {text} % is below 0.1 %; the error is in percent (5 % is written 5)",
        reason="a restitution off by more than half is no accuracy target, and both fits end below it "
        "(at C_ΔT = 0.05 eq 22 reaches 41.7 %, eq 23 6.7 %)",
    ),
    "dt": Limit("time", above=0),
    "stiffness": Limit("stiffness", above=0),
    "tolerance": Limit("percent", at_least=0),
    "onset_phase": Limit("number", at_least=0, below=1),
    "c_dt": Limit("number", above=0),
    "c_min": Limit("number", above=0, below=1),
    "c_max": Limit("number", above=0, at_most=2),
    "rayleigh_limit": Limit("number", above=0),  # F of the recommended step's cap F·T_R
    # δ_max/R* of a Hertz impact (the speed's limit, checked where the pair and the speed meet)
    "overlap_fraction": Limit(
        "number",
        above=0,
        at_most=MAX_OVERLAP_FRACTION,
        reason="Hertz' contact is a small overlap beside the radius (its contact circle would be as wide as R* "
        "here); lower the speed, or check the units of the speed and the modulus",
    ),
    "angle": Limit("angle", at_least=0, below=90),  # degrees from the normal
    "friction": Limit("number", at_least=0),  # Coulomb's μ
    "tangential_stiffness": Limit("number", above=0),  # N/m (linear) or N/m^{3/2} (Hertz–Mindlin)
    "tangential_damping": Limit("number", at_least=0),  # N·s/m (linear) or N·s/m^{5/4}
    "spin": Limit("number"),  # rad/s, any finite value
    "damping_coefficient": Limit("number", at_least=0),  # η of LAMMPS' dampings, in LAMMPS' units
    "surface_energy": Limit("number", above=0),  # γ of DMT and JKR, J/m²
    "cohesion_energy_density": Limit("number", above=0),  # k of LIGGGHTS sjkr, J/m³
    # whole numbers
    "onset_phases": Limit("count", at_least=1, at_most=100_000),
    "max_steps": Limit("count", at_least=1),
    "points": Limit("count", at_least=3, at_most=100_000),
}


# The fractions of the Rayleigh time T_R a recommended step is held to: its cap F·T_R unless told otherwise,
# and the fraction above which a step is warned about (in a packed bed, many contacts at once, it may not be safe).
DEFAULT_RAYLEIGH_LIMIT = 0.4
RAYLEIGH_WARNING = 0.4


# The names of the contact-law parts (dtcalc.models registers one class for each; the CLI offers them
# without importing the models, and so numpy, at start-up).
NORMAL_MODEL_NAMES = ("linear", "hertz", "dmt", "jkr")
DAMPING_MODEL_NAMES = ("restitution", "velocity", "mass_velocity", "viscoelastic", "tsuji")
COHESION_MODEL_NAMES = ("sjkr",)
TANGENTIAL_MODEL_NAMES = ("history", "linear_history", "mindlin", "linear_nohistory")  # dtcalc.decks.models


def check(name: str, value, limit: str | None = None):
    """``value`` if it lies in the range of ``LIMITS[limit or name]``, else :class:`InvalidInput`."""
    return LIMITS[limit or name].check(name, value)


def check_count(name: str, value) -> int:
    """A whole number in the range of ``LIMITS[name]``."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise InvalidInput(name, as_text(value), f"it must be a whole number {LIMITS[name].describe()}")
    return LIMITS[name].check(name, value)
