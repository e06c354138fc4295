"""The peak overlap δ_max and the peak normal force F_max of the simulated collision.

Chung & Ooi (2011, Granular Matter 13:643), benchmark tests 1 and 2: Hertz, glass (E = 48 GPa, ν = 0.20,
ρ = 2800 kg/m³), spheres of R = 10 mm; test 1 two identical spheres at 10 m/s each (20 m/s relative), whose
published Hertz values are δ_max = 274.1 µm and F_max = 10.70 kN; test 2 a sphere on a rigid wall (here at
10 m/s). The expected values are Hertz theory's, written out by hand below,

    δ_max = (15·m*·v²/(16·E*·√R*))^(2/5),   F_max = (4/3)·E*·√R*·δ_max^(3/2),

and the linear spring's undamped peak is v·√(m*/k) (its force v·√(m*·k)). A step Δt samples the peak within
Δt/2 of its time and its integrator errs by O((ω·Δt)²) (velocity Verlet) or O(ω·Δt) (explicit Euler):
the tolerances below are set by the step. LAMMPS (`fix nve/sphere`, the overlap printed at every step) gives
the same maximum at the same step, head-on and oblique.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from engines import LMP, LammpsRun, Sphere, _run, requires

from dtcalc import Body, Pair, Wall
from dtcalc.models import power_law, tsuji_eta  # LAMMPS' damping tsuji η(e), an input of the comparison
from dtcalc.models.tangential import tangential_law
from dtcalc.relations import paper_law
from dtcalc.sim import oblique
from dtcalc.sim.headon import HeadOnJob, collide, collide_many
from dtcalc.sim.oblique import collide_oblique

E, NU, RHO, R = 48e9, 0.20, 2800.0, 0.010  # Chung & Ooi's glass spheres
MASS = 4.0 / 3.0 * math.pi * R**3 * RHO
GLASS = Body(R, density=RHO, youngs=E, poisson=NU)
PHASES = np.linspace(0.0, 0.9, 10)


def hertz_peak(m_star, e_star, r_star, v):
    """(δ_max, F_max) of an undamped Hertz impact, by hand."""
    overlap = (15.0 * m_star * v**2 / (16.0 * e_star * math.sqrt(r_star))) ** 0.4
    return overlap, 4.0 / 3.0 * e_star * math.sqrt(r_star) * overlap**1.5


# test 1: two equal spheres, m* = m/2, R* = R/2, E* = E/(2(1 − ν²)); test 2: a rigid wall, m* = m, R* = R,
# E* = E/(1 − ν²)
TEST_1 = (Pair(GLASS), 20.0, MASS / 2.0, E / (2.0 * (1.0 - NU**2)), R / 2.0)
TEST_2 = (Pair(GLASS, Wall()), 10.0, MASS, E / (1.0 - NU**2), R)
CASES = {"test 1: two spheres": TEST_1, "test 2: a rigid wall": TEST_2}


def duration(overlap, v):
    """The Hertz contact duration 2.87·δ_max/v (s): what a step is a fraction of."""
    return 2.87 * overlap / v


def test_the_hand_formula_gives_chung_and_oois_published_values():
    overlap, force = hertz_peak(*TEST_1[2:], TEST_1[1])
    assert round(overlap * 1e6, 1) == 274.1
    assert round(force / 1e3, 2) == 10.70
    wall_overlap, wall_force = hertz_peak(*TEST_2[2:], TEST_2[1])
    assert round(wall_overlap * 1e6, 2) == 137.06  # half test 1's overlap …
    assert round(wall_force / 1e3, 2) == 10.70  # … at the same force


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
@pytest.mark.parametrize("fraction", [1e-2, 1e-3, 1e-4])
@pytest.mark.parametrize("integrator", ["verlet", "symplectic-euler", "euler"])
def test_the_undamped_hertz_peak_is_hertz_theorys(case, fraction, integrator):
    pair, v, m_star, e_star, r_star = CASES[case]
    overlap, force = hertz_peak(m_star, e_star, r_star, v)
    c = fraction  # Δt / contact duration
    tolerance = 5.0 * c if integrator == "euler" else (math.pi * c) ** 2
    result = collide(paper_law("hertz", pair, 1.0), v, c * duration(overlap, v), integrator=integrator,
                     onset_phase=PHASES, peaks=True)  # fmt: skip
    np.testing.assert_allclose(result.peak_overlap, overlap, rtol=tolerance)
    np.testing.assert_allclose(result.peak_normal_force, force, rtol=1.5 * tolerance)  # F ∝ δ^{3/2}


def test_the_linear_springs_undamped_peak_is_v_times_root_m_over_k():
    k, m_star, v = 2.0e6, 0.013, 0.7
    omega = math.sqrt(k / m_star)
    for c in (1e-2, 1e-3, 1e-4):  # Δt as a fraction of the half period π/ω
        dt = c * math.pi / omega
        result = collide(power_law("linear", k, 0.0, m_star, 1.0), v, dt, onset_phase=PHASES, peaks=True)
        sampled = (omega * dt) ** 2 / 8.0  # 1 − cos(ω·Δt/2): the peak lies within Δt/2 of a step
        np.testing.assert_allclose(result.peak_overlap, v * math.sqrt(m_star / k), rtol=2.0 * sampled)
        np.testing.assert_allclose(result.peak_normal_force, v * math.sqrt(m_star * k), rtol=2.0 * sampled)


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
@pytest.mark.parametrize("restitution", [0.9, 0.5, 0.2])
def test_with_damping_the_peak_is_below_the_undamped_one(case, restitution):
    pair, v, m_star, e_star, r_star = CASES[case]
    overlap, force = hertz_peak(m_star, e_star, r_star, v)
    result = collide(paper_law("hertz", pair, restitution), v, 1e-3 * duration(overlap, v), onset_phase=PHASES,
                     peaks=True)  # fmt: skip
    assert np.all(result.peak_overlap < overlap * (1.0 - 0.01 * (1.0 - restitution)))
    assert np.all(result.peak_normal_force < force)
    assert np.all(result.peak_overlap > 0.5 * overlap)  # (and a collision still)


def test_the_peak_is_kept_where_asked_for():
    law = paper_law("hertz", TEST_1[0], 0.6)
    plain, kept = (collide(law, 20.0, 1e-8, onset_phase=PHASES, peaks=p) for p in (False, True))
    assert np.all(np.isnan(plain.peak_overlap)) and np.all(np.isnan(plain.peak_normal_force))
    np.testing.assert_array_equal(plain.velocity_after, kept.velocity_after)  # (the collision itself the same)


def test_many_jobs_in_one_call_give_each_its_own_peak():
    law = paper_law("hertz", TEST_1[0], 0.6)
    jobs = [HeadOnJob(law, v, dt, onset_phase=PHASES, peaks=True) for v, dt in ((20.0, 1e-8), (3.0, 4e-8), (0.5, 2e-7))]
    for job, together in zip(jobs, collide_many(jobs), strict=True):
        alone = collide(job.law, job.velocity, job.dt, onset_phase=job.onset_phase, peaks=True)
        np.testing.assert_array_equal(together.peak_overlap, alone.peak_overlap)
        np.testing.assert_array_equal(together.peak_normal_force, alone.peak_normal_force)


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_the_in_place_lanes_peak_as_the_general_lanes(case, monkeypatch):
    # the default law's own lanes (PairHertzMindlinLanes, WallHertzMindlinLanes) against ObliqueLanes, which
    # writes the same formulas out plainly
    pair, v = CASES[case][:2]
    law = paper_law("hertz", pair, 0.6)
    tangential = tangential_law(law, pair, 0.3)
    angles = np.repeat([5.0, 30.0, 60.0, 80.0], PHASES.size)
    args = (law, tangential, pair, v, angles, 1e-7)
    fast = collide_oblique(*args, onset_phase=np.tile(PHASES, 4))
    for cls in (oblique.PairHertzMindlinLanes, oblique.WallHertzMindlinLanes):
        monkeypatch.setattr(cls, "fits", staticmethod(lambda *_: False))
    plain = collide_oblique(*args, onset_phase=np.tile(PHASES, 4))
    np.testing.assert_allclose(fast.peak_overlap, plain.peak_overlap, rtol=1e-12)
    np.testing.assert_allclose(fast.peak_normal_force, plain.peak_normal_force, rtol=1e-12)
    assert np.all(np.diff(fast.peak_overlap.reshape(4, -1).max(axis=1)) < 0)  # less of it the more oblique


def test_oblique_without_friction_peaks_as_head_on_at_the_normal_speed():
    pair, v = TEST_1[:2]
    law = paper_law("hertz", pair, 0.75)
    angles = np.array([0.0, 20.0, 50.0])
    result = collide_oblique(law, tangential_law(law, pair, 0.0), pair, v, angles, 2e-8)
    head_on = collide(law, v * np.cos(np.radians(angles)), 2e-8, peaks=True)
    np.testing.assert_array_equal(result.peak_overlap, head_on.peak_overlap)
    np.testing.assert_array_equal(result.peak_normal_force, head_on.peak_normal_force)


# ---------------------------------------------------------------- the commands

GLASS_OPTIONS = ("--radius", "10mm", "--density", "2800", "--youngs", "48GPa", "--poisson", "0.2")


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_verify_prints_the_peak_in_its_json_and_table(dtcalc, case):
    pair, v, m_star, e_star, r_star = CASES[case]
    overlap, force = hertz_peak(m_star, e_star, r_star, v)
    dt = 1e-3 * duration(overlap, v)
    wall = ("--wall",) if pair.is_wall else ()
    args = ("verify", "hertz", *GLASS_OPTIONS, *wall, "--restitution", "1", "-v", str(v), "--dt", repr(dt),
            "--integrator", "verlet", "--onset-phases", "8")  # fmt: skip
    run = dtcalc(*args, "--format", "json")
    assert run.exit_code == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["peak_overlap"] == pytest.approx(overlap, rel=(math.pi * 1e-3) ** 2)
    assert data["peak_overlap_fraction"] == pytest.approx(overlap / r_star, rel=(math.pi * 1e-3) ** 2)
    assert data["peak_normal_force"] == pytest.approx(force, rel=1.5 * (math.pi * 1e-3) ** 2)
    table = dtcalc(*args).stdout
    row = next(line for line in table.splitlines() if "peak overlap, largest" in line).split("│")
    assert row[4].strip() == "µm"
    assert float(row[3]) == pytest.approx(overlap * 1e6, rel=1e-5)
    assert any("peak normal force" in line and " N " in line for line in table.splitlines())


def test_verify_gives_no_peak_at_an_unstable_step(dtcalc):
    run = dtcalc("verify", "hertz", *GLASS_OPTIONS, "-v", "20", "--dt", "30us", "--format", "json")
    data = json.loads(run.stdout)
    assert data["stable"] is False
    assert data["peak_overlap"] is None and data["peak_normal_force"] is None


def test_verify_oblique_reports_the_frictional_collisions_peak(dtcalc):
    _, v, m_star, e_star, r_star = TEST_1
    overlap, _ = hertz_peak(m_star, e_star, r_star, v * math.cos(math.radians(30.0)))
    run = dtcalc("verify", "hertz", *GLASS_OPTIONS, "--restitution", "1", "-v", "20", "--dt", "40ns",
                 "--integrator", "verlet", "--friction", "0.3", "--angle", "30", "--format", "json")  # fmt: skip
    data = json.loads(run.stdout)
    assert data["tangential_judged"] is True
    # friction and a turning line of centres change the normal motion a little: within 1 % of Hertz at v_n
    assert data["peak_overlap"] == pytest.approx(overlap, rel=1e-2)
    assert data["peak_overlap"] != pytest.approx(overlap, rel=1e-6)  # (the frictional engine's own, not head-on)


@pytest.mark.slow
def test_oblique_reports_each_angles_peak_and_the_largest(dtcalc):
    _, v, m_star, e_star, r_star = TEST_1
    args = ("oblique", "hertz", *GLASS_OPTIONS, "--restitution", "1", "-v", "20", "--friction", "0.3",
            "--dt", "40ns", "--angles", "0,30,60")  # fmt: skip
    data = json.loads(dtcalc(*args, "--format", "json").stdout)
    by_angle = [row["peak_overlap"] for row in data["angles"]]
    for row in data["angles"]:
        overlap, _ = hertz_peak(m_star, e_star, r_star, v * math.cos(math.radians(row["angle"])))
        # Hertz at the normal speed head-on; oblique, the line of centres turns during the contact and takes some
        # of the normal motion away (2 % at 60° here)
        assert overlap * 0.95 < row["peak_overlap"] < overlap * (1.0 + (math.pi * 40e-9 / duration(overlap, v)) ** 2)
        assert row["peak_overlap_fraction"] == pytest.approx(row["peak_overlap"] / r_star, rel=1e-12)
    assert data["peak_overlap"] == max(by_angle) and data["peak_angle"] == 0.0
    table = dtcalc(*args).stdout
    assert f"Peak overlap δ_max = {max(by_angle) * 1e6:.4g} µm" in table


@pytest.mark.slow
def test_check_reports_each_pairs_head_on_peak(checked):
    data = json.loads(checked("tests/decks/restart.liggghts", "--format", "json").stdout)
    (pair,) = data["pairs"]
    assert pair["peak_overlap"] > 0 and pair["peak_normal_force"] > 0
    assert pair["peak_overlap_fraction"] == pytest.approx(pair["peak_overlap"] / (pair["radius_a"] / 2), rel=1e-12)
    assert data["governing"]["peak_overlap"] == pair["peak_overlap"]
    table = checked("tests/decks/restart.liggghts").stdout
    assert f"δ_max = {pair['peak_overlap'] * 1e6:.4g} µm" in table


def test_check_peak_is_that_of_the_verify_command_it_prints(checked, dtcalc):
    data = json.loads(checked("tests/decks/mill.liggghts", "--format", "json").stdout)
    head_on = [pair for pair in data["pairs"] if "--angle" not in pair["verify_command"]]  # (the others: oblique)
    assert len(head_on) >= 2
    for pair in head_on:
        words = pair["verify_command"].split()[1:]
        again = json.loads(dtcalc(*words, "--format", "json").stdout)
        assert again["peak_overlap"] == pytest.approx(pair["peak_overlap"], rel=1e-12)
        assert again["peak_normal_force"] == pytest.approx(pair["peak_normal_force"], rel=1e-12)


def test_an_lj_deck_says_its_peak_in_its_own_units(checked):
    table = checked("tests/decks/lj.liggghts").stdout
    line = " ".join(table.split("peak overlap, head-on")[1].split("\n")[:3])
    assert " σ (" in line and "ε/σ" in line and "µm" not in line


# ---------------------------------------------------------------- LAMMPS


def lammps_overlaps(tmp_path: Path, runs: list[LammpsRun]) -> list[np.ndarray]:
    """The overlap R_a + R_b − |x_b − x_a| of the two spheres of each run at the end of every step (and at its
    start), as LAMMPS prints it: all runs in one process."""
    decks = []
    for k, run in enumerate(runs):
        a, b = run.spheres
        extra = (
            f"variable overlap equal {a.radius + b.radius!r}-sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)\n"
            f'fix overlaps all print 1 "$(v_overlap:%.17g)" file overlaps-{k}.txt screen no title ""\n'
        )
        decks.append(run.deck(tmp_path / f"result-{k}.txt").replace("thermo_style", extra + "thermo_style", 1))
    _run(LMP, tmp_path, "clear\n".join(decks), "in.peak", screen=True)
    return [np.array((tmp_path / f"overlaps-{k}.txt").read_text().split(), dtype=float) for k in range(len(runs))]


def spheres(pair, va, vb) -> tuple:
    """a at −R_a and b at +R_b on x (touching), moving in the xy plane."""
    return (
        Sphere(pair.a.radius, pair.a.density, (-pair.a.radius, 0.0, 0.0), (*va, 0.0)),
        Sphere(pair.b.radius, pair.b.density, (pair.b.radius, 0.0, 0.0), (*vb, 0.0)),
    )


@requires("lammps")
def test_lammps_peaks_at_the_same_overlap_head_on(tmp_path):
    # Chung and Ooi's test 1, undamped and damped (LAMMPS' damping tsuji, the same force form as eq 14); the
    # undamped one beside its published 274.1 µm
    pair = TEST_1[0]
    m, k = pair.effective_mass, 4.0 / 3.0 * pair.effective_modulus * math.sqrt(pair.effective_radius)
    cases = [(1.0, "damping velocity", paper_law("hertz", pair, 1.0))]
    cases += [(e, "damping tsuji", power_law("hertz", k, tsuji_eta(e) * math.sqrt(m * k), m, e)) for e in (0.8, 0.4)]
    runs, ours = [], []
    for e, damping, law in cases:
        for dt in (4e-7, 1e-7, 2e-8):
            result = collide(law, 20.0, dt, peaks=True)
            ours.append(float(result.peak_overlap[0]))
            second = 0.0 if e == 1.0 else e  # damping velocity: η = 0; damping tsuji: e
            coeff = f"hertz/material {E!r} {second!r} {NU!r} tangential linear_nohistory 0 0 {damping}"
            lines = ("pair_style granular", f"pair_coeff * * {coeff}")
            steps = int(result.steps_in_contact[0]) + 5
            runs.append(LammpsRun(lines, spheres(pair, (10.0, 0.0), (-10.0, 0.0)), dt, steps))
    theirs = [float(np.max(o)) for o in lammps_overlaps(tmp_path, runs)]
    np.testing.assert_allclose(ours, theirs, rtol=1e-9)
    assert round(theirs[2] * 1e6, 1) == 274.1


@requires("lammps")
@pytest.mark.parametrize(("e", "mu", "angle"), [(0.6, 0.5, 10.0), (0.6, 0.1, 40.0), (0.9, 0.3, 70.0)])
def test_lammps_peaks_at_the_same_overlap_oblique(tmp_path, e, mu, angle):
    # LAMMPS' pair granular with tangential mindlin (src/GRANULAR/pair_granular.cpp), as test_oblique matches it
    pair = TEST_1[0]
    m, k = pair.effective_mass, 4.0 / 3.0 * pair.effective_modulus * math.sqrt(pair.effective_radius)
    law = power_law("hertz", k, tsuji_eta(e) * math.sqrt(m * k), m, e)
    tangential = tangential_law(law, pair, mu, sliding="lammps", damping=0.5 * law.damping)
    coeff = f"hertz/material {E!r} {e!r} {NU!r} tangential mindlin NULL 0.5 {mu!r} damping tsuji"
    va = (10.0 * math.cos(math.radians(angle)), 10.0 * math.sin(math.radians(angle)))
    runs, ours = [], []
    for dt in (2e-7, 5e-8):
        result = collide_oblique(law, tangential, pair, 20.0, angle, dt)
        ours.append(float(result.peak_overlap[0]))
        lines = ("pair_style granular", f"pair_coeff * * {coeff}")
        runs.append(LammpsRun(lines, spheres(pair, va, (-va[0], -va[1])), dt, int(result.steps_in_contact[0]) + 5))
    theirs = [float(np.max(o)) for o in lammps_overlaps(tmp_path, runs)]
    np.testing.assert_allclose(ours, theirs, rtol=1e-9)
