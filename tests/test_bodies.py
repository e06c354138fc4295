"""Bodies, walls and the effective pair quantities (eqs 11, 15, 16)."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from dtcalc import Body, InvalidInput, Pair
from dtcalc.bodies import plane_strain_modulus, series, shear_modulus, sphere_mass


def test_shear_modulus_of_table_1():
    # G = E/(2(1+ν)), not the E/(2(2+ν)(1−ν)) of some peers' code.
    assert shear_modulus(210e9, 0.3) == pytest.approx(210e9 / 2.6, rel=1e-15)


def test_equal_spheres():
    body = Body(radius=0.03)
    pair = Pair(body)
    mass = 4 / 3 * math.pi * 0.03**3 * 8000
    assert body.mass == pytest.approx(mass, rel=1e-15)
    assert pair.effective_mass == pytest.approx(mass / 2, rel=1e-15)
    assert pair.effective_radius == pytest.approx(0.015, rel=1e-15)
    assert pair.effective_modulus == pytest.approx(210e9 / (2 * (1 - 0.09)), rel=1e-15)


def test_rigid_wall_takes_body_a():
    body = Body(radius=0.03)
    pair = Pair.with_wall(body)
    assert pair.effective_mass == body.mass
    assert pair.effective_radius == body.radius
    assert pair.effective_modulus == plane_strain_modulus(210e9, 0.3)


def test_elastic_wall_enters_effective_modulus():
    pair = Pair.with_wall(Body(radius=0.03), youngs=70e9, poisson=0.33)
    k_a, k_b = 210e9 / (1 - 0.09), 70e9 / (1 - 0.33**2)
    assert pair.effective_modulus == pytest.approx(k_a * k_b / (k_a + k_b), rel=1e-14)


@pytest.mark.parametrize(
    ("field", "value"),
    [("radius", 0.0), ("radius", -1.0), ("density", 0.0), ("youngs", -5.0), ("poisson", 0.51), ("poisson", -1.0)],
)
def test_body_rejects(field, value):
    kwargs = {"radius": 0.03, field: value}
    with pytest.raises(InvalidInput) as info:
        Body(**kwargs)
    assert info.value.quantity == field


positive = st.floats(min_value=1e-3, max_value=1e3, allow_nan=False)
poisson = st.floats(min_value=-0.9, max_value=0.49)


@given(positive, positive, positive, poisson, positive, positive, positive, poisson)
def test_pair_symmetric(r1, d1, e1, n1, r2, d2, e2, n2):
    a = Body(r1, d1 * 1e3, e1 * 1e9, n1)
    b = Body(r2, d2 * 1e3, e2 * 1e9, n2)
    ab, ba = Pair(a, b), Pair(b, a)
    assert ab.effective_mass == pytest.approx(ba.effective_mass, rel=1e-14)
    assert ab.effective_radius == pytest.approx(ba.effective_radius, rel=1e-14)
    assert ab.effective_modulus == pytest.approx(ba.effective_modulus, rel=1e-14)


def test_series_with_infinity_is_exact():
    assert series(0.123456789, math.inf) == 0.123456789
    assert sphere_mass(1.0, 3.0 / (4 * math.pi)) == pytest.approx(1.0, rel=1e-15)
