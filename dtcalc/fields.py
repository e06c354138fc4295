"""The fields' older home, kept for imports: see :mod:`dtcalc.output.fields`."""

from __future__ import annotations

from .output.fields import (
    ALIASES,
    FIELDS,
    Field,
    display,
    field,
    label,
    pair_fields,
    quantities,
    si_unit,
    step_fields,
    symbol,
    table_unit,
    with_aliases,
)

__all__ = [
    "ALIASES",
    "FIELDS",
    "Field",
    "display",
    "field",
    "label",
    "pair_fields",
    "quantities",
    "si_unit",
    "step_fields",
    "symbol",
    "table_unit",
    "with_aliases",
]
