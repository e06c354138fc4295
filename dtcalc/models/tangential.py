"""The tangential part of a contact: a spring of the tangential slip with a dashpot, cut at
Coulomb's μ·|Fⁿ|.

F_t = −k_t·s − γ_t·w_c with k_t = ``stiffness``·δ^{``stiffness_exponent``} and
γ_t = ``damping``·δ^{``damping_exponent``}:

- LIGGGHTS ``tangential history`` (src/tangential_model_history.h; EDEM's Hertz–Mindlin no-slip),
  with a Hertz normal part: k_t = 8·G*·√(R*·δ), γ_t = 2√(5/6)·ξ·√(k_t·m*) (the damping of eq 14
  written for the tangential spring);
- with a linear normal part, LAMMPS ``gran/hooke/history``'s defaults: k_t = (2/7)·Kⁿ, γ_t = ½·Cⁿ;
- LAMMPS ``granular … tangential linear_history kt xγt μ`` and ``mindlin kt|NULL xγt μ``
  (src/GRANULAR/pair_granular.cpp): γ_t = xγt times the normal dashpot, so with the normal
  damping's exponent; mindlin's k_t = kt·a, a = √(R*·δ).
"""

from __future__ import annotations

import math

import numpy as np

from .._record import Record
from ..bodies import Pair, shear_modulus
from ..contact import damping_ratio
from ..errors import InvalidInput
from ..limits import check

SLIDING_RULES = ("liggghts", "lammps", "gran", "lammps-nohistory", "gran-nohistory")
SQRT_5_6 = math.sqrt(5.0 / 6.0)


def effective_shear_modulus(pair: Pair):
    """G* with 1/G* = (2 − ν_a)/G_a + (2 − ν_b)/G_b, Pa (Mindlin; LIGGGHTS' Geff, LAMMPS' 8·G_eff/8)."""
    a, b = pair.a, pair.b
    inverse = (2.0 - a.poisson) / shear_modulus(a.youngs, a.poisson)
    if not (pair.is_wall and b.is_rigid):
        inverse = inverse + (2.0 - b.poisson) / shear_modulus(b.youngs, b.poisson)
    return 1.0 / inverse


class TangentialLaw(Record):
    """F_t = −k_t·s (− γ_t·w_c), k_t = ``stiffness``·δ^{``stiffness_exponent``} (or, with
    ``on_contact_radius``, ``stiffness``·a of the normal part's contact radius: LAMMPS' mindlin on
    JKR), γ_t = ``damping``·δ^{``damping_exponent``} (or, with ``normal_damping_factor`` x, x times
    the normal dashpot Cⁿ(δ): LAMMPS granular's xγt); ``friction`` μ; ``sliding`` the rule of the
    Coulomb cut: "liggghts" (LIGGGHTS history), "lammps" (LAMMPS granular linear_history, mindlin),
    "gran" (LAMMPS gran/hooke/history, gran/hertz/history). Fields may be floats or per-lane arrays
    (``friction``)."""

    _fields = ("model", "stiffness", "damping", "friction", "sliding", "stiffness_exponent", "damping_exponent",
               "on_contact_radius", "normal_damping_factor")  # fmt: skip
    __slots__ = _fields
    _defaults = {  # noqa: RUF012
        "stiffness_exponent": None, "damping_exponent": None, "on_contact_radius": False,
        "normal_damping_factor": None,
    }  # fmt: skip

    def _init(self, **values):
        super()._init(**values)
        law_exponent = 0.5 if self.model != "linear" else 0.0
        if self.stiffness_exponent is None:
            object.__setattr__(self, "stiffness_exponent", law_exponent)
        if self.damping_exponent is None:
            object.__setattr__(self, "damping_exponent", 0.5 * law_exponent)

    def stability_limit(self, law, velocity):
        """The tangential spring's own stability limit (s): 2/ω_t of velocity Verlet, undamped, with
        ω_t² = k_t/((2/7)·m*) (with rotation a tangential spring between solid spheres, or against a wall,
        acts on (2/7) of the effective mass) and k_t at the peak overlap of an undamped impact at the normal
        ``velocity``, where it is stiffest; infinite for a contact with no tangential spring (k_t = 0)."""
        m = law.effective_mass
        peak = law.normal.peak_overlap(m, velocity)
        if self.on_contact_radius:  # LAMMPS' mindlin on a JKR contact: k_t = kt·a
            k_t = self.stiffness * law.normal.contact_radius(peak)
        else:
            k_t = self.stiffness * peak**self.stiffness_exponent
        if not k_t > 0:
            return math.inf
        return 2.0 / math.sqrt(k_t / (2.0 / 7.0 * m))


def tangential_law(law, pair: Pair, friction, *, sliding: str = "liggghts", stiffness=None, damping=None,
                   stiffness_exponent=None) -> TangentialLaw:  # fmt: skip
    """The tangential law that goes with the normal ``law`` of ``pair``.

    A Hertz-type normal part (δ^{3/2}) gets LIGGGHTS' defaults: k_t = 8·G*·√(R*·δ) and, for the
    restitution damping, γ_t = 2√(5/6)·ξ·√(k_t·m*) (else ½ of the normal dashpot). A linear one,
    LAMMPS ``gran/hooke/history``'s: k_t = (2/7)·Kⁿ, γ_t = ½·Cⁿ. ``stiffness`` and ``damping``
    override the coefficients; ``stiffness_exponent`` the power of δ in k_t (0: a constant spring,
    LAMMPS' linear_history).
    """
    check("friction", friction)
    if sliding not in SLIDING_RULES:
        raise InvalidInput("sliding", sliding, f"it must be one of {', '.join(SLIDING_RULES)}")
    normal = law.normal
    q = law.damping_exponent if law.damping_exponent is not None else 0.0
    if normal.exponent == 1.5:
        k0 = 8.0 * effective_shear_modulus(pair) * np.sqrt(pair.effective_radius)  # k_t = k0·√δ
        if law.restitution_exact:
            c0 = 2.0 * SQRT_5_6 * damping_ratio(law.restitution) * np.sqrt(k0 * law.effective_mass)  # γ_t = c0·δ^{1/4}
            qt = 0.25
        else:
            c0, qt = 0.5 * law.damping_coefficient, q
        pt = 0.5
    else:
        k0, c0, pt, qt = 2.0 / 7.0 * normal.stiffness, 0.5 * law.damping_coefficient, 0.0, q
    if stiffness_exponent is not None:
        pt = stiffness_exponent
    k0 = k0 if stiffness is None else check("tangential_stiffness", stiffness)
    c0 = c0 if damping is None else check("tangential_damping", damping)
    return TangentialLaw(normal.name, k0, c0, friction, sliding, pt, qt)


def lammps_tangential(law, friction, *, model: str, kt, x_gamma_t, sliding: str = "lammps") -> TangentialLaw:
    """LAMMPS' tangential parts with their coefficients as a deck writes them.

    ``model`` "linear_history" (k_t = kt, N/m), "mindlin" (k_t = kt·a, a the contact radius: kt in
    Pa) or "linear_nohistory" (no spring: F_t = −min(μ|Fⁿ|, γ_t·|w_c|) along the slip; ``gran/hooke``'s
    with ``sliding="gran"``); γ_t = ``x_gamma_t`` times the normal dashpot (pair_granular.cpp: ``damp_tangential =
    tangential_coeffs[1]*damp_normal_prefactor``). ``sliding="gran"`` with model "linear_history" is
    ``gran/hooke/history``'s spring (kt) and dashpot (m*·γt, given as ``x_gamma_t``·Cⁿ), and with
    "mindlin" ``gran/hertz/history``'s (both times √(δR*)).
    """
    check("friction", friction)
    normal = law.normal
    if model == "linear_nohistory":
        k0, pt, on_radius, sliding = 0.0, 0.0, False, f"{sliding}-nohistory"
    elif model == "linear_history":
        k0, pt, on_radius = kt, 0.0, False
    elif model == "mindlin":
        on_radius = not normal.has_power_form
        k0, pt = (kt, 0.0) if on_radius else (kt * np.sqrt(normal.effective_radius), 0.5)
    else:
        raise InvalidInput("tangential", model, "it must be linear_nohistory, linear_history or mindlin")
    if law.damping_coefficient is None:  # the dashpot follows a normal part that is no power law (JKR)
        return TangentialLaw(normal.name, k0, 0.0, friction, sliding, pt, 0.0, on_radius, x_gamma_t)
    return TangentialLaw(normal.name, k0, x_gamma_t * law.damping_coefficient, friction, sliding, pt,
                         law.damping_exponent, on_radius)  # fmt: skip
