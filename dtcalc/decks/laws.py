"""Which contact laws ``check`` can judge today: ONE place to switch a law on once the engine runs it.

A deck's laws are read completely (:class:`~dtcalc.decks.records.ContactDescription`); a law whose
parts are not all in :data:`JUDGED` is refused by :func:`refuse_not_yet_judged` with one line,
"cannot be judged: …", at the line the law comes from. Every law the engines define is run
(:mod:`dtcalc.decks.models`), the paper's two as before, the rest against their converged restitution.
"""

from __future__ import annotations

from ..errors import BadInputFile

# (normal model, damping) pairs dtcalc's engine runs as the engine that defines them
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
    :mod:`dtcalc.decks.models`)."""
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


__all__ = ["JUDGED", "not_runnable", "not_yet_judged", "refuse_not_yet_judged"]
