"""The plain records a deck is read into: where a value came from, particle classes, walls, contact laws."""

from __future__ import annotations

from .._record import Record


class Where(Record):
    """Where a value came from: ``file`` and ``line`` (1-based)."""

    _fields = ("file", "line")
    __slots__ = _fields

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"


class ParticleClass(Record):
    """Particles of one atom type and one radius (a distribution is judged at its smallest radius)."""

    _fields = ("label", "atom_type", "radius", "density", "where", "note")
    __slots__ = _fields


class DeckWall(Record):
    """A wall of the deck: ``atom_type`` its material's type (LIGGGHTS) or None (LAMMPS: the particle's
    own material and the wall fix's law, ``law``), ``where`` its fix, ``contact`` its
    :class:`ContactDescription` (LAMMPS walls; LIGGGHTS walls share the pair law's); ``curvature`` the
    signed radius of curvature one surface of a LAMMPS region wall passes into its law (None: flat;
    :mod:`dtcalc.decks.regions`)."""

    _fields = ("label", "atom_type", "law", "where", "contact", "curvature")
    __slots__ = _fields
    _defaults = {"contact": None, "curvature": None}  # noqa: RUF012


class PairLaw(Record):
    """The pair style of the deck: ``engine`` "liggghts" or "lammps", ``model`` the style's normal model
    ("hertz", "hooke", "granular", …), ``coefficients`` its numbers or keywords (by name), ``where`` its line."""

    _fields = ("engine", "model", "coefficients", "where")
    __slots__ = _fields


class ContactDescription(Record):
    """One contact law, engine-neutral: what the deck says a contact of one pair (or a particle and a
    wall) is made of, every coefficient in SI (or in the deck's own lj units).

    Fields
    ------
    style : str
        The deck's own words for it (``"pair_style gran/hertz/history"``, ``"pair_coeff 1 2 jkr …"``,
        ``"pair_style gran model hertz"``, ``"fix wall/gran/region granular …"``).
    normal : str
        The normal model: ``hooke`` (a linear spring), ``hertz`` (LIGGGHTS hertz from E, ν; LAMMPS
        ``hertz/material``), ``hertz/kn`` (LAMMPS granular ``hertz`` with kn given), ``hertz/history``
        (LAMMPS gran/hertz/history: F = √(δR*)(kn·δ − m*γn·v)), ``dmt``, ``jkr``, ``hooke/characteristic``
        (LIGGGHTS hooke: kn from the characteristic velocity).
    normal_coefficients : dict
        By name: ``kn`` (N/m, or Pa for the Hertzian kn), ``youngs`` (Pa), ``poisson``, ``restitution``,
        ``characteristic_velocity`` (m/s), ``surface_energy`` (J/m², dmt and jkr).
    damping : str
        ``velocity`` (η, kg/s), ``mass_velocity`` (γn, 1/s: c = m*·γn), ``viscoelastic`` (LAMMPS),
        ``tsuji`` (η(e)·√(m*k)), ``restitution`` (LIGGGHTS: from the coefficient of restitution).
    damping_coefficient : float or None
        The damping's own number (η, γn or the restitution).
    tangential : str
        ``history``, ``no_history``, ``linear_history``, ``linear_nohistory``, ``mindlin`` (and its
        ``mindlin_rescale`` / ``…/force`` forms) or ``none``.
    tangential_coefficients : dict
        ``kt`` (N/m or Pa; None where the engine derives it), ``gammat`` (1/s), ``damping_ratio``.
    friction : float or None
        The sliding friction coefficient μ (None: not given).
    cohesion : str or None
        ``sjkr`` (LIGGGHTS), ``jkr``/``dmt`` (LAMMPS, part of the normal model), or None.
    cohesion_energy_density : float or None
        LIGGGHTS cohesionEnergyDensity (J/m³), where a cohesion model uses it.
    not_judged : tuple of str
        The parts read and not judged (rolling and twisting resistance), in the deck's words.
    where : Where
        The line the law comes from.
    limit : bool
        LAMMPS' ``limit_damping`` (the normal force kept ≥ 0; dtcalc's force end).
    """

    _fields = (
        "style",
        "normal",
        "normal_coefficients",
        "damping",
        "damping_coefficient",
        "tangential",
        "tangential_coefficients",
        "friction",
        "cohesion",
        "cohesion_energy_density",
        "not_judged",
        "where",
        "limit",
    )
    __slots__ = _fields
    _defaults = {"cohesion": None, "cohesion_energy_density": None, "not_judged": (), "limit": False}  # noqa: RUF012

    def __hash__(self) -> int:
        return hash((self.style, self.normal, self.damping, self.tangential, self.where))

    def summary(self) -> str:
        """The law in a few words: normal + damping + tangential (+ cohesion)."""
        parts = [self.normal, f"damping {self.damping}", f"tangential {self.tangential}"]
        if self.cohesion:
            parts.append(f"cohesion {self.cohesion}")
        return ", ".join(parts)


class Deck(Record):
    """What the time step of the deck depends on; every value SI (``units`` "si" or "cgs", converted on
    reading) or in the deck's own units (``units`` "lj": times in τ, lengths in σ).

    ``contacts``: (type i, type j) → :class:`ContactDescription` for the types that have particles;
    ``speeds``: (speed, where it came from, "particle" or "wall") of every source of an impact speed
    (``insertion_speed`` is the fastest particle one, as (speed, source)); ``ignored``: what was read
    past, once each; ``warnings``: file:line messages; ``not_judged``: parts read and not judged;
    ``skin``: (neighbour skin, where); ``hard_particles``: LIGGGHTS' ``hard_particles yes``;
    ``timestep_check``: LIGGGHTS' ``fix check/timestep/gran`` (Rayleigh fraction, Hertz fraction, where)."""

    _fields = (
        "path",
        "engine",
        "units",
        "timestep",
        "timestep_where",
        "classes",
        "walls",
        "law",
        "type_laws",
        "youngs",
        "poisson",
        "restitution",
        "friction",
        "characteristic_velocity",
        "gravity",
        "insertion_speed",
        "height",
        "notes",
        "fixed_types",
        "contacts",
        "ignored",
        "warnings",
        "not_judged",
        "speeds",
        "skin",
        "hard_particles",
        "timestep_check",
    )
    __slots__ = _fields
    _defaults = {  # noqa: RUF012
        "contacts": {},
        "ignored": (),
        "warnings": (),
        "not_judged": (),
        "speeds": (),
        "skin": None,
        "hard_particles": False,
        "timestep_check": None,
    }


__all__ = ["ContactDescription", "Deck", "DeckWall", "PairLaw", "ParticleClass", "Where"]
