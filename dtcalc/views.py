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
from .fields import display, label, si_unit, symbol, with_aliases
from .relations import paper_fit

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


def lammps_text(dt: float | None, comment: str, unit: str = "s") -> str:
    """A LAMMPS/LIGGGHTS ``timestep`` input line; the comment gives its unit and says where it comes from."""
    return "" if dt is None else f"timestep {dt!r}  # {unit}; {comment}\n"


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

    rows = [_flat(row) for row in rows]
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


def _flat(row: dict) -> dict:
    """A row with one value per cell: a nested dict's values as key_sub, a list's as key_1, key_2, …"""
    if not any(isinstance(v, (dict, list, tuple)) for v in row.values()):
        return row
    out = {}
    for key, value in row.items():
        if isinstance(value, dict):
            out.update(_flat({f"{key}_{sub}": v for sub, v in value.items()}))
        elif isinstance(value, (list, tuple)):
            out.update(_flat({f"{key}_{i}": v for i, v in enumerate(value, 1)}))
        else:
            out[key] = value
    return out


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


def _longest_word(text: str) -> int:
    from rich.cells import cell_len

    return max((cell_len(word) for word in text.split()), default=0)


def _widest_line(text: str) -> int:
    from rich.cells import cell_len

    return max((cell_len(line) for line in text.splitlines()), default=0)


def fit_widths(columns: list[list[str]], no_wrap: list[bool], width: int, caps=None) -> list[int] | None:
    """Content widths of the columns (each a list of its cells, the header first) so that the table fits
    in ``width`` terminal columns without breaking a word: a column never narrower than its longest word
    (a number is one word), nor than its widest cell where it does not wrap; the widest columns give way
    first; ``caps`` (a width or None per column) bounds a column's width where its words allow. None when
    even that does not fit."""
    natural = [max(map(_widest_line, cells)) for cells in columns]
    least = [
        n if fixed else max(map(_longest_word, cells))
        for cells, n, fixed in zip(columns, natural, no_wrap, strict=True)
    ]
    if caps is not None:
        natural = [n if cap is None else max(lo, min(n, cap)) for n, lo, cap in zip(natural, least, caps, strict=True)]
    room = width - (3 * len(columns) + 1)  # a space either side of each cell, and the rules between
    if sum(least) > room:
        return None
    # first the headers wrap (down to the widest cell under them), then the widest column gives way
    body = [max(max(map(_widest_line, cells[1:]), default=0), lo) for cells, lo in zip(columns, least, strict=True)]
    widths = list(natural)
    excess = sum(widths) - room
    for floor in (body, least):
        while excess > 0:  # narrow the widest column that can give way, one column at a time
            movable = [i for i in range(len(widths)) if widths[i] > floor[i]]
            if not movable:
                break
            i = max(movable, key=widths.__getitem__)
            widths[i] -= 1
            excess -= 1
    return widths


def _grid_layout(v, width: int):
    """(columns, rows, widths, details) of a :class:`Grid` at ``width``: when the table does not fit,
    its detail columns (long words: formulas, sources) move into lines under it, one per row."""
    columns = [tuple(c) for c in v.columns]
    rows = [[str(cell) for cell in row] for row in v.rows]
    keep = list(range(len(columns)))
    for attempt in range(2):
        cells = [[columns[j][0]] + [row[j] for row in rows] for j in keep]
        widths = fit_widths(cells, [False] * len(keep), width)
        if widths is not None or attempt:
            break
        keep = [j for j, c in enumerate(columns) if c[2:] != ("detail",)]
    moved = [j for j in range(len(columns)) if j not in keep]
    details = [
        f"{row[0]} — " + "; ".join(f"{columns[j][0]}: {row[j]}" for j in moved) for row in rows
    ] if moved else []  # fmt: skip
    return [columns[j] for j in keep], [[row[j] for j in keep] for row in rows], widths, details


def table_text(view) -> str:
    """``view`` (a :class:`View`, a :class:`Grid` or a list of them) drawn as text.

    Numbers and words are never broken: the columns are sized by :func:`fit_widths`, so a cell wraps at
    its spaces only, and a grid too wide for the terminal moves its long-worded detail columns under it.
    """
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
        details = []
        if isinstance(v, View):
            sections = [(heading, _rows_of(entries, v.data)) for heading, entries in v.sections]
            sections = [(heading, rows) for heading, rows in sections if rows]
            headers = ("quantity", "symbol", "value", "unit")
            cells = [[h] for h in headers]
            for heading, rows in sections:
                cells[0].append(heading)
                for row in rows:
                    for j, cell in enumerate(row):
                        cells[j].append(cell)
            caps = [None, None, max(16, width // 5), None]  # long text values wrap, the labels keep room
            widths = fit_widths(cells, [False, True, False, True], width, caps) or [None] * 4
            for header, justify, w in zip(headers, ("left", "left", "right", "left"), widths, strict=True):
                table.add_column(header, justify=justify, width=w, no_wrap=header in ("symbol", "unit"))
            for k, (heading, rows) in enumerate(sections):
                if k:
                    table.add_section()
                table.add_row(Text(heading, style="bold"), "", "", "")
                for row in rows:
                    table.add_row(*(Text(cell) for cell in row))
        else:
            columns, rows, widths, details = _grid_layout(v, width)
            for (header, justify, *_), w in zip(columns, widths or [None] * len(columns), strict=True):
                table.add_column(header, justify=justify, width=w)
            for row in rows:
                table.add_row(*(Text(cell) for cell in row))
        console.print(table)
        for line in details:
            console.print(Text(line))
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
    title = paper_fit(result.model).title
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
        [euler_note(result.model)],
    )


def euler_note(model: str) -> str:
    """One line under the paper's step: whose step it is, and which command answers for Verlet."""
    equation = paper_fit(model).equation.capitalize()
    return f"{equation} was fitted with explicit Euler; for velocity Verlet: dtcalc solve {model} …"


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
        if paper.dt is not None
        else "none (the paper fitted no step to this law)"
    )
    confirmed = {None: "—", True: "yes", False: "NO"}[result.confirmed]
    oblique = oblique_rows(result, data, tag)
    sections = [
        (
            "Inputs",
            [
                *input_rows(PAIR_INPUTS, paper.pair),
                *(["angle", "velocity_normal"] if data.get("angle") else []),
                ("time step", "Δt", _us(result.dt), "µs"),
                ("time step from", "", source, ""),
            ],
        ),
        (
            "Contact law",
            [
                "law",
                "stiffness",
                "hertz_stiffness",
                "damping_model",
                "damping_coefficient",
                "damping_exponent",
                "surface_energy",
                "cohesion",
                "cohesion_energy_density",
                "damping",
                "restitution_converged",
                "restitution_agreement",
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
    columns = [("criterion", "left"), ("formula", "left", "detail"), ("time (µs)", "right"), ("fraction", "right")]
    columns.append(("step (µs)", "right"))
    if dt is not None:
        columns.append(("--dt / time", "right"))
    columns.append(("source", "left", "detail"))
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
    lj = result.deck.units == "lj"  # an lj deck is judged in its own units: times in τ
    t_unit, v_unit, time = ("τ", "σ/τ", lambda t: _num(t, ".4g")) if lj else ("µs", "m/s", _us)
    columns = [
        ("pair", "left"),
        (f"T_R ({t_unit})", "right", "detail"),  # listed under the table where the width is short
        ("Δt/T_R", "right", "detail"),
        (f"contact ({t_unit})", "right"),
        ("steps", "right"),
        ("α (%)", "right"),
        ("α_t (%)", "right"),
        (f"solved Δt ({t_unit})", "right"),
    ]
    rows = [
        [
            f"{r['a']} – {r['b']}",
            time(r["rayleigh_time"]),
            _num(r["rayleigh_fraction"], ".3g"),
            time(r["contact_time"]),
            f"{r['steps_per_contact']:.3g}",
            f"{r['alpha']:.3g}",
            _num(r["alpha_tangential"], ".3g"),
            time(r["dt_solved"]),
        ]
        for r in result.rows
    ]
    if not result.friction_judged:  # a column of dashes: the note under the table says it was not judged
        del columns[6]
        for row in rows:
            del row[6]
    g = result.rows[result.governing]
    verdict = "within" if result.passed else "NOT within"
    notes = [
        f"impact speed {result.velocity:.4g} {v_unit}: {result.velocity_source}.",
        f"α: simulated at the deck's step, velocity Verlet, worst of 16 onsets; the deck's step is {verdict} "
        f"{result.error:g} % for every pair."
        if result.passed
        else (
            f"α: simulated at the deck's step, velocity Verlet, worst of 16 onsets; some pair exceeds "
            f"{result.error:g} %."
        ),
        (
            f"governing pair (accuracy): {g['a']} – {g['b']}, {time(result.dt_accuracy)} {t_unit}; recommended "
            f"timestep {result.recommended_dt!r} {'τ' if lj else 's'}, set by "
            f"{RECOMMENDED_LIMIT.get(result.limit, result.limit)}"
            + (
                f", lowered {result.recheck['lowered']} × 0.5 % until every pair passed at it."
                if result.recheck["lowered"]
                else "; checked again at it, every pair is within the target."
                if result.recheck["passed"]
                else "; NOT every pair is within the target at it."
            )
        )
        if result.recommended_dt is not None
        else f"no pair has a step within {result.error:g} % (solve found none): no timestep to recommend.",
    ]
    notes.extend(restitution_notes(result.rows))
    if not result.friction_judged:
        notes.append("The tangential response was not judged: the deck gives no friction, or --no-friction was given.")
    for r in result.rows:
        if r.get("unconverged_angles"):
            notes.append(
                f"{r['a']} – {r['b']}: the converged collision was not found at "
                f"{', '.join(f'{a:g}' for a in r['unconverged_angles'])}° (the tangential impulse jumps with the "
                "step there); α_t is undefined there and was not judged."
            )
    if result.deck.not_judged:
        notes.append(f"read, not judged: {', '.join(result.deck.not_judged)}.")
    if result.deck.ignored:
        notes.append(f"ignored (they do not change the contact or the step): {', '.join(result.deck.ignored)}.")
    units = "lj units" if lj else result.deck.units
    return Grid(
        f"check {result.deck.path}: timestep {time(result.deck.timestep)} {t_unit} ({result.deck.engine}, {units})",
        columns,
        rows,
        notes,
    )


def restitution_notes(rows) -> list[str]:
    """Where the engine's damping law gives another restitution than the deck writes (LAMMPS' damping
    tsuji: e = 0.6 gives 0.699), one line per distinct pair of values, naming the pairs."""
    differ: dict[tuple[float, float], list[str]] = {}
    for r in rows:
        asked, got = r.get("restitution_deck"), r["restitution"]
        if asked is not None and not math.isclose(asked, got, rel_tol=1e-9):
            differ.setdefault((asked, got), []).append(f"{r['a']} – {r['b']}")
    notes = []
    for (asked, got), pairs in differ.items():
        which = "every pair" if len(pairs) == len(rows) else ", ".join(pairs)
        notes.append(
            f"restitution: the deck asks e = {asked:g}; its damping law gives e = {got:.4g} in the collision "
            f"({which}), and α and the steps are judged with that e."
        )
    return notes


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


def _oblique_value(result):
    """The worst judged error max(α, α_t) over the angles (%): what a script tests against its target."""
    return max(max(r["alpha"], r["alpha_tangential"] or 0.0) for r in result.rows())


_VALUES = {
    "StepResult": lambda r: r.dt,
    "Verification": _verify_value,
    "Solution": lambda r: r.dt,
    "DeckCheck": lambda r: r.recommended_dt,
    "AngleTable": _oblique_value,
}
_LAMMPS = {
    "StepResult": lambda r: (
        f"dtcalc {r.model}, {r.equation}, error {r.error:g} % (explicit Euler's; "
        f"velocity Verlet: dtcalc solve {r.model})"
    ),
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


_CSV_ROWS = {
    "Fit": lambda r: r.points(),
    "Scaling": scale_rows,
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
        lj = getattr(record, "units", None) == "lj"  # a deck judged in lj units: its step in τ
        return lammps_text(record.dt, _LAMMPS[kind](record), "τ (lj units)" if lj else "s")
    if fmt == "json":
        return json_text(with_aliases(kind, record.as_dict()))
    if fmt == "csv":
        rows = _CSV_ROWS[kind](record) if kind in _CSV_ROWS else [with_aliases(kind, record.as_dict())]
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
