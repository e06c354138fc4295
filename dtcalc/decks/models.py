"""A deck's contact laws as dtcalc's models: each :class:`~dtcalc.decks.records.ContactDescription`
built from the parts of :mod:`dtcalc.models` exactly as its engine defines it (the operations are
in docs/contact-laws.md; tests/test_laws.py pins every one to a run of its engine):

- LIGGGHTS ``model hertz``: the paper's Hertz–Mindlin (eqs 13, 14: LIGGGHTS' damping is eq 14's), its
  ``tangential history``; ``model hooke``: the linear spring of its characteristic velocity,
  kn = (16/15)·√R*·E*·(15·m*·V²/(16·√R*·E*))^{1/5}, damped by eq 9, with k_t = kn and γ_t = γn
  (src/normal_model_hooke.h); ``cohesion sjkr`` its cohesion energy density;
- LAMMPS ``gran/hooke(/history)``: the spring kn with the dashpot m*·γn; ``gran/hertz/history`` the
  same times √(δR*) (LAMMPS' viscoelastic form); their spring kt (NULL: 2/7·kn) and dashpot m*·γt
  (NULL: ½γn; dampflag 0: none), cut as LAMMPS does (``gran``), gran/hooke without a spring;
- LAMMPS ``granular``: hooke, hertz (kn given), hertz/material, dmt, jkr with its damping; its
  tangential linear_nohistory, linear_history or mindlin with xγt times the normal dashpot.

A LAMMPS wall of ``fix wall/gran granular`` mixes the particle's modulus as E/(2(1−ν)) and its
``mindlin NULL`` stiffness as (E/4)(2−ν)(1+ν) (LAMMPS 29 Sep 2021, measured: docs/contact-laws.md).
"""

from __future__ import annotations

import math

from .._record import Record
from ..models import make_law
from ..models.tangential import lammps_tangential, tangential_law

UNJUDGED_TANGENTIAL = {"mindlin_rescale", "mindlin/force", "mindlin_rescale/force", "no_history"}


def _modulus(youngs, poisson, wall: bool):
    """pair_style granular's E of one material for a pair, E/(2(1 − ν²)); its wall's, E/(2(1 − ν))."""
    return youngs / (2 * (1 - poisson)) if wall else youngs / (2 * (1 - poisson * poisson))


def law_of(contact, pair, restitution=None):
    """(normal law, contact end) of ``contact`` for ``pair`` (whose bodies carry the deck's materials).

    ``restitution``: LIGGGHTS' coefficient of restitution of the pair (its laws take e from the
    materials)."""
    c = contact.normal_coefficients
    end = "force" if contact.limit else "overlap"  # LAMMPS limit_damping, LIGGGHTS limitForce
    cohesion = {}
    if contact.cohesion == "sjkr":
        cohesion = {"cohesion": "sjkr", "cohesion_energy_density": contact.cohesion_energy_density}
    if (contact.normal, contact.damping) == ("hertz", "restitution"):  # LIGGGHTS model hertz
        return make_law("hertz", pair, restitution=restitution, **cohesion), end
    if contact.normal == "hooke/characteristic":  # LIGGGHTS model hooke
        return make_law("linear", pair, restitution=restitution, stiffness=liggghts_hooke_kn(pair, c), **cohesion), end
    if contact.damping == "coeff_restitution":  # LAMMPS 2023+ (gran_sub_mod_damping.cpp): −damp·√(m*·Fn/δ)·v_n,
        # damp = −2 ln e/√(π² + ln²e) (hooke), −√5 ln e/√(π² + ln²e) (else): the paper's eqs 9 and 14 exactly, with
        # LAMMPS' E_mix = 1/((1 − ν₁²)/E₁ + (1 − ν₂²)/E₂), the paper's E*
        e = contact.damping_coefficient
        if contact.normal == "hooke":
            return make_law("linear", pair, restitution=e, stiffness=c["kn"]), end
        return make_law("hertz", pair, restitution=e), end
    if contact.normal == "hertz/history":  # gran/hertz/history: √(δR*)·(kn·δ − m*·γn·v)
        law = make_law("hertz", pair, stiffness=c["kn"], damping="viscoelastic",
                       damping_coefficient=contact.damping_coefficient)  # fmt: skip
        return law, end
    damping = contact.damping
    parts = {"restitution": contact.damping_coefficient} if damping == "tsuji" else {
        "damping_coefficient": contact.damping_coefficient}  # fmt: skip
    if contact.normal == "hooke":
        return make_law("linear", pair, stiffness=c["kn"], damping=damping, **parts), end
    if contact.normal == "hertz/kn":
        return make_law("hertz", pair, stiffness=c["kn"], damping=damping, **parts), end
    kn = 4.0 / 3.0 * _modulus(c["youngs"], c["poisson"], pair.is_wall)  # LAMMPS stores (4/3)·E_mix
    if contact.normal == "hertz/material":
        return make_law("hertz", pair, stiffness=kn, damping=damping, **parts), end
    return make_law(contact.normal, pair, stiffness=kn, damping=damping, surface_energy=c["surface_energy"],
                    **parts), end  # fmt: skip


def liggghts_hooke_kn(pair, coefficients) -> float:
    """LIGGGHTS' hooke kn (N/m) from its characteristic velocity V (src/normal_model_hooke.h)."""
    v = coefficients["characteristic_velocity"]
    m, r, y = pair.effective_mass, pair.effective_radius, pair.effective_modulus
    return 16.0 / 15.0 * math.sqrt(r) * y * (15.0 * m * v * v / (16.0 * math.sqrt(r) * y)) ** 0.2


class TangentialParts(Record):
    """A tangential part as a deck (or ``dtcalc verify``'s options) names it, before the normal law it goes with.

    ``model`` "history": LIGGGHTS' ``tangential history`` and the defaults of
    :func:`~dtcalc.models.tangential.tangential_law` (``stiffness``, ``damping`` override its k_t and γ_t
    coefficients); "linear_history", "mindlin", "linear_nohistory": LAMMPS' parts of
    :func:`~dtcalc.models.tangential.lammps_tangential` with ``stiffness`` its kt (N/m; Pa for mindlin) and
    ``damping_ratio`` its xγt (γ_t as a multiple of the normal dashpot); ``sliding`` the Coulomb cut's rule
    ("liggghts", "lammps", "gran": LAMMPS gran/* styles)."""

    _fields = ("model", "friction", "stiffness", "damping", "damping_ratio", "sliding")
    __slots__ = _fields
    _defaults = {"stiffness": None, "damping": None, "damping_ratio": 0.0, "sliding": "liggghts"}  # noqa: RUF012

    def law(self, law, pair):
        """The :class:`~dtcalc.models.tangential.TangentialLaw` of this part with the normal ``law`` of ``pair``."""
        if self.model == "history":
            return tangential_law(law, pair, self.friction, sliding=self.sliding, stiffness=self.stiffness,
                                  damping=self.damping)  # fmt: skip
        return lammps_tangential(law, self.friction, model=self.model, kt=self.stiffness or 0.0,
                                 x_gamma_t=self.damping_ratio, sliding=self.sliding)  # fmt: skip


def tangential_parts_of(contact, law, pair) -> TangentialParts | None:
    """The tangential part of ``contact`` with its friction (``law`` the normal law built for ``pair``), or None
    (no friction, no tangential force, or a tangential model dtcalc does not run: :data:`UNJUDGED_TANGENTIAL`)."""
    mu = contact.friction or 0.0
    t = contact.tangential
    if mu <= 0.0 or t in (None, "none", "off") or t in UNJUDGED_TANGENTIAL:
        return None
    coeffs = contact.tangential_coefficients or {}
    if t == "history" and contact.style.endswith("hooke/stiffness"):  # LIGGGHTS: kt, γt = m*·gammat (or gammat_abs)
        gamma_t = coeffs["gammat"] * (1.0 if coeffs.get("absolute") else float(pair.effective_mass))
        return TangentialParts("history", mu, coeffs["kt"], gamma_t)
    if (t == "history" and contact.style.startswith("pair_style gran model")) or contact.damping == "restitution":
        if contact.normal == "hooke/characteristic":  # LIGGGHTS hooke: k_t = kn, γ_t = γn (tangential_model_history.h)
            return TangentialParts("history", mu, float(law.stiffness), float(law.damping))
        return TangentialParts("history", mu)
    if "dampflag" in coeffs:  # LAMMPS gran/*: kt (NULL 2/7 kn), γt (NULL ½γn; dampflag 0: none); pair_gran_*.cpp
        kn, gamma_n = contact.normal_coefficients["kn"], contact.damping_coefficient
        kt = 2.0 / 7.0 * kn if coeffs.get("kt") is None else coeffs["kt"]
        gamma_t = (0.5 * gamma_n if coeffs.get("gammat") is None else coeffs["gammat"]) if coeffs["dampflag"] else 0.0
        ratio = gamma_t / gamma_n if gamma_n else 0.0
        model = ("linear_nohistory" if t == "linear_nohistory" else
                 "mindlin" if contact.normal == "hertz/history" else "linear_history")  # fmt: skip
        return TangentialParts(model, mu, kt, None, ratio, "gran")
    kt = coeffs.get("kt")
    if t == "mindlin" and kt is None:  # mindlin NULL: 8·G*, G* = E/(4(2 − ν)(1 + ν)); a wall's (E/4)(2 − ν)(1 + ν)
        youngs, nu = contact.normal_coefficients["youngs"], contact.normal_coefficients["poisson"]
        kt = youngs / 4 * (2 - nu) * (1 + nu) if pair.is_wall else 8 * youngs / (4 * (2 - nu) * (1 + nu))
    return TangentialParts(t, mu, kt or 0.0, None, coeffs.get("damping_ratio", 0.0), "lammps")


def tangential_of(contact, law, pair):
    """The tangential law of ``contact`` with its friction, or None (:func:`tangential_parts_of`)."""
    parts = tangential_parts_of(contact, law, pair)
    return None if parts is None else parts.law(law, pair)


__all__ = [
    "UNJUDGED_TANGENTIAL",
    "TangentialParts",
    "law_of",
    "liggghts_hooke_kn",
    "tangential_of",
    "tangential_parts_of",
]
