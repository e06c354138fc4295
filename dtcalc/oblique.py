"""The oblique collision engine's public names (:mod:`dtcalc.sim.oblique`) and the tangential part
(:mod:`dtcalc.models.tangential`)."""

from __future__ import annotations

from .models.tangential import (
    SLIDING_RULES,
    TangentialLaw,
    effective_shear_modulus,
    lammps_tangential,
    tangential_law,
)
from .sim.oblique import LAMMPS_EPSILON, ObliqueCollisions, collide_oblique

__all__ = [
    "LAMMPS_EPSILON",
    "SLIDING_RULES",
    "ObliqueCollisions",
    "TangentialLaw",
    "collide_oblique",
    "effective_shear_modulus",
    "lammps_tangential",
    "tangential_law",
]
