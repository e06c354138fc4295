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
        ("error", "in (0, 50] %"),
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


# ---------------------------------------------------------------- limits that are physics


def test_an_error_above_50_percent_is_refused_with_the_reason(dtcalc):
    run = dtcalc("hertz", "-r", "3cm", "-v", "1", "--error", "1000")
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1
    assert "--error" in run.stderr and "1000" in run.stderr and "(0, 50] %" in run.stderr
    assert "no accuracy target" in run.stderr
    assert dtcalc("hertz", "-r", "3cm", "-v", "1", "--error", "50.01", "-f", "value").exit_code == 2
    assert dtcalc("linear", "-r", "3cm", "--error", "50%", "-f", "value").exit_code == 0


def steel_speed_at_half_r_star_by_hand() -> float:
    """The speed at which two 3 cm steel balls (210 GPa, ν 0.3, 8000 kg/m³) overlap by half of R* at the
    peak, from δ_max = (15m*v²/(16E*√R*))^(2/5) solved for v."""
    r_star = 0.03 / 2
    m_star = 4 / 3 * math.pi * 0.03**3 * 8000 / 2
    e_star = 210e9 / (2 * (1 - 0.3**2))
    return math.sqrt((0.5 * r_star) ** 2.5 * 16 * e_star * math.sqrt(r_star) / (15 * m_star))


@pytest.mark.parametrize("command", [["hertz"], ["compare"], ["fit", "hertz"]])
def test_a_speed_whose_overlap_passes_half_the_radius_is_refused(dtcalc, command):
    run = dtcalc(*command, "-r", "3cm", "-v", "1e30", "-f", "json")
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1
    assert f"dtcalc {command[0]}: error: --velocity: 1e30 is not allowed" in run.stderr
    assert "× R*" in run.stderr and "Hertz" in run.stderr


def test_the_speed_limit_is_half_of_r_star_by_hertz_formula(dtcalc):
    limit = steel_speed_at_half_r_star_by_hand()
    assert 100 < limit < 1000  # the paper's speeds (0.5–10 m/s) are far inside it
    assert dtcalc("hertz", "-r", "3cm", "-v", f"{limit * 0.999:.6g}", "-f", "value", "-q").exit_code == 0
    run = dtcalc("hertz", "-r", "3cm", "-v", f"{limit * 1.001:.6g}", "-f", "value", "-q")
    assert run.exit_code == 2 and "is 0.5" in run.stderr and "<= 0.5 × R*" in run.stderr


def test_the_papers_softest_case_is_within_the_speed_limit(dtcalc):
    run = dtcalc("hertz", "-r", "3cm", "-v", "0.5", "--youngs", "2.1MPa", "-f", "value", "-q")
    assert run.exit_code == 0 and float(run.stdout) > 0
