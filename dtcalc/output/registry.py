"""Which view renders which record: a registry keyed by the record's class.

A view module registers each record class it draws with :func:`view` (or :func:`register` for a
record without a table), naming the record's other renderings: its ``value`` (the number
``--format value`` prints: the recommended step where the record has one), its ``accuracy`` (the
accuracy step, for ``--step accuracy``), its ``lammps`` comment, its CSV rows and columns, the aliases of renamed
JSON keys. :func:`render` finds the entry by the record's class (its base classes too).

The view modules are imported only when a record of theirs is first rendered: the one
:data:`VIEW_OF` names for the module that defines the record's class, else each of
:data:`VIEW_MODULES` in turn until the class is found. `dtcalc hertz` must not import the studies and
numpy to print one number, nor `dtcalc verify` the views of solve and hertz.
"""

from __future__ import annotations

import importlib

from .._record import Record
from .data import csv_text, json_text
from .fields import with_aliases
from .text import lammps_text, liggghts_text, value_text

FORMATS = ("table", "json", "csv", "value", "lammps", "liggghts")
STEPS = ("recommended", "accuracy")  # which step --format value and lammps print

# the modules of dtcalc.output that register views, cheapest first
VIEW_MODULES = ("steps", "simulate", "solve", "studies", "check")
# a module of the core -> the view module that draws its records (the search starts there)
VIEW_OF = {
    "dtcalc.relations": "steps",
    "dtcalc.studies.verify": "simulate",
    "dtcalc.studies.solve": "solve",
    "dtcalc.studies.fit": "studies",
    "dtcalc.studies.compare": "studies",
    "dtcalc.studies.scale": "studies",
    "dtcalc.studies.figures": "studies",
    "dtcalc.studies.tangential": "studies",
    "dtcalc.check.report": "check",
}


class Renderer(Record):
    """How one record class is rendered: ``table`` (record → a View, a Grid or a list of them), ``value``
    (record → a number or None: the recommended step where there is one), ``accuracy`` (record → the
    accuracy step, or None where the record has no other), ``lammps`` (record → the comment of its
    timestep line), ``liggghts`` ((record, speed) → its Rayleigh time, LIGGGHTS' Hertz time and the
    particle speed v_max they were taken at, for the ``fix check/timestep/gran`` line), ``csv``
    (record → rows; default: its dict as one row), ``csv_columns`` (record → the columns) and
    ``aliases`` ({old JSON key: new key})."""

    _fields = ("table", "value", "accuracy", "lammps", "liggghts", "csv", "csv_columns", "aliases")
    __slots__ = _fields
    _defaults = {  # noqa: RUF012
        "table": None, "value": None, "accuracy": None, "lammps": None, "liggghts": None, "csv": None,
        "csv_columns": None, "aliases": None,
    }  # fmt: skip


_RENDERERS: dict[type, Renderer] = {}
_unloaded = list(VIEW_MODULES)


def register(record_class: type, **renderings) -> None:
    """Register the renderings of ``record_class`` (the fields of :class:`Renderer`)."""
    if record_class in _RENDERERS:
        raise ValueError(f"{record_class.__qualname__} has a view already")
    _RENDERERS[record_class] = Renderer(**renderings)


def view(record_class: type, **renderings):
    """Decorator: the function draws ``record_class`` as a table; ``renderings`` as :func:`register`'s."""

    def decorate(table):
        register(record_class, table=table, **renderings)
        return table

    return decorate


def renderer_of(record_class: type) -> Renderer:
    """The entry of ``record_class`` or of its nearest registered base class."""
    hinted = [VIEW_OF[cls.__module__] for cls in record_class.__mro__ if cls.__module__ in VIEW_OF]
    while True:
        for cls in record_class.__mro__:
            if cls in _RENDERERS:
                return _RENDERERS[cls]
        if not _unloaded:
            raise TypeError(f"no view is registered for {record_class.__qualname__}")
        module = next((m for m in hinted if m in _unloaded), _unloaded[0])
        _unloaded.remove(module)
        importlib.import_module(f"{__package__}.{module}")


def step_of(record, step: str = "recommended"):
    """The step ``--format value`` and ``lammps`` print for ``record``: ``step`` one of :data:`STEPS`
    (a record with one step only prints it whatever ``step`` says)."""
    entry = renderer_of(type(record))
    if step not in STEPS:
        raise ValueError(f"step must be one of {', '.join(STEPS)}, not {step!r}")
    if step == "accuracy" and entry.accuracy is not None:
        return entry.accuracy(record)
    return entry.value(record)


def _lammps_comment(record, entry, step: str) -> str:
    comment = entry.lammps(record)
    if entry.accuracy is None:  # one step only: its comment says what it is
        return comment
    if step == "accuracy":
        return f"{comment}; the accuracy step (--step accuracy)"
    return f"{comment}; the recommended step ({record.limit} governs)"


def render(record, fmt: str, step: str = "recommended", speed=None) -> str:
    """``record`` (a result of the core) as text in ``fmt``, one of :data:`FORMATS`; ``value``, ``lammps`` and
    ``liggghts`` print the step :func:`step_of` names; ``speed`` (m/s) is the impact speed of LIGGGHTS' Hertz
    time where the record keeps none (the linear step)."""
    entry = renderer_of(type(record))
    if fmt not in formats_of(type(record)):
        raise ValueError(f"{type(record).__qualname__} cannot be rendered as {fmt}")
    if fmt == "value":
        return value_text(step_of(record, step))
    if fmt in ("lammps", "liggghts"):
        lj = getattr(record, "units", None) == "lj"  # a deck judged in lj units: its step in τ
        dt, comment, unit = step_of(record, step), _lammps_comment(record, entry, step), "τ (lj units)" if lj else "s"
        if fmt == "liggghts":
            return liggghts_text(dt, comment, unit, *entry.liggghts(record, speed))
        return lammps_text(dt, comment, unit)
    if fmt == "json":
        return json_text(with_aliases(entry.aliases, record.as_dict()))
    if fmt == "csv":
        rows = entry.csv(record) if entry.csv else [with_aliases(entry.aliases, record.as_dict())]
        return csv_text(rows, entry.csv_columns(record) if entry.csv_columns else None)
    from .tables import table_text

    return table_text(entry.table(record))


def formats_of(record_class: type) -> tuple[str, ...]:
    """The formats a record of ``record_class`` can be rendered in."""
    entry = renderer_of(record_class)
    has = {
        "table": entry.table is not None,
        "json": hasattr(record_class, "as_dict"),
        "csv": entry.csv is not None or hasattr(record_class, "as_dict"),
        "value": entry.value is not None,
        "lammps": entry.lammps is not None,
        "liggghts": entry.liggghts is not None,
    }
    return tuple(fmt for fmt in FORMATS if has[fmt])
