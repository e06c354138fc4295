"""dtcalc: DEM time steps from the accepted error in the coefficient of restitution.

The Python API is what ``import dtcalc`` gives, and only that: the names of :data:`__all__` (SI units
everywhere; ``error`` is α in percent)::

    >>> import dtcalc
    >>> pair = dtcalc.Pair(dtcalc.Body(radius=0.03))       # two equal steel spheres (Table 1)
    >>> result = dtcalc.hertz_step(pair, velocity=0.5, error=5)
    >>> f"{result.dt:.5g} s"
    '2.3426e-06 s'
    >>> f"{dtcalc.linear_step(pair, error=5).dt:.5g} s"
    '2.0486e-07 s'

- the bodies and the paper's relations: ``Body``, ``Wall``, ``Pair``, ``make_pair``, ``hertz_step``,
  ``linear_step``, ``step``, the contact and Rayleigh times; ``LIMITS``, every allowed input range;
- the collision engine: ``paper_law(model, pair, restitution)``, the paper's contact law (floats or
  one value per lane), and ``collide(law, velocity, dt, integrator=..., onset_phase=...)``, many
  collisions at once; ``make_law`` composes a law of other parts (DMT, JKR, damping models);
- the studies: ``verify``, ``solve``, ``oblique``, ``fit``, ``compare``, ``scale``, ``figure``, with
  ``Simulation`` (a collision's settings kept whole), ``Obliquity`` and ``onset_phase_values``;
- the decks: ``read_deck`` and ``judge_deck`` (what ``dtcalc check`` runs);
- the errors: ``DtcalcError`` and its family, each also the builtin it resembles.

The modules behind these names are the package's inside and move when it is reorganised. The
engine, the studies and the decks import numpy: they are loaded on first use, so ``import dtcalc``
stays light. The paper's citation and equations: ``dtcalc.paper``.
"""

import importlib

from .bodies import Body, FixedBody, Pair, Wall, make_pair, shear_modulus, sphere_mass
from .contact import damping_ratio
from .errors import (
    BadInputFile,
    DtcalcError,
    ExitStatus,
    FileNotWritable,
    InvalidInput,
    NonFiniteState,
    OutOfNumericRange,
    SimulationError,
    StepBudgetExceeded,
)
from .limits import LIMITS
from .relations import (
    StepResult,
    hertz_contact_time,
    hertz_step,
    linear_step,
    pair_rayleigh_time,
    paper_law,
    rayleigh_time,
    step,
    textbook_hertz_contact_time,
)

__version__ = "0.2.0"

# the names loaded on first use -> the module that defines them
_LAZY = {
    "collide": "dtcalc.sim.headon",
    "make_law": "dtcalc.models",
    "read_deck": "dtcalc.decks",
    "judge_deck": "dtcalc.check",
    **dict.fromkeys(
        ("verify", "solve", "oblique", "fit", "compare", "scale", "figure", "Simulation", "Obliquity",
         "onset_phase_values"),
        "dtcalc.studies",
    ),
}  # fmt: skip


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted({*globals(), *__all__})


__all__ = [
    "BadInputFile",
    "Body",
    "DtcalcError",
    "ExitStatus",
    "FileNotWritable",
    "FixedBody",
    "InvalidInput",
    "LIMITS",
    "NonFiniteState",
    "OutOfNumericRange",
    "Pair",
    "SimulationError",
    "StepBudgetExceeded",
    "StepResult",
    "Wall",
    "__version__",
    *sorted(_LAZY),
    "damping_ratio",
    "hertz_contact_time",
    "hertz_step",
    "linear_step",
    "make_pair",
    "pair_rayleigh_time",
    "paper_law",
    "rayleigh_time",
    "shear_modulus",
    "sphere_mass",
    "step",
    "textbook_hertz_contact_time",
]
