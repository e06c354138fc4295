"""Quantities with unit suffixes (dtcalc/units.py)."""

import re

import pytest

from dtcalc.errors import InvalidInput
from dtcalc.units import Given, as_text, parse_quantity, quantity_text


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


@pytest.mark.parametrize(
    ("value", "kind", "text"),
    [
        (210e9, "pressure", "210GPa"),
        (2.1e6, "pressure", "2.1MPa"),
        (8000.0, "density", "8000kg/m3"),
        (0.03, "length", "3cm"),
        (500e-6, "time", "500us"),
        (5.0, "percent", "5%"),
        (1.0, "velocity", "1m/s"),
        (0.3, "number", "0.3"),
    ],
)
def test_a_default_is_shown_as_it_may_be_typed(value, kind, text):
    assert quantity_text(value, kind) == text
    assert parse_quantity(text, kind) == value


@pytest.mark.parametrize(
    ("text", "kind", "meant"),
    [("3CM", "length", "cm"), ("210GPA", "pressure", "GPa"), ("3cn", "length", "cm"), ("2kg/m^3", "density", "kg/m3")],
)
def test_a_unit_near_a_known_one_is_suggested(text, kind, meant):
    with pytest.raises(InvalidInput, match=rf"\(did you mean {re.escape(meant)}\?\)"):
        parse_quantity(text, kind)


def test_a_unit_far_from_every_known_one_gets_no_suggestion():
    with pytest.raises(InvalidInput) as caught:
        parse_quantity("3xyz", "length")
    assert "did you mean" not in str(caught.value)


def test_the_command_line_suggests_the_unit(dtcalc):
    run = dtcalc("hertz", "-r", "3CM", "-v", "1")
    assert run.exit_code == 2 and run.stderr.count("\n") == 1 and "did you mean cm?" in run.stderr


def test_help_shows_defaults_with_their_units(dtcalc):
    from dtcalc.cli import all_commands

    hertz = " ".join(dtcalc("hertz", "--help").stdout.split())
    assert "[default: 210GPa]" in hertz and "[default: 8000kg/m3]" in hertz and "[default: 5%]" in hertz
    assert "[default: 1m/s]" in " ".join(dtcalc("linear", "--help").stdout.split())
    for name in all_commands():
        text = dtcalc(name, "--help").stdout
        assert "210000000000" not in text and "[default: (" not in " ".join(text.split()), name
