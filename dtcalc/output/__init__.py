"""Output: every record of the core as text, in every format.

- :mod:`~dtcalc.output.fields`: every JSON key's label, symbol and units; records as plain dicts
- :mod:`~dtcalc.output.registry`: the views registered by record class; :func:`render`
- :mod:`~dtcalc.output.tables` (rich tables), :mod:`~dtcalc.output.text` (value, lammps),
  :mod:`~dtcalc.output.data` (json, csv): the formats
- :mod:`~dtcalc.output.steps`, :mod:`~dtcalc.output.simulate`, :mod:`~dtcalc.output.studies`,
  :mod:`~dtcalc.output.check`: the views of the records of each command family (as dtcalc.cli)

Importing this package imports the standard library only; a view module is loaded when a record of
its own is first rendered.
"""

from __future__ import annotations

from .data import csv_text, json_text
from .registry import FORMATS, formats_of, register, render, renderer_of, view
from .text import lammps_text, value_text

__all__ = [
    "FORMATS",
    "csv_text",
    "formats_of",
    "json_text",
    "lammps_text",
    "register",
    "render",
    "renderer_of",
    "value_text",
    "view",
]
