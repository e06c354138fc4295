"""Quantities with unit suffixes (dtcalc/units.py)."""

import pytest

from dtcalc.errors import InvalidInput
from dtcalc.units import Given, as_text, parse_quantity


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("0.03", "length", 0.03),
        ("3cm", "length", 0.03),
        ("30mm", "length", 0.03),
        ("30 mm", "length", 0.03),
        ("210GPa", "pressure", 210e9),
        ("2.1MPa", "pressure", 2.1e6),
        ("7.8g/cm3", "density", 7800.0),
        ("7.8g/cm³", "density", 7800.0),
        ("500us", "time", 500e-6),
        ("500µs", "time", 500e-6),
        ("50cm/s", "velocity", 0.5),
        ("5%", "percent", 5.0),
        ("5", "percent", 5.0),
        ("1e-3", "length", 1e-3),
        ("2kN/m", "stiffness", 2000.0),
    ],
)
def test_parse_quantity(text, kind, expected):
    assert parse_quantity(text, kind) == pytest.approx(expected, rel=1e-15)


@pytest.mark.parametrize("text", ["abc", "nan", "inf", "-inf", "3furlong", "", "1..2", "3 c m"])
def test_parse_quantity_rejects(text):
    with pytest.raises(InvalidInput) as info:
        parse_quantity(text, "length", "radius")
    assert info.value.quantity == "radius"
    assert "expected a finite number" in str(info.value)


def test_unit_of_another_kind_is_rejected():
    with pytest.raises(InvalidInput, match="unknown unit 'GPa'"):
        parse_quantity("3GPa", "length", "radius")


def test_given_remembers_the_text_typed():
    value = parse_quantity("1e6", "stiffness")
    assert isinstance(value, Given) and value == 1e6
    assert as_text(value) == "1e6" and not value.had_unit
    assert parse_quantity("210GPa", "pressure").had_unit
    assert as_text(2.5, "m") == "2.5 m"  # a plain float: the number and its unit
