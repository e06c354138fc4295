"""Quantities written with a unit suffix: ``3cm``, ``210GPa``, ``7.8g/cm3``, ``500us``.

Plain numbers are SI. :func:`parse_quantity` returns the value in SI units;
:func:`check_range` is the one place where an allowed range is enforced, so the
core and the CLI give the same message.

>>> parse_quantity("3cm", "length")
0.03
>>> parse_quantity("210GPa", "pressure")
210000000000.0
>>> parse_quantity("5%", "percent")
5.0
"""

from __future__ import annotations

import math
import re

from .errors import InvalidInput

# Factors to SI for each kind of quantity. Keys are case-sensitive (mm ≠ Mm);
# "u" and "µ" both mean micro.
UNITS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "µm": 1e-6, "km": 1e3},
    "pressure": {
        "Pa": 1.0,
        "kPa": 1e3,
        "MPa": 1e6,
        "GPa": 1e9,
        "N/m2": 1.0,
        "N/mm2": 1e6,
    },
    "density": {
        "kg/m3": 1.0,
        "g/cm3": 1e3,
        "kg/dm3": 1e3,
        "t/m3": 1e3,
        "g/l": 1.0,
        "kg/l": 1e3,
    },
    "velocity": {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3, "km/h": 1 / 3.6},
    "time": {
        "s": 1.0,
        "ms": 1e-3,
        "us": 1e-6,
        "µs": 1e-6,
        "ns": 1e-9,
        "ps": 1e-12,
    },
    "stiffness": {"N/m": 1.0, "kN/m": 1e3, "MN/m": 1e6, "GN/m": 1e9, "N/mm": 1e3},
    "percent": {"%": 1.0},
    "number": {},
}

SI_UNIT = {
    "length": "m",
    "pressure": "Pa",
    "density": "kg/m3",
    "velocity": "m/s",
    "time": "s",
    "stiffness": "N/m",
    "percent": "%",
    "number": "",
}

_NUMBER = r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|[+-]?(?:nan|inf|infinity))\s*(.*?)\s*$"


def parse_quantity(text: str | float | int, kind: str, name: str | None = None) -> float:
    """Read ``text`` (a number with an optional unit suffix) as a quantity of ``kind``.

    ``kind`` is one of the keys of :data:`UNITS`; the result is in SI units.
    Raises :class:`InvalidInput` (naming ``name``) for a non-number, NaN, an
    infinity or an unknown unit.
    """
    name = name or kind
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        value = float(text)
        suffix = ""
    else:
        try:  # the common case: a plain number, no regex needed
            value, suffix = float(text), ""
        except ValueError:
            match = re.match(_NUMBER, str(text), re.IGNORECASE)
            if not match:
                raise InvalidInput(name, repr(str(text)), _expect(kind)) from None
            value = float(match.group(1))
            suffix = match.group(2)
    if not math.isfinite(value):
        raise InvalidInput(name, text, _expect(kind))
    if suffix:
        units = UNITS[kind]
        factor = units.get(suffix)
        if factor is None:
            factor = units.get(suffix.replace("³", "3").replace("²", "2").replace("μ", "µ"))
        if factor is None:
            raise InvalidInput(name, repr(str(text)), f"unknown unit {suffix!r}; {_expect(kind)}")
        value *= factor
    return value


def _expect(kind: str) -> str:
    units = ", ".join(UNITS[kind])
    if not units:
        return "expected a finite number"
    return f"expected a finite number, optionally with a unit ({units}; plain numbers are {SI_UNIT[kind]})"


def check_range(
    name: str,
    value: float,
    *,
    above: float | None = None,
    at_least: float | None = None,
    below: float | None = None,
    at_most: float | None = None,
    unit: str = "",
) -> float:
    """Return ``value`` if it lies in the range, else raise :class:`InvalidInput`.

    The message states the whole allowed range with its unit, e.g.
    ``radius: -1 m is not allowed; it must be > 0 m``.
    """
    ok = math.isfinite(value)
    if above is not None:
        ok = ok and value > above
    if at_least is not None:
        ok = ok and value >= at_least
    if below is not None:
        ok = ok and value < below
    if at_most is not None:
        ok = ok and value <= at_most
    if ok:
        return value
    u = f" {unit}" if unit else ""
    parts = []
    if above is not None:
        parts.append(f"> {above:g}{u}")
    if at_least is not None:
        parts.append(f">= {at_least:g}{u}")
    if below is not None:
        parts.append(f"< {below:g}{u}")
    if at_most is not None:
        parts.append(f"<= {at_most:g}{u}")
    rng = " and ".join(parts) if parts else "finite"
    if len(parts) == 2:
        lo = "(" if above is not None else "["
        hi = ")" if below is not None else "]"
        lo_v = above if above is not None else at_least
        hi_v = below if below is not None else at_most
        rng = f"in {lo}{lo_v:g}, {hi_v:g}{hi}{u}"
    return _raise(name, value, u, f"it must be {rng}")


def _raise(name: str, value: float, unit: str, allowed: str):
    raise InvalidInput(name, f"{value:g}{unit}", allowed)
