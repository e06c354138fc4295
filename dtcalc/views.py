"""One renderer of any result record in any format: table (rich), json, csv, value, lammps.

A record is turned into a :class:`View` — a title, sections of (quantity, symbol, value,
unit) rows and notes — or a :class:`Grid` of columns, and drawn with rich's Table at the
terminal's width. Names, symbols and display units come from :mod:`dtcalc.fields`.
Only the table imports rich, and only when it is drawn: the value, json, csv and lammps
paths stay free of it (shell scripts call dtcalc in loops).
"""

from __future__ import annotations

import io
import math
import os
import sys

from ._record import Record
from .fields import display, label, si_unit, symbol

FORMATS = ("table", "json", "csv", "value", "lammps")
DEFAULT_WIDTH = 80  # columns, when stdout is not a terminal and COLUMNS is not set

PAIR_INPUTS = (
    "model",
    "radius",
    "density",
    "youngs",
    "poisson",
    "wall",
    "radius_b",
    "density_b",
    "youngs_b",
    "poisson_b",
    "fixed_b",
    "restitution",
    "velocity",
)
B_KEYS = ("radius_b", "density_b", "youngs_b", "poisson_b")


class View(Record):
    """A quantity table: ``sections`` is a list of (heading, rows); a row is a key of ``data``
    (label, symbol and unit from :mod:`dtcalc.fields`) or a (label, symbol, value, unit) tuple."""

    _fields = ("title", "sections", "data", "notes")
    __slots__ = _fields
    _defaults = {"data": None, "notes": ()}  # noqa: RUF012


class Grid(Record):
    """A table of rows under ``columns``, a list of (header, justify)."""

    _fields = ("title", "columns", "rows", "notes")
    __slots__ = _fields
    _defaults = {"notes": ()}  # noqa: RUF012


# ---------------------------------------------------------------- the plain formats


def value_text(value: float | None) -> str:
    """A number alone, every digit (the shortest repr that round-trips); nothing for None."""
    return "" if value is None else f"{value!r}\n"


def lammps_text(dt: float | None, comment: str) -> str:
    """A LAMMPS/LIGGGHTS ``timestep`` input line; the comment says where the step comes from."""
    return "" if dt is None else f"timestep {dt!r}  # s; {comment}\n"


def _json_value(obj):
    if isinstance(obj, dict):
        return {k: _json_value(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_value(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):  # a numpy scalar
        return _json_value(obj.item())
    if isinstance(obj, float):
        return float(obj) if math.isfinite(obj) else None
    return obj


def json_text(data) -> str:
    import json

    return json.dumps(_json_value(data), indent=2, ensure_ascii=False) + "\n"


def csv_text(rows: list[dict], columns: list[str] | None = None) -> str:
    """CSV with a header line; numbers with full precision (repr), booleans true/false."""
    import csv

    if columns is None:
        columns = []
        for row in rows:
            columns.extend(key for key in row if key not in columns)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_csv_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _csv_cell(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(float(value))
    return value


# ---------------------------------------------------------------- tables, drawn by rich


def terminal_width() -> int:
    """COLUMNS if set, else the terminal's width, else 80 (a pipe or a file)."""
    try:
        columns = int(os.environ.get("COLUMNS", ""))
        if columns > 0:
            return columns
    except ValueError:
        pass
    if sys.stdout.isatty():
        try:
            return os.get_terminal_size(sys.stdout.fileno()).columns
        except OSError:
            pass
    return DEFAULT_WIDTH


def _rows_of(entries, data) -> list[tuple[str, str, str, str]]:
    rows = []
    for entry in entries:
        if isinstance(entry, str):
            if data is not None and entry in data:
                text, unit = display(entry, data[entry])
                rows.append((label(entry), symbol(entry), text, unit))
        else:
            rows.append(tuple(str(cell) for cell in entry))
    return rows


def table_text(view) -> str:
    """``view`` (a :class:`View`, a :class:`Grid` or a list of them) drawn as text."""
    from rich import box
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    tty = sys.stdout.isatty()
    width = terminal_width()
    buf = io.StringIO()
    console = Console(
        file=buf,
        width=width,
        force_terminal=tty,
        color_system="standard" if tty else None,
        markup=False,
        highlight=False,
        emoji=False,
        soft_wrap=False,
    )
    views = view if isinstance(view, list) else [view]
    for v in views:
        table = Table(title=Text(v.title), title_justify="left", box=box.HEAVY_HEAD, title_style="")
        if isinstance(v, View):
            table.add_column("quantity")
            table.add_column("symbol", no_wrap=True)
            table.add_column("value", justify="right", max_width=max(16, width // 5), overflow="fold")
            table.add_column("unit", no_wrap=True)
            first = True
            for heading, entries in v.sections:
                rows = _rows_of(entries, v.data)
                if not rows:
                    continue
                if not first:
                    table.add_section()
                first = False
                table.add_row(Text(heading, style="bold"), "", "", "")
                for row in rows:
                    table.add_row(*(Text(cell) for cell in row))
        else:
            for header, justify in v.columns:
                table.add_column(header, justify=justify, overflow="fold")
            for row in v.rows:
                table.add_row(*(Text(str(cell)) for cell in row))
        console.print(table)
        for note in v.notes:
            console.print(Text(note))
    return "".join(line.rstrip() + "\n" for line in buf.getvalue().splitlines())


def input_rows(keys, pair) -> list:
    """The input keys of a table; body b's rows collapse to one when it is body a itself."""
    if not pair.is_equal:
        return list(keys)
    rows = []
    for key in keys:
        if key in B_KEYS:
            if key == "radius_b":
                rows.append(("body b", "", "same as body a", ""))
            continue
        rows.append(key)
    return rows


def _us(x) -> str:
    return display("dt", x)[0]


def _num(x, fmt=".6g") -> str:
    return "—" if x is None else format(x, fmt)


# ---------------------------------------------------------------- one view per record


def step_view(result) -> View:
    title = "Linear spring–dashpot time step (eq 22)" if result.model == "linear" else "Hertz–Mindlin time step (eq 23)"
    return View(
        title,
        [
            ("Inputs", [*input_rows(PAIR_INPUTS, result.pair), "stiffness", "error"]),
            (
                "Derived",
                ["shear_modulus", "mass", "effective_mass", "effective_radius", "effective_modulus", "damping_ratio"],
            ),
            ("Result", ["contact_time", "contact_time_equation", "c_dt", "steps_per_contact", "dt", "equation"]),
        ],
        result.as_dict(),
    )


def verify_view(result) -> View:
    data = result.as_dict()
    integrator = result.integrator
    tag = f" [{integrator}]"
    paper = result.paper
    source = "given (--dt)" if result.dt_given else f"the paper's {paper.equation} for α = {result.error:g} %"
    unstable = ("unstable: Δt above the stability limit", "", "—", "")
    if result.stable:
        simulation = [(f"{label(k)}{tag}", symbol(k), *display(k, data[k])) for k in SIMULATION_KEYS]
    else:
        simulation = [
            (f"simulated collision{tag}", "", "unstable", ""),
            ("Δt / stability limit", "", f"{result.dt / result.stability_limit:.4g}", ""),
        ]
    predicted = (
        _num(result.alpha_predicted)
        if result.alpha_predicted is not None
        else "does not apply (the line is negative here)"
    )
    confirmed = {None: "—", True: "yes", False: "NO"}[result.confirmed]
    oblique = oblique_rows(result, data, tag)
    sections = [
        (
            "Inputs",
            [
                *input_rows(PAIR_INPUTS, paper.pair),
                ("time step", "Δt", _us(result.dt), "µs"),
                ("time step from", "", source, ""),
            ],
        ),
        (
            "Contact law",
            [
                "stiffness",
                "hertz_stiffness",
                "damping",
                "contact_time",
                "contact_time_equation",
                "c_dt",
                "steps_per_contact",
                "stability_limit",
                "contact_end",
                "onset_phases",
                ("simulated collision", "", SETTING_TEXT[result.paper_setting], ""),
            ],
        ),
        (f"Simulation, {integrator}", simulation),
        *oblique,
        (
            "All integrators at this step (worst phase)",
            [
                (
                    f"simulated error [{name}]",
                    "α_sim",
                    "unstable" if a is None else f"{a:.6g}",
                    "" if a is None else "%",
                )
                for name, a in result.alpha_by_integrator.items()
            ]
            + [
                (f"tangential error [{name}]", "α_t", f"{a:.6g}", "%")
                for name, a in (result.alpha_tangential_by_integrator or {}).items()
                if a is not None
            ]
            if result.stable
            else [unstable],
        ),
        (
            "Verdict",
            [
                ("error target", "α", f"{result.error:g}", "%"),
                *(
                    [(f"judged error max(α, α_t){tag}", "", _num(result.alpha_judged), "%")]
                    if result.tangential_judged
                    else []
                ),
                (
                    "error the paper predicts at this step",
                    "",
                    predicted,
                    "%" if result.alpha_predicted is not None else "",
                ),
                (f"α_sim within the target{tag}", "", "yes" if result.passed else "NO", ""),
                (f"prediction confirmed |α_sim − predicted| ≤ {result.tolerance:g}{tag}", "", confirmed, ""),
            ],
        ),
    ]
    notes = []
    if not result.tangential_judged:
        notes.append(NOT_JUDGED)
    elif not result.reference_converged:
        notes.append(REFERENCE_NOT_CONVERGED.format(data["reference_agreement"] * 100))
    elif data.get("spin_error_small_impulse"):
        notes.append(SMALL_IMPULSE_NOTE)
    if integrator == "euler" and result.stable:
        notes.append(
            "The paper's steps were fitted with explicit Euler. Codes that use velocity Verlet "
            "(LAMMPS, LIGGGHTS, MercuryDPM) have errors "
            f"{result.alpha_by_integrator['verlet']:.3g} % here; `dtcalc solve` finds the largest "
            "step for the integrator you run."
        )
    return View(f"verify {paper.model}: is the error of this step within {result.error:g} %?", sections, data, notes)


SETTING_TEXT = {False: "as given", True: "the paper's setting"}
REFERENCE_NOT_CONVERGED = (
    "The converged collision was not found: its last two halvings differ by {:.3g} % of μ·|J_n| (over 1 %), so "
    "α_t is undefined (null) and the verdict could not be given (exit 3)."
)
SMALL_IMPULSE_NOTE = (
    "The tangential impulse is under 10 % of μ·|J_n| here: the spin error is the relative error of a small "
    "quantity; α_t measures it on the Coulomb scale μ·|J_n|."
)
NOT_JUDGED = (
    "The tangential response (friction, the spin a collision gives) was not judged: give --friction μ and an "
    "oblique impact (--angle θ) to judge it too."
)


def oblique_rows(result, data: dict, tag: str) -> list:
    """The sections of an oblique, frictional verify: α_t and the motion after beside its reference."""
    if not result.tangential_judged:
        return []
    converged = "converged" if data["reference_converged"] else "NOT converged"
    motion = [(f"reference step ({converged})", "", _us(data["reference_dt"]), "µs")]
    motion.append(("reference agreement (last halving, of μ·|J_n|)", "", f"{data['reference_agreement']:.2g}", ""))
    for key, what, unit in (
        ("tangential_impulse", "tangential impulse on a along t₀", "N·s"),
        ("a_velocity_normal", "velocity of a after, along n₀", "m/s"),
        ("a_velocity_tangential", "velocity of a after, along t₀", "m/s"),
        ("a_spin", "spin of a after", "rad/s"),
        ("b_velocity_normal", "velocity of b after, along n₀", "m/s"),
        ("b_velocity_tangential", "velocity of b after, along t₀", "m/s"),
        ("b_spin", "spin of b after", "rad/s"),
    ):
        motion.append((f"{what}{tag}", "", f"{data[key]:.6g}", unit))
        motion.append((f"{what}, converged", "", f"{data[key + '_ref']:.6g}", unit))
    e_t = data["tangential_restitution"]
    return [
        (
            f"Tangential, {result.integrator}",
            [
                ("impact angle from the normal", "θ", f"{data['angle']:g}", "°"),
                ("friction", "μ", f"{data['friction']:g}", ""),
                ("tangential law", "", data["sliding"], ""),
                (f"tangential error, worst phase{tag}", "α_t", _num(data["alpha_tangential"]), "%"),
                (f"tangential error, mean over phases{tag}", "", _num(data["alpha_tangential_mean"]), "%"),
                (f"spin error |ΔJ_t|/|J_t| (not judged){tag}", "", _num(data["spin_error"]), "%"),
                ("normal impulse on a, converged", "J_n", f"{data['normal_impulse_ref']:.6g}", "N·s"),
                (f"tangential restitution (contact point){tag}", "e_t", _num(e_t), ""),
                (f"rebound angle{tag}", "", f"{data['rebound_angle']:.6g}", "°"),
            ],
        ),
        ("After the collision, beside the converged one", motion),
    ]


SIMULATION_KEYS = ("restitution_sim", "alpha_sim", "alpha_sim_mean", "steps_in_contact", "contact_duration")


def solve_view(result) -> View:
    tag = f" [{result.integrator}]"
    paper = result.paper
    data = result.as_dict()
    sections = [
        ("Inputs", [*input_rows(PAIR_INPUTS, paper.pair), "error", "integrator", "contact_end", "onset_phases"]),
        ("Contact law", ["stiffness", "hertz_stiffness", "damping", "contact_time", "contact_time_equation"]),
        (
            f"Largest step within {result.error:g} %{tag}",
            [
                (f"time step{tag}", "Δt", _us(result.dt), "µs"),
                (f"simulated error at Δt, worst phase{tag}", "α_sim", _num(result.alpha_at_dt), "%"),
                (f"contact time fraction{tag}", "C_ΔT", _num(result.c_dt), ""),
                (f"steps per contact{tag}", "", _num(result.steps_per_contact), ""),
                (f"nearest larger step that exceeds{tag}", "", _us(result.dt_exceeds), "µs"),
                (f"simulated error there{tag}", "", _num(result.alpha_at_dt_exceeds), "%"),
                (
                    "scan grid spacing in Δt",
                    "",
                    _num(None if result.grid_ratio is None else 100 * (result.grid_ratio - 1)),
                    "%",
                ),
                ("every grid step from here up to Δt is within the target", "", _us(result.scan_start), "µs"),
            ],
        ),
        (
            "Recommended step",
            [
                ("recommended step min(Δt, F·T_R, stability limit)", "", _us(result.dt_recommended), "µs"),
                ("what governs it", "", result.limit or "—", ""),
                (
                    "Rayleigh cap F (--rayleigh-limit)",
                    "F",
                    "none" if result.rayleigh_limit is None else f"{result.rayleigh_limit:g}",
                    "",
                ),
            ],
        ),
        (
            "Beside other rules",
            ["rayleigh_time", "rayleigh_fraction", "stability_limit", "stability_fraction"],
        ),
        (
            "The paper's step",
            [
                (f"time step ({paper.equation})", "", _us(paper.dt), "µs"),
                (f"Δt / paper's step{tag}", "", _num(result.ratio_to_paper), ""),
            ],
        ),
    ]
    if result.tangential_judged:
        sections.insert(
            4,
            (
                f"Tangential, judged with μ = {result.friction:g}{tag}",
                [
                    ("impact angles judged", "", ", ".join(f"{a:g}" for a in result.angles), "°"),
                    (f"the angle that governs{tag}", "", f"{result.governing_angle:g}", "°"),
                    (f"the normal-only step{tag}", "", _us(result.dt_normal_only), "µs"),
                    (
                        f"Δt / normal-only step{tag}",
                        "",
                        _num(None if result.dt is None else result.dt / result.dt_normal_only),
                        "",
                    ),
                ],
            ),
        )
    notes = [solve_summary(result)] if result.found else []
    if not result.tangential_judged:
        notes.append(NOT_JUDGED)
    return View(
        f"solve {paper.model}: the largest step within {result.error:g} % for {result.integrator}",
        sections,
        data,
        notes,
    )


def solve_summary(result) -> str:
    """One line that puts the solved step beside the Rayleigh rules and the stability limit."""
    return (
        f"Δt = {_us(result.dt)} µs is {result.steps_per_contact:.3g} steps per contact, "
        f"{result.rayleigh_fraction:.3g} × the Rayleigh time T_R = {_us(result.rayleigh_time)} µs "
        "(EDEM and LIGGGHTS users run 0.1–0.4 × T_R) and "
        f"{result.stability_fraction:.3g} × the stability limit {_us(result.stability_limit)} µs; "
        + (
            f"it judges the restitution and the tangential impulse (μ = {result.friction:g}) [{result.integrator}]."
            if result.tangential_judged
            else f"it judges the restitution only [{result.integrator}]."
        )
    )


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
                    (f"slope{tag}", "a", f"{result.slope:.6g}", "%"),
                    (f"intercept{tag}", "b", f"{result.intercept:.6g}", "%"),
                    (f"coefficient of determination{tag}", "R²", f"{result.r2:.6f}", ""),
                    (f"relation{tag}", "", result.relation(), ""),
                ],
            ),
            (
                "The paper",
                [
                    ("slope", "a", f"{result.paper_slope:.6g}", "%"),
                    ("intercept", "b", f"{result.paper_intercept:.6g}", "%"),
                    ("relation", "", result.paper_relation(), ""),
                    ("constants (offset, divisor)", "", f"{offset}, {divisor}", ""),
                ],
            ),
        ],
    )
    points = Grid(
        f"Simulated points{tag}",
        [("C_ΔT", "right"), (f"α_sim{tag} (%)", "right"), ("α_fit (%)", "right"), ("α_paper (%)", "right")],
        [[f"{p[k]:.6g}" for k in ("c_dt", "alpha_sim", "alpha_fit", "alpha_paper")] for p in result.points()],
    )
    return [summary, points]


def compare_view(result) -> list:
    pair, dt = result.pair, result.dt
    columns = [("criterion", "left"), ("formula", "left"), ("time (µs)", "right"), ("fraction", "right")]
    columns.append(("step (µs)", "right"))
    if dt is not None:
        columns.append(("--dt / time", "right"))
    columns.append(("source", "left"))
    rows = []
    for r in result.rows():
        cells = [r["criterion"], r["formula"], _us(r["time"]), _num(r["fraction"], ".4g"), _us(r["step"])]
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
                f"Simulated error at --dt = {_us(dt)} µs (touching start)",
                [("integrator", "left"), ("α_sim linear (%)", "right"), ("α_sim Hertz–Mindlin (%)", "right")],
                [[name, _num(alphas["linear"][name]), _num(alphas["hertz"][name])] for name in alphas["linear"]],
            )
        )
    return views


def oblique_view(result) -> Grid:
    tag = f"[{result.integrator}]"
    columns = [
        ("θ (°)", "right"),
        ("run", "left"),
        ("e_n", "right"),
        ("e_t", "right"),
        ("rebound (°)", "right"),
        ("ω_a (rad/s)", "right"),
        ("α (%)", "right"),
        ("α_t (%)", "right"),
    ]
    rows = []
    for r in result.rows():
        rows.append(
            [
                f"{r['angle']:g}",
                "Δt",
                f"{r['normal_restitution']:.4f}",
                _num(r["tangential_restitution"], ".4f"),
                f"{r['rebound_angle']:.3f}",
                f"{r['a_spin']:.4g}",
                f"{r['alpha']:.3g}",
                _num(r["alpha_tangential"], ".3g"),
            ]
        )
        rows.append(
            [
                "",
                "conv.",
                f"{r['normal_restitution_ref']:.4f}",
                _num(r["tangential_restitution_ref"], ".4f"),
                f"{r['rebound_angle_ref']:.3f}",
                f"{r['a_spin_ref']:.4g}",
                "",
                "",
            ]
        )
        rows.append(["", "rigid", "", "", f"{r['rebound_angle_rigid']:.3f}", f"{r['a_spin_rigid']:.4g}", "", ""])
    paper = result.paper
    return Grid(
        f"oblique {paper.model}: Δt = {_us(result.dt)} µs (C_ΔT = {result.dt / paper.contact_time:.4g}) {tag}, "
        f"μ = {result.friction:g}, {result.sliding} tangential law",
        columns,
        rows,
        [
            "Δt: simulated at the step; conv.: the same collision converged in the step; rigid: the rigid-body "
            "Coulomb impact of solid spheres. α_t is the error of the tangential impulse as a fraction of μ·|J_n| "
            "(what friction can do in the collision); the relative error of the spin each body leaves with is in "
            "the JSON as spin_error."
        ],
    )


RECOMMENDED_LIMIT = {
    "accuracy": "the governing pair's accuracy step",
    "rayleigh": "the Rayleigh cap F·T_R",
    "stability": "the stability limit",
    "skin": "the neighbour skin test (2·v·Δt < skin)",
}


def check_view(result) -> Grid:
    columns = [
        ("pair", "left"),
        ("T_R (µs)", "right"),
        ("Δt/T_R", "right"),
        ("contact (µs)", "right"),
        ("steps", "right"),
        ("α (%)", "right"),
        ("α_t (%)", "right"),
        ("solved Δt (µs)", "right"),
    ]
    rows = [
        [
            f"{r['a']} – {r['b']}",
            _us(r["rayleigh_time"]),
            _num(r["rayleigh_fraction"], ".3g"),
            _us(r["contact_time"]),
            f"{r['steps_per_contact']:.3g}",
            f"{r['alpha']:.3g}",
            _num(r["alpha_tangential"], ".3g"),
            _us(r["dt_solved"]),
        ]
        for r in result.rows
    ]
    g = result.rows[result.governing]
    verdict = "within" if result.passed else "NOT within"
    notes = [
        f"impact speed {result.velocity:.4g} m/s: {result.velocity_source}.",
        f"α: simulated at the deck's step, velocity Verlet, worst of 16 onsets; the deck's step is {verdict} "
        f"{result.error:g} % for every pair."
        if result.passed
        else (
            f"α: simulated at the deck's step, velocity Verlet, worst of 16 onsets; some pair exceeds "
            f"{result.error:g} %."
        ),
        f"governing pair (accuracy): {g['a']} – {g['b']}, {_us(result.dt_accuracy)} µs; recommended timestep "
        f"{result.recommended_dt!r} s, set by {RECOMMENDED_LIMIT.get(result.limit, result.limit)}"
        + (
            f", lowered {result.recheck['lowered']} × 0.5 % until every pair passed at it."
            if result.recheck["lowered"]
            else "; checked again at it, every pair is within the target."
            if result.recheck["passed"]
            else "; NOT every pair is within the target at it."
        ),
    ]
    if not result.friction_judged:
        notes.append("The tangential response was not judged: the deck gives no friction, or --no-friction was given.")
    for r in result.rows:
        if r.get("unconverged_angles"):
            notes.append(
                f"{r['a']} – {r['b']}: the converged collision was not found at "
                f"{', '.join(f'{a:g}' for a in r['unconverged_angles'])}° (the tangential impulse jumps with the "
                "step there); α_t is undefined there and was not judged."
            )
    return Grid(
        f"check {result.deck.path}: timestep {_us(result.deck.timestep)} µs ({result.deck.engine})",
        columns,
        rows,
        notes,
    )


def scale_view(result) -> Grid:
    change = ", ".join(f"{q} {a:g} → {b:g} {si_unit(q)}".rstrip() for q, (a, b) in result.changes.items())
    rows = []
    for model, name in (("linear", "linear (eq 22)"), ("hertz", "Hertz–Mindlin (eq 23)")):
        old, new = result.steps[model]
        exps = ", ".join(f"{q}^{e:g}" for q, e in result.exponents[model].items())
        rows.append([name, _us(old), _us(new), f"×{result.factors[model]:.6g}", f"Δt ∝ {exps}"])
    return Grid(
        f"scale: {change} (α = {result.error:g} %)",
        [
            ("model", "left"),
            ("Δt before (µs)", "right"),
            ("Δt after (µs)", "right"),
            ("factor", "right"),
            ("exponents", "left"),
        ],
        rows,
    )


# ---------------------------------------------------------------- any record, any format


def _verify_value(result):
    return result.alpha_judged if result.stable else math.inf


_VIEWS = {
    "StepResult": step_view,
    "Verification": verify_view,
    "Solution": solve_view,
    "Fit": fit_view,
    "Comparison": compare_view,
    "Scaling": scale_view,
    "AngleTable": oblique_view,
    "DeckCheck": check_view,
}
_VALUES = {"StepResult": lambda r: r.dt, "Verification": _verify_value, "Solution": lambda r: r.dt}
_LAMMPS = {
    "StepResult": lambda r: f"dtcalc {r.model}, {r.equation}, error {r.error:g} %",
    "Solution": lambda r: (
        f"dtcalc solve {r.paper.model}, {r.integrator}, worst of {r.onset_phases} onset phases, error {r.error:g} %"
    ),
    "DeckCheck": lambda r: (
        f"dtcalc check {r.deck.path}: "
        + (
            f"governed by {r.rows[r.governing]['a']} – {r.rows[r.governing]['b']}"
            if r.limit == "accuracy"
            else f"the {r.limit} limit (accuracy governed by {r.rows[r.governing]['a']} – {r.rows[r.governing]['b']})"
        )
        + f", error {r.error:g} %"
    ),
}
_CSV_ROWS = {
    "Fit": lambda r: r.points(),
    "Comparison": lambda r: r.rows(),
    "FigureData": lambda r: r.records(),
    "AngleTable": lambda r: r.rows(),
    "DeckCheck": lambda r: r.as_dict()["pairs"],
}


def render(record, fmt: str) -> str:
    """``record`` (a result of the core) as text in ``fmt``, one of :data:`FORMATS`."""
    kind = type(record).__name__
    if fmt == "value":
        return value_text(_VALUES[kind](record))
    if fmt == "lammps":
        return lammps_text(record.dt, _LAMMPS[kind](record))
    if fmt == "json":
        return json_text(record.as_dict())
    if fmt == "csv":
        rows = _CSV_ROWS[kind](record) if kind in _CSV_ROWS else [record.as_dict()]
        columns = list(record.columns) if kind == "FigureData" else None
        return csv_text(rows, columns)
    return table_text(_VIEWS[kind](record))


def formats_of(kind: str) -> tuple[str, ...]:
    """The formats a record of type ``kind`` can be rendered in."""
    return tuple(
        fmt
        for fmt in FORMATS
        if (fmt != "value" or kind in _VALUES)
        and (fmt != "lammps" or kind in _LAMMPS)
        and (fmt != "table" or kind in _VIEWS)
    )
