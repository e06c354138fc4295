"""Batch mode: a CSV of particle classes → the steps of each class, and the governing one.

Each class gets the paper's step (eq 22 or 23), its accuracy step for the integrator the user runs, solved
as ``solve`` solves it (one solve per model and restitution, shared: :mod:`dtcalc.studies.batch_steps`),
and the recommended step with the Rayleigh cap.

Columns ``radius,velocity`` are required; ``density,youngs,poisson,restitution,model``
optional (Table 1 defaults; ``model`` is ``hertz`` or ``linear``). Header names are
case-insensitive, a UTF-8 byte-order mark and blank lines are skipped, values may carry
unit suffixes. Parsing, validation and the relations run column-wise on numpy arrays:
with a million rows, reading and writing the text are the cost, not the physics.
"""

from __future__ import annotations

import csv
import io
import re

import numpy as np

from ..bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_RESTITUTION, DEFAULT_YOUNGS, Pair
from ..errors import BadInputFile, InvalidInput, OutOfNumericRange
from ..limits import DEFAULT_RAYLEIGH_LIMIT, LIMITS, check, check_count
from ..relations import DEFAULT_ERROR, MODELS, STUDIED_RADIUS, STUDIED_VELOCITY, paper_fit
from ..sim.headon import DEFAULT_MAX_STEPS
from ..units import parse_quantity
from .settings import SOLVE_INTEGRATOR, SOLVE_PHASES

REQUIRED = ("radius", "velocity")
NUMERIC = ("radius", "velocity", "density", "youngs", "poisson", "restitution")
OPTIONAL = ("density", "youngs", "poisson", "restitution", "model")
DEFAULT_MODEL = "hertz"
DEFAULTS = {
    "density": DEFAULT_DENSITY,
    "youngs": DEFAULT_YOUNGS,
    "poisson": DEFAULT_POISSON,
    "restitution": DEFAULT_RESTITUTION,
}


class Classes:
    """The parsed table: SI arrays per column, the model of each row, and the text to echo."""

    def __init__(self, header, values, models, lines, cells, rows_text, source):
        self.source = source
        self.header = header  # column names, lower case
        self.values = values  # column -> float array (SI), or a float where the column was absent
        self.models = models  # each row's model, as its index in MODELS (int8 array)
        self.lines = lines  # the input line number of each row (the header is line 1 or later)
        self.cells = cells  # column -> list of cells as written (only when some are not plain numbers)
        self.rows_text = rows_text  # the rows as written, when every number is plain SI (echoed as is)

    def __len__(self) -> int:
        return int(self.models.size)

    def row_as_written(self, i: int) -> str:
        if self.rows_text is not None:
            return self.rows_text[i]
        return ",".join(self.cells[name][i].strip() for name in self.header)


def read_classes(text: str, *, model: str | None = None, source: str = "input") -> Classes:
    """Parse and validate the CSV text. ``model`` overrides the column for every row."""
    if text.startswith("\ufeff"):
        text = text[1:]
    lines_in = text.splitlines()
    if lines_in and lines_in[0].strip().lower()[:4] == "sep=" and len(lines_in[0].strip()) == 5:
        delimiter = lines_in[0].strip()[4]  # Excel's "sep=;" line names the delimiter
        lines_in[0] = ""  # and is no header: the header is on the next line
        text = "\n".join(lines_in)
    else:
        delimiter = _delimiter(lines_in)
    if delimiter not in DELIMITERS:
        raise BadInputFile(source, 1, f"sep={delimiter}: the delimiter must be one of , ; or a tab")
    if delimiter != ",":
        lines_in = [_as_comma_line(line, delimiter) for line in lines_in]
        text = "\n".join(lines_in)
    header_line, header_text, body, lines = _kept_lines(text, lines_in, source)
    quoted = '"' in text
    if quoted:
        table = list(csv.reader(io.StringIO("\n".join([header_text, *body]))))
        header = [h.strip().lower() for h in table[0]]
    else:
        header = [h.strip().lower() for h in header_text.split(",")]
    _check_header(header, source, header_line)
    ncol = len(header)
    if not body:
        raise BadInputFile(source, header_line + 1, "no particle classes after the header")

    def line_of(i: int) -> int:
        return int(lines[i])

    numeric = [name for name in header if name in NUMERIC]
    cells = None
    values = None
    if quoted:
        rows = table[1:]
        for i, row in enumerate(rows):
            if len(row) != ncol:
                raise BadInputFile(source, line_of(i), f"expected {ncol} fields ({','.join(header)}), found {len(row)}")
        cells = {name: [row[j] for row in rows] for j, name in enumerate(header)}
    else:
        values = _fast_numeric(body, header, numeric)
        if values is None or len(numeric) < ncol:
            # numpy's loadtxt checks every line's field count only when it reads all columns
            _check_field_counts(body, header, source, line_of)
        if values is None:  # unit suffixes or a bad cell: column by column, naming the line
            flat = ",".join(body).split(",")
            cells = {name: flat[j::ncol] for j, name in enumerate(header)}
        elif "model" in header:
            j = header.index("model")
            cells = {"model": [line.split(",")[j] for line in body]}
    if values is None:
        values = {name: _numeric_column(name, cells[name], source, line_of) for name in numeric}
    else:
        for name in numeric:
            _check_column(name, values[name], lambda i, name=name: _cell(body, header, name, i), source, line_of)
    for name in NUMERIC:
        if name not in values:
            values[name] = DEFAULTS[name]  # a scalar: broadcasts, and costs nothing for a million rows
    n = len(body)
    if model is not None:
        if model not in MODELS:
            raise InvalidInput("model", model, "it must be 'hertz' or 'linear'")
        models = np.full(n, MODELS.index(model), dtype=np.int8)
    elif "model" in header:
        names = [m.strip().lower() for m in cells["model"]]
        wrong = [i for i, m in enumerate(names) if m not in MODELS]
        if wrong:
            i = wrong[0]
            raise BadInputFile(
                source,
                line_of(i),
                f"model: {cells['model'][i].strip()!r} is not allowed; it must be 'hertz' or 'linear'",
            )
        models = np.array([MODELS.index(m) for m in names], dtype=np.int8)
    else:
        models = np.full(n, MODELS.index(DEFAULT_MODEL), dtype=np.int8)
    plain = not quoted and (cells is None or set(cells) == {"model"})
    return Classes(header, values, models, lines, cells, body if plain else None, source)


_BLANK_LINE = re.compile(r'\n[ \t,;"\r]*\n')  # a blank line after the first (led by \n: a fast literal search)


def _kept_lines(text: str, lines_in: list[str], source: str):
    """(header line number, header, the rows, their line numbers): blank lines skipped, and so is a row
    of empty cells (Excel writes ",,,,," for a cleared row). Without such lines inside the file (the usual
    case, found by one regex over the text) no Python code runs per row."""
    probe = text.rstrip(_EMPTY_CELL + "\n")  # only for finding blank lines: trailing ones do not count
    n = len(lines_in)
    while n and not lines_in[n - 1].strip(_EMPTY_CELL):
        n -= 1
    # (where splitlines splits at other characters than \n — a lone \r, \u2028 — the counts differ)
    if n and lines_in[0].strip(_EMPTY_CELL) and n == probe.count("\n") + 1 and _BLANK_LINE.search(probe) is None:
        return 1, lines_in[0], lines_in[1:n], np.arange(2, n + 1, dtype=np.int64)
    numbered = [(i + 1, line) for i, line in enumerate(lines_in) if line.strip(_EMPTY_CELL)]
    if not numbered:
        raise BadInputFile(source, 1, "the file is empty; expected a header line with radius,velocity")
    header_line, header_text = numbered[0]
    lines = np.array([k for k, _ in numbered[1:]], dtype=np.int64)
    return header_line, header_text, [line for _, line in numbered[1:]], lines


DELIMITERS = (",", ";", "\t")
_EMPTY_CELL = ' \t,;"'


def _delimiter(lines: list[str]) -> str:
    """The delimiter of the header line (the first that is not blank): ``,``, ``;`` (Excel in most of
    Europe) or a tab — whichever it holds most of; a column name holds none of them."""
    for line in lines:
        if line.strip(_EMPTY_CELL):
            counts = {d: line.count(d) for d in DELIMITERS}
            best = max(DELIMITERS, key=counts.__getitem__)
            return best if counts[best] else ","
    return ","


def _as_comma_line(line: str, delimiter: str) -> str:
    """A line of a ``;``- or tab-separated file as the comma-separated line it stands for: its decimal
    commas (``0,22``) become points, its delimiters commas (one input line stays one line, so line
    numbers in messages are the file's)."""
    if '"' in line:
        (cells,) = csv.reader([line], delimiter=delimiter)
    else:
        cells = line.split(delimiter)
    return ",".join(cell.replace(",", ".") for cell in cells)


def _check_header(header, source, line):
    known = REQUIRED + OPTIONAL
    for name in header:
        if name not in known:
            raise BadInputFile(source, line, f"unknown column {name!r}; the columns are {', '.join(known)}")
    seen = set()
    for name in header:
        if name in seen:
            raise BadInputFile(source, line, f"column {name!r} appears twice")
        seen.add(name)
    for name in REQUIRED:
        if name not in header:
            raise BadInputFile(source, line, f"the required column {name!r} is missing (required: radius,velocity)")


def _check_field_counts(body: list[str], header: list[str], source: str, line_of) -> None:
    commas = len(header) - 1
    counts = [line.count(",") for line in body]
    if counts.count(commas) != len(counts):
        i = next(i for i, c in enumerate(counts) if c != commas)
        raise BadInputFile(
            source, line_of(i), f"expected {len(header)} fields ({','.join(header)}), found {counts[i] + 1}"
        )


def _fast_numeric(body: list[str], header: list[str], numeric: list[str]) -> dict | None:
    """All numeric columns at C speed (numpy's loadtxt), or None if any cell is not a plain number."""
    usecols = None if len(numeric) == len(header) else [header.index(n) for n in numeric]
    try:
        table = np.loadtxt(body, delimiter=",", usecols=usecols, ndmin=2, dtype=float, comments=None)
    except ValueError:
        return None
    if table.shape[0] != len(body) or table.shape[1] != len(numeric):  # every row with a field too many
        return None
    return {name: table[:, j].copy() for j, name in enumerate(numeric)}


def _is_plain_number(cell: str) -> bool:
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _cell(body, header, name, i) -> str:
    return body[i].split(",")[header.index(name)]


def _numeric_column(name: str, cells: list[str], source: str, line_of) -> np.ndarray:
    values = np.empty(len(cells))
    kind = LIMITS[name].kind
    for i, cell in enumerate(cells):
        try:
            values[i] = parse_quantity(cell, kind, name)
        except InvalidInput as exc:
            raise BadInputFile(source, line_of(i), f"{name}: {exc.value} is not a number; {exc.allowed}") from None
    _check_column(name, values, cells.__getitem__, source, line_of)
    return values


def _check_column(name: str, values: np.ndarray, cell_of, source: str, line_of) -> None:
    """Raise for the first value outside the allowed range of :data:`dtcalc.limits.LIMITS`, naming its line."""
    limit = LIMITS[name]
    with np.errstate(invalid="ignore"):
        ok = limit.allows(values)
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        raise BadInputFile(
            source, line_of(i), f"{name}: {cell_of(i).strip()} is not allowed; it must be {limit.describe()}"
        )


class BatchResult:
    """Steps for every class (arrays, SI), the governing row (the smallest recommended step), and the
    settings they were solved with (``settings``: integrator, contact_end, onset_phases, max_steps, error,
    fixed_b, rayleigh_limit).

    ``data`` holds a column per output quantity: the paper's step (``dt_paper``, eq 22 or 23), the accuracy
    step for the integrator (``dt``, solved), the recommended step (``dt_recommended``) and what governs it
    (``limit``); with a wall the same against it (``…_wall``), and the governing row is the smallest
    recommended step of either. A class without a step (even the scan's smallest exceeds the error) has NaN.
    """

    def __init__(self, classes: Classes, settings: dict, data: dict, wall=None):
        self.classes = classes
        self.settings = settings
        self.data = data
        self.wall = wall
        smallest = data["dt_recommended"]
        if wall is not None:
            smallest = np.fmin(smallest, data["dt_recommended_wall"])
        self.found = bool(np.isfinite(data["dt"]).all() and (wall is None or np.isfinite(data["dt_wall"]).all()))
        self.governing = None if np.isnan(smallest).all() else int(np.nanargmin(smallest))
        g = self.governing
        self.governing_dt = None if g is None else float(smallest[g])
        self.governed_by_wall = (
            g is not None and wall is not None and bool(data["dt_recommended_wall"][g] < data["dt_recommended"][g])
        )

    def __getattr__(self, name):
        try:
            return self.__dict__["data"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def error(self) -> float:
        return self.settings["error"]

    @property
    def integrator(self) -> str:
        return self.settings["integrator"]

    @property
    def governing_line(self) -> int | None:
        return None if self.governing is None else int(self.classes.lines[self.governing])

    def output_columns(self) -> list[str]:
        """The columns batch adds to the input ones, in the order of its CSV."""
        extra = list(OUTPUT_COLUMNS)
        if self.wall is not None:
            extra += WALL_COLUMNS
        if "alpha_verified" in self.data:
            extra.append("alpha_verified")
        return extra

    def columns(self) -> list[str]:
        return list(self.classes.header) + self.output_columns()

    def rows_where(self, mask) -> tuple[int, int]:
        """(how many rows ``mask`` holds, the input line of the first; 0 when none)."""
        rows = np.flatnonzero(mask)
        return int(rows.size), (int(self.classes.lines[rows[0]]) if rows.size else 0)

    def warnings(self) -> list[str]:
        """The single commands' warnings about inputs outside what the paper studied, one per quantity."""
        out = []
        v = self.classes.values
        for name, (lo, hi), unit in (("radius", STUDIED_RADIUS, "m"), ("velocity", STUDIED_VELOCITY, "m/s")):
            values = np.broadcast_to(v[name], (len(self.classes),))
            count, line = self.rows_where((values < lo) | (values > hi))
            if count:
                rows = "row" if count == 1 else "rows"
                out.append(
                    f"{name} is outside the range the paper studied ({lo:g}–{hi:g} {unit}) in {count:,} {rows} "
                    f"(first at line {line})"
                )
        out.extend(self._forgotten_units())
        return out

    def _forgotten_units(self) -> list[str]:
        """Plain numbers below a quantity's plausible range (a density of 7.8: a forgotten g/cm3), as the
        single commands warn; a cell written with a unit is taken as meant."""
        out = []
        for name, example in (("density", "g/cm3"), ("youngs", "GPa")):
            if name not in self.classes.header:
                continue
            limit = LIMITS[name]
            values = np.asarray(self.classes.values[name])
            low = np.flatnonzero(values < limit.plausible)
            cells = (self.classes.cells or {}).get(name)
            if cells is not None:  # some cells carry units: those are meant
                low = np.array([i for i in low if _is_plain_number(cells[i])], dtype=np.int64)
            if low.size:
                rows = "row" if low.size == 1 else "rows"
                out.append(
                    f"{name} below {limit.plausible:g} {limit.unit} in {low.size:,} {rows} (first at line "
                    f"{int(self.classes.lines[low[0]])}): plain numbers are {limit.unit}; did you forget the unit "
                    f"(e.g. {example})?"
                )
        return out

    def write_csv(self, handle, chunk: int = 131072) -> None:
        """Write every input column plus :data:`OUTPUT_COLUMNS` (and the wall's, and alpha_verified), full
        precision, as UTF-8 to the binary file ``handle``; a step that does not exist is an empty cell. Input
        numbers written with a unit are written in SI."""
        handle.write((",".join(self.columns()) + "\n").encode())
        n = len(self.classes)
        ranges = [(start, min(start + chunk, n)) for start in range(0, n, chunk)]
        if self.classes.rows_text is None:  # units or quotes: the csv module writes SI numbers
            for start, stop in ranges:
                buf = io.StringIO()
                writer = csv.writer(buf, lineterminator="\n")
                inputs = [self._input_cells(name, start, stop) for name in self.classes.header]
                for row in zip(*inputs, *self._cells(start, stop), strict=True):
                    writer.writerow(row)
                handle.write(buf.getvalue().encode())
            return
        for data in _map_chunks(self, ranges):
            handle.write(data)

    def _input_cells(self, name, start, stop) -> list[str]:
        if name == "model":
            return [cell.strip().lower() for cell in self.classes.cells["model"][start:stop]]
        return list(map(repr, self.classes.values[name][start:stop].tolist()))

    def _cells(self, start, stop) -> list[list[str]]:
        return [_texts(self.data[name][start:stop], name in SHARED_COLUMNS) for name in self.output_columns()]

    def chunk_bytes(self, start, stop) -> bytes:
        """Output lines ``start`` … ``stop − 1``, UTF-8."""
        lines = map(",".join, zip(self.classes.rows_text[start:stop], *self._cells(start, stop), strict=True))
        return ("\n".join(lines) + "\n").encode()

    def csv_text(self) -> str:
        buf = io.BytesIO()
        self.write_csv(buf)
        return buf.getvalue().decode()

    def row(self, i: int) -> dict:
        """Row ``i`` as a record: its inputs (SI), its input line, the settings, and every output quantity,
        keyed as solve's JSON keys where they mean the same (None where there is no step)."""
        values = {name: float(column_of(self.classes, name)[i]) for name in NUMERIC}
        out = {"line": int(self.classes.lines[i]), "model": MODELS[int(self.classes.models[i])], **values}
        s = self.settings
        out.update(
            fixed_b=s["fixed_b"], integrator=s["integrator"], contact_end=s["contact_end"],
            onset_phases=s["onset_phases"], error=s["error"], rayleigh_limit=s["rayleigh_limit"],
        )  # fmt: skip
        out.update({name: _value(self.data[name][i]) for name in RECORD_KEYS})
        out["equation"] = PAPER_EQUATIONS[out["model"]]
        if self.wall is not None:
            out["against_wall"] = self.wall
            out.update({name: _value(self.data[name][i]) for name in WALL_COLUMNS})
        if "alpha_verified" in self.data:
            out["alpha_verified"] = _value(self.data["alpha_verified"][i])
        return out

    def rows(self) -> list[dict]:
        return [self.row(i) for i in range(len(self.classes))]


# the columns batch adds to the input's (CSV), the steps a wall adds, and the further keys of a row's record
# (the CSV leaves the Rayleigh time and the stability limit to the JSON: formatting floats is most of what a
# large batch costs)
OUTPUT_COLUMNS = ("contact_time", "dt", "c_dt", "dt_paper", "alpha_sim", "dt_recommended", "limit")
SHARED_COLUMNS = frozenset(("c_dt", "alpha_sim"))  # a few distinct values (one per solve): each formatted once
WALL_COLUMNS = ("contact_time_wall", "dt_wall", "dt_paper_wall", "dt_recommended_wall", "limit_wall")
RECORD_KEYS = ("contact_time", "dt_paper", "dt", "dt_accuracy", "dt_exceeds", "c_dt", "steps_per_contact",
               "alpha_sim", "alpha_sim_exceeds", "ratio_to_paper", "rayleigh_time", "rayleigh_fraction",
               "stability_limit", "stability_fraction", "dt_recommended", "limit")  # fmt: skip
PAPER_EQUATIONS = {"linear": "eq 22", "hertz": "eq 23"}
WALLS = ("rigid", "same")  # a rigid wall, or a wall of each class's own material


def column_of(classes: Classes, name: str) -> np.ndarray:
    return np.broadcast_to(classes.values[name], (len(classes),))


def _texts(values: np.ndarray, shared: bool = False) -> list[str]:
    """The cells of a column: floats in full precision (repr), NaN (no step) empty, words as they are; a
    ``shared`` column (few distinct values) formats each distinct value once."""
    if values.dtype == object:
        return list(values.tolist())
    numbers = values.tolist()
    if shared:
        text = {v: repr(v) for v in set(numbers)}
        texts = [text[v] for v in numbers]
    else:
        texts = list(map(repr, numbers))
    if "nan" in texts:
        texts = ["" if t == "nan" else t for t in texts]
    return texts


def _value(x):
    """A JSON value: a float (None for NaN), or a word (None for none)."""
    if isinstance(x, str):
        return x or None
    x = float(x)
    return None if x != x else x


PARALLEL_ROWS = 300_000  # below this, one process is quicker than starting workers
_JOB: BatchResult | None = None  # the result being written, inherited by forked workers


def _chunk_of_job(bounds) -> bytes:
    return _JOB.chunk_bytes(*bounds)


def _map_chunks(result: BatchResult, ranges):
    """The output text of each range, in order. Formatting floats is most of the cost of a large
    batch, so large ones are formatted by forked workers (which share the result, copy-on-write)
    on the machine's cores; elsewhere, and for small batches, in this process."""
    import os

    cores = os.cpu_count() or 1
    if len(result.classes) < PARALLEL_ROWS or cores < 2:
        return (result.chunk_bytes(*bounds) for bounds in ranges)
    import multiprocessing
    import threading

    if threading.active_count() != 1 or "fork" not in multiprocessing.get_all_start_methods():
        return (result.chunk_bytes(*bounds) for bounds in ranges)  # fork is only safe single-threaded
    return _forked_chunks(result, ranges, min(cores, 4))


def _forked_chunks(result, ranges, workers):
    global _JOB
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    _JOB = result
    try:
        with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("fork")) as pool:
            yield from pool.map(_chunk_of_job, ranges)
    finally:
        _JOB = None


def compute(
    classes: Classes,
    *,
    error: float = DEFAULT_ERROR,
    integrator: str = SOLVE_INTEGRATOR,
    onset_phases: int = SOLVE_PHASES,
    contact_end: str = "overlap",
    max_steps: int = DEFAULT_MAX_STEPS,
    rayleigh_limit: float | None = DEFAULT_RAYLEIGH_LIMIT,
    verify: bool = False,
    wall: str | None = None,
    fixed_b: bool = False,
    progress=None,
) -> BatchResult:
    """Every class's paper's step (eq 22 or 23), its accuracy step for ``integrator`` solved as :func:`solve`
    solves it (the worst of ``onset_phases`` onsets within ``error``; one solve per model and restitution:
    :mod:`dtcalc.studies.batch_steps`) and its recommended step min(accuracy step, stability limit,
    ``rayleigh_limit``·T_R) (None: no Rayleigh cap).

    ``wall`` ("rigid" or "same") adds each class against a flat wall, rigid or of the class's own material;
    ``fixed_b`` makes each class's pair one ball against a fixed equal ball (m* = m); ``verify`` adds
    ``alpha_verified``, each row's own collision simulated at its step, worst over the onset phases.
    """
    if wall is not None and wall not in WALLS:
        raise InvalidInput("wall", wall, "it must be 'rigid' or 'same'")
    check("error", error)
    check_count("onset_phases", onset_phases)
    if rayleigh_limit is not None:
        check("rayleigh_limit", rayleigh_limit)
    settings = dict(
        integrator=integrator, contact_end=contact_end, onset_phases=int(onset_phases), max_steps=max_steps,
        error=float(error), fixed_b=bool(fixed_b), rayleigh_limit=rayleigh_limit,
    )  # fmt: skip
    with np.errstate(all="ignore"):  # extreme rows are found below, by their non-finite steps
        return _compute(classes, settings, verify, wall, progress)


def _steps(pair: Pair, classes: Classes, error):
    """(contact time, step) of every row for ``pair`` (bodies of arrays): each model's own relations
    (eqs 12 and 22, 17 and 23), computed only for the models the table has."""
    n = len(classes)
    present = np.unique(classes.models)
    if present.size == 1:  # most tables are of one model: compute only that one
        times = paper_fit(MODELS[present[0]]).times(pair, classes.values["velocity"], error)
        return tuple(np.asarray(np.broadcast_to(t, (n,)), dtype=float) for t in times)
    contact_time, dt = np.empty(n), np.empty(n)
    for code in present:
        times = paper_fit(MODELS[code]).times(pair, classes.values["velocity"], error)
        t, step = (np.broadcast_to(x, (n,)) for x in times)
        rows = classes.models == code
        contact_time[rows], dt[rows] = t[rows], step[rows]
    return contact_time, dt


def _check_finite(classes: Classes, times, steps) -> None:
    """Refuse the first row whose contact time or paper's step is not a positive finite number."""
    bad = ~((steps > 0) & np.isfinite(steps) & (times > 0) & np.isfinite(times))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise BadInputFile(
            classes.source, int(classes.lines[i]), str(OutOfNumericRange(f"the time step ({float(steps[i])!r} s)"))
        )


def _compute(classes: Classes, settings: dict, verify: bool, wall, progress) -> BatchResult:
    from . import batch_steps as bs

    error, fixed_b = settings["error"], settings["fixed_b"]
    limit = settings["rayleigh_limit"]
    pair = bs.pair_of(classes, np.arange(len(classes)), fixed_b=fixed_b)
    contact_time, dt_paper = _steps(pair, classes, error)
    _check_finite(classes, contact_time, dt_paper)
    against = None
    if wall is not None:
        against = _steps(bs.pair_of(classes, np.arange(len(classes)), wall=wall), classes, error)
        _check_finite(classes, *against)
    groups = bs.Groups(classes)
    shared = bs.shared_columns(groups, bs.solve_groups(classes, groups, settings, limit, progress))
    data = {"contact_time": contact_time, "dt_paper": dt_paper}
    data.update(
        bs.accuracy_and_recommended(
            classes, shared, contact_time, lambda rows: bs.pair_of(classes, rows, fixed_b=fixed_b), limit
        )
    )
    dt = data["dt"]
    data.update(
        dt_accuracy=dt, c_dt=dt / contact_time, steps_per_contact=contact_time / dt, ratio_to_paper=dt / dt_paper,
        rayleigh_fraction=dt / data["rayleigh_time"], stability_fraction=dt / data["stability_limit"],
        alpha_sim=shared["alpha_sim"], alpha_sim_exceeds=shared["alpha_sim_exceeds"],
    )  # fmt: skip
    if wall is not None:
        walled = bs.accuracy_and_recommended(
            classes, shared, against[0], lambda rows: bs.pair_of(classes, rows, wall=wall), limit
        )
        data.update(
            contact_time_wall=against[0], dt_paper_wall=against[1], dt_wall=walled["dt"],
            dt_recommended_wall=walled["dt_recommended"], limit_wall=walled["limit"],
        )  # fmt: skip
    if verify:
        data["alpha_verified"] = bs.verified_alpha(classes, dt, settings)
    return BatchResult(classes, settings, data, wall)
