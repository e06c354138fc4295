"""The paper's relations (eqs 10, 12, 17–23) and its headline numbers.

The expected values are the paper's own, or the equations written out by hand, never dtcalc's output.
"""

import itertools
import math

import pytest
from conftest import STEEL
from hypothesis import given
from hypothesis import strategies as st

from dtcalc import Body, InvalidInput, Pair, damping_ratio, hertz_step, linear_step, rayleigh_time
from dtcalc.bodies import Wall
from dtcalc.relations import (
    hertz_c_dt,
    hertz_contact_time,
    linear_c_dt,
    pair_hertz_base,
    pair_rayleigh_time,
    paper_hertz_base,
    textbook_hertz_contact_time,
)


def ratio(radius, velocity):
    pair = Pair(Body(radius=radius))
    return hertz_step(pair, velocity=velocity, error=5).dt / linear_step(pair, error=5).dt


class TestHeadlineNumbers:
    def test_hertz_step(self):
        assert hertz_step(STEEL, velocity=0.5, error=5).dt == pytest.approx(2.3426e-6, abs=0.00005e-6)

    def test_linear_step(self):
        assert linear_step(STEEL, error=5).dt == pytest.approx(0.20486e-6, abs=0.000005e-6)

    def test_ratio_at_3cm(self):
        assert ratio(0.03, 0.5) == pytest.approx(11.43, abs=0.005)

    def test_ratio_at_5cm_5ms(self):
        assert ratio(0.05, 5.0) == pytest.approx(7.21, abs=0.005)

    def test_ratio_over_velocity_range(self):
        assert ratio(0.03, 0.5) == pytest.approx(11.43, abs=0.005)
        assert ratio(0.03, 10.0) == pytest.approx(6.28, abs=0.005)
        # "6 to 12 times" over 0.5–10 m/s, falling monotonically
        values = [ratio(0.03, 0.5 + 0.5 * i) for i in range(20)]
        assert all(a > b for a, b in itertools.pairwise(values))
        assert 6 < min(values) < max(values) < 12

    @pytest.mark.parametrize(("r_from", "factor"), [(0.05, 20.0), (0.03, 33.3)])
    def test_scale_up_radius(self, r_from, factor):
        for step_of in (lambda p: linear_step(p).dt, lambda p: hertz_step(p, velocity=0.5).dt):
            grown = step_of(Pair(Body(radius=1.0))) / step_of(Pair(Body(radius=r_from)))
            assert grown == pytest.approx(factor, abs=0.05)

    def test_softer_material(self):
        hard, soft = Pair(Body(0.03, youngs=210e9)), Pair(Body(0.03, youngs=2.1e6))
        assert linear_step(soft).dt / linear_step(hard).dt == pytest.approx(316.2, abs=0.05)
        assert hertz_step(soft, velocity=0.5).dt / hertz_step(hard, velocity=0.5).dt == pytest.approx(100, abs=0.05)

    def test_rayleigh_time(self):
        assert rayleigh_time(0.03, 8000, 210e9, 0.3) == pytest.approx(32.048e-6, abs=0.0005e-6)


def test_eq_12_by_hand():
    g = 210e9 / (2 * 1.3)
    expected = math.pi * 0.03 * math.sqrt(8000 / g) / (0.1631 * 0.3 + 0.8766)
    assert rayleigh_time(0.03, 8000, 210e9, 0.3) == pytest.approx(expected, rel=1e-15)


def test_eq_22_written_out():
    g = 210e9 / 2.6
    expected = math.pi * 0.03 * math.sqrt(8000 / g) * (0.3776 + 5) / ((0.1631 * 0.3 + 0.8766) * 841.25)
    assert linear_step(STEEL, error=5).dt == pytest.approx(expected, rel=1e-14)


def test_eq_23_written_out_with_eq_18():
    r, v = 0.03, 0.5
    g = 210e9 / 2.6
    gamma = 9 / (16 * r) * ((1 - 0.3) / g) ** 2
    m = 4 / 3 * math.pi * r**3 * 8000
    expected = (25 * gamma * m**2 / (64 * v)) ** 0.2 * (0.3854 + 5) / 142.049
    assert hertz_step(STEEL, velocity=v, error=5).dt == pytest.approx(expected, rel=1e-14)


def test_damping_ratio_eq_10():
    assert damping_ratio(1.0) == 0.0
    ln = math.log(0.75)
    assert damping_ratio(0.75) == pytest.approx(-ln / math.sqrt(math.pi**2 + ln**2), rel=1e-15)


def test_textbook_hertz_time_is_longer_by_2_to_the_fifth():
    paper = hertz_contact_time(STEEL, 0.5)
    textbook = textbook_hertz_contact_time(STEEL, 0.5)
    assert textbook / paper == pytest.approx(2**0.2, rel=1e-4)
    # 2.8683·(m*²/(R*E*²v))^{1/5}
    m, r, e = STEEL.effective_mass, STEEL.effective_radius, STEEL.effective_modulus
    assert textbook == pytest.approx(2.8683 * (m**2 / (r * e**2 * 0.5)) ** 0.2, rel=1e-4)


def test_unequal_pair_takes_the_smaller_rayleigh_time():
    small, large = Body(radius=0.01), Body(radius=0.05)
    pair = Pair(large, small)
    assert pair_rayleigh_time(pair) == rayleigh_time(0.01, 8000, 210e9, 0.3)
    assert pair_rayleigh_time(Pair(small, large)) == pair_rayleigh_time(pair)


def test_wall_rayleigh_time_is_the_particles():
    pair = Pair(Body(radius=0.03), Wall())
    assert pair_rayleigh_time(pair) == rayleigh_time(0.03, 8000, 210e9, 0.3)


def test_c_dt_of_the_fits():
    assert linear_c_dt(5) == pytest.approx(5.3776 / 841.25, rel=1e-15)
    assert hertz_c_dt(5) == pytest.approx(5.3854 / (142.049 * 2.9432), rel=1e-15)
    assert linear_step(STEEL, error=5).c_dt == pytest.approx(linear_c_dt(5), rel=1e-14)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"error": 0}, "error"),
        ({"error": -1}, "error"),
        ({"restitution": 0}, "restitution"),
        ({"restitution": 1.5}, "restitution"),
    ],
)
def test_step_rejects(kwargs, name):
    with pytest.raises(InvalidInput) as info:
        linear_step(STEEL, **kwargs)
    assert info.value.quantity == name


def test_hertz_rejects_velocity():
    for v in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(InvalidInput):
            hertz_step(STEEL, velocity=v)


# ---------------------------------------------------------------- properties

radii = st.floats(min_value=1e-4, max_value=10.0)
scales = st.floats(min_value=1e-3, max_value=1e3)
moduli = st.floats(min_value=1e5, max_value=1e12)
poissons = st.floats(min_value=-0.9, max_value=0.49)
velocities = st.floats(min_value=1e-3, max_value=100.0)
errors = st.floats(min_value=0.01, max_value=50.0)


@given(radii, scales, velocities, errors)
def test_step_proportional_to_radius(radius, s, v, alpha):
    for step_of in (lambda p: linear_step(p, error=alpha).dt, lambda p: hertz_step(p, velocity=v, error=alpha).dt):
        assert step_of(Pair(Body(radius * s))) == pytest.approx(s * step_of(Pair(Body(radius))), rel=1e-12)


@given(moduli, scales, poissons)
def test_linear_step_goes_as_g_to_minus_half(youngs, s, nu):
    a, b = Pair(Body(0.03, youngs=youngs, poisson=nu)), Pair(Body(0.03, youngs=youngs * s, poisson=nu))
    assert linear_step(b).dt == pytest.approx(linear_step(a).dt * s**-0.5, rel=1e-12)


@given(moduli, scales, scales, poissons, velocities)
def test_hertz_step_goes_as_g_and_v(youngs, s, t, nu, v):
    a, b = Pair(Body(0.03, youngs=youngs, poisson=nu)), Pair(Body(0.03, youngs=youngs * s, poisson=nu))
    expected = hertz_step(a, velocity=v).dt * s**-0.4 * t**-0.2
    assert hertz_step(b, velocity=v * t).dt == pytest.approx(expected, rel=1e-12)


@given(radii, st.floats(min_value=100, max_value=20000), moduli, poissons, velocities)
def test_effective_base_equals_the_papers_for_equal_spheres(radius, density, youngs, nu, v):
    pair = Pair(Body(radius, density, youngs, nu))
    assert pair_hertz_base(pair, v) == pytest.approx(paper_hertz_base(radius, density, youngs, nu, v), rel=1e-12)


@given(radii, radii, velocities, errors)
def test_unequal_pair_steps_symmetric(r1, r2, v, alpha):
    a, b = Body(r1), Body(r2, density=2500, youngs=70e9, poisson=0.22)
    assert hertz_step(Pair(a, b), velocity=v, error=alpha).dt == pytest.approx(
        hertz_step(Pair(b, a), velocity=v, error=alpha).dt, rel=1e-12
    )
    assert linear_step(Pair(a, b), error=alpha).dt == linear_step(Pair(b, a), error=alpha).dt


@given(radii, velocities)
def test_huge_second_body_tends_to_the_wall(radius, v):
    a = Body(radius)
    huge = Body(radius * 1e9, density=8000 * 1e9, youngs=210e9 * 1e9)
    wall = Pair.with_wall(a)
    assert hertz_step(Pair(a, huge), velocity=v).dt == pytest.approx(hertz_step(wall, velocity=v).dt, rel=1e-6)
    assert linear_step(Pair(a, huge)).dt == pytest.approx(linear_step(wall).dt, rel=1e-12)
    assert Pair(a, huge).effective_mass == pytest.approx(wall.effective_mass, rel=1e-6)


def test_result_quantities_name_their_units():
    from dtcalc.fields import quantities as listed

    quantities = {key: (what, unit) for key, what, _value, unit in listed(hertz_step(STEEL, velocity=0.5).as_dict())}
    assert quantities["dt"] == ("time step", "s")
    assert quantities["contact_time"][1] == "s"
    assert quantities["effective_modulus"][1] == "Pa"
    assert quantities["effective_mass"][1] == "kg"
    assert quantities["c_dt"][1] == ""
