"""Judging the time step of a LIGGGHTS or LAMMPS input deck (``dtcalc check``).

Every pair of particle classes and every class–wall pair of the deck (:mod:`dtcalc.deck`) gets
its contact law exactly as that engine defines it for the deck, written as one of dtcalc's laws:

- LIGGGHTS ``model hertz``: eqs 13, 14 with the deck's E, ν and e (its damping is eq 14's);
- LIGGGHTS ``model hooke``: the linear spring kn = (16/15)·√R*·E*·(15·m*·V²/(16·√R*·E*))^{1/5} with
  V its characteristicVelocity, damped by eq 9 (src/normal_model_hooke.h: its γn = 2ξ√(m*·kn));
- LAMMPS ``hertz/material E e ν … damping tsuji``: k = (4/3)E*√R*, c = η(e)·√(m*·k), which is eq 14
  for the restitution whose ξ = η/√5;
- LAMMPS ``hooke kn η … damping velocity`` and ``gran/hooke kn … γn``: the linear spring kn with the
  damping η (or m*·γn), which is eq 9 for the restitution whose ξ = η/(2√(m*·kn)).

Then for each pair: the Rayleigh time and the deck's step as its fraction, the contact time of the
deck's law and the steps per contact, α simulated at the deck's step with velocity Verlet (what
both engines run), the worst over onset phases, LIGGGHTS ``check/timestep/gran``'s own fractions,
and the step ``solve`` gives for the error; the governing pair is the one with the smallest.
"""

from __future__ import annotations

import math

import numpy as np

from . import engine
from ._record import Record
from .bodies import DEFAULT_POISSON, DEFAULT_YOUNGS, Body, FixedBody, Pair, Wall
from .criteria import liggghts_hertz_time
from .decks import Deck, refuse_not_yet_judged
from .decks.laws import not_yet_judged
from .decks.models import liggghts_hooke_kn
from .errors import BadInputFile, BodiesStick, InvalidInput, NonFiniteState, OutOfNumericRange, StepBudgetExceeded
from .limits import check
from .models import tsuji_eta  # LAMMPS' damping tsuji η(e)
from .relations import DEFAULT_ERROR, hertz_contact_time, pair_rayleigh_time, step

LIGGGHTS_SPRINGS = {"hertz": False, "hooke": True}  # LIGGGHTS' normal models: is it the linear spring?
CHECK_PHASES = 16  # onset phases of the simulated α (and of solve's step)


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
    # law: the deck's own law where it is none of the paper's two (dtcalc.decks.models), judged against
    # its converged restitution, with its contact end; contact: the deck's ContactDescription (its tangential part)
    _defaults = {"material": True, "restitution_deck": None, "law": None, "contact_end": "overlap",  # noqa: RUF012
                 "contact": None}  # fmt: skip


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
            out.append(_with_contact(_pair_check(deck, moving, other, fixed_b=other.atom_type in fixed), deck, moving,
                                     other))  # fmt: skip
        if ci.atom_type not in fixed:  # a fixed particle never meets a wall
            for wall in deck.walls:
                curvature = getattr(wall, "curvature", None)
                if curvature is not None and curvature < 0 and -curvature <= ci.radius:
                    raise BadInputFile(wall.where.file, wall.where.line, f"cannot be judged: {wall.label}: a concave "
                                       f"surface of radius of curvature {-curvature:g} against particles of radius "
                                       f"{ci.radius:g}: R* = R·R_w/(R + R_w) is negative, and LAMMPS' force is not a "
                                       "number there")  # fmt: skip
                out.append(_with_contact(_pair_check(deck, ci, wall), deck, ci, wall))
    return out


def _with_contact(c: PairCheck, deck: Deck, ci, other) -> PairCheck:
    """``c`` carrying the deck's description of its contact (for its tangential part)."""
    return PairCheck(*(getattr(c, name) for name in PairCheck._fields[:-1]), contact=contact_of(deck, ci, other))


def pair_tangential(c: PairCheck, law):
    """The pair's tangential part (:class:`~dtcalc.decks.models.TangentialParts`) as its deck defines it, for
    the normal ``law`` it is judged with; None where its friction is not judged (μ = 0, or a tangential model
    dtcalc does not run)."""
    from .decks.models import TangentialParts, tangential_parts_of

    if c.friction <= 0:
        return None
    if c.contact is None:  # no description of the law: the tangential defaults of its normal part
        return TangentialParts("history", c.friction)
    return tangential_parts_of(c.contact, law, c.pair)


def _pair_check(deck: Deck, ci, other, fixed_b: bool = False) -> PairCheck:
    is_wall = not hasattr(other, "radius")
    second = FixedBody if fixed_b else Body
    label_b = other.label + (" (fixed)" if fixed_b else "")
    contact = contact_of(deck, ci, other)
    if contact is not None and not is_papers(contact):
        return _deck_law_check(deck, ci, other, contact, second, label_b, is_wall)
    if deck.engine == "liggghts":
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
    # LAMMPS
    if is_wall:
        model, coeffs = other.law
    else:
        key = (min(ci.atom_type, other.atom_type), max(ci.atom_type, other.atom_type))
        if deck.law.model == "granular":
            if key not in deck.type_laws:
                raise InvalidInput("deck", f"types {key[0]} {key[1]}", "no pair_coeff for this pair of types")
            model, coeffs, _where = deck.type_laws[key]
        else:
            model, coeffs = "gran/hooke", deck.law.coefficients
    if model == "hertz/material":
        a = Body(ci.radius, ci.density, coeffs["youngs"], coeffs["poisson"])
        b = (
            Wall(coeffs["youngs"], coeffs["poisson"], _wall_radius(other))
            if is_wall
            else second(other.radius, other.density, coeffs["youngs"], coeffs["poisson"])
        )
        pair = Pair(a, b)
        zeta = restitution_for(tsuji_eta(coeffs["restitution"]) / math.sqrt(5.0))  # eq 14: c = ξ√(5m*k)
        return PairCheck(
            ci.label, label_b, pair, "hertz", zeta, None, coeffs.get("friction", 0.0),
            restitution_deck=coeffs["restitution"],
        )  # fmt: skip
    a = Body(ci.radius, ci.density)
    b = Wall(radius=_wall_radius(other)) if is_wall else second(other.radius, other.density)
    pair = Pair(a, b)
    kn = coeffs["kn"]
    damping = coeffs["damping"] if "damping" in coeffs else pair.effective_mass * coeffs["gamman"]
    zeta = restitution_for(damping / (2.0 * math.sqrt(pair.effective_mass * kn)))  # eq 9
    if zeta <= 0.0:
        where = other.where if is_wall else deck.law.where
        raise BadInputFile(
            where.file, where.line, f"{ci.label} – {label_b}: the damping overdamps the spring (no rebound: "
            "restitution 0); dtcalc judges collisions that rebound"
        )  # fmt: skip
    return PairCheck(ci.label, label_b, pair, "linear", zeta, kn, coeffs.get("friction", 0.0), material=False)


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
    return not_yet_judged(contact) is None and not contact.limit


def _deck_law_check(deck, ci, other, contact, second, label_b, is_wall) -> PairCheck:
    """A pair under a law the paper's two do not express (dtcalc.decks.models): bodies of the deck's materials."""
    from .decks.models import law_of

    c = contact.normal_coefficients
    if deck.engine == "liggghts":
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


def verify_command(
    c: PairCheck, velocity: float, dt: float, onset_phases: int = CHECK_PHASES, tangential=None, angle=None,
    tangential_defined: bool = True, criterion: str = "rebound",
) -> str | None:  # fmt: skip
    """The ``dtcalc verify`` command line that reproduces the pair's head-on α at ``dt`` (velocity Verlet,
    the check's onset phases), its numbers printed with repr() so they round-trip; in the deck's own
    units for an lj deck, SI else. A deck law (:func:`~dtcalc.decks.models.law_of`) on the paper's
    restitution damping (LIGGGHTS limitForce) is judged, as check judges it, against its converged
    restitution (``--judge-against converged``).

    With the pair's ``tangential`` part (:class:`~dtcalc.decks.models.TangentialParts`, its friction judged)
    and the ``angle`` where its α_t is worst, the command is that oblique impact with the deck's tangential
    part: its ε and α_t are the pair's (the same command with ``--angle 0`` gives the head-on α); with the
    Coulomb ``criterion`` it says so."""
    pair, law = c.pair, c.law
    a, b = pair.a, pair.b
    words = ["dtcalc", "verify"]
    options = {"radius": a.radius, "density": a.density, "youngs": a.youngs, "poisson": a.poisson}
    if pair.is_wall:
        words.append("--wall")
        if not b.is_rigid:
            options["youngs_b"] = b.youngs
        options["poisson_b"] = b.poisson
        if not b.is_flat:  # a curved region wall: R* = R·R_w/(R + R_w)
            options["wall_radius"] = b.radius
    else:
        if pair.b_is_fixed:
            words.append("--fixed-b")
        options.update(radius_b=b.radius, density_b=b.density, youngs_b=b.youngs, poisson_b=b.poisson)
    if law is None:  # one of the paper's two laws: ζ and, for a spring, its kn
        model = c.model
        options.update(restitution=c.restitution, stiffness=c.stiffness)
    else:
        model = law.normal.name
        damping = law.damping_model
        if damping == "restitution" and law.cohesion is None:  # the paper's law, judged as a deck law
            options["judge_against"] = "converged"
        options["restitution"] = law.restitution if damping in ("restitution", "tsuji") else None
        if damping != "restitution":
            options["damping"] = damping
        if damping not in ("restitution", "tsuji"):
            options["damping_coefficient"] = law.damping_factor
        if not (damping == "restitution" and law.normal.exponent != 1.0):  # (the paper's Hertz: its modulus)
            options["stiffness"] = float(law.normal.stiffness_option)
        options["surface_energy"] = getattr(law.normal, "surface_energy", None)  # dmt, jkr
        if law.cohesion is not None:
            options.update(cohesion="sjkr", cohesion_energy_density=law.cohesion.energy_density)
    options.update(velocity=velocity, dt=dt, integrator="verlet", onset_phases=onset_phases)
    if c.contact_end != "overlap":
        options["contact_end"] = c.contact_end
    if tangential is not None and angle is not None and tangential_defined:
        options.update(friction=tangential.friction, angle=angle)
        if criterion != "rebound":
            options["tangential_criterion"] = criterion
        if tangential.model == "history":  # LIGGGHTS' (k_t, γ_t coefficients where the deck sets them)
            options.update(tangential_stiffness=tangential.stiffness, tangential_damping=tangential.damping)
        else:  # LAMMPS' parts with their kt and xγt
            options.update(tangential=tangential.model, tangential_damping_ratio=tangential.damping_ratio,
                           sliding=tangential.sliding)  # fmt: skip
            if tangential.model != "linear_nohistory":
                options["tangential_stiffness"] = tangential.stiffness
    words.insert(2, model)
    for name, value in options.items():
        if value is not None:
            text = str(value) if isinstance(value, (str, int)) else repr(float(value))
            words += [f"--{name.replace('_', '-')}", text]
    return " ".join(words)


def estimate_velocity(deck: Deck) -> tuple[float, str]:
    """The impact speed the deck suggests: the fastest particle source (insertion, read_data velocities)
    with a free fall over the domain height, plus the fastest moving wall (met head on)."""
    speed = "σ/τ" if deck.units == "lj" else "m/s"
    length, accel = ("σ", "σ/τ²") if deck.units == "lj" else ("m", "m/s²")
    parts, v2 = [], 0.0
    particles = [s for s in deck.speeds if s[2] == "particle"]
    walls = [s for s in deck.speeds if s[2] == "wall"]
    if particles:
        v, source, _ = max(particles)
        v2 += v * v
        parts.append(f"{source.split(' (')[0]} {v:g} {speed} ({source.split(' (', 1)[1]}")
    if deck.gravity is not None and deck.height is not None:
        g, gwhere = deck.gravity
        h, hwhere = deck.height
        v2 += 2.0 * g * h
        parts.append(f"free fall over the domain height {h:g} {length} (g = {g:g} {accel}, {gwhere}; {hwhere})")
    v = math.sqrt(v2)
    if walls:
        w, source, _ = max(walls)
        v += w
        parts.append(f"{source.split(' (')[0]} {w:g} {speed} ({source.split(' (', 1)[1]}")
    if not v > 0:
        raise BadInputFile(
            deck.path, 1, "no impact speed: the deck has no insertion speed, read_data velocities, moving wall, or "
            "gravity and a domain height; give --velocity"
        )  # fmt: skip
    return v, " + ".join(parts)


def _missed_text(missed_at) -> str:
    """Where a pair's friction scan missed at its smallest step: the angle and the measure."""
    if not missed_at or missed_at[0] is None:
        return " (head-on α)"
    angle, measure = missed_at
    name = {"rebound": "ε", "coulomb": "α_t", "normal": "α"}.get(measure, measure or "the judged error")
    return f" (at {angle:g}°, by {name})"


class DeckCheck(Record):
    """The judged deck: per pair the figures of :func:`check_deck`; the governing pair, the accuracy step
    (the smallest of the pairs' own), the recommended step (capped at F·T_R, the stability limit and
    the skin test) and what governs it, and the re-check of every pair at the recommended step."""

    _fields = (
        "deck",
        "velocity",
        "velocity_source",
        "error",
        "rows",
        "governing",
        "friction_judged",
        "rayleigh_limit",
        "limits",
        "dt_recommended",
        "limit",
        "recheck",
        "warnings",
        "angles",
    )
    __slots__ = _fields
    _defaults = {"warnings": (), "angles": ()}  # noqa: RUF012

    @property
    def units(self) -> str:
        """The deck's units: "si", "cgs" (both judged in SI) or "lj" (judged in the deck's own units)."""
        return self.deck.units

    @property
    def recommended_dt(self) -> float:
        return self.dt_recommended

    @property
    def dt_accuracy(self):
        return self.rows[self.governing]["dt_solved"]

    @property
    def unsolved(self) -> list[str]:
        """The pairs that no step of the scan keeps within the target (then nothing is recommended)."""
        return [
            f"{row['a']} – {row['b']}" + _missed_text(row.get("missed_at"))
            for row in self.rows
            if row["dt_solved"] is None and not row["sticks"]
        ]

    @property
    def passed(self) -> bool:
        return all(row["judged"] <= self.error for row in self.rows if row["judged"] is not None)

    @property
    def dt(self) -> float:  # for `--format lammps`
        return self.recommended_dt

    def as_dict(self) -> dict:
        keys = (
            "a", "b", "model", "radius_a", "radius_b", "rayleigh_time", "rayleigh_fraction", "contact_time",
            "steps_per_contact", "alpha", "alpha_tangential", "dt_solved", "liggghts_rayleigh_fraction",
            "liggghts_hertz_fraction", "restitution", "restitution_deck", "friction", "judged", "stability_limit",
            "alpha_recommended", "unconverged_angles", "verify_command", "tangential_shared_with", "sticks",
            "rebound_error", "tangential_criterion", "governing_measure", "governing_angle",
        )  # fmt: skip
        pairs = [{k: row[k] for k in keys} for row in self.rows]
        return {
            "deck": self.deck.path,
            "engine": self.deck.engine,
            "timestep": self.deck.timestep,
            "velocity": self.velocity,
            "velocity_source": self.velocity_source,
            "error": self.error,
            "friction_judged": self.friction_judged,
            "angles": [float(a) for a in self.angles] if self.friction_judged else [],
            "pairs": pairs,
            "governing": pairs[self.governing],
            "recommended_dt": self.recommended_dt,
            "dt_recommended": self.dt_recommended,
            "dt_accuracy": self.dt_accuracy,
            "rayleigh_limit": self.rayleigh_limit,
            "limit": self.limit,
            "limits": dict(self.limits),
            "recheck": dict(self.recheck),
            "passed": self.passed,
            "notes": list(self.deck.notes),
            "units": self.units,
            "ignored": list(self.deck.ignored),
            "warnings": [*self.deck.warnings, *self.warnings],
            "not_judged": list(self.deck.not_judged),
        }


DECK_FRACTION = "deck"  # --rayleigh-limit's default: the deck's own check/timestep/gran fraction, else 0.4
TANGENTIAL_ANGLES = tuple(a for a in range(5, 90, 5))  # α_t at the deck's step: 5, 10, …, 85°
CHECK_SAFE_BELOW = (
    1.1  # the friction scan's fine window: 10 % below each kind's step (the recommended one is re-checked)
)
KIND_LANE_STEPS = 3e6 * 10.0  # the oblique lane steps of one kind's references and solve, ~10 head-on ones each
CHECK_SCAN_BATCH = 8  # the friction scans of all kinds go 8 grid points a round (a round is one engine call)
REFERENCE_PHASE_STRIDE = 4  # every 4th judged onset phase is run at the reference's finest step too
RECHECK_RATIO = 1.005  # the recommended step is lowered by this factor until every pair passes
RECHECK_MAX = 40  # … at most this many times (18 %)


def rayleigh_fraction_of(deck: Deck, rayleigh_limit=DECK_FRACTION):
    """F of the Rayleigh cap: the option's, else the deck's own check/timestep/gran fraction, else 0.4."""
    from .studies import DEFAULT_RAYLEIGH_LIMIT

    if rayleigh_limit != DECK_FRACTION:
        return rayleigh_limit
    check = getattr(deck, "timestep_check", None)
    return DEFAULT_RAYLEIGH_LIMIT if check is None else float(check[0])


def _significant(x: float) -> float:
    """``x`` to 9 significant digits: groups equal in exact arithmetic, unequal by rounding, fall together."""
    return float(f"{float(x):.9g}")


def _tangential_kind(
    i: int, c: PairCheck, law, tangential, velocity: float, contact_end: str, share_sizes: bool = False
) -> tuple:
    """Everything the pair's oblique collision depends on, made dimensionless: pairs with equal kinds run the
    same collision to a scale, so one simulation (its steps mapped by the contact times) gives each its own
    α_t. For a power-form law Fⁿ = k·δ^p + c·δ^q·δ̇ (the paper's two, and a deck's Hertz or spring without
    cohesion) and the tangential k_t = k_t0·δ^{p_t}, γ_t = γ_t0·δ^{q_t}, with the undamped peak overlap
    δ_u (k·δ_u^{p+1}/(p+1) = m*·v²/2) as the length and δ_u/v as the time: p, q, the damping c·δ_u^q·v
    and the tangential k_t0·δ_u^{p_t+1}, γ_t0·δ_u^{q_t}·v against the normal force k·δ_u^p, μ and the
    Coulomb rule; the lever arms R − δ/2 and the turning line of centres through δ_u/R_a and δ_u/R_b; the
    spins through m*·R²/I = 2.5·m*/m of each body (solid spheres; 0 for a wall or a fixed body). Any other
    law (cohesion, an adhesive normal part, a dashpot of the normal part) is its own kind (``i``).

    With ``share_sizes`` the sizes and masses are left out (δ_u/R_a, δ_u/R_b, 2.5·m*/m): pairs of one law
    and material pair share one collision whatever their sizes. For solid spheres the slip answers the
    tangential force through 1/m* + R_a²/I_a + R_b²/I_b = 3.5/m* whatever the sizes, so what is left out
    acts only through δ/R and the spins' shares; measured, it moves α_t by up to 0.38 points (a 2 mm ball on
    a 40 mm one judged on equal balls' collision: 2.18 against its own 1.80 %). On a deck of many sizes that
    is one collision per law and material pair instead of nearly one per pair, and check's time with it."""
    power = law.power_form
    if (
        power is None or law.coulomb_offset is not None or tangential.normal_damping_factor is not None
        or tangential.on_contact_radius
    ):  # fmt: skip
        return ("own", i)
    k, p, damping, q = (float(x) for x in power)
    pair = c.pair
    m = float(law.effective_mass)
    overlap = float(law.normal.peak_overlap(m, velocity))
    force = k * overlap**p
    free_b = not (pair.is_wall or pair.b_is_fixed)
    groups = (
        p, q, damping * overlap**q * velocity / force,
        float(tangential.stiffness) * overlap ** (float(tangential.stiffness_exponent) + 1.0) / force,
        float(tangential.damping) * overlap ** float(tangential.damping_exponent) * velocity / force,
        float(tangential.friction),
    )  # fmt: skip
    geometry = (
        overlap / pair.a.radius, overlap / pair.b.radius if not pair.is_wall else 0.0,
        2.5 * m / pair.a.mass, 2.5 * m / pair.b.mass if free_b else 0.0,
    )  # fmt: skip
    if not share_sizes:
        groups += geometry
    return (
        "power", tangential.sliding, pair.is_wall, pair.b_is_fixed, contact_end, *(_significant(g) for g in groups),
    )  # fmt: skip


def contact_time_of(c: PairCheck, law, speed: float, error: float = DEFAULT_ERROR) -> float:
    """ΔT of the pair at the impact speed ``speed``: the paper's contact time for its two laws, the law's
    own undamped duration for a deck's law (what ``solve`` and ``verify`` scale their steps by)."""
    if c.law is not None:
        return float(law.duration(speed))
    found = step(c.model, c.pair, error=error, velocity=speed, restitution=c.restitution, stiffness=c.stiffness)
    return found.contact_time


def contact_times_of(c: PairCheck, law, speeds, error: float = DEFAULT_ERROR) -> list[float]:
    """:func:`contact_time_of` at each of ``speeds``, the same numbers: the pair's values checked once (the
    first speed's step), then at the other speeds eq 17 alone for a Hertz pair (a linear pair's contact time
    is the same at every speed), the whole step again only where that fails, for its error."""
    if c.law is not None:
        return [float(law.duration(speed)) for speed in speeds]
    first = step(c.model, c.pair, error=error, velocity=speeds[0], restitution=c.restitution, stiffness=c.stiffness)
    if first.model != "hertz":
        return [first.contact_time] * len(speeds)
    times = [first.contact_time]
    for speed in speeds[1:]:
        check("velocity", speed)
        try:
            duration = hertz_contact_time(c.pair, speed)  # eq 17, as hertz_step takes it
        except ArithmeticError:
            duration = math.nan
        times.append(duration if 0.0 < duration < math.inf else contact_time_of(c, law, speed, error))
    return times


def check_deck(deck: Deck, **options) -> DeckCheck:
    """Judge the deck's step for every pair (:func:`judge_deck`); what the deck's values make impossible
    to judge is refused naming the deck's line (:class:`~dtcalc.errors.BadInputFile`)."""
    try:
        return judge_deck(deck, **options)
    except BodiesStick as exc:
        where = deck.law.where
        raise BadInputFile(where.file, where.line, f"{deck.law.model}: {exc}") from None
    except (StepBudgetExceeded, NonFiniteState, OutOfNumericRange) as exc:
        where = deck.timestep_where
        raise BadInputFile(where.file, where.line, f"timestep {deck.timestep:g}: {exc}") from None
    except InvalidInput as exc:
        where = deck.law.where
        raise BadInputFile(where.file, where.line, f"the law's values cannot be judged: {exc}") from None


def judge_deck(
    deck: Deck,
    *,
    velocity: float | None = None,
    error: float = DEFAULT_ERROR,
    friction: bool = True,
    onset_phases: int = CHECK_PHASES,
    rayleigh_limit=DECK_FRACTION,
    progress=None,
    share_sizes: bool = False,
    tangential_criterion: str = "rebound",
    angles=TANGENTIAL_ANGLES,
) -> DeckCheck:
    """Judge the deck's step for every pair: α (one vectorised engine call per model), α_t with the deck's
    friction (one batch per shared dimensionless collision), the accuracy step of each pair (``solve``,
    friction-aware), the recommended step min(accuracy, F·T_R, stability limit, skin test) and its re-check.
    With ``share_sizes`` pairs of one law and material pair share one collision whatever their sizes, an
    approximation (see :func:`_tangential_kind`); without, every pair's α_t is that of its own collision."""
    from .oblique_study import AngleJudge
    from .sim import processes
    from .sim.steps import lockstep, run_together
    from .studies import Obliquity, Simulation, converged_restitution, onset_phase_values
    from .studies.settings import SOLVE_INTEGRATOR
    from .studies.solve import friction_solve_steps, head_on_solve_steps

    refuse_not_yet_judged(deck)
    if velocity is None:
        velocity, source = estimate_velocity(deck)
    else:
        source = "--velocity"
    checks = pairs_of(deck)
    dt = deck.timestep
    phases = onset_phase_values(onset_phases)
    fraction = rayleigh_fraction_of(deck, rayleigh_limit)
    rows = []
    laws = []
    references = {}  # pair index -> the converged restitution of a deck law (what its α is judged against)
    sticks = set()  # the pairs of a cohesive law whose head-on collision at the impact speed sticks
    for i, c in enumerate(checks):
        if c.law is not None:
            law = c.law
            try:
                references[i] = converged_restitution(law, velocity, contact_end=c.contact_end)[0]
            except BodiesStick as exc:  # no rebound at the impact speed: no error of the step to judge (see below)
                sticks.add(i)
                if len(sticks) == len(checks):  # … at all, for any pair: refused, as before
                    raise exc from None
        else:
            law = engine.contact_law(c.model, c.pair, c.restitution, stiffness=c.stiffness)
        paper_contact_time = contact_time_of(c, law, velocity, error)
        laws.append(law)
        t_r = float(pair_rayleigh_time(c.pair)) if c.material else None  # a bare spring has no Rayleigh time
        contact = float(engine.estimated_duration(law, velocity))
        rows.append(
            {
                "a": c.a,
                "b": c.b,
                "model": c.model,
                "radius_a": c.pair.a.radius,
                "radius_b": None if c.pair.is_wall else c.pair.b.radius,
                "restitution": references.get(i, c.restitution),
                "restitution_deck": c.restitution_deck,
                "friction": c.friction,
                "rayleigh_time": t_r,
                "rayleigh_fraction": None if t_r is None else dt / t_r,
                "contact_time": contact,
                "steps_per_contact": contact / dt,
                "liggghts_rayleigh_fraction": None if t_r is None else dt / t_r,
                "liggghts_hertz_fraction": dt / float(liggghts_hertz_time(c.pair, velocity)) if c.material else None,
                "stability_limit": float(engine.stability_limit(law, velocity)),
                "_paper_contact_time": paper_contact_time,
            }
        )
    basis = np.array([row.pop("_paper_contact_time") for row in rows])

    def normal_alpha(step_dt):
        """α (eq 20) of every pair at ``step_dt``, worst onset: every pair × onset one engine call per model."""
        out = np.zeros(len(checks))
        out[list(sticks)] = np.nan
        for i in references:  # a deck law: its own collision, against its converged restitution
            c = checks[i]
            result = engine.collide(
                laws[i], velocity, step_dt, integrator="verlet", onset_phase=phases, contact_end=c.contact_end,
                target_restitution=references[i],
            )  # fmt: skip
            out[i] = float(np.max(result.alpha))
        for model in ("hertz", "linear"):
            idx = [i for i, c in enumerate(checks) if c.model == model and i not in references]
            if not idx:
                continue
            fields = {name: np.repeat([float(getattr(laws[i], name)) for i in idx], phases.size) for name in
                      ("stiffness", "damping", "effective_mass", "restitution")}  # fmt: skip
            law = engine.ContactLaw(
                model, fields["stiffness"], fields["damping"], fields["effective_mass"], fields["restitution"]
            )
            result = engine.collide(law, velocity, step_dt, integrator="verlet", onset_phase=np.tile(phases, len(idx)))
            out[idx] = result.alpha.reshape(len(idx), phases.size).max(axis=1)
        return out

    def normal_kind(i):
        """What the pair's normal half head-on depends on: for the paper's two laws only the law's form and its
        restitution, so one scan per kind; a deck law its own, against its converged restitution."""
        c = checks[i]
        return ("own", i) if c.law is not None else (c.model, round(c.restitution, 12), c.stiffness is None)

    def normal_simulation(i) -> Simulation:
        """The head-on collision of the pair's normal half, as ``solve`` takes it."""
        c = checks[i]
        own = (dict(parts=DeckLaw(c.law), contact_end=c.contact_end) if c.law is not None
               else dict(restitution=c.restitution, stiffness=c.stiffness))  # fmt: skip
        return Simulation(model=c.model, pair=c.pair, integrator=SOLVE_INTEGRATOR, velocity=velocity, error=error,
                          phases=phases, **own)  # fmt: skip

    # C_ΔT of each normal kind's head-on solve, all of them in lockstep (their lanes pooled)
    firsts = {}
    for i in range(len(checks)):
        if i not in sticks:
            firsts.setdefault(normal_kind(i), i)

    def head_on_solves() -> list:
        """C_ΔT of each normal kind's head-on solve (None: no step meets the target)."""
        steps = (head_on_solve_steps(normal_simulation(i)) for i in firsts.values())
        return [found.c_dt for found in run_together(steps)]

    solved = {}

    def normal_c_of(i):
        return None if i in sticks else solved[normal_kind(i)]

    # the tangential half: one judge (references) and one friction solve per shared dimensionless collision
    # (a deck law's: its own judge, on its own collision)
    tangential_parts = [
        pair_tangential(c, laws[i]) if friction and i not in sticks else None for i, c in enumerate(checks)
    ]
    judged_t = [parts is not None for parts in tangential_parts]
    tangentials = [None if p is None else p.law(laws[i], checks[i].pair) for i, p in enumerate(tangential_parts)]
    kinds: dict[tuple, list[int]] = {}
    kind_of: dict[int, tuple] = {}
    judges = {}
    for i, c in enumerate(checks):
        if judged_t[i]:
            key = _tangential_kind(i, c, laws[i], tangentials[i], velocity, c.contact_end, share_sizes)
            kinds.setdefault(key, []).append(i)
            kind_of[i] = key
    work = _Stages(progress, 3 if kinds else 0, len(kinds) * KIND_LANE_STEPS)  # references with solves, two judgements
    c_accuracy = {}
    for key, idx in kinds.items():
        i = idx[0]
        c = checks[i]
        # the references' steps from each angle's contact time at its normal speed v·cos θ, as verify's, so
        # that the pair's verify_command at any angle gives its α_t there to rounding
        normal_speeds = velocity * np.cos(np.radians(angles))
        times = contact_times_of(c, laws[i], [float(v_n) for v_n in normal_speeds], error)
        judges[key] = (
            i, AngleJudge(laws[i], tangentials[i], c.pair, velocity, angles, times, normal=False,
                          contact_end=c.contact_end, reference_phases=phases[::REFERENCE_PHASE_STRIDE],
                          prepared=False, criterion=tangential_criterion)
        )  # fmt: skip

    def deck_steps(step_dt, key):
        """``step_dt`` for each pair of the kind ``key`` as the same fraction of the pair's contact time, on the
        kind's own collision."""
        return step_dt / basis[kinds[key]] * basis[judges[key][0]]

    # the head-on solves in a child process beside the tangential half's references and solves, where there
    # are both and worker processes to share the cores (else, or where the child fails, here: the same numbers)
    background = processes.start(head_on_solves) if kinds and processes.workers() > 1 else None
    if background is None:
        solved.update(zip(firsts, head_on_solves(), strict=True))
    try:
        # every kind's references, its judgement at the deck's step and its friction solve, as lanes of shared
        # engine calls: the judgement's lanes and the solve's first ones need no reference (their α_t does, once
        # the references are known), so they run in the references' round
        solves = []
        for key, idx in kinds.items():
            i = idx[0]
            c = checks[i]
            simulation = Simulation(
                model=c.model, pair=c.pair, integrator="verlet", restitution=c.restitution, velocity=velocity,
                stiffness=c.stiffness, error=error, contact_end=c.contact_end, phases=phases,
                obliquity=Obliquity(friction=c.friction, criterion=tangential_criterion),
                parts=None if c.law is None else DeckLaw(c.law),
            )  # fmt: skip
            solves.append(friction_solve_steps(
                simulation, angles, judge=judges[key][1], safe_below=CHECK_SAFE_BELOW,
                oblique_normal=False, normal_only=False, scan_batch=CHECK_SCAN_BATCH,
            ))  # fmt: skip
        outcomes = run_together(
            lockstep([judge.prepare(), judge.judge_steps(deck_steps(dt, key), phases), solve])
            for (key, (_, judge)), solve in zip(judges.items(), solves, strict=True)
        )
        at_deck_step = [outcome[1] for outcome in outcomes]
        tangential_solutions = [outcome[2] for outcome in outcomes]
    except BaseException as exc:
        if background is not None and processes.finish(background) is processes.FAILED and isinstance(exc, Exception):
            head_on_solves()  # its error first, as where the head-on half runs before the tangential one
        raise
    if background is not None:
        c_dts = processes.finish(background)
        solved.update(zip(firsts, head_on_solves() if c_dts is processes.FAILED else c_dts, strict=True))
    missed_at = {}  # kind -> (angle, measure) where the friction scan's first step missed: what allows no step
    for key, found in zip(kinds, tangential_solutions, strict=True):
        # the friction-aware accuracy step: ε (or α_t) over the angles and α head-on, each within the target
        normal_c = normal_c_of(kinds[key][0])
        c_accuracy[key] = None if found.c_dt is None or normal_c is None else min(found.c_dt, normal_c)
        if found.c_dt is None:
            missed_at[key] = (found.governing_angle, found.governing_measure)
    work.step()

    unconverged = {}  # pair index -> the angles whose reference did not converge
    for key, idx in kinds.items():
        for i in idx:
            if judges[key][1].unconverged_angles:
                unconverged[i] = judges[key][1].unconverged_angles

    def oblique_judged(step_dt, judged=None):
        """Per pair at ``step_dt`` (None where not judged): the judged measure (ε, or α_t with the Coulomb
        criterion) worst over the angles and onsets, α_t and ε on their own, and the angle where the judged one is
        worst (from each kind's ``judged`` there where given)."""
        worst = [None] * len(checks)
        alpha_t = [None] * len(checks)
        epsilon = [None] * len(checks)
        angle = {}
        if judged is None:  # every kind's lanes in shared engine calls
            judged = run_together(judges[key][1].judge_steps(deck_steps(step_dt, key), phases) for key in kinds)
        for idx, judgement in zip(kinds.values(), judged, strict=True):
            for k, i in enumerate(idx):
                worst[i], angle[i] = float(judgement.worst[k]), float(judgement.angle[k])
                alpha_t[i], epsilon[i] = float(judgement.alpha_tangential[k]), float(judgement.rebound_error[k])
        return worst, alpha_t, epsilon, angle

    def tangential_converged(i) -> bool:
        """Whether the pair's α_t is defined: its reference converged at one angle at least."""
        return judged_t[i] and len(unconverged.get(i, ())) < len(angles)

    alpha = normal_alpha(dt)
    worst_t, alpha_t, epsilon, governing_t = oblique_judged(dt, at_deck_step)
    work.step()
    for i, c in enumerate(checks):
        row = rows[i]
        row["sticks"] = i in sticks
        row["alpha"] = None if i in sticks else float(alpha[i])
        row["alpha_tangential"] = alpha_t[i] if tangential_converged(i) else None  # undefined: no reference
        row["rebound_error"] = epsilon[i] if tangential_converged(i) else None
        row["tangential_criterion"] = tangential_criterion if judged_t[i] else None
        row["judged"] = None if i in sticks else max(row["alpha"], worst_t[i] or 0.0)
        row["governing_angle"] = governing_t.get(i) if tangential_converged(i) else None
        row["governing_measure"] = None if i in sticks else (
            tangential_criterion if (worst_t[i] or 0.0) > row["alpha"] else "normal"
        )  # fmt: skip
        row["unconverged_angles"] = unconverged.get(i, [])
        rep = judges[kind_of[i]][0] if judged_t[i] else i
        row["tangential_shared_with"] = None if rep == i else f"{checks[rep].a} – {checks[rep].b}"
        # α_t simulated on its own collision (its kind's first): the oblique command
        own_t = judged_t[i] and rep == i
        row["verify_command"] = None if i in sticks else verify_command(
            c, velocity, dt, onset_phases, tangential_parts[i] if own_t else None, governing_t.get(i),
            tangential_converged(i), tangential_criterion,
        )  # fmt: skip
        c_dt = c_accuracy[kind_of[i]] if judged_t[i] else normal_c_of(i)
        row["dt_solved"] = None if c_dt is None else float(c_dt * basis[i])
        row["missed_at"] = missed_at.get(kind_of.get(i)) if c_dt is None else None
    candidates = [i for i, row in enumerate(rows) if row["dt_solved"] is not None]
    governing = min(candidates, key=lambda i: rows[i]["dt_solved"]) if candidates else 0
    # the recommended step: the accuracy step, capped
    limits = {"accuracy": rows[governing]["dt_solved"] if candidates else None}
    rayleigh = [row["rayleigh_time"] for row in rows if row["rayleigh_time"]]
    if fraction is not None and rayleigh:
        limits["rayleigh"] = fraction * min(rayleigh)
    limits["stability"] = min(row["stability_limit"] for row in rows)
    springs = [float(tangentials[i].stability_limit(laws[i], velocity)) for i in range(len(checks)) if judged_t[i]]
    if springs and math.isfinite(min(springs)):  # (a contact without a tangential spring has no such limit)
        limits["tangential_stability"] = min(springs)
    skin = getattr(deck, "skin", None)
    if skin is not None:
        limits["skin"] = skin[0] / (2.0 * velocity)  # LIGGGHTS' skin test: 2·v·Δt below the skin
    known = {k: v for k, v in limits.items() if v is not None}
    if any(row["dt_solved"] is None and not row["sticks"] for row in rows):  # a pair with no step within the target:
        known = {}  # no step that every pair meets, so nothing to recommend (the pairs are named: DeckCheck.unsolved)
    limit = min(known, key=lambda k: (known[k], k != "accuracy")) if known else None
    recommended = known[limit] if known else None
    # checked again at the recommended step, every pair must pass: lowered 0.5 % at a time until it does
    recheck = {"dt": None, "lowered": 0, "passed": None, "worst": None}
    if recommended is not None:
        for lowered in range(RECHECK_MAX + 1):
            again = normal_alpha(recommended)
            again_t, _, _, _ = oblique_judged(recommended)
            judged = [None if i in sticks else max(float(again[i]), again_t[i] or 0.0) for i in range(len(checks))]
            worst = max(x for x in judged if x is not None)
            if worst <= error or lowered == RECHECK_MAX:
                break
            recommended /= RECHECK_RATIO
        for i, row in enumerate(rows):
            row["alpha_recommended"] = judged[i]
        recheck = {"dt": recommended, "lowered": lowered, "passed": worst <= error, "worst": worst}
    else:
        for row in rows:
            row["alpha_recommended"] = None
    work.step()
    work.done()
    return DeckCheck(
        deck, velocity, source, error, rows, governing, friction and any(judged_t), fraction, known, recommended,
        limit, recheck, skin_warnings(deck, velocity) + overlap_warnings(checks, laws, velocity, deck.units) + tuple(
            f"{checks[i].a} – {checks[i].b}: its {laws[i].name} collision sticks at the impact speed {velocity:.4g} "
            f"{'σ/τ' if deck.units == 'lj' else 'm/s'}: no rebound, so no error of the step to judge; not judged "
            "(the recommended step is the other pairs', capped at every pair's stability limit)" for i in sorted(sticks)
        ),
        angles=tuple(float(a) for a in angles),
    )  # fmt: skip


OVERLAP_WARNING = 0.5  # an impact whose undamped peak overlap passes half the smaller radius is warned about


def overlap_warnings(checks, laws, velocity, units) -> tuple[str, ...]:
    """Pairs whose undamped peak overlap at the impact speed passes half the smaller radius: no longer a
    collision of two spheres (at R_a + R_b they would pass through each other), whatever the step."""
    out = []
    length = "σ" if units == "lj" else "m"
    for c, law in zip(checks, laws, strict=True):
        peak = float(law.normal.peak_overlap(float(law.effective_mass), velocity))
        smaller = c.pair.a.radius if c.pair.is_wall else min(c.pair.a.radius, c.pair.b.radius)
        if peak > OVERLAP_WARNING * smaller:
            out.append(
                f"{c.a} – {c.b}: at the impact speed the undamped overlap would reach {peak:.3g} {length}, more than "
                f"half the smaller radius ({smaller:g} {length}): the law is stretched past a collision of spheres"
            )
    return tuple(out)


def skin_warnings(deck: Deck, velocity: float) -> tuple[str, ...]:
    """LIGGGHTS check/timestep/gran's skin test: the neighbour skin must exceed 2·v·Δt."""
    if deck.skin is None:
        return ()
    skin, where = deck.skin
    travel = 2.0 * velocity * deck.timestep
    if skin > travel:
        return ()
    unit = "σ" if deck.units == "lj" else "m"
    return (
        f"{where}: neighbour skin {skin:g} {unit} ≤ 2·v·Δt = {travel:g} {unit}: two particles close more than the "
        "skin in one step (LIGGGHTS check/timestep/gran warns of this)",
    )


class DeckLaw:
    """The parts of a deck's law already built (:func:`dtcalc.decks.models.law_of`), for ``solve``."""

    def __init__(self, law):
        self._law = law

    def law(self, model, pair, restitution, *, stiffness=None, contact_time=None):
        return self._law

    def are_the_papers(self, model, stiffness=None) -> bool:
        return False


class _Stages:
    """One progress bar over ``count`` equal stages (the references of every kind of collision with their
    friction solves, two judgements), of ``lane_steps`` estimated work in all (head-on engine lane steps)."""

    def __init__(self, progress, count: int, lane_steps: float = 0.0):
        self.progress = progress
        self.count = max(count, 1)
        self.index = 0
        if progress is not None and count:
            progress(0.0, lane_steps)

    def step(self):
        """A stage has ended."""
        if self.progress is not None:
            self.index += 1
            self.progress(min(1.0, self.index / self.count), 0.0)

    def done(self):
        if self.progress is not None:
            self.progress(1.0, 0.0)


__all__ = [
    "DeckCheck",
    "PairCheck",
    "check_deck",
    "estimate_velocity",
    "pairs_of",
    "restitution_for",
    "verify_command",
]
