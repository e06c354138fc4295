"""The in-place lanes of the default oblique law (:class:`PairHertzMindlinLanes`, and
:class:`WallHertzMindlinLanes` against a wall) against the general lanes (:class:`ObliqueLanes`), which
write the same physics operation by operation as LIGGGHTS (their LIGGGHTS cross-checks are in
test_oblique.py)."""

import numpy as np
import pytest

from dtcalc import Body, Pair
from dtcalc.bodies import FixedBody
from dtcalc.models.tangential import tangential_law
from dtcalc.relations import paper_law
from dtcalc.sim.integrators import INTEGRATORS
from dtcalc.sim.oblique import PairHertzMindlinLanes, WallHertzMindlinLanes, collide_oblique

PAIRS = {
    "equal": Pair(Body(radius=0.03)),
    "unequal": Pair(Body(radius=0.02, density=2500.0), Body(radius=0.035, density=7800.0)),
    "fixed": Pair(Body(radius=0.03), FixedBody(radius=0.05)),
    "wall": Pair.with_wall(Body(radius=0.03)),
    "curved wall": Pair.with_wall(Body(radius=0.02, density=2500.0), youngs=7e10, radius=-0.3),
}
FIELDS = ("normal_after", "tangential_after", "spin_a", "spin_b", "separation_x", "separation_y")


def _lanes(pair, law):
    """Lanes that stick, slide and roll: angles 2°–80°, frictions 0.05–0.6, steps and phases per lane."""
    angle = np.repeat([2.0, 10.0, 25.0, 45.0, 80.0], 4)
    friction = np.tile([0.05, 0.2, 0.4, 0.6], 5)
    contact = float(law.duration(0.5))
    dt = contact / np.linspace(30.0, 120.0, angle.size)
    phase = np.linspace(0.0, 0.95, angle.size)
    return angle, friction, dt, phase


def _run(pair, integrator, *, spins=(0.0, 0.0), per_lane=True):
    law = paper_law("hertz", pair, 0.75)
    angle, friction, dt, phase = _lanes(pair, law)
    if not per_lane:
        return law, angle, friction, dt, phase
    tangential = tangential_law(law, pair, friction)
    return collide_oblique(law, tangential, pair, 0.5, angle, dt, spin_a=spins[0], spin_b=spins[1],
                           integrator=integrator, onset_phase=phase)  # fmt: skip


def test_the_default_law_between_two_bodies_takes_the_in_place_lanes():
    pair = PAIRS["equal"]
    law = paper_law("hertz", pair, 0.75)
    assert PairHertzMindlinLanes.fits(law, tangential_law(law, pair, 0.3), pair, "overlap")
    assert not PairHertzMindlinLanes.fits(law, tangential_law(law, pair, 0.3, sliding="lammps"), pair, "overlap")
    wall = Pair.with_wall(Body(radius=0.03))
    wall_law = paper_law("hertz", wall, 0.75)
    assert not PairHertzMindlinLanes.fits(wall_law, tangential_law(wall_law, wall, 0.3), wall, "overlap")
    assert WallHertzMindlinLanes.fits(wall_law, tangential_law(wall_law, wall, 0.3), wall, "overlap")
    assert not WallHertzMindlinLanes.fits(law, tangential_law(law, pair, 0.3), pair, "overlap")
    assert not WallHertzMindlinLanes.fits(wall_law, tangential_law(wall_law, wall, 0.3, sliding="lammps"), wall,
                                          "overlap")  # fmt: skip
    linear = paper_law("linear", pair, 0.75, stiffness=2e6)
    assert not PairHertzMindlinLanes.fits(linear, tangential_law(linear, pair, 0.3), pair, "overlap")


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("name", PAIRS)
@pytest.mark.parametrize("spins", [(0.0, 0.0), (40.0, -25.0)])
def test_the_in_place_lanes_are_the_general_lanes(monkeypatch, name, integrator, spins):
    pair = PAIRS[name]
    if pair.b_is_fixed:
        spins = (spins[0], 0.0)  # (the wall or the fixed body takes none)
    fast = _run(pair, integrator, spins=spins)
    for lanes in (PairHertzMindlinLanes, WallHertzMindlinLanes):
        monkeypatch.setattr(lanes, "fits", staticmethod(lambda *args: False))
    general = _run(pair, integrator, spins=spins)
    np.testing.assert_array_equal(fast.steps_in_contact, general.steps_in_contact)
    for field in FIELDS:
        ours, theirs = getattr(fast, field), getattr(general, field)
        # δ = R − |d| loses the digits of |d| above δ: one ulp of |d| is ~1e-12 of δ at these overlaps
        np.testing.assert_allclose(ours, theirs, rtol=1e-10, atol=1e-12 * np.max(np.abs(theirs)), err_msg=field)
    assert np.ptp(fast.tangential_after) > 0.1  # the lanes do differ: sticking, sliding, rolling


@pytest.mark.parametrize("name", ["unequal", "wall"])
def test_ended_lanes_kept_frozen_change_no_digit(monkeypatch, name):
    """The in-place lanes drop their ended lanes only once they are an eighth of those held; until then
    those are kept frozen, at rest in contact with no force. Dropping them at every step gives the same,
    to the last digit."""
    import dtcalc.sim.oblique as oblique

    pair = PAIRS[name]
    law, angle, friction, dt, phase = _run(pair, "verlet", per_lane=False)
    tangential = tangential_law(law, pair, friction)
    frozen = []
    freeze = oblique.PairHertzMindlinLanes._freeze
    monkeypatch.setattr(oblique.PairHertzMindlinLanes, "_freeze", lambda self, lanes: (frozen.append(lanes.size),
                                                                                      freeze(self, lanes)))
    later = collide_oblique(law, tangential, pair, 0.5, angle, dt, onset_phase=phase)
    assert frozen  # (ended lanes were kept, frozen, before they were dropped)
    monkeypatch.setattr(oblique, "COMPACT_FROM", 1)
    at_once = collide_oblique(law, tangential, pair, 0.5, angle, dt, onset_phase=phase)
    for field in (*FIELDS, "steps_in_contact", "contact_duration"):
        np.testing.assert_array_equal(getattr(later, field), getattr(at_once, field), err_msg=field)
    assert np.unique(later.steps_in_contact).size > 5  # (the lanes do end at different steps)


def test_a_lane_among_others_is_that_lane_alone():
    pair = PAIRS["unequal"]
    law, angle, friction, dt, phase = _run(pair, "verlet", per_lane=False)
    together = collide_oblique(law, tangential_law(law, pair, friction), pair, 0.5, angle, dt, onset_phase=phase)
    for i in (0, 7, 13, 19):
        alone = collide_oblique(law, tangential_law(law, pair, friction[i]), pair, 0.5, angle[i], dt[i],
                                onset_phase=phase[i])  # fmt: skip
        for field in FIELDS:
            assert getattr(alone, field)[0] == pytest.approx(getattr(together, field)[i], rel=1e-13, abs=1e-18)
        assert alone.steps_in_contact[0] == together.steps_in_contact[i]


def test_jobs_run_as_lanes_of_one_call_are_each_jobs_own_run(monkeypatch):
    """collide_oblique_many: jobs of different bodies, laws, rules and frictions, pooled into shared lanes,
    give each job's own run to the last digit (and pool where their lanes are alike)."""
    import dtcalc.sim.oblique as oblique
    from dtcalc.sim.oblique import ObliqueJob, collide_oblique_many

    pairs = [*PAIRS.values(), Pair.with_wall(Body(radius=0.03)), Pair.with_wall(Body(radius=0.01, youngs=7e10)),
             Pair(Body(radius=0.004, youngs=3e9, density=1200.0), Body(radius=0.01))]  # fmt: skip
    jobs = []
    for i, pair in enumerate(pairs):
        for model, sliding in (("hertz", "liggghts"), ("hertz", "lammps"), ("linear", "liggghts")):
            law = paper_law(model, pair, 0.6 + 0.05 * i, stiffness=2e6 if model == "linear" else None)
            angles = np.linspace(0.0, 85.0, 18)
            jobs.append(ObliqueJob(law, tangential_law(law, pair, 0.2 + 0.05 * i, sliding=sliding), pair, 0.5 + 0.1 * i,
                                   angles, float(law.duration(0.5)) / (20 + 7 * i), spin_a=3.0 * i,
                                   onset_phase=np.linspace(0.0, 0.9, 18)))  # fmt: skip
    monkeypatch.setenv("DTCALC_WORKERS", "1")  # (the calls of this process: none shared out to workers)
    calls = []
    drive = oblique._drive
    monkeypatch.setattr(oblique, "_drive", lambda cls, members, progress: (calls.append(len(members)),
                                                                            drive(cls, members, progress))[1])
    pooled = collide_oblique_many(jobs)
    assert len(calls) < len(jobs) and max(calls) >= 4  # (the default law's pairs: one call)
    for job, result in zip(jobs, pooled, strict=True):
        own = collide_oblique(job.law, job.tangential, job.pair, job.velocity, job.angle, job.dt, spin_a=job.spin_a,
                              onset_phase=job.onset_phase)  # fmt: skip
        for name in result._fields:
            np.testing.assert_array_equal(getattr(result, name), getattr(own, name), err_msg=name)


def _jobs_of_many_lengths():
    """Jobs whose lanes span several octaves of length (steps from ΔT/8 to ΔT/300), pairs and walls."""
    from dtcalc.sim.oblique import ObliqueJob

    jobs = []
    for pair in (PAIRS["unequal"], Pair.with_wall(Body(radius=0.01))):
        law = paper_law("hertz", pair, 0.7)
        contact = float(law.duration(0.5))
        for friction in (0.1, 0.4):
            angles, dts = np.repeat([10.0, 45.0, 80.0], 6), contact / np.geomspace(8.0, 300.0, 18)
            jobs.append(ObliqueJob(law, tangential_law(law, pair, friction), pair, 0.5, angles, dts,
                                   onset_phase=np.tile([0.0, 0.5], 9)))  # fmt: skip
    return jobs


def test_calls_shared_out_among_worker_processes_give_the_same_results(monkeypatch):
    import dtcalc.sim.oblique_rounds as rounds
    from dtcalc.sim import processes
    from dtcalc.sim.oblique import collide_oblique_many

    jobs = _jobs_of_many_lengths()
    monkeypatch.setenv("DTCALC_WORKERS", "1")
    alone = collide_oblique_many(jobs)
    monkeypatch.setenv("DTCALC_WORKERS", "2")
    monkeypatch.setattr(rounds, "PARALLEL_FROM", 0.0)
    shared, share = [], processes.share
    monkeypatch.setattr(processes, "share", lambda function, items: shared.append(len(items)) or share(function, items))
    together = collide_oblique_many(jobs)
    processes.shutdown()
    assert shared and shared[0] >= 2  # the round's calls went to the workers' share-out
    for a, b in zip(alone, together, strict=True):
        for name in a._fields:
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_the_calls_of_one_kind_a_process_runs_are_merged_into_one(monkeypatch):
    """Lanes of many lengths (octaves apart) of one kind run as one engine call in one process, the longest
    lanes' steps carrying the shorter ones, and each job's results are its own run's to the last digit."""
    import dtcalc.sim.oblique as oblique
    from dtcalc.sim.oblique import collide_oblique_many

    jobs = _jobs_of_many_lengths()  # two kinds (the pair's, the wall's), each of lanes from ΔT/8 to ΔT/300
    monkeypatch.setenv("DTCALC_WORKERS", "1")
    calls = []
    drive = oblique._drive
    monkeypatch.setattr(oblique, "_drive", lambda cls, members, progress: (calls.append(cls),
                                                                            drive(cls, members, progress))[1])
    pooled = collide_oblique_many(jobs)
    assert sorted(c.__name__ for c in calls) == ["PairHertzMindlinLanes", "WallHertzMindlinLanes"]
    for job, result in zip(jobs, pooled, strict=True):
        own = collide_oblique(job.law, job.tangential, job.pair, job.velocity, job.angle, job.dt,
                              onset_phase=job.onset_phase)  # fmt: skip
        for name in result._fields:
            np.testing.assert_array_equal(getattr(result, name), getattr(own, name), err_msg=name)


def test_a_round_is_shared_out_so_that_no_process_waits_long_for_another():
    """The work of a round shared out among two processes: the costliest call to one, and the others, merged
    by kind, to the other as long as it carries less; every process's calls of a kind are one call."""
    from dtcalc.sim.oblique import PairHertzMindlinLanes, WallHertzMindlinLanes
    from dtcalc.sim.oblique_rounds import _shares, _work

    class Call:
        def __init__(self, lanes, steps):
            self.size, self.steps_needed = lanes, np.full(lanes, float(steps))
            self.longest, self.lane_steps = float(steps), float(lanes * steps)

    pair, wall = (PairHertzMindlinLanes, "verlet"), (WallHertzMindlinLanes, "verlet")
    calls = [(pair, [Call(3128, 9192)]), (pair, [Call(782, 4597)]), (pair, [Call(782, 2299)]),
             (pair, [Call(782, 1151)]), (wall, [Call(612, 9192)]), (wall, [Call(153, 4597)])]  # fmt: skip
    shares = _shares(calls, 2)
    assert [[(cls.__name__, sum(m.size for m in members)) for cls, members in share] for share in shares] == [
        [("PairHertzMindlinLanes", 3128)], [("PairHertzMindlinLanes", 2346), ("WallHertzMindlinLanes", 765)]
    ]
    loads = [sum(_work(cls, members) for cls, members in share) for share in shares]
    assert loads[1] < loads[0]  # (the longest call alone sets the round's time)
