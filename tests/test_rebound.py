"""The rebound error ε = |v′(Δt) − v′(ref)|/|v′(ref)|: the judged measure of an oblique, frictional collision
(dtcalc/studies/tangential.py), α_t reported beside it and judged with the Coulomb criterion."""

import json
import math

import numpy as np
import pytest
from conftest import STEEL
from engines import requires

from dtcalc import hertz_step
from dtcalc.models.tangential import tangential_law
from dtcalc.relations import paper_law
from dtcalc.studies import Obliquity, onset_phase_values, solve, verify
from dtcalc.studies.tangential import AngleJudge

HERTZ = ["hertz", "-r", "3cm", "-v", "0.5"]


def _relative(data, suffix=""):
    """v′ along n₀ and t₀ from the bodies' velocities in the centre-of-mass frame (a's minus b's)."""
    return tuple(data[f"a_velocity_{q}{suffix}"] - data[f"b_velocity_{q}{suffix}"] for q in ("normal", "tangential"))


@pytest.mark.parametrize("angle", [20.0, 60.0, 85.0])
def test_the_rebound_error_is_the_relative_error_of_the_velocity_after(angle):
    # read off the bodies' velocities after the collision and after the converged one, as a user would
    data = verify(
        "hertz", STEEL, velocity=0.5, integrator="verlet", dt=2e-5, obliquity=Obliquity(angle=angle, friction=0.3)
    ).as_dict()
    (n, t), (n_ref, t_ref) = _relative(data), _relative(data, "_ref")
    expected = math.hypot(n - n_ref, t - t_ref) / math.hypot(n_ref, t_ref) * 100
    assert data["rebound_error"] == pytest.approx(expected, rel=1e-9)
    assert data["tangential_criterion"] == "rebound"
    assert data["alpha_judged"] == max(data["alpha_sim"], data["rebound_error"])
    assert data["governing_measure"] == ("rebound" if data["rebound_error"] > data["alpha_sim"] else "normal")


def test_head_on_the_rebound_error_is_eq_20s_alpha_exactly():
    # θ = 0 without spin: nothing tangential happens, v′ = −e·v_n, and ε is the paper's α to the last digit
    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    phases = onset_phase_values(4)
    dts = np.array([5e-6, 2e-5, 3.4e-5])
    judged = AngleJudge(law, tangential, STEEL, 0.5, [0.0], float(law.duration(0.5))).judge(dts, phases)
    np.testing.assert_array_equal(judged.rebound_error, judged.alpha)
    np.testing.assert_array_equal(judged.worst, judged.alpha)
    head_on = [
        verify("hertz", STEEL, velocity=0.5, integrator="verlet", dt=float(dt), onset_phases=4).alpha_sim for dt in dts
    ]
    assert judged.alpha.tolist() == head_on  # the head-on engine's eq 20 α, to the last digit


@pytest.mark.slow  # (six oblique verifies down to 1 µs)
def test_the_rebound_error_converges_with_the_step():
    # ε is ragged in Δt (the tangential phase at separation moves with the step) but converges at first order
    # at least: below a bound that falls with Δt, and 32× finer gives an error over 8× smaller
    steps = [3.2e-5 / 2**k for k in range(6)]
    errors = [
        verify(
            "hertz", STEEL, velocity=0.5, integrator="verlet", dt=dt, obliquity=Obliquity(angle=45.0, friction=0.3)
        ).as_dict()["rebound_error"]
        for dt in steps
    ]
    assert all(e <= 2 * errors[0] * dt / steps[0] for e, dt in zip(errors, steps, strict=True)), errors
    assert errors[-1] < errors[0] / 8, errors


@pytest.mark.slow
def test_the_coulomb_criterion_judges_alpha_t_and_says_so(dtcalc):
    args = (
        "verify", *HERTZ, "--dt", "34.4us", "--angle", "20", "--friction", "0.3", "-i", "verlet", "--onset-phases",
        "64", "-f", "json",
    )  # fmt: skip
    rebound = json.loads(dtcalc(*args).stdout)
    coulomb = json.loads(dtcalc(*args, "--tangential-criterion", "coulomb").stdout)
    assert coulomb["tangential_criterion"] == "coulomb" and rebound["tangential_criterion"] == "rebound"
    assert coulomb["alpha_judged"] == max(coulomb["alpha_sim"], coulomb["alpha_tangential"])
    assert rebound["alpha_judged"] == max(rebound["alpha_sim"], rebound["rebound_error"])
    # the same collision: only the verdict differs
    for key in ("alpha_sim", "alpha_tangential", "rebound_error", "spin_error", "tangential_impulse"):
        assert coulomb[key] == rebound[key], key
    # at the normal-only 5 % step a 20° impact's α_t is 5.5 % (a fail), while its rebound is within 5 %
    assert coulomb["alpha_tangential"] > 5 > rebound["rebound_error"]
    assert coulomb["passed"] is False and rebound["passed"] is True
    table = dtcalc(*args[:-2], "--tangential-criterion", "coulomb").stdout
    assert "max(α, α_t)" in table and "max(α, ε)" in dtcalc(*args[:-2]).stdout


def test_a_criterion_that_is_none_is_refused_naming_the_option(dtcalc):
    run = dtcalc("verify", *HERTZ, "--angle", "20", "--friction", "0.3", "--tangential-criterion", "wear")
    assert run.exit_code == 2
    assert "--tangential-criterion" in run.stderr and "rebound" in run.stderr and "Traceback" not in run.stderr


@pytest.mark.slow  # (two friction solves and four verifies)
def test_solve_by_the_rebound_gives_a_step_no_smaller_than_by_alpha_t_and_names_what_governs():
    # the friction-aware step: by ε it lies between the Coulomb criterion's and the normal-only one
    common = dict(velocity=0.5, integrator="verlet", angles=[10.0, 20.0, 40.0, 70.0])
    by_rebound = solve("hertz", STEEL, obliquity=Obliquity(friction=0.3), **common)
    by_coulomb = solve("hertz", STEEL, obliquity=Obliquity(friction=0.3, criterion="coulomb"), **common)
    assert by_coulomb.dt < by_rebound.dt <= by_rebound.dt_normal_only
    assert by_rebound.governing_measure in ("normal", "rebound") and by_coulomb.governing_measure in (
        "normal",
        "coulomb",
    )
    data = by_rebound.as_dict()
    assert data["tangential_criterion"] == "rebound" and data["governing_angle"] in common["angles"]
    # its promise: the step itself is within the target at every angle judged, by ε
    for angle in common["angles"]:
        checked = verify(
            "hertz", STEEL, velocity=0.5, integrator="verlet", dt=by_rebound.dt, onset_phases=64,
            obliquity=Obliquity(angle=angle, friction=0.3),
        )  # fmt: skip
        assert checked.alpha_judged <= 5.0, angle


@pytest.mark.slow
def test_the_tangential_springs_stability_limit_is_a_limit_of_the_recommended_step():
    # Hertz–Mindlin, solid steel spheres: k_t = 8·G*·√(R*·δ) on (2/7)·m*, at the undamped peak overlap
    # δ = (15·m*·v²/(16·E*·√R*))^(2/5) of the head-on impact; 2/ω_t is velocity Verlet's limit for it
    e, nu, radius, density, v = 210e9, 0.3, 0.03, 8000.0, 0.5
    m_star = 4 / 3 * math.pi * radius**3 * density / 2
    r_star = radius / 2
    e_star = e / (2 * (1 - nu**2))
    g_star = e / (2 * (1 + nu)) / (2 * (2 - nu))
    peak = (15 * m_star * v**2 / (16 * e_star * math.sqrt(r_star))) ** 0.4
    expected = 2 / math.sqrt(8 * g_star * math.sqrt(r_star * peak) / (2 / 7 * m_star))
    result = solve("hertz", STEEL, velocity=v, obliquity=Obliquity(friction=0.3), angles=[0.0, 30.0], onset_phases=2)
    assert result.tangential_stability_limit == pytest.approx(expected, rel=1e-12)
    assert result.limits["tangential_stability"] == result.tangential_stability_limit
    # it governs where the others allow more: with the Rayleigh cap off and a loose target (50 %: an accuracy
    # step of 82.7 µs, the normal spring's limit 95.4 µs), solve's recommended step is the spring's and says so
    loose = solve(
        "hertz", STEEL, velocity=v, obliquity=Obliquity(friction=0.3), angles=[0.0, 30.0], onset_phases=2,
        error=50.0, rayleigh_limit=None,
    )  # fmt: skip
    assert loose.dt > loose.stability_limit * 0.8 > expected
    assert loose.limit == "tangential_stability" and loose.dt_recommended == pytest.approx(expected, rel=1e-12)


def test_where_the_scans_first_step_misses_it_goes_down_to_1e_4_of_the_contact_time():
    # a 0.001 % target misses at C_ΔT = 1e-3 already: the scan goes on from 1e-4, and its answer is one
    # the head-on engine bears out (within at it, not at the next grid step)
    found = solve("hertz", STEEL, velocity=0.5, error=1e-3, onset_phases=8)
    contact = found.paper.contact_time
    assert 1e-4 < found.dt / contact < 1e-3 and found.scan_start == pytest.approx(1e-4 * contact, rel=1e-12)
    at = verify("hertz", STEEL, velocity=0.5, integrator="verlet", dt=found.dt, onset_phases=8)
    above = verify("hertz", STEEL, velocity=0.5, integrator="verlet", dt=found.dt_exceeds, onset_phases=8)
    assert at.alpha_sim <= 1e-3 < above.alpha_sim
    # below what even 1e-4 meets, no step, and it says where the scan stopped
    none = solve("hertz", STEEL, velocity=0.5, error=1e-5, onset_phases=8)
    assert none.dt is None and none.dt_exceeds == pytest.approx(1e-4 * contact, rel=1e-12)


@requires("liggghts")
def test_the_rebound_error_is_the_one_two_liggghts_runs_give(tmp_path):
    # a 22° steel impact in LIGGGHTS (model hertz tangential history) at a coarse step and at the finest step
    # of dtcalc's reference: ε read off the two runs' velocities after is dtcalc's ε (its reference is the
    # extrapolation of its finest runs, which differs from LIGGGHTS' finest run by far less than ε)
    from engines import liggghts_materials, run_liggghts
    from test_oblique import LIGGGHTS_MODEL, after, relative, spheres_of

    va, vb, mu = (0.25, 0.0), (-0.25, -0.2), 0.3
    speed, angle = relative(va, vb)
    normal = speed * math.cos(math.radians(angle))
    contact = hertz_step(STEEL, velocity=normal).contact_time
    data = verify(
        "hertz", STEEL, velocity=speed, integrator="verlet", dt=0.05 * contact,
        obliquity=Obliquity(angle=angle, friction=mu),
    ).as_dict()  # fmt: skip
    materials = liggghts_materials((STEEL.a.youngs,) * 2, (STEEL.a.poisson,) * 2, 0.75, mu)
    rebound = []
    for dt in (0.05 * contact, data["reference_dt"]):
        steps = int(1.3 * contact / dt) + 30  # all of the contact and some free flight
        a, b, _, _ = after(run_liggghts(tmp_path, LIGGGHTS_MODEL, materials, spheres_of(STEEL, va, vb), dt, steps))
        rebound.append(a - b)  # v′ along x (n₀) and y (t₀ up to its sign)
    at_dt, finest = rebound
    epsilon = float(np.linalg.norm(at_dt - finest) / np.linalg.norm(finest) * 100)
    assert 0.05 < data["rebound_error"] < 5  # a real error of the step, not the reference's noise
    assert data["rebound_error"] == pytest.approx(epsilon, rel=2e-3)
