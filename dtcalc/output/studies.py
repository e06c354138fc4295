"""The views of the paper's studies redone: ``fit``, ``compare``, ``scale``, ``oblique`` and ``figure``."""

from __future__ import annotations

import numpy as np

from ..studies import Comparison, FigureData, Fit, Scaling
from ..studies.tangential import AngleTable
from .fields import display, si_unit, table_unit
from .registry import register, view
from .tables import SETTING_TEXT, Grid, View, header, number_text, overlap_text, quantity, step_text

US = table_unit("dt")  # the unit tables show steps in


@view(Fit, csv=lambda r: r.points())
def fit_view(result) -> list:
    tag = f" [{result.integrator}]"
    offset, divisor = result.paper_constants
    c = result.c_dt
    summary = View(
        f"fit {result.model}: the paper's method with {result.integrator}",
        [
            (
                "Sweep",
                [
                    ("contact model", "", result.model, ""),
                    ("integrator", "", result.integrator, ""),
                    ("contact end", "", result.contact_end, ""),
                    ("simulated collision", "", SETTING_TEXT[result.paper_setting], ""),
                    ("C_ΔT range", "", f"{c[0]:g} – {c[-1]:g}", ""),
                    ("points", "", str(len(c)), ""),
                ],
            ),
            (
                f"Least squares α = a·C_ΔT + b{tag}",
                [
                    quantity("slope", result.slope, "slope", tag=tag),
                    quantity("intercept", result.intercept, "intercept", tag=tag),
                    quantity("r2", result.r2, tag=tag, fmt=".6f"),
                    (f"relation{tag}", "", result.relation(), ""),
                ],
            ),
            (
                "The paper",
                [
                    quantity("paper_slope", result.paper_slope, "slope"),
                    quantity("paper_intercept", result.paper_intercept, "intercept"),
                    ("relation", "", result.paper_relation(), ""),
                    ("constants (offset, divisor)", "", f"{offset}, {divisor}", ""),
                ],
            ),
        ],
    )
    points = Grid(
        f"Simulated points{tag}",
        [
            ("C_ΔT", "right"),
            (header("alpha_sim", f"α_sim{tag}"), "right"),
            (header("alpha_fit", "α_fit"), "right"),
            (header("alpha_paper", "α_paper"), "right"),
        ],
        [[f"{p[k]:.6g}" for k in ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper")] for p in result.points()],
    )
    return [summary, points]


@view(Comparison, csv=lambda r: r.rows())
def compare_view(result) -> list:
    pair, dt = result.pair, result.dt
    columns = [("criterion", "left"), ("formula", "left", "detail"), (header("time", "time"), "right")]
    columns += [("fraction", "right"), (header("step", "step"), "right")]
    if dt is not None:
        columns.append(("--dt / time", "right"))
    columns.append(("source", "left", "detail"))
    rows = []
    for r in result.rows():
        cells = [
            r["criterion"],
            r["formula"],
            step_text(r["time"]),
            number_text(r["fraction"], ".4g"),
            step_text(r["step"]),
        ]
        if dt is not None:
            cells.append(f"{r['dt_fraction_of_time']:.4g}")
        cells.append(r["source"])
        rows.append(cells)
    notes = [
        f"EDEM's equivalent linear stiffness (16/15)√R*·E*·(15m*V²/(16√R*E*))^(1/5) = {result.edem_stiffness:.4g} N/m.",
        "The paper's Hertz time (eq 17) is 2^(-1/5) = 0.871 of the textbook time: eq 18 uses R where "
        "Hertz theory uses R* = R/2.",
    ]
    views = [
        Grid(
            f"compare: time-step criteria for R = {pair.a.radius:g} m, v = {result.velocity:g} m/s, "
            f"α = {result.error:g} %",
            columns,
            rows,
            notes,
        )
    ]
    if dt is not None:
        alphas = result.alpha_by_model
        views.append(
            Grid(
                f"Simulated error at --dt = {step_text(dt)} {US} (touching start)",
                [
                    ("integrator", "left"),
                    (header("alpha_sim", "α_sim linear"), "right"),
                    (header("alpha_sim", "α_sim Hertz–Mindlin"), "right"),
                ],
                [
                    [name, number_text(alphas["linear"][name]), number_text(alphas["hertz"][name])]
                    for name in alphas["linear"]
                ],
            )
        )
    return views


def oblique_value(result):
    """The worst judged error max(α, ε) (max(α, α_t) by the Coulomb criterion) over the angles (%): what a script
    tests against its target."""
    key = result.judged_key
    return max(max(r["alpha"], r[key] or 0.0) for r in result.rows())


@view(AngleTable, value=oblique_value, csv=lambda r: r.rows())
def oblique_view(result) -> Grid:
    tag = f"[{result.integrator}]"
    key, coulomb = result.judged_key, result.criterion == "coulomb"
    columns = [
        (header("angle", "θ"), "right"),
        ("run", "left"),
        ("e_n", "right"),
        ("e_t", "right"),
        (header("rebound_angle", "rebound"), "right"),
        (header("a_spin", "ω_a"), "right"),
        (header("alpha", "α"), "right"),
        (header(key, "α_t" if coulomb else "ε"), "right"),
    ]
    rows = []
    for r in result.rows():
        rows.append(
            [
                f"{r['angle']:g}",
                "Δt",
                f"{r['normal_restitution']:.4f}",
                number_text(r["tangential_restitution"], ".4f"),
                f"{r['rebound_angle']:.3f}",
                f"{r['a_spin']:.4g}",
                f"{r['alpha']:.3g}",
                number_text(r[key], ".3g"),
            ]
        )
        rows.append(
            [
                "",
                "conv.",
                f"{r['normal_restitution_ref']:.4f}",
                number_text(r["tangential_restitution_ref"], ".4f"),
                f"{r['rebound_angle_ref']:.3f}",
                f"{r['a_spin_ref']:.4g}",
                "",
                "",
            ]
        )
        rows.append(["", "rigid", "", "", f"{r['rebound_angle_rigid']:.3f}", f"{r['a_spin_rigid']:.4g}", "", ""])
    paper = result.paper
    return Grid(
        f"oblique {paper.model}: Δt = {step_text(result.dt)} {US} (C_ΔT = {result.dt / paper.contact_time:.4g}) {tag}, "
        f"μ = {result.friction:g}, {result.sliding} tangential law",
        columns,
        rows,
        [
            "Δt: simulated at the step; conv.: the same collision converged in the step; rigid: the rigid-body "
            "Coulomb impact of solid spheres. "
            + (
                "α_t is the error of the tangential impulse as a fraction of μ·|J_n| (what friction can do in the "
                "collision; --tangential-criterion coulomb)"
                if coulomb
                else "ε is the rebound error |Δv′|/|v′| of the relative velocity after the collision; α_t, the "
                "error of the tangential impulse as a fraction of μ·|J_n|, is in the JSON"
            )
            + "; the relative error of the spin each body leaves with is in the JSON as spin_error.",
            *grazing_notes(result),
            *peak_note(result.peak(result.rows())),
        ],
    )


PHASE_SPREAD = 2.0  # onsets spread where the worst onset's judged error is over twice their mean


def grazing_notes(result) -> list[str]:
    """What the table shows at grazing angles that reads as wrong and is not: a negative e_n, and (with several
    onset phases) a judged error that spreads widely over them (the worst onset's over :data:`PHASE_SPREAD`
    times their mean); one note each, only where the table has such an angle."""
    negative = [c.impact.angle for c in result.checks if float(c.result.restitution_sim[c.worst]) < 0.0]
    spread = []
    for c in result.checks:
        judged = np.asarray(c.judged, dtype=float)
        if judged.size > 1 and float(np.max(judged)) > PHASE_SPREAD * float(np.mean(judged)):
            spread.append(c.impact.angle)
            phases = judged.size
    notes = []
    if negative:
        notes.append(
            f"e_n < 0 at {_degrees(negative)}: no energy gained. e_n is the rebound read along the first normal n₀; "
            "during a long sliding contact the line of centres turns, and the bodies part along the turned normal, "
            "so their velocity along n₀ can still point inwards."
        )
    if spread:
        notes.append(
            f"At {_degrees(spread)} the worst of the {phases} onsets (the table's) is over {PHASE_SPREAD:g} × their "
            "mean: where in the step the first touch falls moves the first and last steps of contact, and at "
            "grazing angles the tangential spring, stretched over the whole contact, carries that into the rebound."
        )
    return notes


def _degrees(angles) -> str:
    return ", ".join(f"{a:g}" for a in angles) + "°"


def peak_note(peak: dict) -> list[str]:
    """The line of the collision's peak: its overlap and normal force at the step, the largest over the angles
    (the most nearly head-on) and onsets; each angle's in the JSON."""
    if not peak:
        return []
    force, force_unit = display("peak_normal_force", peak["peak_normal_force"], ".4g")
    overlap = overlap_text(peak["peak_overlap"])
    return [
        f"Peak overlap δ_max = {overlap} ({peak['peak_overlap_fraction']:.3g} R*) and peak normal force "
        f"F_max = {force} {force_unit} at the step, the largest over the angles (θ = {peak['peak_angle']:g}°) "
        "and onsets; each angle's is in the JSON."
    ]


@view(Scaling, csv=lambda r: scale_rows(r))
def scale_view(result) -> Grid:
    change = ", ".join(f"{q} {a:g} → {b:g} {si_unit(q)}".rstrip() for q, (a, b) in result.changes.items())
    rows = []
    for model, name in (("linear", "linear (eq 22)"), ("hertz", "Hertz–Mindlin (eq 23)")):
        old, new = result.steps[model]
        exps = ", ".join(f"{q}^{e:g}" for q, e in result.exponents[model].items())
        rows.append([name, step_text(old), step_text(new), f"×{result.factors[model]:.6g}", f"Δt ∝ {exps}"])
    return Grid(
        f"scale: {change} (α = {result.error:g} %)",
        [
            ("model", "left"),
            (header("dt_from", "Δt before"), "right"),
            (header("dt_to", "Δt after"), "right"),
            ("factor", "right"),
            ("exponents", "left"),
        ],
        rows,
    )


def scale_rows(result) -> list[dict]:
    """One CSV row per model, one value per cell: model, error, <q>_from, <q>_to, factor, dt_from, dt_to,
    exponent_<q>."""
    rows = []
    for model in result.factors:
        row = {"model": model, "error": result.error}
        for q, (a, b) in result.changes.items():
            row[f"{q}_from"], row[f"{q}_to"] = a, b
        old, new = result.steps[model]
        row.update(factor=result.factors[model], dt_from=old, dt_to=new)
        row.update({f"exponent_{q}": e for q, e in result.exponents[model].items()})
        rows.append(row)
    return rows


register(FigureData, csv=lambda r: r.records(), csv_columns=lambda r: list(r.columns))
