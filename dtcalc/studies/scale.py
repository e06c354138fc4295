"""scale: the factors by which the step grows with R or E."""

from __future__ import annotations

from .._record import Record
from ..bodies import Body, Pair
from ..errors import InvalidInput
from ..relations import (
    DEFAULT_ERROR,
    step,
)


class Scaling(Record):
    """How the step of each model changes from one state of the particles to another."""

    _fields = ("changes", "factors", "exponents", "steps", "error")
    __slots__ = _fields

    def as_dict(self) -> dict:
        return {
            "error": self.error,
            "changes": {q: {"from": a, "to": b} for q, (a, b) in self.changes.items()},
            "models": {
                model: {
                    "factor": self.factors[model],
                    "dt_from": self.steps[model][0],
                    "dt_to": self.steps[model][1],
                    "exponents": self.exponents[model],
                }
                for model in self.factors
            },
        }


# Δt ∝ R (both), ∝ G^{-1/2}·ρ^{1/2} (linear, eq 22), ∝ G^{-2/5}·ρ^{2/5}·v^{-1/5} (Hertz, eq 23)
EXPONENTS = {
    "linear": {"radius": 1.0, "youngs": -0.5, "density": 0.5, "velocity": 0.0},
    "hertz": {"radius": 1.0, "youngs": -0.4, "density": 0.4, "velocity": -0.2},
}


def scale(
    body: Body,
    velocity: float,
    *,
    error: float = DEFAULT_ERROR,
    to_radius=None,
    to_youngs=None,
    to_density=None,
    to_velocity=None,
) -> Scaling:
    """The factors Δt_new/Δt_old for both models when R, E, ρ or v change (equal spheres)."""
    changes = {}
    for name, new in (("radius", to_radius), ("youngs", to_youngs), ("density", to_density), ("velocity", to_velocity)):
        if new is not None:
            old = velocity if name == "velocity" else getattr(body, name)
            changes[name] = (old, new)
    if not changes:
        raise InvalidInput(
            "to_radius", "missing", "give at least one of --to-radius, --to-youngs, --to-density, --to-velocity"
        )
    new_body = Body(
        changes.get("radius", (0, body.radius))[1],
        changes.get("density", (0, body.density))[1],
        changes.get("youngs", (0, body.youngs))[1],
        body.poisson,
    )
    new_velocity = changes.get("velocity", (0, velocity))[1]
    steps = {
        "linear": (step("linear", Pair(body), error=error).dt, step("linear", Pair(new_body), error=error).dt),
        "hertz": (
            step("hertz", Pair(body), error=error, velocity=velocity).dt,
            step("hertz", Pair(new_body), error=error, velocity=new_velocity).dt,
        ),
    }
    factors = {model: new / old for model, (old, new) in steps.items()}
    exponents = {model: {q: EXPONENTS[model][q] for q in changes} for model in steps}
    return Scaling(changes, factors, exponents, steps, error)
