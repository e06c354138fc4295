"""dtcalc: DEM time steps from the accepted error in the coefficient of restitution.

The Python API (SI units everywhere; ``error`` is α in percent)::

    >>> import dtcalc
    >>> pair = dtcalc.Pair(dtcalc.Body(radius=0.03))       # two equal steel spheres (Table 1)
    >>> result = dtcalc.hertz_step(pair, velocity=0.5, error=5)
    >>> f"{result.dt:.5g} s"
    '2.3426e-06 s'
    >>> f"{dtcalc.linear_step(pair, error=5).dt:.5g} s"
    '2.0486e-07 s'

The collision engine (``dtcalc.engine``) and the studies (``dtcalc.studies``: verify,
solve, fit, compare, scale, figures) import numpy; they are loaded on first use, so
``import dtcalc`` stays light. The paper's citation and equations: ``dtcalc.paper``.
"""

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
from .relations import (
    StepResult,
    hertz_contact_time,
    hertz_step,
    linear_step,
    pair_rayleigh_time,
    rayleigh_time,
    step,
    textbook_hertz_contact_time,
)

__version__ = "0.2.0"

__all__ = [
    "BadInputFile",
    "Body",
    "DtcalcError",
    "ExitStatus",
    "FileNotWritable",
    "FixedBody",
    "InvalidInput",
    "NonFiniteState",
    "OutOfNumericRange",
    "Pair",
    "SimulationError",
    "StepBudgetExceeded",
    "StepResult",
    "Wall",
    "__version__",
    "damping_ratio",
    "hertz_contact_time",
    "hertz_step",
    "linear_step",
    "make_pair",
    "pair_rayleigh_time",
    "rayleigh_time",
    "shear_modulus",
    "sphere_mass",
    "step",
    "textbook_hertz_contact_time",
]
