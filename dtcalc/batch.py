"""Batch mode: a CSV of particle classes → the step of each class, and the governing one.

Columns ``radius,velocity`` are required; ``density,youngs,poisson,restitution,model``
optional (Table 1 defaults; ``model`` is ``hertz`` or ``linear``). Values may carry unit
suffixes. Parsing, validation and the relations run column-wise on numpy arrays: with a
million rows, reading and writing the text are the cost, not the physics.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from .bodies import DEFAULT_DENSITY, DEFAULT_POISSON, DEFAULT_RESTITUTION, DEFAULT_YOUNGS, Body, Pair
from .errors import DtcalcError, ExitStatus, InvalidInput, OutOfNumericRange
from .relations import (
    HERTZ_TIME_FACTOR,
    hertz_c_dt,
    hertz_dt,
    linear_c_dt,
    linear_dt,
    pair_hertz_base,
    pair_rayleigh_time,
)
from .units import parse_quantity

REQUIRED = ("radius", "velocity")
OPTIONAL = ("density", "youngs", "poisson", "restitution", "model")
KINDS = {
    "radius": "length",
    "velocity": "velocity",
    "density": "density",
    "youngs": "pressure",
    "poisson": "number",
    "restitution": "number",
}
DEFAULTS = {
    "density": DEFAULT_DENSITY,
    "youngs": DEFAULT_YOUNGS,
    "poisson": DEFAULT_POISSON,
    "restitution": DEFAULT_RESTITUTION,
}
# allowed ranges: (lower, lower inclusive, upper, upper inclusive, text)
RANGES = {
    "radius": (0.0, False, np.inf, False, "it must be > 0 m"),
    "velocity": (0.0, False, np.inf, False, "it must be > 0 m/s"),
    "density": (0.0, False, np.inf, False, "it must be > 0 kg/m3"),
    "youngs": (0.0, False, np.inf, False, "it must be > 0 Pa"),
    "poisson": (-1.0, False, 0.5, False, "it must be in (-1, 0.5)"),
    "restitution": (0.0, False, 1.0, True, "it must be in (0, 1]"),
}
MODELS = ("hertz", "linear")
OUTPUT_COLUMNS = ("contact_time", "dt", "c_dt")


class BadInputFile(DtcalcError):
    """A malformed CSV of particle classes; ``line`` counts from 1 = the header."""

    exit_status = ExitStatus.BAD_INPUT

    def __init__(self, line: int, message: str, source: str = "input"):
        self.line = line
        self.message = message
        self.source = source
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"{self.source}, line {self.line}: {self.message}"


class Classes:
    """The parsed table: SI arrays per column, the model of each row, and the text to echo."""

    def __init__(self, header, rows_text, values, is_hertz, quoted_rows=None, source="input"):
        self.source = source
        self.header = header
        self.rows_text = rows_text  # the input lines, echoed in the output (None when quoted)
        self.values = values  # column -> float array (SI), or a float where the column was absent
        self.is_hertz = is_hertz  # bool array
        self.quoted_rows = quoted_rows  # list of lists of cells when the input needed the csv module

    def __len__(self) -> int:
        return int(self.is_hertz.size)


def read_classes(text: str, *, model: str | None = None, source: str = "input") -> Classes:
    """Parse and validate the CSV text. ``model`` overrides the column for every row."""
    lines = text.splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise BadInputFile(1, "the file is empty; expected a header line with radius,velocity", source)
    quoted = '"' in text
    if quoted:
        table = list(csv.reader(io.StringIO("\n".join(lines))))
        header = [h.strip() for h in table[0]]
    else:
        header = [h.strip() for h in lines[0].split(",")]
    _check_header(header, source)
    ncol = len(header)
    body = lines[1:]
    if quoted:
        rows = table[1:]
        for i, row in enumerate(rows):
            if len(row) != ncol:
                raise BadInputFile(i + 2, f"expected {ncol} fields ({','.join(header)}), found {len(row)}", source)
        columns = {name: [row[j] for row in rows] for j, name in enumerate(header)}
    else:
        rows = None
    n = len(body)
    if n == 0:
        raise BadInputFile(2, "no particle classes after the header", source)

    numeric = [name for name in header if name in KINDS]
    values = None
    if not quoted:
        values = _fast_numeric(body, header, numeric)
        if values is None or len(numeric) < ncol:
            # numpy's loadtxt checks every line's field count only when it reads all columns
            _check_field_counts(body, header, source)
    if values is None:  # unit suffixes, quoted fields or a bad cell: column by column, naming the line
        if not quoted:
            flat = ",".join(body).split(",")
            columns = {name: flat[j::ncol] for j, name in enumerate(header)}
        values = {name: _numeric_column(name, columns[name], source) for name in numeric}
    else:
        for name in numeric:
            _check_column(name, values[name], lambda i, name=name: _cell(body, header, name, i), source)
        columns = {"model": [line.split(",")[header.index("model")] for line in body]} if "model" in header else {}
    for name in KINDS:
        if name not in values:
            values[name] = DEFAULTS[name]  # a scalar: broadcasts, and costs nothing for a million rows
    if model is not None:
        if model not in MODELS:
            raise InvalidInput("model", model, "it must be 'hertz' or 'linear'")
        is_hertz = np.full(n, model == "hertz")
    elif "model" in columns:
        names = [m.strip().lower() for m in columns["model"]]
        wrong = [i for i, m in enumerate(names) if m not in MODELS]
        if wrong:
            i = wrong[0]
            raise BadInputFile(
                i + 2, f"model: {columns['model'][i].strip()!r} is not allowed; it must be 'hertz' or 'linear'", source
            )
        is_hertz = np.array([m == "hertz" for m in names], dtype=bool)
    else:
        is_hertz = np.ones(n, dtype=bool)
    return Classes(header, None if quoted else body, values, is_hertz, rows, source)


def _check_header(header, source):
    known = REQUIRED + OPTIONAL
    for name in header:
        if name not in known:
            raise BadInputFile(1, f"unknown column {name!r}; the columns are {', '.join(known)}", source)
    seen = set()
    for name in header:
        if name in seen:
            raise BadInputFile(1, f"column {name!r} appears twice", source)
        seen.add(name)
    for name in REQUIRED:
        if name not in header:
            raise BadInputFile(1, f"the required column {name!r} is missing (required: radius,velocity)", source)


def _check_field_counts(body: list[str], header: list[str], source: str) -> None:
    commas = len(header) - 1
    counts = [line.count(",") for line in body]
    if counts.count(commas) != len(counts):
        i = next(i for i, c in enumerate(counts) if c != commas)
        raise BadInputFile(i + 2, f"expected {len(header)} fields ({','.join(header)}), found {counts[i] + 1}", source)


def _fast_numeric(body: list[str], header: list[str], numeric: list[str]) -> dict | None:
    """All numeric columns at C speed (numpy's loadtxt), or None if any cell is not a plain number."""
    usecols = None if len(numeric) == len(header) else [header.index(n) for n in numeric]
    try:
        table = np.loadtxt(body, delimiter=",", usecols=usecols, ndmin=2, dtype=float, comments=None)
    except ValueError:
        return None
    if table.shape[0] != len(body):  # loadtxt skips blank lines; the slow path names them
        return None
    return {name: table[:, j].copy() for j, name in enumerate(numeric)}


def _cell(body, header, name, i) -> str:
    return body[i].split(",")[header.index(name)]


def _numeric_column(name: str, cells: list[str], source: str) -> np.ndarray:
    values = np.empty(len(cells))
    for i, cell in enumerate(cells):
        try:
            values[i] = parse_quantity(cell, KINDS[name], name)
        except InvalidInput as exc:
            raise BadInputFile(i + 2, f"{name}: {exc.value} is not a number; {exc.allowed}", source) from None
    _check_column(name, values, cells.__getitem__, source)
    return values


def _check_column(name: str, values: np.ndarray, cell_of, source: str) -> None:
    """Raise for the first value outside the allowed range, naming its line."""
    lo, lo_in, hi, hi_in, text = RANGES[name]
    with np.errstate(invalid="ignore"):
        ok = (
            np.isfinite(values)
            & ((values >= lo) if lo_in else (values > lo))
            & ((values <= hi) if hi_in else (values < hi))
        )
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        raise BadInputFile(i + 2, f"{name}: {cell_of(i).strip()} is not allowed; {text}", source)


class BatchResult:
    """Steps for every class (arrays, SI) and the governing (smallest-step) row."""

    def __init__(self, classes: Classes, error, contact_time, dt, c_dt, alpha_sim=None, integrator=None):
        self.classes = classes
        self.error = error
        self.contact_time = contact_time
        self.dt = dt
        self.c_dt = c_dt
        self.alpha_sim = alpha_sim
        self.integrator = integrator
        self.governing = int(np.argmin(dt))

    @property
    def governing_line(self) -> int:
        return self.governing + 2

    def columns(self) -> list[str]:
        extra = list(OUTPUT_COLUMNS) + (["alpha_sim"] if self.alpha_sim is not None else [])
        return list(self.classes.header) + extra

    def write_csv(self, handle, chunk: int = 131072) -> None:
        """Write every input column (as written) plus contact_time, dt, c_dt (and alpha_sim), full
        precision, as UTF-8 to the binary file ``handle``."""
        handle.write((",".join(self.columns()) + "\n").encode())
        n = len(self.classes)
        ranges = [(start, min(start + chunk, n)) for start in range(0, n, chunk)]
        if self.classes.rows_text is None:  # quoted input: the csv module writes it back
            for start, stop in ranges:
                buf = io.StringIO()
                writer = csv.writer(buf, lineterminator="\n")
                for row, *extra in zip(self.classes.quoted_rows[start:stop], *self._cells(start, stop), strict=True):
                    writer.writerow([*row, *extra])
                handle.write(buf.getvalue().encode())
            return
        for data in _map_chunks(self, ranges):
            handle.write(data)

    def _cells(self, start, stop) -> list[list[str]]:
        cells = [
            list(map(repr, self.contact_time[start:stop].tolist())),
            list(map(repr, self.dt[start:stop].tolist())),
            self._c_dt_text(start, stop),
        ]
        if self.alpha_sim is not None:
            cells.append(list(map(repr, self.alpha_sim[start:stop].tolist())))
        return cells

    def chunk_bytes(self, start, stop) -> bytes:
        """Output lines ``start`` … ``stop − 1``, UTF-8."""
        lines = map(",".join, zip(self.classes.rows_text[start:stop], *self._cells(start, stop), strict=True))
        return ("\n".join(lines) + "\n").encode()

    def _c_dt_text(self, start, stop) -> list[str]:
        # C_ΔT is one constant per model (eqs 22, 23): format each distinct value once
        values = self.c_dt[start:stop].tolist()
        text = {v: repr(v) for v in set(values)}
        return [text[v] for v in values]

    def csv_text(self) -> str:
        buf = io.BytesIO()
        self.write_csv(buf)
        return buf.getvalue().decode()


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
    classes: Classes, *, error: float = 5.0, verify: bool = False, integrator: str = "euler", progress=None
) -> BatchResult:
    """Eq 22 (linear rows) or eq 23 (Hertz rows) for every class, as one array computation; with
    ``verify`` also the simulated α of each row at its step (one batch of collisions per model)."""
    with np.errstate(all="ignore"):  # extreme rows are found below, by their non-finite steps
        return _compute(classes, error, verify, integrator, progress)


def _compute(classes: Classes, error, verify, integrator, progress) -> BatchResult:
    v = classes.values
    pair = Pair(Body(v["radius"], v["density"], v["youngs"], v["poisson"]))
    hertz = classes.is_hertz
    n = len(classes)
    any_hertz, all_hertz = bool(hertz.any()), bool(hertz.all())
    if any_hertz:
        base = pair_hertz_base(pair, v["velocity"])
    if not all_hertz:
        rayleigh = np.broadcast_to(pair_rayleigh_time(pair), (n,))
    if all_hertz:  # most tables are of one model: compute only that one
        contact_time, dt = HERTZ_TIME_FACTOR * base, hertz_dt(base, error)  # eq 17, eq 23
    elif not any_hertz:
        contact_time, dt = rayleigh.copy(), linear_dt(rayleigh, error)  # eq 12, eq 22
    else:
        contact_time = np.where(hertz, HERTZ_TIME_FACTOR * base, rayleigh)  # eq 17 / eq 12
        dt = np.where(hertz, hertz_dt(base, error), linear_dt(rayleigh, error))  # eq 23 / eq 22
    c_dt = np.where(hertz, hertz_c_dt(error), linear_c_dt(error))  # eq 21
    alpha = None
    if verify:
        from . import engine
        from .contact import hertz_coefficients, linear_damping, linear_stiffness_for_contact_time

        alpha = np.empty(n)
        m, r, e = (
            np.broadcast_to(x, (n,)) for x in (pair.effective_mass, pair.effective_radius, pair.effective_modulus)
        )
        zeta = np.broadcast_to(v["restitution"], (n,))
        if not any_hertz or not all_hertz:
            rayleigh = np.broadcast_to(pair_rayleigh_time(pair), (n,))
        for is_hertz in (True, False):
            rows = np.flatnonzero(hertz == is_hertz)
            if not rows.size:
                continue
            if is_hertz:
                k, c = hertz_coefficients(e[rows], r[rows], m[rows], zeta[rows])
                law = engine.ContactLaw("hertz", k, c, m[rows], zeta[rows])
            else:
                k = linear_stiffness_for_contact_time(m[rows], rayleigh[rows], zeta[rows])
                law = engine.ContactLaw("linear", k, linear_damping(k, m[rows], zeta[rows]), m[rows], zeta[rows])
            velocity = np.broadcast_to(v["velocity"], (n,))
            result = engine.collide(law, velocity[rows], dt[rows], integrator=integrator, progress=progress)
            alpha[rows] = result.alpha
    with np.errstate(invalid="ignore"):
        bad = ~((dt > 0) & np.isfinite(dt) & (contact_time > 0) & np.isfinite(contact_time))
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise BadInputFile(i + 2, str(OutOfNumericRange(f"the time step ({float(dt[i])!r} s)")), classes.source)
    return BatchResult(classes, error, contact_time, dt, c_dt, alpha, integrator if verify else None)
