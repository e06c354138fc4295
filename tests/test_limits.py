"""The one table of limits (dtcalc/limits.py): ranges, their words, arrays, plausibility."""

import math

import numpy as np
import pytest

from dtcalc.errors import InvalidInput
from dtcalc.limits import LIMITS, check, check_count
from dtcalc.units import parse_quantity


@pytest.mark.parametrize(
    ("name", "words"),
    [
        ("radius", "> 0 m"),
        ("poisson", "in (-1, 0.5]"),
        ("restitution", "in (0, 1]"),
        ("onset_phase", "in [0, 1)"),
        ("error", "> 0 %"),
        ("tolerance", ">= 0 %"),
        ("onset_phases", "in [1, 100000]"),
    ],
)
def test_ranges_describe_themselves(name, words):
    assert LIMITS[name].describe() == words


@pytest.mark.parametrize(
    ("name", "bad", "good"),
    [
        ("radius", [0.0, -1.0, math.nan, math.inf], [1e-9, 3.0]),
        ("poisson", [0.51, -1.0], [-0.99, 0.0, 0.49, 0.5]),
        ("restitution", [0.0, 1.01], [1e-9, 1.0]),
        ("onset_phase", [1.0, -1e-12], [0.0, 0.999]),
        ("tolerance", [-0.1], [0.0]),
    ],
)
def test_check_accepts_the_range_and_nothing_else(name, bad, good):
    for value in good:
        assert check(name, value) == value
    for value in bad:
        with pytest.raises(InvalidInput) as info:
            check(name, value)
        assert info.value.quantity == name
        assert LIMITS[name].describe() in info.value.allowed


def test_the_message_echoes_the_users_text():
    with pytest.raises(InvalidInput) as info:
        check("radius", parse_quantity("-3cm", "length"))
    assert str(info.value) == "radius: -3cm is not allowed; it must be > 0 m"


def test_arrays_are_checked_elementwise_naming_the_first_bad_value():
    values = np.array([0.03, 0.05, -2.0, -3.0])
    with pytest.raises(InvalidInput, match="-2 m is not allowed"):
        check("radius", values)
    assert check("radius", values[:2]) is not None
    for bad, named in ((math.nan, "nan m"), (math.inf, "inf m"), (-math.inf, "-inf m")):
        with pytest.raises(InvalidInput, match=f"radius: {named} is not allowed"):
            check("radius", np.array([0.03, bad, 0.05]))
    assert check("radius", np.array([])).size == 0


def test_whole_numbers():
    assert check_count("onset_phases", 64) == 64
    for bad in (0, 100_001, 2.5, True):
        with pytest.raises(InvalidInput):
            check_count("onset_phases", bad)


def test_plain_numbers_below_the_plausible_range_are_flagged_not_refused():
    modulus = LIMITS["youngs"]
    assert modulus.implausible(parse_quantity("63", "pressure"))
    assert not modulus.implausible(parse_quantity("63Pa", "pressure"))  # the unit was written: meant
    assert not modulus.implausible(parse_quantity("210e9", "pressure"))
    assert LIMITS["error"].implausible(parse_quantity("0.05", "percent"))
    assert not LIMITS["error"].implausible(parse_quantity("5", "percent"))
    assert "did you forget the unit" in modulus.hint
