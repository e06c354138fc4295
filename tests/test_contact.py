"""The force laws (eqs 6, 8, 9, 10, 13, 14; dtcalc/contact.py)."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dtcalc.contact import (
    damping_ratio,
    hertz_coefficients,
    hertz_damping,
    hertz_stiffness,
    linear_contact_duration,
    linear_damping,
    linear_pair_stiffness,
    linear_stiffness_for_contact_time,
)

zetas = st.floats(min_value=0.01, max_value=1.0)
positive = st.floats(min_value=1e-3, max_value=1e3)


def test_eq_8_springs_in_series():
    assert linear_pair_stiffness(2e6, 2e6) == 1e6
    assert linear_pair_stiffness(1e6, 3e6) == pytest.approx(0.75e6, rel=1e-15)


@given(zetas, positive, positive)
def test_eq_9_damping_gives_the_restitution_of_a_linear_oscillator(zeta, m, k):
    # a damped linear oscillator that leaves at the end of its half period has ζ = exp(−ξπ/√(1−ξ²))
    c = linear_damping(k, m, zeta)
    xi = c / (2 * math.sqrt(m * k))
    assert xi == pytest.approx(damping_ratio(zeta), rel=1e-12, abs=1e-15)
    assert math.exp(-xi * math.pi / math.sqrt(1 - xi * xi)) == pytest.approx(zeta, rel=1e-10)


@given(zetas, positive, st.floats(min_value=1e-6, max_value=1.0))
def test_stiffness_for_contact_time_lasts_that_time(zeta, m, t):
    k = linear_stiffness_for_contact_time(m, t, zeta)
    assert linear_contact_duration(k, m, zeta) == pytest.approx(t, rel=1e-10)


@given(zetas, positive, positive, st.floats(min_value=1e-9, max_value=1e-2))
def test_eq_14_equals_edem_and_liggghts_damping(zeta, m, e_star_gpa, overlap):
    # EDEM/LIGGGHTS: F_d = −2√(5/6)·β·√(S_n m*)·v, S_n = 2E*√(R*δ), β = ln e/√(ln²e + π²)
    e_star, r_star = e_star_gpa * 1e9, 0.015
    beta = math.log(zeta) / math.sqrt(math.log(zeta) ** 2 + math.pi**2)
    s_n = 2 * e_star * math.sqrt(r_star * overlap)
    edem = -2 * math.sqrt(5 / 6) * beta * math.sqrt(s_n * m)
    ours = hertz_damping(hertz_stiffness(e_star, r_star, overlap), m, zeta)
    assert ours == pytest.approx(edem, rel=1e-12, abs=1e-300)


def test_eq_13_secant_stiffness_gives_the_hertz_force():
    e_star, r_star, overlap = 115e9, 0.015, 1e-5
    force = hertz_stiffness(e_star, r_star, overlap) * overlap
    assert force == pytest.approx(4 / 3 * e_star * math.sqrt(r_star) * overlap**1.5, rel=1e-14)
    k, c = hertz_coefficients(e_star, r_star, 0.45, 0.75)
    assert k * overlap**1.5 == pytest.approx(force, rel=1e-14)
    assert c * overlap**0.25 == pytest.approx(
        hertz_damping(hertz_stiffness(e_star, r_star, overlap), 0.45, 0.75), rel=1e-14
    )
