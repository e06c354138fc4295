"""The view of ``dtcalc check``: a deck's step judged for every pair of classes and walls."""

from __future__ import annotations

import math

from ..check import DeckCheck
from .fields import LJ_UNITS, si_unit, table_unit
from .registry import view
from .tables import Grid, header, number_text, overlap_text, step_text


def check_lammps(r) -> str:
    governing = r.rows[r.governing].label
    return (
        f"dtcalc check {r.deck.path}: "
        + (
            f"governed by {governing}"
            if r.limit == "accuracy"
            else f"the {r.limit} limit (accuracy governed by {governing})"
        )
        + f", error {r.error:g} %"
    )


RECOMMENDED_LIMIT = {
    "accuracy": "the governing pair's accuracy step",
    "rayleigh": "the Rayleigh cap F·T_R",
    "stability": "the stability limit",
    "tangential_stability": "the tangential spring's stability limit 2/ω_t",
    "skin": "the neighbour skin test (2·v·Δt < skin)",
}


def check_liggghts(r, speed=None) -> tuple:
    """(smallest Rayleigh time, smallest Hertz time, v_max) as LIGGGHTS' fix check/timestep/gran takes them
    (src/fix_check_timestep_gran.cpp, calc_rayleigh_hertz_estims: each particle's own Rayleigh time, and its
    Hertz time in a collision with itself at 2·v_max, the minimum over the particles): over the deck's pairs of
    a class with itself, the Hertz time the deck's step over its fraction, at the impact speed = 2·v_max.
    (None, None, None) where no such pair has a Young's modulus: the timestep line alone."""
    own = [row for row in r.rows if row.a == row.b and row.rayleigh_time and row.liggghts_hertz_fraction]
    if not own:
        return None, None, None
    dt = r.deck.timestep
    return min(row.rayleigh_time for row in own), min(dt / row.liggghts_hertz_fraction for row in own), r.velocity / 2


@view(
    DeckCheck, value=lambda r: r.recommended_dt, lammps=check_lammps, liggghts=check_liggghts,
    csv=lambda r: r.as_dict()["pairs"],
)  # fmt: skip
def check_view(result) -> Grid:
    lj = result.deck.units == "lj"  # an lj deck is judged in its own units: times in τ
    coulomb = any(r.tangential_criterion == "coulomb" for r in result.rows)  # the column of the judged measure
    judged_key = "alpha_tangential" if coulomb else "rebound_error"
    angles = angles_text(result.angles)
    t_unit, v_unit = (LJ_UNITS["s"], LJ_UNITS["m/s"]) if lj else (table_unit("dt"), table_unit("velocity"))
    time = (lambda t: number_text(t, ".4g")) if lj else step_text
    columns = [
        ("pair", "left"),
        (header("rayleigh_time", "T_R", lj=lj), "right", "detail"),  # listed under the table where the width is short
        ("Δt/T_R", "right", "detail"),
        (header("contact_time", "contact", lj=lj), "right"),
        ("steps", "right"),
        (header("alpha", "α"), "right"),
        (header(judged_key, "α_t" if coulomb else "ε"), "right"),
        (header("dt_solved", "solved Δt", lj=lj), "right"),
    ]
    rows = [
        [
            r.label,
            time(r.rayleigh_time),
            number_text(r.rayleigh_fraction, ".3g"),
            time(r.contact_time),
            f"{r.steps_per_contact:.3g}",
            "sticks" if r.sticks else f"{r.alpha:.3g}",
            "undefined" if r.verdict_undefined else number_text(getattr(r, judged_key), ".3g"),
            time(r.dt_solved),
        ]
        for r in result.rows
    ]
    if not result.friction_judged:  # a column of dashes: the note under the table says it was not judged
        del columns[6]
        for row in rows:
            del row[6]
    notes = verdict_notes(result, time, t_unit, v_unit)
    notes.extend(restitution_notes(result.rows))
    notes.extend(peak_notes(result.rows, lj))
    if not result.friction_judged:
        notes.append("The tangential response was not judged: the deck gives no friction, or --no-friction was given.")
    elif coulomb:
        notes.append(
            f"α_t: the tangential impulse's error on the Coulomb scale μ·|J_n|, worst over {angles} and onsets "
            "(--tangential-criterion coulomb)."
        )
    else:
        notes.append(
            f"ε: the rebound error |Δv′|/|v′| of the velocity after the collision, worst over {angles} and onsets; "
            "α_t, the Coulomb-scaled error, is in the JSON (--tangential-criterion coulomb judges it)."
        )
    for r in result.rows:
        if r.unconverged_angles:
            notes.append(
                f"{r.label}: the converged collision was not found at "
                f"{', '.join(f'{a:g}' for a in r.unconverged_angles)}° (the tangential impulse jumps with the "
                f"step there); {'α_t' if coulomb else 'ε'} is undefined there and was not judged"
                + (": more than a quarter of the angles, so the pair's verdict is undefined." if r.verdict_undefined
                   else ".")
            )  # fmt: skip
    notes.extend(stuck_notes(result.rows))
    if result.deck.not_judged:
        notes.append(f"read, not judged: {', '.join(result.deck.not_judged)}.")
    if result.deck.ignored:
        notes.append(f"ignored (they do not change the contact or the step): {', '.join(result.deck.ignored)}.")
    units = "lj units" if lj else result.deck.units
    grid = Grid(
        f"check {result.deck.path}: timestep {time(result.deck.timestep)} {t_unit} ({result.deck.engine}, {units})",
        columns,
        rows,
        notes,
    )
    return grid if result.pair_angles is None else [grid, pair_angles_grid(result.pair_angles, time, t_unit)]


def pair_angles_grid(breakdown: dict, time, t_unit: str) -> Grid:
    """``check --pair``: the pair's errors angle by angle, at the deck's step and at the recommended one."""
    coulomb = breakdown["tangential_criterion"] == "coulomb"
    judged_name, other_key, other_name = ("α_t", "rebound_error", "ε") if coulomb else ("ε", "alpha_tangential", "α_t")
    recommended = breakdown["dt_recommended"] is not None
    columns = [("angle", "right"), ("judged %", "right"), ("α %", "right"), (f"{other_name} %", "right")]
    if recommended:
        columns.append(("judged % at rec.", "right"))
    rows = []
    for r in breakdown["angles"]:
        row = [f"{r['angle']:g}°", number_text(r["judged"], ".3g"), number_text(r["alpha"], ".3g"),
               number_text(r[other_key], ".3g")]  # fmt: skip
        if recommended:
            row.append(number_text(r["judged_recommended"], ".3g"))
        rows.append(row)
    steps = f"the columns at the deck's step {time(breakdown['dt'])} {t_unit}"
    if recommended:
        steps += f"; \"at rec.\": at the recommended step {time(breakdown['dt_recommended'])} {t_unit}"
    notes = [
        steps + ".",
        f"judged: head on α, at each angle {judged_name} (worst of the onsets); the pair's judged error is the "
        "largest of the column.",
        f"α at an angle: the normal restitution's error there (reported, not judged); {other_name}: reported.",
    ]
    if breakdown["sticks"]:
        notes.append("the pair's collision sticks at the impact speed: no rebound, nothing to judge.")
    elif not breakdown["friction_judged"]:
        notes.append(
            "its friction is not judged (no friction coefficient, --no-friction, or a part not run): head on only."
        )
    if any(not r["converged"] for r in breakdown["angles"]):
        notes.append("—: the converged collision was not found at that angle; not judged there.")
    return Grid(f"{breakdown['pair']}, by impact angle", columns, rows, notes)


def verdict_notes(result, time, t_unit: str, v_unit: str) -> list[str]:
    """The lines under the table: the impact speed, the verdict at the deck's step, the governing pair and the
    recommended step (or why there is none)."""
    lj = result.deck.units == "lj"
    g = result.rows[result.governing]
    simulated = f"α: simulated at the deck's step, velocity Verlet, worst of {result.onset_phases} onsets"
    notes = [
        f"impact speed {result.velocity:.4g} {v_unit}: {result.velocity_source}.",
        f"{simulated}; the deck's step is within {result.error:g} % for every pair."
        if result.passed
        else f"{simulated}; the verdict of {', '.join(result.undefined)} is undefined, so the deck's is too."
        if result.passed is None
        else f"{simulated}; some pair exceeds {result.error:g} %.",
    ]
    if result.recommended_dt is None:
        notes.append(
            f"{'; '.join(result.unsolved)}: no step scanned is within {result.error:g} % (solve found none), so "
            "no step keeps every pair within it: no timestep to recommend."
        )
        return notes
    if result.recheck["lowered"]:
        rechecked = f", lowered {result.recheck['lowered']} × 0.5 % until every pair passed at it."
    elif result.recheck["passed"]:
        rechecked = "; checked again at it, every pair is within the target."
    elif result.recheck["passed"] is None:
        rechecked = "; no pair has a verdict to check again at it."
    else:
        rechecked = "; NOT every pair is within the target at it."
    by = ""
    if g.accuracy_governing_measure is not None:
        name = {"rebound": "ε", "coulomb": "α_t"}.get(g.accuracy_governing_measure)
        by = " (head-on α)" if name is None else f" (by {name} at {g.accuracy_governing_angle:g}°)"
    notes.append(
        f"governing pair (accuracy): {g.label}, {time(result.dt_accuracy)} {t_unit}{by}; recommended "
        f"timestep {result.recommended_dt!r} {'τ' if lj else 's'}, set by "
        f"{RECOMMENDED_LIMIT.get(result.limit, result.limit)}{rechecked}"
    )
    return notes


def stuck_notes(rows) -> list[str]:
    """Where a pair's oblique collision sticks (a cohesive law at a low normal speed): the angles where the
    converged collision sticks, and whether the deck's step sticks there too (the same outcome, no error) or
    changes the outcome (counted as ε = 100 %)."""
    notes = []
    for r in rows:
        ref, step = set(r.stuck_angles), set(r.stuck_angles_deck_step)
        if not ref and not step:
            continue
        text = f"{r.label}: "
        if ref:
            text += f"the converged collision sticks at {_degrees(ref)}"
            if step >= ref:
                text += "; so does the deck's step's"
            elif ref & step:
                text += f"; the deck's step's too at {_degrees(ref & step)}"
        changed = ref ^ step
        if changed:
            text += ("; " if ref else "") + (
                f"the deck's step changes the outcome at {_degrees(changed)} (it sticks where the converged "
                "collision rebounds, or rebounds where it sticks), counted as ε = 100 %"
            )
        notes.append(text + " (a sticking collision hands back no rebound: an outcome, not left out).")
    return notes


def _degrees(angles) -> str:
    return ", ".join(f"{a:g}" for a in sorted(angles)) + "°"


def peak_notes(rows, lj: bool) -> list[str]:
    """The pair whose head-on collision at the deck's step overlaps most (as a fraction of R*): its peak overlap
    and peak normal force, in µm and N (an lj deck: σ and ε/σ); every pair's in the JSON."""
    known = [r for r in rows if r.peak_overlap_fraction is not None]
    if not known:
        return []
    r = max(known, key=lambda row: row.peak_overlap_fraction)
    overlap = f"{r.peak_overlap:.4g} {LJ_UNITS['m']}" if lj else overlap_text(r.peak_overlap)
    force = f"{r.peak_normal_force:.4g} {LJ_UNITS['N'] if lj else si_unit('peak_normal_force')}"
    which = "" if len(rows) == 1 else f"largest of the pairs ({r.label}): "
    return [
        "peak overlap, head-on at the impact speed and the deck's step, largest over the onsets: "
        f"{which}δ_max = {overlap} ({r.peak_overlap_fraction:.3g} R*), F_max = {force}"
        + ("; every pair's in the JSON." if len(rows) > 1 else ".")
    ]


def angles_text(angles) -> str:
    """The impact angles judged, as a reader writes them: 5–85° for an even grid, else listed."""
    a = [float(x) for x in angles]
    even = len(a) > 2 and len({round(b - c, 9) for b, c in zip(a[1:], a, strict=False)}) == 1
    return f"{a[0]:g}–{a[-1]:g}°" if even else ", ".join(f"{x:g}" for x in a) + "°"


def restitution_notes(rows) -> list[str]:
    """Where the engine's damping law gives another restitution than the deck writes (LAMMPS' damping
    tsuji: e = 0.6 gives 0.699), one line per distinct pair of values, naming the pairs."""
    differ: dict[tuple[float, float], list[str]] = {}
    for r in rows:
        asked, got = r.restitution_deck, r.restitution
        if asked is not None and not math.isclose(asked, got, rel_tol=1e-9):
            differ.setdefault((asked, got), []).append(r.label)
    notes = []
    for (asked, got), pairs in differ.items():
        which = "every pair" if len(pairs) == len(rows) else ", ".join(pairs)
        notes.append(
            f"restitution: the deck asks e = {asked:g}; its damping law gives e = {got:.4g} in the collision "
            f"({which}), and α and the steps are judged with that e."
        )
    return notes
