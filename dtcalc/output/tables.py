"""Tables, drawn by rich at the terminal's width: a :class:`View` (sections of quantity rows) or a
:class:`Grid` (columns of cells), and the helpers that make rows and column headers from
:mod:`dtcalc.output.fields`, so that labels, symbols and units are written there once.

Only :func:`table_text` imports rich, and only when a table is drawn.
"""

from __future__ import annotations

import io
import os
import sys

from .._record import Record
from .fields import FIELDS, LJ_UNITS, display, label, symbol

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
SETTING_TEXT = {False: "as given", True: "the paper's setting"}  # the simulated collision (--paper-setting)


class View(Record):
    """A quantity table: ``sections`` is a list of (heading, rows); a row is a key of ``data``
    (label, symbol and unit from :mod:`dtcalc.output.fields`) or a (label, symbol, value, unit) tuple."""

    _fields = ("title", "sections", "data", "notes")
    __slots__ = _fields
    _defaults = {"data": None, "notes": ()}  # noqa: RUF012


class Grid(Record):
    """A table of rows under ``columns``, a list of (header, justify)."""

    _fields = ("title", "columns", "rows", "notes")
    __slots__ = _fields
    _defaults = {"notes": ()}  # noqa: RUF012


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


NO_VALUE = "—"  # what a quantity without a value displays as


def _rows_of(entries, data) -> list[tuple[str, str, str, str]]:
    """The rows of a View's section that have a value: a row of "—" is a line of filler (the quantity does not
    apply, or the run has none: the notes and warnings say why), so it is left out."""
    rows = []
    for entry in entries:
        if isinstance(entry, str):
            if data is not None and entry in data:
                text, unit = display(entry, data[entry])
                rows.append((label(entry), symbol(entry), text, unit))
        else:
            rows.append(tuple(str(cell) for cell in entry))
    return [row for row in rows if row[2] != NO_VALUE]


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
            sections = [(heading, rows) for heading, rows in sections if rows]  # a section without a value goes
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


def step_text(x) -> str:
    """A time step as tables show it (µs, 6 digits), without its unit; "—" for None."""
    return display("dt", x)[0]


def overlap_text(x) -> str:
    """An overlap (m) as a note writes it, with its unit: in µm, in mm from 1 mm."""
    return f"{x * 1e6:.4g} µm" if abs(x) < 1e-3 else f"{x * 1e3:.4g} mm"


def number_text(x, fmt=".6g") -> str:
    return "—" if x is None else format(x, fmt)


def quantity(key, value=None, label=None, *, text=None, tag="", fmt=".6g", missing=None, symbol=None):
    """A table row (label, symbol, value, unit) of the field ``key``: its label (or ``label``) followed by
    ``tag``, its symbol, ``value`` (SI) in the field's table unit formatted with ``fmt``, or ``text`` as
    written. None is "—" in that unit, or ``missing`` without one (as "unstable", "none")."""
    field = FIELDS[key]
    unit = field.table_unit
    if text is None:
        if isinstance(value, str):
            text, unit = value, ""
        elif value is None:
            text = "—" if missing is None else missing
            unit = unit if missing is None else ""
        else:
            text = format(value * field.table_factor, fmt)
    name = field.label if label is None else label
    return (f"{name}{tag}", field.symbol if symbol is None else symbol, text, unit)


def header(key, name, *, lj=False):
    """A grid column's header: ``name`` and the table unit of the field ``key`` in brackets (an lj deck's
    own unit with ``lj``); ``name`` alone where the field has no unit."""
    field = FIELDS[key]
    unit = LJ_UNITS.get(field.unit, field.table_unit) if lj else field.table_unit
    return f"{name} ({unit})" if unit else name
