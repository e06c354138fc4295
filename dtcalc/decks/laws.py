"""A deck's contact laws as dtcalc's laws: the ONE home of deck → law.

Every pair of particle classes and every class–wall pair of a deck (:func:`pairs_of`) gets its
contact law exactly as that engine defines it for the deck (a :class:`PairCheck`):

- LIGGGHTS ``model hertz``: eqs 13, 14 with the deck's E, ν and e (its damping is eq 14's);
- LIGGGHTS ``model hooke``: the linear spring kn = (16/15)·√R*·E*·(15·m*·V²/(16·√R*·E*))^{1/5} with
  V its characteristicVelocity, damped by eq 9 (src/normal_model_hooke.h: its γn = 2ξ√(m*·kn));
- LAMMPS ``hertz/material E e ν … damping tsuji``: k = (4/3)E*√R*, c = η(e)·√(m*·k), which is eq 14
  for the restitution whose ξ = η/√5;
- LAMMPS ``hooke kn η … damping velocity`` and ``gran/hooke kn … γn``: the linear spring kn with the
  damping η (or m*·γn), which is eq 9 for the restitution whose ξ = η/(2√(m*·kn)).

Those are the paper's two laws (:func:`is_papers`). Any other law the engines define is built from the
parts of :mod:`dtcalc.models` (:func:`law_of`; the operations are in docs/contact-laws.md,
tests/test_laws.py pins every one to a run of its engine) and judged against its converged
restitution. A law whose parts dtcalc cannot run is refused by :func:`refuse_not_yet_judged` with one
line, "cannot be judged: …", at the line the law comes from; :data:`JUDGED` lists the (normal,
damping) pairs that are the paper's. The tangential parts are in :mod:`dtcalc.decks.models`.
"""

from __future__ import annotations

import math

from .._record import Record
from ..bodies import DEFAULT_POISSON, DEFAULT_YOUNGS, Body, FixedBody, Pair, Wall
from ..errors import BadInputFile, InvalidInput
from .records import Deck

# (normal model, damping) pairs that are the paper's two laws as the engine that defines them runs them
JUDGED = {
    ("hertz", "restitution"),  # LIGGGHTS model hertz
    ("hooke/characteristic", "restitution"),  # LIGGGHTS model hooke
    ("hertz", "tsuji"),  # LAMMPS hertz/material … damping tsuji (the normal model is named hertz/material)
    ("hertz/material", "tsuji"),
    ("hooke", "velocity"),  # LAMMPS granular hooke … damping velocity
    ("hooke", "mass_velocity"),  # LAMMPS gran/hooke(/history), granular hooke … damping mass_velocity
}
JUDGED_TANGENTIAL = {"history", "no_history", "off", "linear_nohistory", "linear_history", "mindlin",
                     "mindlin_rescale"}  # fmt: skip
CURVATURE_FREE = {"hooke"}  # normal models that a region wall's curvature does not change (one flat wall);
# the others are judged per surface of the region, each with the curvature LAMMPS passes (dtcalc.decks.regions)


def not_yet_judged(contact) -> str | None:
    """Why ``contact`` cannot be judged yet (None: it can)."""
    if contact.cohesion:
        energy = contact.cohesion_energy_density
        extra = f" (cohesion energy density {energy:g})" if energy is not None else ""
        return f"cohesion {contact.cohesion}{extra}"
    if (contact.normal, contact.damping) not in JUDGED:
        return f"normal {contact.normal} with damping {contact.damping}"
    if contact.tangential not in JUDGED_TANGENTIAL:
        return f"tangential {contact.tangential}"
    return None


def not_runnable(contact) -> str | None:
    """Why dtcalc cannot run ``contact`` at all (None: it can, as the paper's law or as its own,
    :func:`law_of`)."""
    if contact.cohesion == "sjkr2":
        return "cohesion sjkr2 (a cohesion with range)"
    return None


def refuse_not_yet_judged(deck) -> None:
    """Raise :class:`~dtcalc.errors.BadInputFile` for the first law of ``deck`` its classes meet that
    dtcalc cannot run."""
    types = {c.atom_type for c in deck.classes}
    contacts = [c for (i, j), c in sorted(deck.contacts.items()) if i in types and j in types]
    contacts += [w.contact for w in deck.walls if w.contact is not None]
    for contact in contacts:
        reason = not_runnable(contact)
        if reason:
            where = contact.where
            raise BadInputFile(where.file, where.line, f"cannot be judged: {contact.style}: {reason}")



def _modulus(youngs, poisson, wall: bool):
    """pair_style granular's E of one material for a pair, E/(2(1 − ν²)); its wall's, E/(2(1 − ν))."""
    return youngs / (2 * (1 - poisson)) if wall else youngs / (2 * (1 - poisson * poisson))


def law_of(contact, pair, restitution=None):
    """(normal law, contact end) of ``contact`` for ``pair`` (whose bodies carry the deck's materials).

    ``restitution``: LIGGGHTS' coefficient of restitution of the pair (its laws take e from the
    materials)."""
    from ..models import make_law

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


LIGGGHTS_SPRINGS = {"hertz": False, "hooke": True}  # LIGGGHTS' normal models: is it the linear spring?


def restitution_for(ratio: float) -> float:
    """The ζ whose damping ratio (eq 10) is ``ratio``: ζ = exp(−πξ/√(1 − ξ²)), 0 for ξ ≥ 1."""
    if ratio >= 1.0:
        return 0.0
    return math.exp(-math.pi * ratio / math.sqrt(1.0 - ratio * ratio))


class PairCheck(Record):
    """One judged pair: labels, the pair, the law as dtcalc runs it (model, restitution, stiffness)."""

    _fields = ("a", "b", "pair", "model", "restitution", "stiffness", "friction", "material", "restitution_deck",
               "law", "contact_end", "contact")  # fmt: skip
    __slots__ = _fields
    # material False: the deck gives a spring, no Young's modulus; restitution_deck: the e the deck writes;
    # law: the deck's own law where it is none of the paper's two (:func:`law_of`), judged against
    # its converged restitution, with its contact end; contact: the deck's ContactDescription (its tangential part)
    _defaults = {"material": True, "restitution_deck": None, "law": None, "contact_end": "overlap",  # noqa: RUF012
                 "contact": None}  # fmt: skip

    @property
    def label(self) -> str:
        """The pair as the output names it: "a – b"."""
        return f"{self.a} – {self.b}"


def pairs_of(deck: Deck) -> list[PairCheck]:
    """Every pair of classes (each with itself too) and every class–wall pair, with its law; a type held
    by ``fix freeze`` is a fixed body b (:class:`~dtcalc.bodies.FixedBody`, m* = m_a)."""
    out = []
    classes = deck.classes
    fixed = deck.fixed_types
    for i, ci in enumerate(classes):
        for cj in classes[i:]:
            if ci.atom_type in fixed and cj.atom_type in fixed:
                continue  # two fixed particles never collide
            moving, other = (cj, ci) if ci.atom_type in fixed else (ci, cj)  # the fixed one is body b
            out.append(_pair_check(deck, moving, other, fixed_b=other.atom_type in fixed))
        if ci.atom_type not in fixed:  # a fixed particle never meets a wall
            for wall in deck.walls:
                curvature = getattr(wall, "curvature", None)
                if curvature is not None and curvature < 0 and -curvature <= ci.radius:
                    raise BadInputFile(wall.where.file, wall.where.line, f"cannot be judged: {wall.label}: a concave "
                                       f"surface of radius of curvature {-curvature:g} against particles of radius "
                                       f"{ci.radius:g}: R* = R·R_w/(R + R_w) is negative, and LAMMPS' force is not a "
                                       "number there")  # fmt: skip
                out.append(_pair_check(deck, ci, wall))
    return out


def pair_tangential(c: PairCheck, law):
    """The pair's tangential part (:class:`~dtcalc.decks.models.TangentialParts`) as its deck defines it, for
    the normal ``law`` it is judged with; None where its friction is not judged (μ = 0, or a tangential model
    dtcalc does not run)."""
    from .models import TangentialParts, tangential_parts_of

    if c.friction <= 0:
        return None
    if c.contact is None:  # no description of the law: the tangential defaults of its normal part
        return TangentialParts("history", c.friction)
    return tangential_parts_of(c.contact, law, c.pair)


def _pair_check(deck: Deck, ci, other, fixed_b: bool = False) -> PairCheck:
    """The class ``ci`` against ``other`` (a class, fixed where ``fixed_b``, or a wall) with its law, carrying the
    deck's description of its contact (for its tangential part)."""
    is_wall = not hasattr(other, "radius")
    second = FixedBody if fixed_b else Body
    label_b = other.label + (" (fixed)" if fixed_b else "")
    contact = contact_of(deck, ci, other)
    if contact is not None and not is_papers(contact):
        made = _deck_law_check(deck, ci, other, contact, second, label_b, is_wall)
    elif deck.engine == "liggghts":
        made = _liggghts_papers(deck, ci, other, second, label_b, is_wall)
    else:
        made = _lammps_papers(deck, ci, other, contact, second, label_b, is_wall)
    return PairCheck(*(getattr(made, name) for name in PairCheck._fields[:-1]), contact=contact)


def _liggghts_papers(deck: Deck, ci, other, second, label_b: str, is_wall: bool) -> PairCheck:
    """A LIGGGHTS pair under one of the paper's two laws: model hertz (eqs 13, 14 with the deck's E, ν, e) or
    model hooke (the linear spring of its characteristic velocity)."""
    ti = ci.atom_type
    tj = other.atom_type
    a = Body(ci.radius, ci.density, deck.youngs[ti], deck.poisson[ti])
    b = (
        Wall(deck.youngs[tj], deck.poisson[tj], _wall_radius(other))
        if is_wall
        else second(other.radius, other.density, deck.youngs[tj], deck.poisson[tj])
    )
    pair = Pair(a, b)
    e = deck.restitution[(ti, tj)]
    mu = deck.friction[(ti, tj)] if deck.friction else 0.0
    hooke = LIGGGHTS_SPRINGS[deck.law.model]  # model hertz: eqs 13, 14 with the deck's E, ν, e
    if not hooke:
        return PairCheck(ci.label, label_b, pair, "hertz", e, None, mu, restitution_deck=e)
    kn = liggghts_hooke_kn(pair, {"characteristic_velocity": deck.characteristic_velocity})  # model hooke
    return PairCheck(ci.label, label_b, pair, "linear", e, kn, mu, restitution_deck=e)


def _lammps_papers(deck: Deck, ci, other, contact, second, label_b: str, is_wall: bool) -> PairCheck:
    """A LAMMPS pair under one of the paper's two laws, from its contact (its pair_coeff, its pair style's
    or its wall's): hertz/material … damping tsuji, or the spring kn with the dashpot η (damping velocity)
    or m*·γn (mass_velocity, gran/hooke)."""
    if contact is None:
        key = (min(ci.atom_type, other.atom_type), max(ci.atom_type, other.atom_type))
        raise InvalidInput("deck", f"types {key[0]} {key[1]}", "no pair_coeff for this pair of types")
    c = contact.normal_coefficients
    friction = contact.friction or 0.0
    if contact.normal == "hertz/material":
        from ..models import tsuji_eta  # LAMMPS' damping tsuji η(e)

        youngs, poisson = c["youngs"], c["poisson"]
        a = Body(ci.radius, ci.density, youngs, poisson)
        b = Wall(youngs, poisson, _wall_radius(other)) if is_wall else second(other.radius, other.density, youngs,
                                                                                 poisson)  # fmt: skip
        e = contact.damping_coefficient  # damping tsuji's coefficient: the restitution the deck asks
        zeta = restitution_for(tsuji_eta(e) / math.sqrt(5.0))  # eq 14: c = ξ√(5m*k)
        return PairCheck(ci.label, label_b, Pair(a, b), "hertz", zeta, None, friction, restitution_deck=e)
    a = Body(ci.radius, ci.density)
    b = Wall(radius=_wall_radius(other)) if is_wall else second(other.radius, other.density)
    pair = Pair(a, b)
    kn = c["kn"]
    eta = contact.damping_coefficient
    damping = eta if contact.damping == "velocity" else pair.effective_mass * eta  # mass_velocity: m*·γn
    zeta = restitution_for(damping / (2.0 * math.sqrt(pair.effective_mass * kn)))  # eq 9
    if zeta <= 0.0:
        where = other.where if is_wall else deck.law.where
        raise BadInputFile(
            where.file, where.line, f"{ci.label} – {label_b}: the damping overdamps the spring (no rebound: "
            "restitution 0); dtcalc judges collisions that rebound"
        )  # fmt: skip
    return PairCheck(ci.label, label_b, pair, "linear", zeta, kn, friction, material=False)


def _wall_radius(wall) -> float:
    """The signed radius of curvature a wall's surface passes into its law (a LAMMPS region wall's cylinder,
    sphere, …: :mod:`dtcalc.decks.regions`); infinite for a flat one."""
    curvature = getattr(wall, "curvature", None)
    return math.inf if curvature is None else curvature


def contact_of(deck: Deck, ci, other):
    """The :class:`~dtcalc.decks.records.ContactDescription` of a class and a class or wall, or None."""
    if not hasattr(other, "radius"):  # a wall: its own law (LAMMPS), the pair law of its type (LIGGGHTS)
        if other.contact is not None:
            return other.contact
        key = (min(ci.atom_type, other.atom_type), max(ci.atom_type, other.atom_type))
    else:
        key = (min(ci.atom_type, other.atom_type), max(ci.atom_type, other.atom_type))
    return deck.contacts.get(key)


def is_papers(contact) -> bool:
    """Whether the contact is one the paper's two laws express exactly (judged as such, as before)."""
    granular_wall = contact.style.startswith(("fix wall/gran granular", "fix wall/gran/region granular"))
    if granular_wall and contact.normal != "hooke":
        return False  # LAMMPS' granular wall mixes the modulus as E/(2(1 − ν)), not as E*: its own law
    if contact.style.endswith("model hooke/stiffness"):
        return False  # LIGGGHTS hooke/stiffness: kn, γn per type pair, no material: its own law
    return not_yet_judged(contact) is None and not contact.limit


def _deck_law_check(deck, ci, other, contact, second, label_b, is_wall) -> PairCheck:
    """A pair under a law the paper's two do not express (:func:`law_of`): bodies of the deck's materials."""
    c = contact.normal_coefficients
    if deck.engine == "liggghts" and deck.youngs is not None:  # (hooke/stiffness has no material)
        ti, tj = ci.atom_type, other.atom_type
        youngs_a, nu_a, youngs_b, nu_b = deck.youngs[ti], deck.poisson[ti], deck.youngs[tj], deck.poisson[tj]
        e = deck.restitution[(min(ti, tj), max(ti, tj))] if (min(ti, tj), max(ti, tj)) in deck.restitution else (
            deck.restitution[(ti, tj)])  # fmt: skip
        material = True
    else:
        youngs_a = youngs_b = c.get("youngs", DEFAULT_YOUNGS)
        nu_a = nu_b = c.get("poisson", DEFAULT_POISSON)
        e = contact.damping_coefficient if contact.damping == "tsuji" else None
        material = "youngs" in c
    a = Body(ci.radius, ci.density, youngs_a, nu_a)
    b = Wall(youngs_b, nu_b, _wall_radius(other)) if is_wall else second(other.radius, other.density, youngs_b, nu_b)
    pair = Pair(a, b)
    law, end = law_of(contact, pair, restitution=e)
    return PairCheck(
        ci.label, label_b, pair, law.name, e, None, contact.friction or 0.0, material, e, law, end,
    )  # fmt: skip


__all__ = [
    "JUDGED",
    "LIGGGHTS_SPRINGS",
    "PairCheck",
    "contact_of",
    "is_papers",
    "law_of",
    "liggghts_hooke_kn",
    "not_runnable",
    "not_yet_judged",
    "pair_tangential",
    "pairs_of",
    "refuse_not_yet_judged",
    "restitution_for",
]
