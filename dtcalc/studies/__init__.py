"""Studies built on the relations and the engine: verify, solve, fit, compare, scale, figures; the
tangential error α_t of an oblique collision (:mod:`~dtcalc.studies.tangential`, which verify, solve
and check use) and the steps of a table of particle classes (:mod:`~dtcalc.studies.batch`).

Each takes plain numbers (SI; ``error`` is α in %) and returns a small result record with an
``as_dict()`` of SI values under snake_case keys; none prints or reads options. One module per study;
:mod:`~dtcalc.studies.settings` holds what they share: the
:class:`~dtcalc.studies.settings.Simulation` record of a collision's settings, built and validated once,
which verify, solve, fit and oblique also take whole as ``simulation=``.

Importing the package imports none of them: each public name is looked up in its module on first use
(``from dtcalc.studies import verify`` loads verify.py and settings.py, not solve, fit or the figures),
so `dtcalc verify` pays for no study it does not run.
"""

from __future__ import annotations

import importlib
import sys
import types

# module -> the public names it defines, as the package re-exports them
PUBLIC = {
    "settings": (
        "DEFAULT_RAYLEIGH_LIMIT",
        "DEFAULT_TOLERANCE",
        "FIT_C_MAX",
        "FIT_C_MIN",
        "FIT_POINTS",
        "FIT_R2_WARNING",
        "LOCATE_PHASES",
        "LOCATE_RATIO",
        "OBLIQUE_LANE_COST",
        "RAYLEIGH_WARNING",
        "REFERENCE_STEPS",
        "SAFE_BELOW",
        "SCAN_BATCH",
        "SOLVE_C_MAX",
        "SOLVE_C_MIN",
        "SOLVE_GRID_RATIO",
        "SOLVE_INTEGRATOR",
        "SOLVE_PHASES",
        "STEP_OVERHEAD",
        "VERIFY_INTEGRATOR",
        "LawTimes",
        "Obliquity",
        "Simulation",
        "converged_restitution",
        "impact_velocity",
        "onset_phase_values",
        "paper_setting_law",
    ),
    "verify": (
        "Verification",
        "verify",
    ),
    "solve": (
        "Solution",
        "oblique",
        "solve",
        "solve_grid",
    ),
    "fit": (
        "Fit",
        "fit",
    ),
    "compare": (
        "Comparison",
        "compare",
    ),
    "scale": (
        "EXPONENTS",
        "Scaling",
        "scale",
    ),
    "figures": (
        "FIGURE5_REAL",
        "FIGURE5_SCALED",
        "FIGURE6_RADII",
        "FIGURE_COLUMNS",
        "FIGURE_NUMBERS",
        "FIGURE_TITLES",
        "FIGURE_VELOCITIES",
        "OBLIQUE_FIGURE_FRICTION",
        "PAPER_RADIUS",
        "SETTING_COLUMNS",
        "FigureData",
        "figure",
    ),
}
_MODULE_OF = {name: module for module, names in PUBLIC.items() for name in names}


def __getattr__(name: str):
    module = _MODULE_OF.get(name)
    if module is None:
        if name in PUBLIC:  # a submodule by its own name (``from dtcalc.studies import settings``)
            return importlib.import_module(f"{__name__}.{name}")
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{module}"), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted({*globals(), *__all__})


class _Package(types.ModuleType):
    """The package, whose names ``verify``, ``solve``, ``fit``, ``compare`` and ``scale`` stay the
    study functions when their submodules are imported (the import system binds a submodule on its
    package under the submodule's name)."""

    def __setattr__(self, name, value):
        if isinstance(value, types.ModuleType) and name in _MODULE_OF and value.__name__ == f"{__name__}.{name}":
            value = getattr(value, name)
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package

__all__ = sorted(_MODULE_OF)  # every public name of PUBLIC
