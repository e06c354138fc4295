"""Formatting of results: table (rich), json, csv, value, lammps.

Only the table imports rich, and only when it is drawn: ``--format value`` must
start as fast as a bare click command.
"""

from __future__ import annotations

import io
import math
import sys

from .fields import FIELDS, display, label

FORMATS = ("table", "json", "csv", "value", "lammps")


def _json_value(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def to_json(data) -> str:
    import json

    def clean(obj):
        if isinstance(obj, dict):
            return {k: clean(v) for k, v in obj.items()}
        if isinstance(obj, (list, tuple)):
            return [clean(v) for v in obj]
        if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):  # numpy scalar
            return clean(obj.item())
        return _json_value(obj)

    return json.dumps(clean(data), indent=2, ensure_ascii=False) + "\n"


def csv_text(rows: list[dict], columns: list[str] | None = None) -> str:
    """CSV with a header line; numbers written with full precision (repr)."""
    import csv

    if columns is None:
        columns = []
        for row in rows:
            for key in row:
                if key not in columns:
                    columns.append(key)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow(["" if row.get(c) is None else _csv_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _csv_cell(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return value


def value_text(dt: float) -> str:
    """The step in seconds alone, every digit (shortest repr that round-trips)."""
    return f"{dt!r}\n"


def lammps_text(dt: float, comment: str) -> str:
    """A LAMMPS/LIGGGHTS input line; the comment says where the step comes from."""
    return f"timestep {dt!r}  # s; {comment}\n"


def field_rows(keys, data: dict, suffix: str = "") -> list[tuple[str, str, str, str]]:
    """(label, symbol, value, unit) rows for the keys of ``data`` that are present."""
    rows = []
    for key in keys:
        if key not in data:
            continue
        text, unit = display(key, data[key])
        symbol = FIELDS.get(key, ("", "", "", None))[1]
        rows.append((label(key) + suffix, symbol, text, unit))
    return rows


def _bold(text: str, tty: bool) -> str:
    return f"\x1b[1m{text}\x1b[0m" if tty else text


def grid_text(title: str, headers, justify, sections, notes=(), tty: bool | None = None) -> str:
    """A box-drawn table (the look of rich's default table), as text.

    ``sections`` is a list of row lists, separated by rules; a row is a list of
    cells (text); a row whose only non-empty cell is the first is a bold heading.
    Drawn here rather than by rich: importing rich costs more than the whole
    calculation, and shell scripts call dtcalc in loops. Bold only on a terminal.
    """
    if tty is None:
        tty = sys.stdout.isatty()
    widths = [len(h) for h in headers]
    for rows in sections:
        for row in rows:
            for i, cell in enumerate(row):
                widths[i] = max(widths[i], len(cell))

    def line(left, fill, mid, right):
        return left + mid.join(fill * (w + 2) for w in widths) + right

    def cells(row, bar, bold=False):
        parts = []
        for i, (cell, w) in enumerate(zip(row, widths, strict=True)):
            text = cell.rjust(w) if justify[i] == "right" else cell.ljust(w)
            parts.append(" " + (_bold(text, tty) if bold and cell else text) + " ")
        return bar + bar.join(parts) + bar

    out = [title, line("┏", "━", "┳", "┓"), cells(headers, "┃", bold=True), line("┡", "━", "╇", "┩")]
    for k, rows in enumerate(sections):
        if k:
            out.append(line("├", "─", "┼", "┤"))
        for row in rows:
            heading = bool(row[0]) and not any(row[1:])
            out.append(cells(row, "│", bold=heading))
    out.append(line("└", "─", "┴", "┘"))
    out.extend(notes)
    return "\n".join(out) + "\n"


def table_text(title: str, sections, data: dict | None = None, notes=()) -> str:
    """A quantity/symbol/value/unit table grouped in sections.

    ``sections`` is a list of (heading, entries); an entry is a key of ``data`` or a
    (label, symbol, value, unit) tuple.
    """
    groups = []
    for heading, entries in sections:
        rows = []
        for entry in entries:
            if isinstance(entry, str):
                rows.extend(field_rows([entry], data or {}))
            else:
                rows.append(tuple(str(cell) for cell in entry))
        if rows:
            groups.append([[heading, "", "", ""], *[list(r) for r in rows]])
    return grid_text(title, ["quantity", "symbol", "value", "unit"], ["left", "left", "right", "left"], groups, notes)


def rows_table_text(title: str, columns: list[tuple[str, str]], rows: list[list[str]], notes=()) -> str:
    """A table with the given (header, justify) columns and rows of text."""
    return grid_text(title, [c[0] for c in columns], [c[1] for c in columns], [rows], notes)
