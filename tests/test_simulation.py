"""The Simulation settings record (dtcalc/studies/settings.py) and the one upward scan (studies/solve.py)."""

import math

import numpy as np
import pytest
from conftest import STEEL

from dtcalc import InvalidInput
from dtcalc.models import Parts
from dtcalc.sim.steps import run_steps
from dtcalc.studies import Obliquity, Simulation, fit, oblique, onset_phase_values, solve, verify
from dtcalc.studies import settings as settings_module
from dtcalc.studies.solve import _scan_upward_steps


def test_the_record_resolves_and_validates_its_settings_once():
    linear = Simulation("linear", STEEL, "euler")
    assert linear.velocity == 1.0  # the linear model's documented default speed, m/s
    assert linear.phases.tolist() == [0.0]  # the touching start
    assert not linear.phases.flags.writeable
    with pytest.raises(InvalidInput) as missing:
        Simulation("hertz", STEEL, "verlet")
    assert missing.value.quantity == "velocity"
    with pytest.raises(InvalidInput) as scheme:
        Simulation("hertz", STEEL, "leapfrog", velocity=1.0)
    assert scheme.value.quantity == "integrator"
    with pytest.raises(InvalidInput) as end:
        Simulation("hertz", STEEL, "verlet", velocity=1.0, contact_end="gap")
    assert end.value.quantity == "contact_end"
    with pytest.raises(InvalidInput) as phase:
        Simulation("hertz", STEEL, "verlet", velocity=1.0, phases=(0.0, 1.5))
    assert phase.value.quantity == "onset_phase"
    with pytest.raises(InvalidInput) as none:
        Simulation("hertz", STEEL, "verlet", velocity=1.0, phases=())
    assert none.value.quantity == "onset_phase"
    with pytest.raises(TypeError):
        Simulation("hertz", None, "verlet", velocity=1.0)


def test_the_record_is_a_value():
    a = Simulation("hertz", STEEL, "verlet", velocity=2.0, phases=np.array([0.0, 0.5]))
    b = Simulation("hertz", STEEL, "verlet", velocity=2.0, phases=(0.0, 0.5))
    assert a == b and hash(a) == hash(b)
    assert a != b.replace(phases=(0.0,))
    assert a.replace(integrator="euler").integrator == "euler" and a.integrator == "verlet"
    with pytest.raises(AttributeError):
        a.velocity = 3.0


def test_the_normal_speed_is_the_normal_part_of_the_impact():
    sim = Simulation("hertz", STEEL, "verlet", velocity=2.0, obliquity=Obliquity(angle=60.0))
    assert sim.velocity == 2.0
    assert sim.normal_speed == pytest.approx(2.0 * math.cos(math.radians(60.0)), rel=1e-15)
    assert sim.paper.velocity == pytest.approx(1.0, rel=1e-12)  # the paper's step at v_n = 1 m/s


def test_the_law_and_the_papers_step_are_worked_out_once(monkeypatch):
    calls = []
    real = settings_module.step
    monkeypatch.setattr(settings_module, "step", lambda *a, **k: calls.append(1) or real(*a, **k))
    sim = Simulation("hertz", STEEL, "verlet", velocity=1.0, obliquity=Obliquity(angle=30.0, friction=0.3))
    assert sim.law is sim.law and sim.paper is sim.paper
    assert len(calls) == 1
    # verify with friction judges all three integrators, each from a copy of the record: no new law
    result = verify(simulation=sim.replace(phases=(0.0, 0.5)), dt=2e-6)
    assert result.integrator == "verlet" and set(result.alpha_by_integrator) == {"euler", "symplectic-euler", "verlet"}
    assert len(calls) == 1
    assert sim.replace(restitution=0.9).paper.restitution == 0.9  # a setting the law depends on: worked out anew
    assert len(calls) == 2


def test_verify_takes_its_settings_whole_or_one_by_one():
    loose = verify("hertz", STEEL, dt=1.5e-6, velocity=2.0, integrator="verlet", onset_phases=4, contact_end="force")
    sim = Simulation("hertz", STEEL, "verlet", velocity=2.0, phases=onset_phase_values(4), contact_end="force")
    whole = verify(simulation=sim, dt=1.5e-6)
    assert whole.as_dict() == loose.as_dict()
    with pytest.raises(TypeError, match=r"integrator, onset_phases"):
        verify(simulation=sim, dt=1.5e-6, integrator="verlet", onset_phases=4)
    with pytest.raises(TypeError, match=r"model"):
        verify("hertz", simulation=sim)
    with pytest.raises(TypeError, match=r"model and the pair"):
        verify(velocity=2.0)


def test_verify_of_another_law_takes_its_parts_in_the_record():
    parts = Parts(damping="tsuji")
    loose = verify("hertz", STEEL, dt=1e-6, velocity=2.0, parts=parts)
    whole = verify(simulation=Simulation("hertz", STEEL, "euler", velocity=2.0, parts=parts), dt=1e-6)
    assert whole.as_dict() == loose.as_dict()
    assert "restitution_converged" in whole.as_dict()


def test_solve_holds_the_impact_angle_at_zero_since_it_scans_its_own():
    head_on = solve("hertz", STEEL, velocity=2.0, onset_phases=4)
    tilted = Simulation(
        "hertz", STEEL, "verlet", velocity=2.0, phases=onset_phase_values(4), obliquity=Obliquity(angle=40.0)
    )
    whole = solve(simulation=tilted)
    assert whole.dt == head_on.dt and whole.velocity == 2.0
    assert whole.as_dict() == head_on.as_dict()


def test_fit_and_oblique_take_the_record_whole():
    loose = fit("hertz", STEEL, velocity=1.0, points=5, onset_phases=2)
    whole = fit(simulation=Simulation("hertz", STEEL, "euler", velocity=1.0, phases=onset_phase_values(2)), points=5)
    assert whole.as_dict() == loose.as_dict()
    rough = Obliquity(friction=0.3)
    table = oblique("hertz", STEEL, velocity=1.0, obliquity=rough, angles=[20.0, 70.0], dt=2e-6)
    same = oblique(
        simulation=Simulation("hertz", STEEL, "verlet", velocity=1.0, obliquity=rough), angles=[20.0, 70.0], dt=2e-6
    )
    assert same.as_dict() == table.as_dict()
    with pytest.raises(InvalidInput) as smooth:
        oblique(simulation=Simulation("hertz", STEEL, "verlet", velocity=1.0), dt=2e-6)
    assert smooth.value.quantity == "friction"


@pytest.mark.parametrize("batch", [1, 3, 64])
def test_the_scan_stops_at_the_first_miss_whatever_its_batches(batch):
    dts = np.arange(1.0, 21.0)
    alpha = np.where(dts < 8, 1.0, 9.0)  # within a 5 % target up to 7, a miss from 8 on
    alpha[3] = 4.999  # close below the target: not a miss
    evaluated = []

    def evaluate(points, step):  # (steps that need no collision)
        evaluated.extend(step.tolist())
        return alpha[points], -alpha[points]
        yield

    def nothing_misses(points, step):
        return np.zeros(step.size), None
        yield

    alphas, first_miss, extras = run_steps(_scan_upward_steps(evaluate, dts, 5.0, batch=batch))
    assert first_miss == 7  # dts[7] = 8, the first above the target
    assert alphas.tolist() == alpha[:8].tolist() and extras.tolist() == (-alpha[:8]).tolist()
    assert max(evaluated) == min(20.0, math.ceil(8 / batch) * batch)  # no batch after the one with the miss
    alphas, first_miss = run_steps(_scan_upward_steps(nothing_misses, dts, 5.0, batch=batch))
    assert first_miss is None and alphas.size == dts.size
