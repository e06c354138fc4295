"""The collision engine (reading notes §8): reference values, limits, phases, guard rails."""

import math

import numpy as np
import pytest
from conftest import STEEL
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from dtcalc import Body, NonFiniteState, Pair, StepBudgetExceeded, hertz_step, linear_step
from dtcalc.errors import InvalidInput
from dtcalc.relations import paper_law
from dtcalc.sim.headon import body_velocities_after, collide
from dtcalc.sim.integrators import INTEGRATORS

V = 0.5


def paper_dt(model):
    return hertz_step(STEEL, velocity=V).dt if model == "hertz" else linear_step(STEEL).dt


def contact_time(model):
    return hertz_step(STEEL, velocity=V).contact_time if model == "hertz" else linear_step(STEEL).contact_time


# Reading notes §12, the reference table: α (%) at the paper's 5 % steps, touching start, overlap end.
REFERENCE = [
    ("hertz", "euler", 6.387),
    ("hertz", "symplectic-euler", 0.1492),
    ("hertz", "verlet", 0.1492),
    ("linear", "euler", 3.301),
    ("linear", "symplectic-euler", 0.0850),
    ("linear", "verlet", 0.0850),
]


def scalar_euler_collision(model: str) -> float:
    """The paper's eqs 1–4 as a plain scalar loop, independent of the engine: two free steel balls
    (R 3 cm, ρ 8000, E 210 GPa, ν 0.3, ζ 0.75) meet head-on at 0.5 m/s, touching at t = 0, each ball
    advanced by explicit Euler with the force of eq 6 at the paper's own 5 % step; α of eq 20 (%)."""
    r, rho, e, nu, zeta = 0.03, 8000.0, 210e9, 0.3, 0.75
    m = 4 / 3 * math.pi * r**3 * rho
    m_eff, r_eff, e_eff, g = m / 2, r / 2, e / (2 * (1 - nu * nu)), e / (2 * (1 + nu))
    xi = -math.log(zeta) / math.sqrt(math.pi**2 + math.log(zeta) ** 2)  # eq 10
    if model == "hertz":
        gamma = 9 / (16 * r) * ((1 - nu) / g) ** 2  # eq 18
        dt = (25 * gamma * m * m / (64 * 0.5)) ** 0.2 * (0.3854 + 5) / 142.049  # eq 23
        k = 4 / 3 * e_eff * math.sqrt(r_eff)  # eq 13
        force = lambda d, u: k * d**1.5 + xi * math.sqrt(5 * m_eff * k) * d**0.25 * u  # noqa: E731  eq 14
    else:
        t_r = math.pi * r * math.sqrt(rho / g) / (0.1631 * nu + 0.8766)  # eq 12
        dt = t_r * (0.3776 + 5) / 841.25  # eq 22
        kn = m_eff * (math.pi**2 + math.log(zeta) ** 2) / t_r**2  # the stiffness whose contact lasts T_R
        force = lambda d, u: kn * d + 2 * xi * math.sqrt(m_eff * kn) * u  # noqa: E731  eqs 6, 9
    xa, xb, va, vb = -r, r, 0.25, -0.25
    while True:
        d, u = 2 * r - (xb - xa), va - vb
        f = force(d, u) if d > 0 else 0.0
        xa, xb = xa + va * dt, xb + vb * dt  # eq 4 (positions from the old velocities)
        va, vb = va - f / m * dt, vb + f / m * dt  # eqs 3, 5 (velocities from the old force)
        if 2 * r - (xb - xa) <= 0:  # the first step after which the overlap is ≤ 0
            return abs(zeta - (vb - va) / 0.5) / zeta * 100  # eqs 19, 20


@pytest.mark.parametrize(("model", "alpha"), [("hertz", 6.387), ("linear", 3.301)])
def test_the_papers_steps_miss_their_target_in_explicit_euler(model, alpha):
    """The central claim, from a loop that shares nothing with the engine: at the paper's 5 % steps its
    own scheme errs by 6.387 % (Hertz–Mindlin) and 3.301 % (linear); the engine gives the same."""
    independent = scalar_euler_collision(model)
    assert round(independent, 3) == alpha
    engine = collide(paper_law(model, STEEL, 0.75), V, paper_dt(model), integrator="euler")
    assert float(engine.alpha[0]) == pytest.approx(independent, rel=1e-9)


@pytest.mark.parametrize(("model", "integrator", "alpha"), REFERENCE)
def test_reference_values(model, integrator, alpha):
    law = paper_law(model, STEEL, 0.75)
    result = collide(law, V, paper_dt(model), integrator=integrator)
    digits = 3 if alpha > 1 else 4
    assert round(float(result.alpha[0]), digits) == alpha


@pytest.mark.parametrize("model", ["linear", "hertz"])
@pytest.mark.parametrize("zeta", [0.05, 0.1, 0.3, 0.5, 0.75, 0.9, 0.99])
def test_small_step_returns_the_restitution(model, zeta):
    law = paper_law(model, STEEL, zeta)
    result = collide(law, V, contact_time(model) * 1e-4, integrator="verlet")
    assert float(result.alpha[0]) < 0.04
    assert float(result.restitution_sim[0]) == pytest.approx(zeta, abs=0.04 * zeta / 100 + 1e-12)


@pytest.mark.parametrize("model", ["linear", "hertz"])
def test_explicit_euler_converges_at_first_order(model):
    law = paper_law(model, STEEL, 0.75)
    steps = contact_time(model) * np.array([1e-2, 5e-3, 2.5e-3, 1.25e-3])
    alpha = collide(law, V, steps, integrator="euler").alpha
    assert_allclose(alpha[1:] / alpha[:-1], 0.5, atol=0.02)


def test_verlet_errors_are_far_below_eulers():
    for model, bound in (("linear", 0.5), ("hertz", 0.05)):
        law = paper_law(model, STEEL, 0.75)
        steps = contact_time(model) * np.array([1e-2, 5e-3, 2.5e-3, 1.25e-3])
        verlet = collide(law, V, steps, integrator="verlet").alpha
        euler = collide(law, V, steps, integrator="euler").alpha
        assert np.all(verlet < bound)
        assert np.all(verlet < euler / 10)


@pytest.mark.parametrize(("zeta", "expected"), [(0.5, 0.5503), (0.3, 0.3971)])
def test_force_end_of_the_linear_model(zeta, expected):
    law = paper_law("linear", STEEL, zeta)
    result = collide(law, V, contact_time("linear") * 2e-5, integrator="verlet", contact_end="force")
    assert float(result.restitution_sim[0]) == pytest.approx(expected, abs=1e-4)


def test_force_end_changes_nothing_for_an_undamped_contact():
    for model in ("linear", "hertz"):
        law = paper_law(model, STEEL, 1.0)
        a = collide(law, V, contact_time(model) / 500, contact_end="overlap")
        b = collide(law, V, contact_time(model) / 500, contact_end="force")
        assert_allclose(a.restitution_sim, b.restitution_sim, rtol=1e-12)


@pytest.mark.parametrize("model", ["linear", "hertz"])
@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_onset_phase_lanes_equal_single_runs(model, integrator):
    law = paper_law(model, STEEL, 0.75)
    n = 8
    phases = np.arange(n) / n
    together = collide(law, V, paper_dt(model), integrator=integrator, onset_phase=phases)
    for k in range(n):
        alone = collide(law, V, paper_dt(model), integrator=integrator, onset_phase=k / n)
        assert together.alpha[k] == alone.alpha[0]
        assert together.steps_in_contact[k] == alone.steps_in_contact[0]


def test_lanes_with_different_steps_equal_single_runs():
    law = paper_law("hertz", STEEL, 0.75)
    steps = paper_dt("hertz") * np.array([0.1, 1.0, 3.0, 0.5])
    together = collide(law, V, steps, integrator="verlet")
    for i, dt in enumerate(steps):
        assert together.alpha[i] == collide(law, V, dt, integrator="verlet").alpha[0]


def test_jobs_run_as_lanes_of_one_call_are_each_jobs_own_run(monkeypatch):
    """collide_many: the paper's laws of different bodies and restitutions pool into one call of their
    integrator; a law of other parts (LIGGGHTS' cohesion) runs alone; each job's results are its own run's,
    to the last digit."""
    import dtcalc.sim.headon as headon
    from dtcalc.models import make_law
    from dtcalc.sim.headon import HeadOnJob, collide_many

    glass = Pair(Body(radius=0.004, youngs=7e10, poisson=0.22, density=2500.0), Body(radius=0.01))
    jobs = []
    for k, (pair, zeta) in enumerate([(STEEL, 0.75), (STEEL, 0.4), (glass, 0.9)]):
        law = paper_law("hertz", pair, zeta)
        steps = float(law.duration(V)) / np.array([30.0, 80.0, 200.0])
        jobs.append(HeadOnJob(law, V + 0.1 * k, np.repeat(steps, 3), onset_phase=np.tile([0.0, 0.3, 0.7], 3)))
    linear = paper_law("linear", STEEL, 0.6)
    jobs.append(HeadOnJob(linear, V, float(linear.duration(V)) / 50.0, integrator="euler"))
    cohesive = make_law("hertz", STEEL, restitution=0.8, cohesion="sjkr", cohesion_energy_density=1e3)
    jobs.append(HeadOnJob(cohesive, V, float(cohesive.duration(V)) / 100.0))
    calls = []
    run = headon._run

    def counted(law, lanes, *rest):
        calls.append(lanes.v.size)
        return run(law, lanes, *rest)

    monkeypatch.setattr(headon, "_run", counted)
    pooled = collide_many(jobs)
    assert sorted(calls) == [1, 1, 27]  # the paper's Hertz jobs in one call; the linear (euler), the cohesive alone
    for job, result in zip(jobs, pooled, strict=True):
        own = collide(job.law, job.velocity, job.dt, onset_phase=job.onset_phase, integrator=job.integrator)
        for name in result._fields:
            np.testing.assert_array_equal(getattr(result, name), getattr(own, name), err_msg=name)


def test_the_touching_start_is_not_the_worst_onset():
    # at 15 steps per contact the error depends on where in a step the contact begins: the worst of
    # 16 onsets is over three times the touching start's (which is what solve's worst case guards)
    law = paper_law("hertz", STEEL, 0.75)
    result = collide(law, V, paper_dt("hertz") * 5, integrator="verlet", onset_phase=np.arange(16) / 16)
    assert result.alpha.max() > 3 * result.alpha[0]
    assert result.alpha.min() < result.alpha[0] / 10


@pytest.mark.parametrize("model", ["linear", "hertz"])
@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_momentum_is_conserved_in_every_lane(model, integrator):
    a, b = Body(radius=0.03), Body(radius=0.02, density=2500, youngs=70e9, poisson=0.22)
    pair = Pair(a, b)
    law = paper_law(model, pair, 0.6)
    va, vb = 0.7, -0.3
    dt = (hertz_step(pair, velocity=1.0) if model == "hertz" else linear_step(pair)).dt * np.array([0.5, 1, 2, 4])
    result = collide(law, va - vb, dt, integrator=integrator, onset_phase=np.array([0.0, 0.25, 0.5, 0.75]))
    ua, ub = body_velocities_after(pair, va, vb, result)
    before = a.mass * va + b.mass * vb
    assert_allclose(a.mass * ua + b.mass * ub, before, rtol=1e-12)
    # and the relative velocity after is −ζ_sim·v
    assert_allclose(ub - ua, result.restitution_sim * (va - vb), rtol=1e-12)


def test_contact_duration_near_the_analytic_one():
    law = paper_law("linear", STEEL, 0.75)
    result = collide(law, V, contact_time("linear") * 1e-4)
    # the stiffness is chosen so that the damped contact lasts exactly the eq 12 time
    assert float(result.contact_duration[0]) == pytest.approx(contact_time("linear"), rel=2e-4)


def test_step_budget_is_refused_up_front():
    law = paper_law("linear", STEEL, 0.75)
    with pytest.raises(StepBudgetExceeded) as info:
        collide(law, V, 1e-13)
    assert info.value.steps_needed > 1e6
    assert "steps" in str(info.value)
    with pytest.raises(StepBudgetExceeded):
        collide(law, V, contact_time("linear") / 1000, max_steps=500)


def test_step_far_above_stability_stops_cleanly():
    for model in ("linear", "hertz"):
        law = paper_law(model, STEEL, 0.75)
        with pytest.raises(NonFiniteState, match="non-finite"):
            collide(law, V, 1e100, integrator="euler")


def test_bad_arguments():
    law = paper_law("hertz", STEEL, 0.75)
    with pytest.raises(InvalidInput):
        collide(law, V, 1e-6, integrator="rk4")
    with pytest.raises(InvalidInput):
        collide(law, V, 1e-6, contact_end="never")
    with pytest.raises(InvalidInput):
        collide(law, V, 1e-6, onset_phase=1.0)
    with pytest.raises(InvalidInput):
        collide(law, V, -1e-6)
    with pytest.raises(InvalidInput):
        collide(law, -V, 1e-6)
    with pytest.raises(InvalidInput):
        paper_law("hertz", STEEL, 0.75, stiffness=1e6)


def test_given_stiffness_is_used():
    law = paper_law("linear", STEEL, 0.75, stiffness=1e7)
    assert law.stiffness == 1e7
    omega = np.sqrt(1e7 / STEEL.effective_mass)
    xi = -np.log(0.75) / np.sqrt(np.pi**2 + np.log(0.75) ** 2)  # eq 10, written out
    assert law.damping == pytest.approx(2 * xi * STEEL.effective_mass * omega, rel=1e-12)  # eq 9: 2ξ√(mK)


def test_wall_collision_bounces_the_sphere():
    pair = Pair.with_wall(Body(radius=0.03))
    law = paper_law("hertz", pair, 0.8)
    result = collide(law, 1.0, hertz_step(pair, velocity=1.0).contact_time * 1e-3)
    ua, ub = body_velocities_after(pair, 1.0, 0.0, result)
    assert float(ua[0]) == pytest.approx(-0.8, abs=1e-3)
    assert float(ub[0]) == 0.0


@settings(max_examples=40, deadline=None)
@given(
    st.floats(min_value=1e-3, max_value=2.0),
    st.floats(min_value=0.05, max_value=50.0),
    st.floats(min_value=1e6, max_value=1e12),
    st.floats(min_value=500.0, max_value=20000.0),
    st.sampled_from(INTEGRATORS),
)
def test_error_depends_only_on_c_dt_and_restitution(radius, velocity, youngs, density, integrator):
    # In units of the contact time and the peak overlap both laws are the same for every particle:
    # α at a fixed C_ΔT must not depend on R, v, E or ρ (a scaling law of the simulation itself).
    reference = {}
    for model in ("linear", "hertz"):
        law = paper_law(model, STEEL, 0.75)
        reference[model] = collide(law, V, paper_dt(model), integrator=integrator).alpha[0]
    pair = Pair(Body(radius, density=density, youngs=youngs))
    for model in ("linear", "hertz"):
        step = hertz_step(pair, velocity=velocity) if model == "hertz" else linear_step(pair)
        law = paper_law(model, pair, 0.75)
        alpha = collide(law, velocity, step.dt, integrator=integrator).alpha[0]
        assert alpha == pytest.approx(reference[model], rel=1e-6)
