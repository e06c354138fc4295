"""Quantities written with a unit suffix: ``3cm``, ``210GPa``, ``7.8g/cm3``, ``500us``.

Plain numbers are SI. :func:`parse_quantity` returns the value in SI units as a
:class:`Given`: a float that remembers the text it was read from, so that a message
about it can echo what the user wrote (``1e6``, not ``1000000.0``).

>>> parse_quantity("3cm", "length")
0.03
>>> parse_quantity("210GPa", "pressure").text
'210GPa'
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
    "pressure": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "N/m2": 1.0, "N/mm2": 1e6},
    "density": {"kg/m3": 1.0, "g/cm3": 1e3, "kg/dm3": 1e3, "t/m3": 1e3, "g/l": 1.0, "kg/l": 1e3},
    "velocity": {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3, "km/h": 1 / 3.6},
    "time": {"s": 1.0, "ms": 1e-3, "us": 1e-6, "µs": 1e-6, "ns": 1e-9, "ps": 1e-12},
    "stiffness": {"N/m": 1.0, "kN/m": 1e3, "MN/m": 1e6, "GN/m": 1e9, "N/mm": 1e3},
    "percent": {"%": 1.0},
    "angle": {"deg": 1.0, "°": 1.0},
    "number": {},
    "count": {},
}

SI_UNIT = {
    "length": "m",
    "pressure": "Pa",
    "density": "kg/m3",
    "velocity": "m/s",
    "time": "s",
    "stiffness": "N/m",
    "percent": "%",
    "angle": "°",
    "number": "",
    "count": "",
}

_NUMBER = r"^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|[+-]?(?:nan|inf|infinity))\s*(.*?)\s*$"


class Given(float):
    """A float read from text: ``text`` is what was written, ``had_unit`` whether it carried a unit."""

    __slots__ = ("had_unit", "text")

    def __new__(cls, value: float, text: str, had_unit: bool = False):
        self = super().__new__(cls, value)
        self.text = text
        self.had_unit = had_unit
        return self

    def __reduce__(self):  # pickles (and copies) as the plain float
        return (float, (float(self),))


# The units a value is shown in (help's defaults), the largest that leaves a number of 1 or more; others SI.
SHOWN_UNITS = {
    "length": ("um", "mm", "cm", "m"),
    "pressure": ("Pa", "kPa", "MPa", "GPa"),
    "time": ("ps", "ns", "us", "ms", "s"),
    "stiffness": ("N/m", "kN/m", "MN/m", "GN/m"),
}


def quantity_text(value: float, kind: str) -> str:
    """``value`` (SI) as it may be typed: ``210GPa``, ``8000kg/m3``, ``5%``, ``1m/s``; a plain number for a
    kind without units. :func:`parse_quantity` reads it back to the same float.

    >>> quantity_text(210e9, "pressure"), quantity_text(8000.0, "density"), quantity_text(0.3, "number")
    ('210GPa', '8000kg/m3', '0.3')
    """
    units = UNITS[kind]
    if not units:
        return f"{value:g}"
    shown = SI_UNIT[kind]
    for unit in SHOWN_UNITS.get(kind, ()):
        if abs(value) >= units[unit]:
            shown = unit
    number = value / units[shown]
    text = f"{number:.12g}"
    return f"{text}{shown}" if float(text) * units[shown] == value else f"{value!r}{SI_UNIT[kind]}"


def as_text(value, unit: str = "") -> str:
    """How a value is named in a message: the user's own text, else the number with its unit."""
    text = getattr(value, "text", None)
    if text is not None:
        return text.strip()
    if isinstance(value, float):
        return f"{value:g}{' ' + unit if unit else ''}"
    return str(value)


def parse_quantity(text: str | float | int, kind: str, name: str | None = None) -> float:
    """Read ``text`` (a number with an optional unit suffix) as a quantity of ``kind``.

    ``kind`` is one of the keys of :data:`UNITS`; the result is in SI units, a :class:`Given`
    when read from text. Raises :class:`InvalidInput` (naming ``name``) for a non-number, NaN,
    an infinity or an unknown unit.
    """
    name = name or kind
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        value = float(text)
        if not math.isfinite(value):
            raise InvalidInput(name, text, _expect(kind))
        return value
    raw = str(text)
    try:  # the common case: a plain number, no regex needed
        value, suffix = float(raw), ""
    except ValueError:
        match = re.match(_NUMBER, raw, re.IGNORECASE)
        if not match:
            raise InvalidInput(name, repr(raw), _expect(kind)) from None
        number = match.group(1)
        value = float(number)
        suffix = match.group(2)
    if not math.isfinite(value):
        raise InvalidInput(name, raw.strip(), _expect(kind))
    if suffix:
        units = UNITS[kind]
        factor = units.get(suffix)
        if factor is None:
            factor = units.get(suffix.replace("³", "3").replace("²", "2").replace("μ", "µ"))
        if factor is None:
            hint = _did_you_mean(suffix, kind)
            raise InvalidInput(name, repr(raw), f"unknown unit {suffix!r}{hint}; {_expect(kind)}")
        value = _scaled(number, value, factor)
    return Given(value, raw, bool(suffix))


def _scaled(number: str, value: float, factor: float) -> float:
    """``number`` (as written) times ``factor``: for a power of ten the decimal point moves, so 4.002mm is
    the float nearest 0.004002 (not 4.002 × 0.001 = 0.0040019999999999995); others multiply."""
    exponent = round(math.log10(factor))
    if 10.0**exponent != factor:  # km/h
        return value * factor
    from decimal import Decimal

    return float(Decimal(number).scaleb(exponent))


def _did_you_mean(suffix: str, kind: str) -> str:
    """`` (did you mean cm?)`` for a suffix near a unit of ``kind`` (its case changed, or a letter off)."""
    units = [unit for unit in UNITS[kind] if unit != "°"]
    same = [unit for unit in units if unit.lower() == suffix.lower()]
    if not same:
        import difflib  # on an error only: its import costs every start-up

        same = difflib.get_close_matches(suffix, units, n=1, cutoff=0.5)
    return f" (did you mean {same[0]}?)" if same else ""


def _expect(kind: str) -> str:
    units = ", ".join(UNITS[kind])
    if not units:
        return "expected a finite number"
    return f"expected a finite number, optionally with a unit ({units}; plain numbers are {SI_UNIT[kind]})"
