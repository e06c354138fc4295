"""verify and solve through the Python API (dtcalc/studies.py)."""

import json

import numpy as np
import pytest
from conftest import STEEL

from dtcalc import InvalidInput, hertz_step, linear_step
from dtcalc.relations import paper_law
from dtcalc.sim.headon import collide
from dtcalc.studies import onset_phase_values, solve, verify


def test_verify_at_the_papers_hertz_step():
    result = verify("hertz", STEEL, error=5, velocity=0.5)
    assert result.dt == hertz_step(STEEL, velocity=0.5).dt
    assert round(result.alpha_sim, 3) == 6.387
    assert not result.passed  # 6.387 % > 5 %
    assert not result.confirmed  # |6.387 − 5| > 0.5
    assert round(result.alpha_by_integrator["verlet"], 4) == 0.1492
    data = result.as_dict()
    for key in (
        "dt",
        "integrator",
        "restitution_sim",
        "alpha_sim",
        "alpha_sim_mean",
        "error",
        "steps_in_contact",
        "contact_duration",
        "passed",
        "confirmed",
        "alpha_euler",
        "alpha_symplectic_euler",
        "alpha_verlet",
    ):
        assert key in data
    assert data["integrator"] == "euler"


def test_verify_linear_passes_and_tolerance_decides_confirmation():
    result = verify("linear", STEEL, error=5)
    assert round(result.alpha_sim, 3) == 3.301
    assert result.passed
    assert not result.confirmed
    assert verify("linear", STEEL, error=5, tolerance=2.0).confirmed


def test_verify_with_dt_predicts_from_the_papers_line():
    dt = linear_step(STEEL, error=2).dt
    result = verify("linear", STEEL, error=5, dt=dt)
    assert result.dt_given
    assert result.alpha_predicted == pytest.approx(2.0, rel=1e-12)
    assert result.error == 5


def test_verify_phases_report_mean_and_worst():
    result = verify("hertz", STEEL, velocity=0.5, onset_phases=16, integrator="verlet")
    alphas = result.collisions.alpha
    assert result.alpha_sim == alphas.max()
    assert result.alpha_sim_mean == pytest.approx(alphas.mean())
    assert result.as_dict()["onset_phases"] == 16
    # lane k of N phases equals a single run at φ = k/N
    k = 5
    single = verify("hertz", STEEL, velocity=0.5, onset_phase=k / 16, integrator="verlet")
    assert single.alpha_sim == alphas[k]


def test_verify_rejects_both_phase_options():
    with pytest.raises(InvalidInput):
        verify("hertz", STEEL, velocity=0.5, onset_phase=0.5, onset_phases=4)


def worst_alpha(model, dt, integrator="verlet", phases=64):
    law = paper_law(model, STEEL, 0.75)
    return float(collide(law, 0.5, dt, integrator=integrator, onset_phase=onset_phase_values(phases)).alpha.max())


@pytest.mark.parametrize(
    ("model", "integrator", "target"),
    [("hertz", "verlet", 5.0), ("linear", "verlet", 1.0), ("hertz", "euler", 5.0), ("linear", "symplectic-euler", 0.5)],
)
def test_solve_brackets_the_target(model, integrator, target):
    result = solve(model, STEEL, error=target, velocity=0.5, integrator=integrator)
    assert result.found
    assert worst_alpha(model, result.dt, integrator) <= target
    assert worst_alpha(model, result.dt_exceeds, integrator) > target
    # the answer is the grid point before the first miss: the next step of the 0.5 % grid exceeds
    assert result.dt_exceeds / result.dt == pytest.approx(1.005, rel=1e-9) and result.grid_ratio == 1.005
    assert result.ratio_to_paper == pytest.approx(result.dt / result.paper.dt)
    # every point of the 0.5 % grid below the step stays within the target (no bisection steps above untried ones)
    grid = result.c_min * 1.005 ** np.arange(round(np.log(result.c_dt / result.c_min) / np.log(1.005)) + 1)
    assert grid[-1] * result.paper.contact_time == pytest.approx(result.dt, rel=1e-9)
    law = paper_law(model, STEEL, 0.75)
    lanes = collide(
        law,
        0.5,
        np.repeat(grid * result.paper.contact_time, 64),
        integrator=integrator,
        onset_phase=np.tile(onset_phase_values(64), grid.size),
    )
    assert lanes.alpha.max() <= target


def test_solve_keeps_the_accuracy_step_and_the_recommended_step_apart(dtcalc):
    # the 5 % step of velocity Verlet for the paper's balls is 1.07 T_R: recommended 0.4 T_R, warned about
    run = dtcalc("solve", "hertz", "-r", "3cm", "-v", "0.5", "-f", "json")
    data = json.loads(run.stdout)
    assert data["dt"] == data["dt_accuracy"] and data["dt"] / data["rayleigh_time"] > 1.05
    assert data["limit"] == "rayleigh" and data["rayleigh_limit"] == 0.4
    assert data["dt_recommended"] == pytest.approx(0.4 * data["rayleigh_time"], rel=1e-12)
    assert "× the Rayleigh time, above 0.4" in run.stderr
    uncapped = json.loads(
        dtcalc("solve", "hertz", "-r", "3cm", "-v", "0.5", "--rayleigh-limit", "none", "-f", "json").stdout
    )
    assert uncapped["rayleigh_limit"] is None and uncapped["dt_recommended"] == uncapped["dt"]
    assert uncapped["limit"] == "accuracy"
    loose = json.loads(dtcalc("solve", "hertz", "-r", "3cm", "-v", "0.5", "--rayleigh-limit", "2", "-f", "json").stdout)
    assert loose["limit"] == "accuracy" and loose["dt_recommended"] == loose["dt"]
    assert dtcalc("solve", "hertz", "-r", "3cm", "-v", "0.5", "--rayleigh-limit", "-1").exit_code == 2


def test_solve_for_euler_is_close_to_but_not_the_papers_step():
    result = solve("hertz", STEEL, error=5, velocity=0.5, integrator="euler", onset_phases=1)
    # the paper's fit is off for Euler too: 6.4 % at its 5 % step, so the real step is smaller
    assert 0.7 < result.ratio_to_paper < 0.9


def test_solve_verlet_allows_a_much_larger_step():
    assert solve("linear", STEEL, error=5).ratio_to_paper > 5


def test_solve_reports_when_even_the_smallest_step_exceeds():
    result = solve("linear", STEEL, error=0.01, integrator="euler", onset_phases=4)
    assert not result.found
    assert result.dt is None
    assert result.alpha_at_dt_exceeds > 0.01


@pytest.mark.slow  # (the longest of the quick round)
def test_the_progress_estimate_counts_steps_not_only_lanes():
    # one lane at a fine step: 3 × 72,700 engine steps take seconds although they are few lane steps;
    # the estimate the bar decides on (head-on lane steps at 5e7 a second) says so
    calls = []
    verify("hertz", STEEL, velocity=0.5, dt=2.5e-9, integrator="verlet", progress=lambda f, s: calls.append((f, s)))
    lane_steps = 3 * hertz_step(STEEL, velocity=0.5).contact_time / 2.5e-9
    assert calls[0][1] / 5e7 > 1.0 > lane_steps / 5e7
    assert calls[-1][0] == 1.0


@pytest.mark.slow
def test_friction_solves_run_together_are_each_solve_run_alone():
    """check runs the friction solves of all its collisions in lockstep, their lanes pooled: the answers are
    solve's own."""
    from dtcalc.bodies import make_pair
    from dtcalc.sim.steps import run_together
    from dtcalc.studies import Obliquity, Simulation
    from dtcalc.studies.solve import friction_solve_steps

    angles = (20.0, 70.0)
    settings = [(make_pair(0.03), 0.3), (make_pair(0.01, density=2500.0, youngs=7e10, poisson=0.22), 0.45)]
    alone, simulations = [], []
    for pair, friction in settings:
        alone.append(solve("hertz", pair, velocity=1.0, obliquity=Obliquity(friction=friction), angles=angles,
                           onset_phases=4, rayleigh_limit=None))  # fmt: skip
        obliquity = Obliquity(friction=friction)
        simulations.append(Simulation(model="hertz", pair=pair, integrator="verlet", velocity=1.0,
                                      phases=onset_phase_values(4), obliquity=obliquity))  # fmt: skip
    together = run_together(friction_solve_steps(s, angles) for s in simulations)
    for one, pooled in zip(alone, together, strict=True):
        assert one.dt is not None
        assert pooled.dt == one.dt and pooled.governing_angle == one.governing_angle
        assert pooled.dt_exceeds == one.dt_exceeds and pooled.dt_normal_only == one.dt_normal_only


def test_a_friction_solve_run_in_the_round_of_its_references_is_the_solve_run_after_them():
    """check runs each kind's friction solve in the round of its judge's references (the solve's first lanes
    need no reference, only their α_t does): the same solution, to the last digit, in one round fewer."""
    from dtcalc.models.tangential import tangential_law
    from dtcalc.sim.steps import _collide, lockstep
    from dtcalc.studies import Obliquity, Simulation
    from dtcalc.studies.solve import friction_solve_steps
    from dtcalc.studies.tangential import AngleJudge

    angles = (10.0, 40.0)
    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    simulation = Simulation(model="hertz", pair=STEEL, integrator="verlet", velocity=0.5,
                            phases=onset_phase_values(4), obliquity=Obliquity(friction=0.3))  # fmt: skip

    def solve_with(judge):
        return friction_solve_steps(simulation, angles, judge=judge, safe_below=1.1, oblique_normal=False,
                                    normal_only=False, scan_batch=8)  # fmt: skip

    def rounds_of(steps):
        count, jobs = 0, next(steps)
        with pytest.raises(StopIteration) as done:
            while True:
                count += 1
                jobs = steps.send(_collide(jobs))
        return count, done.value.value

    def judge():
        return AngleJudge(law, tangential, STEEL, 0.5, angles, float(law.duration(0.5)), normal=False,
                          prepared=False)  # fmt: skip

    after = judge()
    prepare_rounds, _ = rounds_of(after.prepare())
    solve_rounds, expected = rounds_of(solve_with(after))
    together = judge()
    rounds, (prepared, found) = rounds_of(lockstep([together.prepare(), solve_with(together)]))
    assert prepared is together
    assert expected.dt is not None and found == expected
    assert rounds == prepare_rounds + solve_rounds - 1


def test_head_on_solves_run_together_are_each_solve_run_alone():
    """check runs the head-on solves of all its kinds of collision in lockstep, their lanes pooled: the
    answers are solve's own."""
    from dtcalc.bodies import make_pair
    from dtcalc.sim.steps import run_together
    from dtcalc.studies import Simulation
    from dtcalc.studies.solve import head_on_solve_steps

    settings = [("hertz", make_pair(0.03), 0.75), ("hertz", make_pair(0.01, density=2500.0), 0.4),
                ("linear", make_pair(0.02), 0.6)]  # fmt: skip
    alone = [solve(model, pair, velocity=1.0, restitution=zeta, onset_phases=4, rayleigh_limit=None)
             for model, pair, zeta in settings]  # fmt: skip
    together = run_together(
        head_on_solve_steps(Simulation(model=model, pair=pair, integrator="verlet", velocity=1.0, restitution=zeta,
                                       phases=onset_phase_values(4)))
        for model, pair, zeta in settings
    )  # fmt: skip
    for one, pooled in zip(alone, together, strict=True):
        assert one.dt is not None
        assert pooled.dt == one.dt and pooled.dt_exceeds == one.dt_exceeds and pooled.c_dt == one.c_dt


@pytest.mark.parametrize(
    ("where", "answer", "lowest"),
    [("above the start", 0.05, "start"), ("below the start", 0.0015, 1e-3), ("nowhere", 10.0, "start")],
)
def test_the_friction_solves_locating_pass_looks_below_its_start_only_where_the_start_misses(where, answer, lowest):
    """The locating pass scans the 10 % grid upward from C_ΔT = 0.004; the points below, the dearest, only
    where 0.004 already misses (α here rises through the 5 % target at C_ΔT = ``answer``)."""
    from dtcalc.sim.steps import run_steps
    from dtcalc.studies.settings import LOCATE_RATIO, LOCATE_START
    from dtcalc.studies.solve import _locate_steps, solve_grid

    coarse = solve_grid(1e-3, 0.5, LOCATE_RATIO)
    asked = []

    def evaluate(dts):  # (steps that need no collision)
        asked.extend(dts)
        return 5.0 * np.asarray(dts) / answer, np.zeros(np.size(dts))
        yield

    points, miss = run_steps(_locate_steps(evaluate, coarse, 1.0, 5.0))
    first_over = coarse[coarse > answer]
    assert miss == (float(first_over[0]) if first_over.size else None), where
    assert min(asked) == pytest.approx(LOCATE_START if lowest == "start" else lowest, rel=0.1)
    judged = coarse[(coarse >= min(asked)) & (coarse <= (miss or coarse[-1]))]
    assert points == judged.size and set(judged) <= set(asked)
