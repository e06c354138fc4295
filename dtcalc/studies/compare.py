"""compare: every peer's criterion for the same particles."""

from __future__ import annotations

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Pair
from ..models import NORMAL_MODELS
from ..relations import (
    DEFAULT_ERROR,
)
from .verify import (
    verify,
)


class Comparison(Record):
    """Every peer's criterion for the same particles; with a step ``dt``, that step as a fraction of
    each criterion's time and its simulated α (touching start) for each model and integrator."""

    _fields = ("pair", "velocity", "error", "dt", "criteria", "alpha_by_model", "edem_stiffness")
    __slots__ = _fields

    def rows(self) -> list[dict]:
        """One dict per criterion; with ``dt`` also ``dt``, ``dt_fraction_of_time`` and, on the
        paper's rows, ``alpha_sim_<integrator>`` of that row's model."""
        rows = []
        for criterion in self.criteria:
            row = criterion.as_dict()
            if self.dt is not None:
                row["dt"] = self.dt
                row["dt_fraction_of_time"] = self.dt / criterion.time
                if criterion.model is not None:
                    for name, alpha in self.alpha_by_model[criterion.model].items():
                        row[f"alpha_sim_{name.replace('-', '_')}"] = alpha
            rows.append(row)
        return rows

    def as_dict(self) -> list[dict]:  # the JSON of compare is its list of rows
        return self.rows()


def compare(
    pair: Pair,
    velocity: float,
    *,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    stiffness: float | None = None,
    dt: float | None = None,
) -> Comparison:
    """The criteria of :func:`dtcalc.criteria.criteria` and, with ``dt``, its simulated α in both models."""
    from ..criteria import criteria, edem_linear_stiffness

    rows = criteria(pair, velocity, error=error, restitution=restitution, stiffness=stiffness)
    alpha_by_model = None
    if dt is not None:
        alpha_by_model = {
            model: verify(
                model,
                pair,
                error=error,
                dt=dt,
                velocity=velocity,
                restitution=restitution,
                stiffness=None if NORMAL_MODELS[model].needs_velocity else stiffness,
            ).alpha_by_integrator
            for model in ("linear", "hertz")
        }
    return Comparison(pair, velocity, error, dt, rows, alpha_by_model, edem_linear_stiffness(pair, velocity))
