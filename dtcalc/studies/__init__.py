"""Studies built on the relations and the engine: verify, solve, fit, compare, scale, figures.

Each takes plain numbers (SI; ``error`` is α in %) and returns a small result record with an
``as_dict()`` of SI values under snake_case keys; none prints or reads options. One module per study;
:mod:`~dtcalc.studies.settings` holds what they share: the
:class:`~dtcalc.studies.settings.Simulation` record of a collision's settings, built and validated once,
which verify, solve, fit and oblique also take whole as ``simulation=``.
"""

from __future__ import annotations

from .compare import (
    Comparison,
    compare,
)
from .figures import (
    FIGURE5_REAL,
    FIGURE5_SCALED,
    FIGURE6_RADII,
    FIGURE_COLUMNS,
    FIGURE_NUMBERS,
    FIGURE_TITLES,
    FIGURE_VELOCITIES,
    OBLIQUE_FIGURE_FRICTION,
    PAPER_RADIUS,
    SETTING_COLUMNS,
    FigureData,
    figure,
)
from .fit import (
    Fit,
    fit,
)
from .scale import (
    EXPONENTS,
    Scaling,
    scale,
)
from .settings import (
    DEFAULT_RAYLEIGH_LIMIT,
    DEFAULT_TOLERANCE,
    FIT_C_MAX,
    FIT_C_MIN,
    FIT_POINTS,
    FIT_R2_WARNING,
    LOCATE_PHASES,
    LOCATE_RATIO,
    OBLIQUE_LANE_COST,
    RAYLEIGH_WARNING,
    REFERENCE_STEPS,
    SAFE_BELOW,
    SCAN_BATCH,
    SOLVE_C_MAX,
    SOLVE_C_MIN,
    SOLVE_GRID_RATIO,
    SOLVE_INTEGRATOR,
    SOLVE_PHASES,
    STEP_OVERHEAD,
    VERIFY_INTEGRATOR,
    LawTimes,
    Obliquity,
    Simulation,
    converged_restitution,
    impact_velocity,
    onset_phase_values,
    paper_setting_law,
)
from .solve import (
    Solution,
    oblique,
    solve,
    solve_grid,
)
from .verify import (
    Verification,
    verify,
)

__all__ = [
    "DEFAULT_RAYLEIGH_LIMIT",
    "DEFAULT_TOLERANCE",
    "EXPONENTS",
    "FIGURE5_REAL",
    "FIGURE5_SCALED",
    "FIGURE6_RADII",
    "FIGURE_COLUMNS",
    "FIGURE_NUMBERS",
    "FIGURE_TITLES",
    "FIGURE_VELOCITIES",
    "FIT_C_MAX",
    "FIT_C_MIN",
    "FIT_POINTS",
    "FIT_R2_WARNING",
    "LOCATE_PHASES",
    "LOCATE_RATIO",
    "OBLIQUE_FIGURE_FRICTION",
    "OBLIQUE_LANE_COST",
    "PAPER_RADIUS",
    "RAYLEIGH_WARNING",
    "REFERENCE_STEPS",
    "SAFE_BELOW",
    "SCAN_BATCH",
    "SETTING_COLUMNS",
    "SOLVE_C_MAX",
    "SOLVE_C_MIN",
    "SOLVE_GRID_RATIO",
    "SOLVE_INTEGRATOR",
    "SOLVE_PHASES",
    "STEP_OVERHEAD",
    "VERIFY_INTEGRATOR",
    "Comparison",
    "FigureData",
    "Fit",
    "LawTimes",
    "Obliquity",
    "Scaling",
    "Simulation",
    "Solution",
    "Verification",
    "compare",
    "converged_restitution",
    "figure",
    "fit",
    "impact_velocity",
    "oblique",
    "onset_phase_values",
    "paper_setting_law",
    "scale",
    "solve",
    "solve_grid",
    "verify",
]
