"""The last stage of ``check``: the report. Each pair's figures as one typed record (:class:`PairRow`), the
judged deck (:class:`DeckCheck`), the ``dtcalc verify`` command that reproduces a pair's α, and the
warnings of the deck's values (its skin, its overlaps, the pairs that stick)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from .._record import Record
from ..decks import Deck
from ..decks.laws import PairCheck
from ..limits import RAYLEIGH_WARNING

CHECK_PHASES = 16  # onset phases of the simulated α (and of solve's step)


@dataclass(frozen=True)
class PairRow:
    """One judged pair: what it is, what its law gives at the impact speed, its α and α_t at the deck's
    step, its accuracy step and its α at the recommended step. Times in s (an lj deck's own units), α in %."""

    a: str
    b: str
    model: str
    radius_a: float
    radius_b: float | None  # None for a wall
    rayleigh_time: float | None  # None for a bare spring (no Young's modulus)
    rayleigh_fraction: float | None  # the deck's step over T_R (LIGGGHTS check/timestep/gran's own too)
    contact_time: float
    steps_per_contact: float
    alpha: float | None  # None where the pair sticks
    alpha_tangential: float | None  # None where its friction is not judged or its reference never converged
    dt_solved: float | None  # the pair's accuracy step; None: no step meets the target
    liggghts_hertz_fraction: float | None
    restitution: float  # the restitution the collision gives (a deck law's converged one)
    restitution_deck: float | None  # the e the deck writes
    friction: float
    judged: float | None  # max(α, ε) at the deck's step (max(α, α_t) by the Coulomb criterion)
    stability_limit: float
    unconverged_angles: list
    verify_command: str | None
    tangential_shared_with: str | None  # the pair whose collision gives its α_t, where not its own
    sticks: bool
    alpha_recommended: float | None = None  # the judged error at the recommended step
    rebound_error: float | None = None  # ε at the deck's step, worst over the angles and onsets (None: not judged)
    tangential_criterion: str | None = None  # what judges its friction: rebound (ε) or coulomb (α_t)
    governing_measure: str | None = None  # the error that governs at the deck's step: normal, rebound or coulomb
    governing_angle: float | None = None  # the angle where its judged tangential error is worst
    missed_at: tuple | None = None  # (angle, measure) where its friction scan's smallest step missed: not JSON
    stuck_angles: list = field(default_factory=list)  # the angles where its converged collision sticks
    stuck_angles_deck_step: list = field(default_factory=list)  # … where its collision at the deck's step sticks
    verdict_undefined: bool = False  # more than a quarter of its angles left out (no converged reference)
    accuracy_governing_angle: float | None = None  # the angle that set its accuracy step (0: head on)
    accuracy_governing_measure: str | None = None  # the measure that set it: normal (α), rebound (ε) or coulomb (α_t)
    peak_overlap: float | None = None  # head-on at the impact speed and the deck's step, largest over the onsets
    peak_overlap_fraction: float | None = None  # … over R*
    peak_normal_force: float | None = None  # … N (an lj deck's own units)

    @property
    def liggghts_rayleigh_fraction(self) -> float | None:
        """LIGGGHTS check/timestep/gran's Rayleigh fraction: the deck's step over T_R."""
        return self.rayleigh_fraction

    @property
    def label(self) -> str:
        return f"{self.a} – {self.b}"

    def as_dict(self) -> dict:
        return {key: getattr(self, key) for key in PAIR_KEYS}

    def replace(self, **changes) -> PairRow:
        return dataclasses.replace(self, **changes)


PAIR_KEYS = (
    "a", "b", "model", "radius_a", "radius_b", "rayleigh_time", "rayleigh_fraction", "contact_time",
    "steps_per_contact", "alpha", "alpha_tangential", "dt_solved", "liggghts_rayleigh_fraction",
    "liggghts_hertz_fraction", "restitution", "restitution_deck", "friction", "judged", "stability_limit",
    "alpha_recommended", "unconverged_angles", "verify_command", "tangential_shared_with", "sticks",
    "rebound_error", "tangential_criterion", "governing_measure", "governing_angle", "stuck_angles",
    "stuck_angles_deck_step", "accuracy_governing_angle", "accuracy_governing_measure", "peak_overlap",
    "peak_overlap_fraction", "peak_normal_force",
)  # fmt: skip  # the JSON keys of a pair, in their order


def _missed_text(missed_at) -> str:
    """Where a pair's friction scan missed at its smallest step: the angle and the measure."""
    if not missed_at or missed_at[0] is None:
        return " (head-on α)"
    angle, measure = missed_at
    name = {"rebound": "ε", "coulomb": "α_t", "normal": "α"}.get(measure, measure or "the judged error")
    return f" (at {angle:g}°, by {name})"


class DeckCheck(Record):
    """The judged deck: per pair its :class:`PairRow`; the governing pair, the accuracy step (the smallest
    of the pairs' own), the recommended step (capped at F·T_R, the stability limit and the skin test) and
    what governs it, the re-check of every pair at the recommended step, the number of onset phases α was
    simulated at, and with ``check --pair`` that pair's verdict angle by angle (``pair_angles``)."""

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
        "onset_phases",
        "angles",
        "pair_angles",
    )
    __slots__ = _fields
    _defaults = {"warnings": (), "onset_phases": CHECK_PHASES, "angles": (), "pair_angles": None}  # noqa: RUF012

    @property
    def units(self) -> str:
        """The deck's units: "si", "cgs" (both judged in SI) or "lj" (judged in the deck's own units)."""
        return self.deck.units

    @property
    def recommended_dt(self) -> float:
        return self.dt_recommended

    @property
    def dt_accuracy(self):
        return self.rows[self.governing].dt_solved

    @property
    def unsolved(self) -> list[str]:
        """The pairs that no step of the scan keeps within the target (then nothing is recommended)."""
        return [
            row.label + _missed_text(row.missed_at) for row in self.rows if row.dt_solved is None and not row.sticks
        ]

    @property
    def undefined(self) -> list[str]:
        """The pairs whose verdict is undefined: more than a quarter of their angles left out."""
        return [row.label for row in self.rows if row.verdict_undefined]

    @property
    def passed(self) -> bool | None:
        """Whether every pair is within the target at the deck's step; None where a pair's verdict is undefined."""
        if self.undefined:
            return None
        return all(row.judged <= self.error for row in self.rows if row.judged is not None)

    @property
    def smallest_rayleigh_time(self) -> float | None:
        """The smallest Rayleigh time of the pairs (None where no pair has one: bare springs)."""
        rayleigh = [row.rayleigh_time for row in self.rows if row.rayleigh_time]
        return min(rayleigh) if rayleigh else None

    @property
    def packed_bed_fraction(self) -> float | None:
        """The recommended step as a fraction of the smallest Rayleigh time where it is above
        :data:`~dtcalc.limits.RAYLEIGH_WARNING` (in a packed bed, many contacts at once, it may not be safe);
        None where it is not."""
        t_r = self.smallest_rayleigh_time
        if self.recommended_dt is None or t_r is None or not self.recommended_dt > RAYLEIGH_WARNING * t_r:
            return None
        return self.recommended_dt / t_r

    @property
    def dt(self) -> float:  # for `--format lammps`
        return self.recommended_dt

    def as_dict(self) -> dict:
        pairs = [row.as_dict() for row in self.rows]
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
            "pair_angles": self.pair_angles,
        }


def verify_command(
    c: PairCheck, velocity: float, dt: float, onset_phases: int = CHECK_PHASES, tangential=None, angle=None,
    tangential_defined: bool = True, criterion: str = "rebound", units: str = "si",
) -> str | None:
    """The ``dtcalc verify`` command line that reproduces the pair's head-on α at ``dt`` (velocity Verlet,
    the check's onset phases), its numbers printed with repr() so they round-trip; in the deck's own
    units for an lj deck, SI else. A deck law (:func:`~dtcalc.decks.laws.law_of`) on the paper's
    restitution damping (LIGGGHTS limitForce) is judged, as check judges it, against its converged
    restitution (``--judge-against converged``).

    With the pair's ``tangential`` part (:class:`~dtcalc.decks.models.TangentialParts`, its friction judged)
    and the ``angle`` where its α_t is worst, the command is that oblique impact with the deck's tangential
    part: its α_t is the pair's (the same command with ``--angle 0`` gives the head-on α). An lj deck's command
    says ``--units lj``, so that verify judges its numbers without SI's plausible ranges."""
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
    if not c.material:  # a spring the deck gives, no material: only what the deck gives (no steel defaults)
        for name in ("youngs", "poisson", "youngs_b", "poisson_b"):
            options.pop(name, None)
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
    if units == "lj":
        options["units"] = "lj"
    for name, value in options.items():
        if value is not None:
            text = str(value) if isinstance(value, (str, int)) else repr(float(value))
            words += [f"--{name.replace('_', '-')}", text]
    return " ".join(words)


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


ESTIMATE_WARNING = 30.0  # m/s: an impact speed estimated from a free fall above this is warned about


def estimate_warnings(deck: Deck, velocity: float, source: str) -> tuple[str, ...]:
    """An impact speed above 30 m/s that comes from a free-fall estimate (not --velocity, not the deck's own
    velocities alone): most likely a fall over a tall box the grains never make; said so."""
    if deck.units == "lj" or "free fall" not in source or not velocity > ESTIMATE_WARNING:
        return ()
    return (
        f"the impact speed {velocity:.4g} m/s comes from a free-fall estimate and is above {ESTIMATE_WARNING:g} m/s: "
        "implausible for most granular flows (is the fall that long?); give --velocity",
    )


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



def stick_warnings(rows, velocity: float, units: str, laws) -> tuple[str, ...]:
    """The pairs whose collision sticks at the impact speed: not judged."""
    return tuple(
        f"{row.label}: its {law.name} collision sticks at the impact speed {velocity:.4g} "
        f"{'σ/τ' if units == 'lj' else 'm/s'}: no rebound, so no error of the step to judge; not judged "
        "(the recommended step is the other pairs', capped at every pair's stability limit)"
        for row, law in zip(rows, laws, strict=True) if row.sticks
    )  # fmt: skip
