"""The normal dashpot: Cⁿ(δ)·δ̇, as the engines name their damping models.

- ``restitution`` (the paper's eq 9 and 14, EDEM's and LIGGGHTS' ζ-based damping): the
  coefficient that gives the restitution ζ exactly (linear) or by the √5 calibration (Hertz);
- LAMMPS ``pair_style granular … damping`` (29 Sep 2021, src/GRANULAR/pair_granular.cpp, the
  ``damp_normal`` of each model times the coefficient η): ``velocity`` η; ``mass_velocity`` η·m*
  (also ``gran/hooke*``'s m*·γn); ``viscoelastic`` η·m*·a, a the contact radius (also
  ``gran/hertz/history``'s √(δR*)·m*·γn; LAMMPS' default); ``tsuji`` η(e)·√(m*·knfac), η(e) the
  polynomial LAMMPS fits to Tsuji's restitution, knfac the normal part's stiffness factor.
"""

from __future__ import annotations

import numpy as np

from ..errors import InvalidInput
from ..limits import DAMPING_MODEL_NAMES as DAMPING_MODELS


def tsuji_eta(e):
    """η(e) of LAMMPS' ``damping tsuji`` (pair_granular.cpp, init_one), for the restitution e."""
    return 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6


def check_damping_model(name: str) -> str:
    if name not in DAMPING_MODELS:
        raise InvalidInput("damping", name, f"it must be one of {', '.join(DAMPING_MODELS)}")
    return name


def power_form(model: str, normal, effective_mass, factor):
    """(c, q) with Cⁿ = c·δ^q for a power-law normal part (k·δ^p): velocity (η, 0); mass_velocity
    (η·m*, 0); viscoelastic (η·m*·√R*, 1/2); tsuji (η·√(m*·k), (p − 1)/2)."""
    if model == "velocity":
        return factor, 0.0
    if model == "mass_velocity":
        return factor * effective_mass, 0.0
    if model == "viscoelastic":
        return factor * effective_mass * normal.effective_radius**0.5, 0.5
    # tsuji: knfac = k·δ^{p−1}
    return factor * (effective_mass * normal.stiffness) ** 0.5, 0.5 * (normal.exponent - 1.0)


def coefficient_of(law, delta):
    """Cⁿ(δ) (N·s/m) of a law whose normal part is no power law (JKR): the damping model's
    ``damp_normal`` with the part's own contact radius and stiffness factor."""
    model, eta, m, normal = law.damping_model, law.damping_factor, law.effective_mass, law.normal
    if model == "velocity":
        return eta * np.ones_like(np.asarray(delta, dtype=float))
    if model == "mass_velocity":
        return eta * m * np.ones_like(np.asarray(delta, dtype=float))
    if model == "viscoelastic":
        return eta * m * normal.contact_radius(delta)
    if model == "tsuji":
        return eta * np.sqrt(m * normal.stiffness_factor(delta))
    raise InvalidInput("damping", model, f"the {normal.name} normal model has no {model} damping")
