"""The data formats: JSON (a record's dict, nested as it is) and CSV (one row per item, nested values
flattened into columns). Numbers keep every digit; infinities become null/empty."""

from __future__ import annotations

import io
import math


def _json_value(obj):
    if isinstance(obj, dict):
        return {k: _json_value(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_value(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):  # a numpy scalar
        return _json_value(obj.item())
    if isinstance(obj, float):
        return float(obj) if math.isfinite(obj) else None
    return obj


def json_text(data) -> str:
    import json

    return json.dumps(_json_value(data), indent=2, ensure_ascii=False) + "\n"


def csv_text(rows: list[dict], columns: list[str] | None = None) -> str:
    """CSV with a header line; numbers with full precision (repr), booleans true/false."""
    import csv

    rows = [_flat(row) for row in rows]
    if columns is None:
        columns = []
        for row in rows:
            columns.extend(key for key in row if key not in columns)
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([_csv_cell(row.get(c)) for c in columns])
    return buf.getvalue()


def _flat(row: dict) -> dict:
    """A row with one value per cell: a nested dict's values as key_sub, a list's as key_1, key_2, …"""
    if not any(isinstance(v, (dict, list, tuple)) for v in row.values()):
        return row
    out = {}
    for key, value in row.items():
        if isinstance(value, dict):
            out.update(_flat({f"{key}_{sub}": v for sub, v in value.items()}))
        elif isinstance(value, (list, tuple)):
            out.update(_flat({f"{key}_{i}": v for i, v in enumerate(value, 1)}))
        else:
            out[key] = value
    return out


def _csv_cell(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(float(value))
    return value
