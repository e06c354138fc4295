"""Formatting of results: table (rich), json, csv, value, lammps.

Only the table imports rich, and only when it is drawn: ``--format value`` must
start as fast as a bare click command.
"""

from __future__ import annotations

import io
import math
import sys

from .fields import FIELDS, display, label, si_unit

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


def table_text(title: str, sections, data: dict | None = None, notes=(), width=None) -> str:
    """A rich table grouped in sections, as text; colour codes only when stdout is a terminal.

    ``sections`` is a list of (heading, rows); a row is a key of ``data`` or a
    (label, symbol, value, unit) tuple.
    """
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    table = Table(title=title, title_justify="left", show_header=True, header_style="bold")
    table.add_column("quantity")
    table.add_column("symbol")
    table.add_column("value", justify="right")
    table.add_column("unit")
    first = True
    for heading, entries in sections:
        rows = []
        for entry in entries:
            if isinstance(entry, str):
                rows.extend(field_rows([entry], data or {}))
            else:
                rows.append(entry)
        if not rows:
            continue
        if not first:
            table.add_section()
        first = False
        table.add_row(f"[bold]{escape(heading)}[/bold]", "", "", "")
        for row in rows:
            table.add_row(*(escape(str(cell)) for cell in row))
    tty = sys.stdout.isatty()
    buf = io.StringIO()
    console = Console(
        file=buf,
        force_terminal=tty,
        no_color=not tty,
        width=width or (None if tty else 110),
        highlight=False,
        soft_wrap=False,
    )
    console.print(table)
    for note in notes:
        console.print(escape(note), highlight=False)
    return buf.getvalue()


def rows_table_text(title: str, columns: list[tuple[str, str]], rows: list[list[str]], notes=()) -> str:
    """A rich table with the given (header, justify) columns and rows of text."""
    from rich.console import Console
    from rich.table import Table

    table = Table(title=title, title_justify="left", header_style="bold")
    for header, justify in columns:
        table.add_column(header, justify=justify)
    for row in rows:
        table.add_row(*row)
    tty = sys.stdout.isatty()
    buf = io.StringIO()
    console = Console(file=buf, force_terminal=tty, no_color=not tty, width=None if tty else 140, highlight=False)
    console.print(table)
    for note in notes:
        console.print(note, highlight=False)
    return buf.getvalue()


def unit_of(key: str) -> str:
    return si_unit(key)
