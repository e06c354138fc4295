"""The renderer's older home, kept for imports: see :mod:`dtcalc.output`."""

from __future__ import annotations

from .output import FORMATS, csv_text, formats_of, json_text, lammps_text, render, value_text
from .output.tables import DEFAULT_WIDTH, Grid, View, fit_widths, table_text, terminal_width

__all__ = [
    "DEFAULT_WIDTH",
    "FORMATS",
    "Grid",
    "View",
    "csv_text",
    "fit_widths",
    "formats_of",
    "json_text",
    "lammps_text",
    "render",
    "table_text",
    "terminal_width",
    "value_text",
]
