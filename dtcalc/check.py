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
from .bodies import Body, FixedBody, Pair, Wall
from .criteria import liggghts_hertz_time
from .decks import Deck, refuse_not_yet_judged
from .errors import BadInputFile, InvalidInput, NonFiniteState, OutOfNumericRange, StepBudgetExceeded
from .relations import DEFAULT_ERROR, pair_rayleigh_time, step

CHECK_PHASES = 16  # onset phases of the simulated α (and of solve's step)


def restitution_for(ratio: float) -> float:
    """The ζ whose damping ratio (eq 10) is ``ratio``: ζ = exp(−πξ/√(1 − ξ²)), 0 for ξ ≥ 1."""
    if ratio >= 1.0:
        return 0.0
    return math.exp(-math.pi * ratio / math.sqrt(1.0 - ratio * ratio))


def tsuji_eta(e):
    """LAMMPS' damping tsuji: η(e), its normal damping η·√(m*·k_n) (pair_granular.cpp)."""
    return 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6


class PairCheck(Record):
    """One judged pair: labels, the pair, the law as dtcalc runs it (model, restitution, stiffness)."""

    _fields = ("a", "b", "pair", "model", "restitution", "stiffness", "friction", "material", "restitution_deck")
    __slots__ = _fields
    # material False: the deck gives a spring, no Young's modulus; restitution_deck: the e the deck writes
    _defaults = {"material": True, "restitution_deck": None}  # noqa: RUF012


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
                out.append(_pair_check(deck, ci, wall))
    return out


def _pair_check(deck: Deck, ci, other, fixed_b: bool = False) -> PairCheck:
    is_wall = not hasattr(other, "radius")
    second = FixedBody if fixed_b else Body
    label_b = other.label + (" (fixed)" if fixed_b else "")
    if deck.engine == "liggghts":
        ti = ci.atom_type
        tj = other.atom_type
        a = Body(ci.radius, ci.density, deck.youngs[ti], deck.poisson[ti])
        b = (
            Wall(deck.youngs[tj], deck.poisson[tj])
            if is_wall
            else second(other.radius, other.density, deck.youngs[tj], deck.poisson[tj])
        )
        pair = Pair(a, b)
        e = deck.restitution[(ti, tj)]
        mu = deck.friction[(ti, tj)] if deck.friction else 0.0
        if deck.law.model == "hertz":
            return PairCheck(ci.label, label_b, pair, "hertz", e, None, mu, restitution_deck=e)
        v = deck.characteristic_velocity
        m, r, y = pair.effective_mass, pair.effective_radius, pair.effective_modulus
        kn = 16.0 / 15.0 * math.sqrt(r) * y * (15.0 * m * v * v / (16.0 * math.sqrt(r) * y)) ** 0.2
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
            Wall(coeffs["youngs"], coeffs["poisson"])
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
    b = Wall() if is_wall else second(other.radius, other.density)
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


class DeckCheck(Record):
    """The judged deck: per pair the figures of :func:`check_deck`; the governing pair and its step."""

    _fields = ("deck", "velocity", "velocity_source", "error", "rows", "governing", "friction_judged", "warnings")
    __slots__ = _fields
    _defaults = {"warnings": ()}  # noqa: RUF012

    @property
    def units(self) -> str:
        """The deck's units: "si", "cgs" (both judged in SI) or "lj" (judged in the deck's own units)."""
        return self.deck.units

    @property
    def recommended_dt(self) -> float:
        return self.rows[self.governing]["dt_solved"]

    @property
    def passed(self) -> bool:
        return all(row["judged"] <= self.error for row in self.rows)

    @property
    def dt(self) -> float:  # for `--format lammps`
        return self.recommended_dt

    def as_dict(self) -> dict:
        keys = (
            "a", "b", "model", "radius_a", "radius_b", "rayleigh_time", "rayleigh_fraction", "contact_time",
            "steps_per_contact", "alpha", "alpha_tangential", "dt_solved", "liggghts_rayleigh_fraction",
            "liggghts_hertz_fraction", "restitution", "restitution_deck", "friction",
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
            "pairs": pairs,
            "governing": pairs[self.governing],
            "recommended_dt": self.recommended_dt,
            "passed": self.passed,
            "notes": list(self.deck.notes),
            "units": self.units,
            "ignored": list(self.deck.ignored),
            "warnings": [*self.deck.warnings, *self.warnings],
            "not_judged": list(self.deck.not_judged),
        }


def check_deck(deck: Deck, **options) -> DeckCheck:
    """Judge the deck's step for every pair (:func:`judge_deck`); what the deck's values make impossible
    to judge is refused naming the deck's line (:class:`~dtcalc.errors.BadInputFile`)."""
    try:
        return judge_deck(deck, **options)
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
    friction: bool = False,
    onset_phases: int = CHECK_PHASES,
) -> DeckCheck:
    """Judge the deck's step for every pair (one vectorised engine call per model for α)."""
    from .studies import onset_phase_values, solve

    refuse_not_yet_judged(deck)
    if velocity is None:
        velocity, source = estimate_velocity(deck)
    else:
        source = "--velocity"
    checks = pairs_of(deck)
    dt = deck.timestep
    phases = onset_phase_values(onset_phases)
    rows = []
    laws = []
    for c in checks:
        law = engine.contact_law(c.model, c.pair, c.restitution, stiffness=c.stiffness)
        laws.append(law)
        paper = step(c.model, c.pair, error=error, velocity=velocity, restitution=c.restitution, stiffness=c.stiffness)
        t_r = float(pair_rayleigh_time(c.pair)) if c.material else None  # a bare spring has no Rayleigh time
        contact = float(engine.estimated_duration(law, velocity))
        rows.append(
            {
                "a": c.a,
                "b": c.b,
                "model": c.model,
                "radius_a": c.pair.a.radius,
                "radius_b": None if c.pair.is_wall else c.pair.b.radius,
                "restitution": c.restitution,
                "restitution_deck": c.restitution_deck,
                "friction": c.friction,
                "rayleigh_time": t_r,
                "rayleigh_fraction": None if t_r is None else dt / t_r,
                "contact_time": contact,
                "steps_per_contact": contact / dt,
                "liggghts_rayleigh_fraction": None if t_r is None else dt / t_r,
                "liggghts_hertz_fraction": dt / float(liggghts_hertz_time(c.pair, velocity)) if c.material else None,
                "_paper_contact_time": paper.contact_time,
            }
        )
    # α at the deck's step: every pair × onset phase, one engine call per model
    for model in ("hertz", "linear"):
        idx = [i for i, c in enumerate(checks) if c.model == model]
        if not idx:
            continue
        fields = {name: np.repeat([float(getattr(laws[i], name)) for i in idx], phases.size) for name in
                  ("stiffness", "damping", "effective_mass", "restitution")}  # fmt: skip
        law = engine.ContactLaw(
            model, fields["stiffness"], fields["damping"], fields["effective_mass"], fields["restitution"]
        )
        result = engine.collide(law, velocity, dt, integrator="verlet", onset_phase=np.tile(phases, len(idx)))
        worst = result.alpha.reshape(len(idx), phases.size).max(axis=1)
        for k, i in enumerate(idx):
            rows[i]["alpha"] = float(worst[k])
    # solve's step: C_ΔT depends only on the law's form and its restitution, so once per kind
    solved: dict[tuple, float] = {}
    for i, c in enumerate(checks):
        kind = (c.model, round(c.restitution, 12), c.stiffness is None)
        if kind not in solved:
            found = solve(
                c.model, c.pair, error=error, velocity=velocity, restitution=c.restitution, stiffness=c.stiffness,
                onset_phases=onset_phases,
            )  # fmt: skip
            solved[kind] = found.c_dt
        c_dt = solved[kind]
        basis = rows[i].pop("_paper_contact_time")
        rows[i]["dt_solved"] = None if c_dt is None else c_dt * basis
    # the tangential error, with the deck's friction
    for i, c in enumerate(checks):
        rows[i]["alpha_tangential"] = None
        if friction and c.friction > 0:
            rows[i]["alpha_tangential"] = _tangential(c, velocity, dt)
    for row in rows:
        row["judged"] = max(row["alpha"], row["alpha_tangential"] or 0.0)
    candidates = [i for i, row in enumerate(rows) if row["dt_solved"] is not None]
    governing = min(candidates, key=lambda i: rows[i]["dt_solved"]) if candidates else 0
    return DeckCheck(deck, velocity, source, error, rows, governing, friction, skin_warnings(deck, velocity))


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


def _tangential(c: PairCheck, velocity, dt) -> float:
    """The worst α_t over the impact angles 5, 10, …, 85° at the deck's step (touching start)."""
    from .oblique_study import DEFAULT_ANGLES
    from .studies import Obliquity, oblique

    table = oblique(
        c.model, c.pair, velocity=velocity, obliquity=Obliquity(friction=c.friction), angles=DEFAULT_ANGLES[1:],
        dt=dt, restitution=c.restitution, stiffness=c.stiffness,
    )  # fmt: skip
    return max(row["alpha_tangential"] or 0.0 for row in table.rows())


__all__ = ["DeckCheck", "PairCheck", "check_deck", "estimate_velocity", "pairs_of", "restitution_for"]
