"""A deck's tangential parts as dtcalc's (the normal laws are built in :mod:`dtcalc.decks.laws`):

- LIGGGHTS ``tangential history``: the paper's Mindlin part; under ``model hooke`` with k_t = kn and
  γ_t = γn (src/tangential_model_history.h);
- LAMMPS ``gran/hooke(/history)``, ``gran/hertz/history``: their spring kt (NULL: 2/7·kn) and dashpot
  m*·γt (NULL: ½γn; dampflag 0: none), cut as LAMMPS does (``gran``), gran/hooke without a spring;
- LAMMPS ``granular``: its tangential linear_nohistory, linear_history or mindlin with xγt times the
  normal dashpot.

A LAMMPS wall of ``fix wall/gran granular`` mixes its ``mindlin NULL`` stiffness as (E/4)(2−ν)(1+ν)
(LAMMPS 29 Sep 2021, measured: docs/contact-laws.md).
"""

from __future__ import annotations

import functools
from typing import ClassVar

from .._record import Record
from ..errors import ConflictingInputs
from ..limits import TANGENTIAL_MODEL_NAMES
from ..models.tangential import lammps_tangential, tangential_law

UNJUDGED_TANGENTIAL = {"mindlin_rescale", "mindlin/force", "mindlin_rescale/force", "no_history"}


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


TANGENTIAL_MODELS = TANGENTIAL_MODEL_NAMES  # the tangential parts verify and solve run


def obliquity_of(tangential: str, damping_ratio, **values):
    """The :class:`~dtcalc.studies.Obliquity` of an oblique impact (``values``: its angle, friction, spins,
    ``sliding``, ``stiffness``, ``damping``) under the tangential part ``tangential`` (one of
    :data:`TANGENTIAL_MODELS`): LIGGGHTS' history, or one of LAMMPS' parts with its kt (``stiffness``) and
    xγt (``damping_ratio``). What does not go with the part is refused (:class:`~dtcalc.errors.ConflictingInputs`)."""
    from ..studies import Obliquity

    if tangential == "history":
        if damping_ratio is not None:
            raise ConflictingInputs(
                "tangential_damping_ratio", "it is LAMMPS' xγt: give --tangential linear_history, mindlin or "
                "linear_nohistory"
            )  # fmt: skip
        return Obliquity(**{**values, "sliding": values["sliding"] or "liggghts"})
    if values["sliding"] == "liggghts":
        raise ConflictingInputs("sliding", f"LAMMPS' {tangential} cuts as LAMMPS does: lammps or gran")
    if values["damping"] is not None:
        raise ConflictingInputs(
            "tangential_damping", f"{tangential} takes its γ_t from --tangential-damping-ratio (xγt)"
        )
    if values["stiffness"] is None and tangential != "linear_nohistory":
        raise ConflictingInputs("tangential_stiffness", f"{tangential} needs its kt")
    lammps = {**values, "sliding": values["sliding"] or "lammps"}
    return _lammps_obliquity()(**lammps, tangential=tangential, damping_ratio=damping_ratio or 0.0)


@functools.cache
def _lammps_obliquity():
    """The Obliquity whose tangential law is one of LAMMPS' parts (built on first use: dtcalc.studies imports
    numpy, which `dtcalc hertz` never needs)."""
    from ..studies import Obliquity

    class LammpsObliquity(Obliquity):
        """An :class:`~dtcalc.studies.Obliquity` with LAMMPS' tangential part ``tangential`` and its xγt."""

        _fields = (*Obliquity._fields, "tangential", "damping_ratio")
        __slots__ = ("damping_ratio", "tangential")
        _defaults: ClassVar[dict] = {**Obliquity._defaults, "tangential": "history", "damping_ratio": 0.0}

        def law(self, law, pair):
            parts = TangentialParts(self.tangential, self.friction, self.stiffness, None, self.damping_ratio,
                                    self.sliding)  # fmt: skip
            return parts.law(law, pair)

    return LammpsObliquity


__all__ = [
    "TANGENTIAL_MODELS",
    "UNJUDGED_TANGENTIAL",
    "TangentialParts",
    "obliquity_of",
    "tangential_parts_of",
]
