"""The oblique collision (dtcalc/sim/oblique.py): exact limits, and real LIGGGHTS and LAMMPS runs.

The cross-checks run two spheres in the engines themselves, `fix nve/sphere` (velocity Verlet):

- LIGGGHTS 3.8 (`apt-get install liggghts`): `pair_style gran model hertz tangential history`
  with its material properties — dtcalc's default tangential law, with no coefficient translated.
- LAMMPS (`apt-get install lammps`): `pair_style granular`, `hertz/material E e ν tangential mindlin
  NULL x_γt μ damping tsuji` against `sliding="lammps"`, and `hooke kn γn tangential linear_history
  kt x_γt μ damping velocity` for the linear model. Keywords → dtcalc: kn, γn → the normal law's
  stiffness and damping; `mindlin NULL` → k_t = 8·G*·√(R*δ) (G* of Mindlin); kt → the tangential
  stiffness; x_γt → the tangential damping as a multiple of the normal one; μ → friction; tsuji's
  η(e) → the normal damping coefficient (the form c·δ^{1/4}·δ̇ of eq 14).

Each body's velocity and spin after the collision must equal the engine's to 1e-9 relative (to v
and v/R). Skipped, loudly, where an engine is not installed, except in CI.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import STEEL
from engines import LammpsRun, Sphere, liggghts_materials, requires, run_lammps_batch, run_liggghts

from dtcalc import Body, Pair, Wall, hertz_step, linear_step, make_pair
from dtcalc.errors import InvalidInput
from dtcalc.models import power_law, tsuji_eta  # LAMMPS' damping tsuji η(e), an input of the comparison
from dtcalc.models.tangential import effective_shear_modulus, tangential_law
from dtcalc.relations import paper_law
from dtcalc.sim.headon import collide
from dtcalc.sim.integrators import INTEGRATORS
from dtcalc.sim.oblique import collide_oblique

GLASS = Body(0.02, density=2500, youngs=70e9, poisson=0.22)


def bodies_after(pair, result, va, vb):
    """Each body's velocity (x, y) after, from the relative velocity after and momentum."""
    m_a, m_b = pair.a.mass, pair.b.mass
    w0 = np.array(va) - np.array(vb)
    dw = np.array([result.normal_after[0], result.tangential_after[0]]) - w0
    return np.array(va) + m_b / (m_a + m_b) * dw, np.array(vb) - m_a / (m_a + m_b) * dw


def relative(va, vb):
    w = np.array(va) - np.array(vb)
    return float(np.hypot(*w)), float(np.degrees(np.arctan2(w[1], w[0])))


# ---------------------------------------------------------------- exact limits


def test_head_on_is_the_head_on_engine_to_the_last_digit():
    law = paper_law("hertz", STEEL, 0.75)
    dt = hertz_step(STEEL, velocity=0.5).dt * np.array([1.0, 7.0, 30.0])
    for integrator in INTEGRATORS:
        ours = collide_oblique(law, tangential_law(law, STEEL, 0.3), STEEL, 0.5, 0.0, dt, integrator=integrator)
        head_on = collide(law, 0.5, dt, integrator=integrator)
        assert np.array_equal(ours.restitution_sim, head_on.restitution_sim)
        assert np.array_equal(ours.alpha, head_on.alpha)
        assert np.array_equal(ours.steps_in_contact, head_on.steps_in_contact)
        assert np.all(ours.spin_a == 0) and np.all(ours.tangential_impulse == 0)


def test_without_friction_the_tangential_motion_and_the_spins_are_untouched():
    law = paper_law("linear", STEEL, 0.75)
    result = collide_oblique(
        law, tangential_law(law, STEEL, 0.0), STEEL, 1.0, np.array([10.0, 45.0, 80.0]), 1e-7, spin_a=5.0, spin_b=-1.0
    )
    assert np.all(result.tangential_after == np.sin(np.radians([10.0, 45.0, 80.0])))
    assert np.all(result.spin_a == 5.0) and np.all(result.spin_b == -1.0)


def wall_ratio(restitution, sliding, integrator, multiple):
    """Δw_t/Δw_n of a sliding impact on a rigid wall at 80°, μ = 0.2, with the force end."""
    wall = make_pair(0.03, wall=True)
    law = paper_law("hertz", wall, restitution)
    dt = multiple * hertz_step(wall, velocity=1.0).dt
    r = collide_oblique(
        law,
        tangential_law(law, wall, 0.2, sliding=sliding),
        wall,
        1.0,
        80.0,
        dt,
        integrator=integrator,
        contact_end="force",
    )
    dn = r.normal_after[0] - math.cos(math.radians(80.0))
    return (r.tangential_after[0] - math.sin(math.radians(80.0))) / dn, r


@pytest.mark.parametrize("sliding", ["liggghts", "lammps"])
@pytest.mark.parametrize("integrator", INTEGRATORS)
# (0.01 of the paper's step: ~10⁴ steps a contact, a second each; the coarser steps make the quick round's case)
@pytest.mark.parametrize("multiple", [pytest.param(0.01, marks=pytest.mark.slow), 0.5, 3.0, 15.0])
def test_gross_sliding_changes_the_tangential_velocity_by_mu_times_the_normal(sliding, integrator, multiple):
    # an undamped contact that slides at every step on a wall (whose normal does not turn), Fⁿ ≥ 0:
    # |F_t| = μ·Fⁿ at every force evaluation, so Δw_t = μ·Δw_n to rounding, at any step
    ratio, r = wall_ratio(1.0, sliding, integrator, multiple)
    assert ratio == pytest.approx(0.2, rel=1e-12)
    # and in the rigid-impact limit −Δw_t = μ(1 + e_n)·v_n
    slowed = math.sin(math.radians(80.0)) - r.tangential_after[0]
    assert slowed == pytest.approx(0.2 * (1 + r.restitution_sim[0]) * math.cos(math.radians(80.0)), rel=1e-12)


@pytest.mark.slow  # (0.01 of the paper's step)
def test_with_damping_each_peer_departs_from_coulomb_at_fine_steps_in_its_own_way():
    # LIGGGHTS compares the spring force alone with μ|Fⁿ| and adds damping below it: the damped force
    # exceeds μ|Fⁿ| while the spring loads (ratio > μ). LAMMPS cuts the damped force, but the spring it
    # leaves (shorter than the damping asks) pulls the other way once k_t grows with √δ (ratio < μ).
    # From a couple of steps per loading phase on, both slide at every step and give μ exactly.
    for multiple in (0.01, 0.5):
        assert wall_ratio(0.75, "liggghts", "verlet", multiple)[0] > 0.2
        assert wall_ratio(0.75, "lammps", "verlet", multiple)[0] < 0.2
    for sliding in ("liggghts", "lammps"):
        assert wall_ratio(0.75, sliding, "verlet", 3.0)[0] == pytest.approx(0.2, rel=1e-12)


@pytest.mark.parametrize("sliding", ["liggghts", "lammps"])
@pytest.mark.parametrize("integrator", ["verlet", "symplectic-euler"])
def test_angular_momentum_of_the_pair_is_conserved(sliding, integrator):
    pair = Pair(Body(0.03), GLASS)
    law = paper_law("hertz", pair, 0.75)
    i_a, i_b = 0.4 * pair.a.mass * 0.03**2, 0.4 * pair.b.mass * 0.02**2
    dt = hertz_step(pair, velocity=0.5).dt * np.array([1.0, 5.0, 20.0])
    r = collide_oblique(
        law,
        tangential_law(law, pair, 0.3, sliding=sliding),
        pair,
        0.5,
        30.0,
        dt,
        integrator=integrator,
        spin_a=3.0,
        spin_b=-2.0,
    )
    m = pair.effective_mass
    before = -m * 0.05 * 0.5 * math.sin(math.radians(30.0)) + i_a * 3.0 - i_b * 2.0  # m*·(x_a − x_b) × w + Σ Iω
    after = (
        -m * (r.separation_x * r.tangential_after - r.separation_y * r.normal_after) + i_a * r.spin_a + i_b * r.spin_b
    )
    np.testing.assert_allclose(after, before, rtol=1e-12)


def test_equal_spheres_end_with_equal_spins():
    law = paper_law("hertz", STEEL, 0.75)
    r = collide_oblique(law, tangential_law(law, STEEL, 0.3), STEEL, 0.5, np.arange(5.0, 90.0, 5.0), 2e-6)
    assert np.array_equal(r.spin_a, r.spin_b) and np.all(r.spin_a < 0)  # turned by friction


@pytest.mark.slow
def test_the_tangential_impulse_converges_and_every_integrator_approaches_it():
    # the stick–slip transitions are resolved to one step: the impulse converges at first order
    # (the differences halve with the step), for every integrator, to the same value
    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    contact = hertz_step(STEEL, velocity=0.5).contact_time
    fractions = (1000, 2000, 4000, 8000, 16000)
    finest = {}
    for integrator in INTEGRATORS:
        values = [
            collide_oblique(law, tangential, STEEL, 0.5, 20.0, contact / n, integrator=integrator).tangential_impulse[0]
            for n in fractions
        ]
        differences = np.abs(np.diff(values))
        assert np.all(differences[1:] < differences[:-1]), integrator
        assert differences[-1] / abs(values[-1]) < 2e-4, integrator
        finest[integrator] = values[-1]
    for integrator, value in finest.items():
        assert value == pytest.approx(finest["verlet"], rel=1e-4), integrator


def test_the_mindlin_shear_modulus():
    g = 210e9 / 2.6
    assert effective_shear_modulus(STEEL) == pytest.approx(1 / (2 * 1.7 / g), rel=1e-15)
    wall = make_pair(0.03, wall=True)
    assert effective_shear_modulus(wall) == pytest.approx(g / 1.7, rel=1e-15)  # a rigid wall adds nothing


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [({"angle": 90.0}, "angle"), ({"angle": -1.0}, "angle"), ({"friction": -0.1}, "friction")],
)
def test_bad_angles_and_frictions_are_refused(kwargs, name):
    law = paper_law("hertz", STEEL, 0.75)
    friction = kwargs.pop("friction", 0.3)
    with pytest.raises(InvalidInput) as info:
        collide_oblique(law, tangential_law(law, STEEL, friction), STEEL, 0.5, kwargs.get("angle", 10.0), 1e-6)
    assert info.value.quantity == name


# ---------------------------------------------------------------- LIGGGHTS, the default law
# (LIGGGHTS 3.8's `set` has no omega: these start without spin; the LAMMPS cases below spin)

LIGGGHTS_MODEL = "model hertz tangential history"  # dtcalc's default law, as LIGGGHTS names it


def spheres_of(pair, va, vb, wa=0.0, wb=0.0) -> tuple:
    """a at −R_a and b at +R_b on x (touching), moving in the xy plane, spinning about z."""
    return (
        Sphere(pair.a.radius, pair.a.density, (-pair.a.radius, 0.0, 0.0), (va[0], va[1], 0.0), (0.0, 0.0, wa)),
        Sphere(pair.b.radius, pair.b.density, (pair.b.radius, 0.0, 0.0), (vb[0], vb[1], 0.0), (0.0, 0.0, wb)),
    )


def after(states):
    """Each body's (vx, vy) and spin about z, as the engine printed them."""
    a, b = states
    return np.array(a.velocity[:2]), np.array(b.velocity[:2]), a.omega[2], b.omega[2]


LIGGGHTS_CASES = [
    # name, pair, restitution, friction, va, vb, spin a, spin b, step as a fraction of the eq 17 time
    ("equal, sticking", STEEL, 0.75, 0.5, (0.25, 0.0), (-0.25, -0.03), 0.0, 0.0, 0.0129),
    ("equal, sliding", STEEL, 0.75, 0.1, (0.25, 0.0), (-0.25, -0.3), 0.0, 0.0, 0.0129),
    ("equal, coarse", STEEL, 0.6, 0.3, (0.3, 0.05), (-0.2, -0.1), 0.0, 0.0, 0.1),
    ("unequal, two materials", Pair(Body(0.03), GLASS), 0.75, 0.3, (0.4, 0.0), (-0.1, -0.2), 0.0, 0.0, 0.02),
]


@requires("liggghts")
@pytest.mark.parametrize(("name", "pair", "e", "mu", "va", "vb", "wa", "wb", "c"), LIGGGHTS_CASES,
                         ids=[c[0] for c in LIGGGHTS_CASES])  # fmt: skip
def test_the_default_law_is_liggghts(tmp_path, name, pair, e, mu, va, vb, wa, wb, c):
    speed, angle = relative(va, vb)
    law = paper_law("hertz", pair, e)
    dt = c * hertz_step(pair, velocity=speed * math.cos(math.radians(angle))).contact_time
    ours = collide_oblique(law, tangential_law(law, pair, mu), pair, speed, angle, dt, spin_a=wa, spin_b=wb)
    steps = int(ours.steps_in_contact[0]) + 30  # all of the contact and some free flight
    materials = liggghts_materials((pair.a.youngs, pair.b.youngs), (pair.a.poisson, pair.b.poisson), e, mu)
    la, lb, lwa, lwb = after(run_liggghts(tmp_path, LIGGGHTS_MODEL, materials, spheres_of(pair, va, vb), dt, steps))
    ua, ub = bodies_after(pair, ours, va, vb)
    np.testing.assert_allclose(ua, la, rtol=0, atol=1e-9 * speed)
    np.testing.assert_allclose(ub, lb, rtol=0, atol=1e-9 * speed)
    assert ours.spin_a[0] == pytest.approx(lwa, abs=1e-9 * speed / pair.a.radius)
    assert ours.spin_b[0] == pytest.approx(lwb, abs=1e-9 * speed / min(pair.a.radius, pair.b.radius))
    assert abs(ours.spin_a[0] - wa) > 1e-3  # the collision did turn the spheres


# ---------------------------------------------------------------- LAMMPS, sliding="lammps"

LAMMPS_CASES = [
    # name, model, pair (one material: hertz/material takes one E, ν), e, μ, va, vb, wa, wb, C_ΔT
    ("hertz, sticking", "hertz", STEEL, 0.6, 0.5, (0.25, 0.0), (-0.25, -0.05), 0.0, 0.0, 0.01),
    ("hertz, sliding", "hertz", STEEL, 0.6, 0.1, (0.25, 0.0), (-0.25, -0.4), 0.0, 0.0, 0.01),
    ("hertz, unequal, spinning, coarse", "hertz", Pair(Body(0.03), Body(0.015, density=2500)), 0.8, 0.3,
     (0.4, 0.0), (-0.1, -0.15), 4.0, -6.0, 0.08),
    ("linear, sliding", "linear", STEEL, 0.75, 0.2, (0.25, 0.0), (-0.25, -0.3), 0.0, 0.0, 0.02),
    ("linear, unequal, sticking", "linear", Pair(Body(0.03), Body(0.015, density=2500)), 0.5, 0.6,
     (0.3, 0.02), (-0.2, -0.05), 2.0, 0.0, 0.05),
]  # fmt: skip


@requires("lammps")
@pytest.mark.parametrize(("name", "model", "pair", "e", "mu", "va", "vb", "wa", "wb", "c"), LAMMPS_CASES,
                         ids=[c[0] for c in LAMMPS_CASES])  # fmt: skip
def test_the_lammps_rule_is_lammps(tmp_path, name, model, pair, e, mu, va, vb, wa, wb, c):
    speed, angle = relative(va, vb)
    vn = speed * math.cos(math.radians(angle))
    m = pair.effective_mass
    x_gammat = 0.5
    if model == "hertz":
        k = 4 / 3 * pair.effective_modulus * math.sqrt(pair.effective_radius)
        law = power_law("hertz", k, tsuji_eta(e) * math.sqrt(m * k), m, e)
        tangential = tangential_law(law, pair, mu, sliding="lammps", damping=x_gammat * law.damping)
        coeff = (
            f"hertz/material {pair.a.youngs!r} {e!r} {pair.a.poisson!r} "
            f"tangential mindlin NULL {x_gammat!r} {mu!r} damping tsuji"
        )
        dt = c * hertz_step(pair, velocity=vn).contact_time
    else:
        law = paper_law("linear", pair, e)
        kt = 2 / 7 * law.stiffness
        tangential = tangential_law(law, pair, mu, sliding="lammps", stiffness=kt, damping=x_gammat * law.damping)
        coeff = (
            f"hooke {law.stiffness!r} {law.damping!r} "
            f"tangential linear_history {kt!r} {x_gammat!r} {mu!r} damping velocity"
        )
        dt = c * linear_step(pair).contact_time
    ours = collide_oblique(law, tangential, pair, speed, angle, dt, spin_a=wa, spin_b=wb)
    steps = int(ours.steps_in_contact[0]) + 30
    run = LammpsRun(("pair_style granular", f"pair_coeff * * {coeff}"), spheres_of(pair, va, vb, wa, wb), dt, steps)
    la, lb, lwa, lwb = after(run_lammps_batch(tmp_path, [run])[0])
    ua, ub = bodies_after(pair, ours, va, vb)
    np.testing.assert_allclose(ua, la, rtol=0, atol=1e-9 * speed)
    np.testing.assert_allclose(ub, lb, rtol=0, atol=1e-9 * speed)
    assert ours.spin_a[0] == pytest.approx(lwa, abs=1e-9 * speed / pair.a.radius)
    assert ours.spin_b[0] == pytest.approx(lwb, abs=1e-9 * speed / min(pair.a.radius, pair.b.radius))
    assert abs(ours.spin_a[0] - wa) > 1e-3


@requires("liggghts")
@pytest.mark.parametrize(("mu", "va"), [(0.3, (0.3, 0.2)), (0.1, (0.2, 0.5)), (0.6, (0.4, 0.05))])
def test_the_default_law_on_a_wall_is_liggghts(tmp_path, mu, va):
    # a LIGGGHTS primitive wall of a material of its own (glass) against a steel ball
    wall = Pair(Body(0.03), Wall(youngs=70e9, poisson=0.22))
    speed, angle = relative(va, (0.0, 0.0))
    law = paper_law("hertz", wall, 0.75)
    dt = 0.015 * hertz_step(wall, velocity=speed * math.cos(math.radians(angle))).contact_time
    ours = collide_oblique(law, tangential_law(law, wall, mu), wall, speed, angle, dt)
    steps = int(ours.steps_in_contact[0]) + 30
    materials = liggghts_materials((wall.a.youngs, 70e9), (wall.a.poisson, 0.22), 0.75, mu)
    ball = Sphere(0.03, wall.a.density, (-0.03, 0.0, 0.0), (va[0], va[1], 0.0))
    (state,) = run_liggghts(tmp_path, LIGGGHTS_MODEL, materials, (ball,), dt, steps, wall_plane=0.0)
    vx, vy, spin = state.velocity[0], state.velocity[1], state.omega[2]
    assert ours.normal_after[0] == pytest.approx(vx, abs=1e-9 * speed)  # a wall does not move: w is a's velocity
    assert ours.tangential_after[0] == pytest.approx(vy, abs=1e-9 * speed)
    assert ours.spin_a[0] == pytest.approx(spin, abs=1e-9 * speed / 0.03)
    assert abs(spin) > 1e-3


def test_a_fixed_body_neither_moves_nor_turns():
    fixed = make_pair(0.03, fixed_b=True)
    law = paper_law("hertz", fixed, 0.75)
    r = collide_oblique(law, tangential_law(law, fixed, 0.3), fixed, 0.5, 30.0, 2e-6, spin_b=4.0)
    assert r.spin_b[0] == 0.0 and r.spin_a[0] < 0  # b held: its spin is not even the one given
    # the impulse turns a alone: I_a·Δω_a ≈ R·J_t (to 1 %: the lever is R − δ/2 and the normal turns as a rolls)
    i_a = 0.4 * fixed.a.mass * 0.03**2
    assert i_a * r.spin_a[0] == pytest.approx(0.03 * r.tangential_impulse[0], rel=1e-2)


@requires("lammps")
@pytest.mark.parametrize(("e", "mu", "v"), [(0.6, 0.3, (0.3, 0.2)), (0.8, 0.1, (0.2, 0.4))])
def test_the_lammps_rule_on_a_wall_is_lammps(tmp_path, e, mu, v):
    # LAMMPS (29 Sep 2021) fix wall/gran granular makes a wall of the particle's own material, but mixes its
    # modulus as E/(2(1 − ν)) and, for `mindlin NULL`, k_t as (E/4)(2 − ν)(1 + ν): explicit coefficients
    # E_l = E/(1 + ν) and k_t = 8·G* make its law the one of Wall(E, ν) (E* = E/(2(1 − ν²)), G* = G/(2(2 − ν))).
    youngs, nu = 210e9, 0.3
    wall = Pair(Body(0.03), Wall(youngs=youngs, poisson=nu))
    k = 4 / 3 * wall.effective_modulus * math.sqrt(wall.effective_radius)
    m = wall.effective_mass
    law = power_law("hertz", k, tsuji_eta(e) * math.sqrt(m * k), m, e)
    tangential = tangential_law(law, wall, mu, sliding="lammps", damping=0.5 * law.damping)
    g_star = youngs / (2 * (1 + nu)) / (2 * (2 - nu))
    coeff = (
        f"hertz/material {youngs / (1 + nu)!r} {e!r} {nu!r} tangential mindlin {8 * g_star!r} 0.5 {mu!r} damping tsuji"
    )
    speed, angle = relative(v, (0.0, 0.0))
    dt = 0.01 * hertz_step(wall, velocity=v[0]).contact_time
    ours = collide_oblique(law, tangential, wall, speed, angle, dt)
    ball = Sphere(0.03, 8000.0, (-0.03, 0.0, 0.0), (v[0], v[1], 0.0))
    lines = ("pair_style granular", f"pair_coeff * * {coeff}")
    run = LammpsRun(lines, (ball,), dt, int(ours.steps_in_contact[0]) + 30, wall=f"granular {coeff}", wall_plane=0.0)
    (state,) = run_lammps_batch(tmp_path, [run])[0]
    vx, vy, spin = state.velocity[0], state.velocity[1], state.omega[2]
    assert ours.normal_after[0] == pytest.approx(vx, abs=1e-9 * speed)
    assert ours.tangential_after[0] == pytest.approx(vy, abs=1e-9 * speed)
    assert ours.spin_a[0] == pytest.approx(spin, abs=1e-9 * speed / 0.03)
    assert abs(spin) > 1e-3
