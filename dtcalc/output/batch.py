"""The views of ``dtcalc batch``: a table of the classes, one JSON object per class (the CSV is the
result's own, streamed: :meth:`dtcalc.studies.batch.BatchResult.write_csv`), and the lines stderr gets."""

from __future__ import annotations

import json

from .fields import display
from .tables import Grid, header, table_text

BATCH_FORMATS = ("csv", "json", "table")  # csv first: the default, what batch has always written


def batch_json(result) -> str:
    """One object per class, in the order of the input, keyed as solve's JSON where the meaning is the same."""
    return json.dumps(result.rows(), indent=2, ensure_ascii=False) + "\n"


def _cell(key: str, value) -> str:
    return display(key, value)[0] if value is not None else "—"


def batch_table(result) -> str:
    """The classes as a table: the paper's step, the accuracy step for the integrator, the recommended
    step and what governs it, per class; with ``--wall`` a second table, against the wall."""
    s = result.settings
    cap = "no Rayleigh cap" if s["rayleigh_limit"] is None else f"capped at {s['rayleigh_limit']:g} × T_R"
    title = (
        f"batch: the largest step within {s['error']:g} % for {s['integrator']} (worst of {s['onset_phases']} "
        f"onset phases), and the recommended one ({cap})"
    )
    records = result.rows()
    wall = result.wall is not None
    grids = [_grid(title, records, "", result.integrator, last=not wall)]
    if wall:
        grids.append(_grid(f"against a {result.wall} wall", records, "_wall", result.integrator, last=True))
    return table_text(grids)


def _grid(title: str, records: list[dict], suffix: str, integrator: str, last: bool) -> Grid:
    """The table of one pair of every class (``suffix`` "": the pair; "_wall": against the wall)."""
    columns = [
        ("line", "right"),
        ("model", "left"),
        ("ζ", "right"),
        (header("dt_paper", "Δt paper"), "right"),
        (header("dt", f"Δt [{integrator}]"), "right"),
        (header("dt_recommended", "recommended"), "right"),
        ("governs", "left"),
    ]
    rows = []
    for r in records:
        dt = r["dt" + suffix]
        rows.append([
            str(r["line"]), r["model"], f"{r['restitution']:g}", _cell("dt_paper", r["dt_paper" + suffix]),
            _cell("dt", dt),
            _cell("dt_recommended", r["dt_recommended" + suffix]), r["limit" + suffix] or "—",
        ])  # fmt: skip
    return Grid(title, columns, rows, [PAPER_NOTE] if last else [])


PAPER_NOTE = "Δt paper: eq 22 (linear) or eq 23 (hertz), the paper's fit to explicit Euler."


def render_batch(result, fmt: str) -> str:
    """The text of ``result`` as ``json`` or ``table``."""
    return batch_json(result) if fmt == "json" else batch_table(result)


def summary(result) -> str:
    """The line that names the governing class: the smallest recommended step and what governs it."""
    n = len(result.classes)
    classes = f"{n:,} {'class' if n == 1 else 'classes'}"
    g = result.governing
    if g is None:
        return f"{classes}; no class has a step within {result.error:g} % [{result.integrator}]"
    against = " against the wall" if result.governed_by_wall else ""
    limit = result.data["limit_wall" if result.governed_by_wall else "limit"][g]
    model = result.row(g)["model"]
    dt = result.governing_dt
    return (
        f"{classes}; the smallest recommended step is dt_recommended = {dt!r} s ({dt * 1e6:.6g} µs, {model}"
        f"{against}, {limit} governs [{result.integrator}]) at line {result.governing_line}: "
        f"{result.classes.row_as_written(g)}"
    )


def batch_notes(result) -> tuple[list[str], list[str]]:
    """(alerts, notes) about the steps: alerts a script must not miss (a class without a step, a recommended
    step above 0.4 × T_R), notes a reader may silence (accuracy steps capped, scans that never missed)."""
    from ..limits import RAYLEIGH_WARNING

    data, s = result.data, result.settings
    alerts, notes = [], []
    tag = f"[{s['integrator']}]"
    count, line = result.rows_where(data["dt"] != data["dt"])  # NaN: no step
    if count:
        alerts.append(
            f"no step for {_rows(count)} (first at line {line}): even the smallest step of the scan gives "
            f"α > {s['error']:g} % {tag}; their steps are empty"
        )
    count, line = result.rows_where(data["dt_recommended"] > RAYLEIGH_WARNING * data["rayleigh_time"])
    if count:
        why = "uncapped: --rayleigh-limit none" if s["rayleigh_limit"] is None else "by --rayleigh-limit"
        alerts.append(
            f"the recommended step of {_rows(count)} (first at line {line}; {why}) is above {RAYLEIGH_WARNING:g} × "
            "the Rayleigh time: in a packed bed (many contacts at once) it may not be stable"
        )
    count, line = result.rows_where(
        (data["dt"] > RAYLEIGH_WARNING * data["rayleigh_time"]) & (data["limit"] == "rayleigh")
    )
    if count:
        notes.append(
            f"the accuracy step of {_rows(count)} (first at line {line}) is above {RAYLEIGH_WARNING:g} × the "
            "Rayleigh time: in a packed bed run dt_recommended, capped by the Rayleigh time (limit: rayleigh)"
        )
    count, line = result.rows_where((data["dt"] == data["dt"]) & (data["dt_exceeds"] != data["dt_exceeds"]))
    if count:
        notes.append(
            f"in {_rows(count)} (first at line {line}) no step of the scan exceeded {s['error']:g} % {tag}: the "
            "step shown is the end of the scan"
        )
    return alerts, notes


def _rows(count: int) -> str:
    return f"{count:,} {'row' if count == 1 else 'rows'}"
