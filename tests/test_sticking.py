"""Adhesive contacts that stick: at grazing angles the normal speed v·cos θ is small and an adhesive law
(LIGGGHTS ``cohesion sjkr``, LAMMPS ``pair granular … dmt`` / ``jkr``) captures. That is an outcome of the
collision, judged by whether the step under test gives the same outcome — never a whole-deck error.

The decks are written the way users write them (two spheres, friction, a cohesive or adhesive law), and the
engine cross-checks run each engine's own two-sphere collision at an angle dtcalc calls sticking (still in
contact long after) and at one it calls rebounding (the spheres part)."""

from __future__ import annotations

import json
import math
import os
import shlex
import subprocess
from pathlib import Path

import numpy as np
import pytest
from engines import ENGINE_ENV, LIGGGHTS, LMP, requires

from dtcalc.studies.sticking import sticking_errors

LAMMPS_TWO_SPHERES = """# Two glass beads, adhesive ({name}), with friction (LAMMPS pair granular)
units           si
atom_style      sphere
atom_modify     map array
boundary        f f f
newton          off
comm_modify     vel yes

region          box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box      1 box

create_atoms    1 single -0.0051 0 0 units box
create_atoms    1 single  0.0051 0 0 units box
set             type 1 diameter 0.01
set             type 1 density 2500
set             atom 1 vx 0.05
set             atom 2 vx -0.05

pair_style      granular
pair_coeff      * * {name} {coefficients}

timestep        {dt}
fix             1 all nve/sphere
thermo          100
run             20000
"""
TSUJI = "1e7 0.5 0.3 0.5 tangential mindlin NULL 1.0 0.5 damping tsuji"
# LAMMPS 2025 refuses tsuji damping on a cohesive normal model (src/GRANULAR/granular_model.cpp: "Cannot use tsuji
# model with a cohesive normal model"): its run takes mass_velocity damping, e ≈ 0.34
MASS_VELOCITY = "1e7 800 0.3 0.5 tangential mindlin NULL 1.0 0.5 damping mass_velocity"


def _two_spheres(name, dt="1.0e-6", coefficients=TSUJI):
    return LAMMPS_TWO_SPHERES.format(name=name, dt=dt, coefficients=coefficients)


SJKR_POWDER = """# Cohesive powder, LIGGGHTS cohesion sjkr, with friction
units si
atom_style granular
region reg block -0.01 0.01 -0.01 0.01 0 0.02 units box
create_box 1 reg
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
fix m5 all property/global cohesionEnergyDensity peratomtypepair 1 1e5
pair_style gran model hertz tangential history cohesion sjkr
pair_coeff * *
timestep 1e-6
fix gravi all gravity 9.81 vector 0 0 -1
fix pts all particletemplate/sphere 1 atom_type 1 density constant 1500 radius constant 1e-4
fix pdd all particledistribution/discrete 5 1 pts 1.0
fix ins all insert/pack seed 7 distributiontemplate pdd insert_every once overlapcheck yes &
    volumefraction_region 0.3 region reg
run 10
"""


def _check(dtcalc, tmp_path, text, name, *extra):
    path = tmp_path / name
    path.write_text(text)
    run = dtcalc("check", str(path), "-f", "json", "-q", *extra)
    assert run.exit_code in (0, 1), run.stderr
    assert "did not end" not in run.stderr and "Traceback" not in run.stderr
    (pair,) = json.loads(run.stdout)["pairs"]
    return pair, run


def _verified(dtcalc, pair):
    """What the pair's verify command prints (JSON): its judged error at the angle where it is worst."""
    run = dtcalc(*shlex.split(pair["verify_command"])[1:], "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout)


def _assert_sticks_at_grazing_angles(pair):
    # head on the collision rebounds (judged), at grazing angles it sticks: the angles that stick are the
    # largest ones (the smallest normal speeds), a run up to 85°, and none of them is left out
    assert pair["sticks"] is False and pair["judged"] is not None and pair["alpha"] > 0
    stuck = pair["stuck_angles"]
    assert stuck and stuck[-1] == 85.0 and stuck == [float(a) for a in range(int(stuck[0]), 90, 5)]
    assert not set(stuck) & set(pair["unconverged_angles"])
    assert pair["dt_solved"] is not None and pair["verify_command"] is not None


@pytest.mark.slow
@pytest.mark.parametrize("name", ["dmt", "jkr"])
def test_a_lammps_adhesive_two_sphere_deck_with_friction_is_judged_and_names_its_stuck_angles(
    dtcalc, tmp_path, name
):
    pair, run = _check(dtcalc, tmp_path, _two_spheres(name), f"in.{name}")
    _assert_sticks_at_grazing_angles(pair)
    # at the deck's fine step (over 200 steps per contact) the outcome is the converged one at every angle
    assert pair["steps_per_contact"] > 200 and pair["stuck_angles_deck_step"] == pair["stuck_angles"]
    assert pair["judged"] <= 5.0 and run.exit_code == 0
    assert _verified(dtcalc, pair)["rebound_error"] == pytest.approx(pair["rebound_error"], rel=1e-9)
    table = dtcalc("check", str(tmp_path / f"in.{name}"), "-q")
    assert "converged collision sticks at" in " ".join(table.stdout.split())


@pytest.mark.slow
def test_a_liggghts_sjkr_deck_with_friction_is_judged_and_names_its_stuck_angles(dtcalc, tmp_path):
    # (the deck ended with "the collision did not end within 33,000 steps", an option check had not)
    pair, _ = _check(dtcalc, tmp_path, SJKR_POWDER, "in.sjkr")
    _assert_sticks_at_grazing_angles(pair)
    assert pair["model"] == "hertz+sjkr"


@pytest.mark.slow
def test_a_step_that_changes_the_outcome_fails_at_that_angle(dtcalc, tmp_path):
    # the DMT beads at a coarse step, about 5 steps per contact: at the edge between sticking and rebounding the
    # step's collision rebounds where the converged one sticks; the step fails there, ε counted 100 %
    pair, run = _check(dtcalc, tmp_path, _two_spheres("dmt", dt="6e-4"), "in.coarse")
    assert pair["steps_per_contact"] < 6
    changed = set(pair["stuck_angles"]) ^ set(pair["stuck_angles_deck_step"])
    assert changed and min(changed) >= min(pair["stuck_angles"]) - 5.0  # (at the edge, not head on)
    assert pair["judged"] == 100.0 and pair["rebound_error"] == 100.0 and run.exit_code == 1
    verified = _verified(dtcalc, pair)  # (at the governing angle: the step's verify judges the outcome alike)
    assert verified["angle"] == pair["governing_angle"] and verified["rebound_error"] == 100.0
    table = " ".join(dtcalc("check", str(tmp_path / "in.coarse"), "-q").stdout.split())
    assert "changes the outcome at" in table and "counted as ε = 100 %" in table


def test_the_check_has_a_step_budget_as_verify_and_solve_have(dtcalc, tmp_path):
    path = tmp_path / "in.sjkr"
    path.write_text(SJKR_POWDER)
    tight = dtcalc("check", str(path), "--max-steps", "20", "-q")
    bad = dtcalc("check", str(path), "--max-steps", "0", "-q")
    # the contact needs about 48 steps at the deck's step: refused at once, naming the deck's timestep line
    assert tight.exit_code == 2 and tight.stdout == "" and tight.stderr.count("\n") == 1
    assert f"{path}:13: timestep 1e-06:" in tight.stderr and "budget of 20" in tight.stderr
    assert bad.exit_code == 2 and "--max-steps" in bad.stderr and bad.stderr.count("\n") == 1


def test_sticking_outcomes_are_judged_by_the_definition_of_the_rebound_error():
    # lanes: (step sticks, converged sticks) = both, step only, converged only, neither
    stuck = np.array([True, True, False, False])
    ref = np.array([True, False, True, False])
    given = np.array([7.0, 7.0, 7.0, 7.0])
    for out in sticking_errors(stuck, ref, given, given, given):
        # both stick: the same outcome (0); the step sticks where the converged collision rebounds: v′ = 0, so
        # |0 − v′(ref)|/|v′(ref)| = 100 %; the converged one sticks where the step rebounds: counted 100 %;
        # neither: the error as simulated
        assert list(out) == [0.0, 100.0, 100.0, 7.0]


# ---------------------------------------------------------------- the engines' own two-sphere runs


def _oblique_spheres(speed, angle, radius, gap=1e-9):
    """Positions and velocities of two equal spheres about to touch, relative speed ``speed`` at ``angle``."""
    theta = math.radians(angle)
    v = (0.5 * speed * math.cos(theta), 0.5 * speed * math.sin(theta))
    return [((-radius - gap, 0.0), v), ((radius + gap, 0.0), (-v[0], -v[1]))]


LMP_2025 = Path(os.environ.get("DTCALC_LAMMPS_2025", "/nonexistent/lmp"))  # (as tests/test_lammps_2025.py)


def _engine_gap(binary, tmp_path, deck, name):
    """Run ``deck`` in the engine; the surfaces' gap it printed at the end (m; < 0: still in contact)."""
    (tmp_path / name).write_text(deck)
    env = ENGINE_ENV
    if Path(binary) == LMP_2025:  # (its venv's lib/ for MPICH's libmpi)
        env = {**ENGINE_ENV, "LD_LIBRARY_PATH": f"{LMP_2025.parent.parent / 'lib'}:{env.get('LD_LIBRARY_PATH', '')}"}
    subprocess.run([str(binary), "-in", name, "-log", "none", "-screen", "none"], cwd=tmp_path, env=env,
                   check=True, timeout=300)  # fmt: skip
    return float((tmp_path / f"{name}.gap").read_text().split()[-1])


def _lammps_deck(law, radius, density, speed, angle, dt, steps, name):
    lines = [
        "units si", "atom_style sphere", "atom_modify map array", "boundary f f f", "newton off",
        "comm_modify vel yes", "region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box", "create_box 1 box",
    ]  # fmt: skip
    for k, ((x, y), (vx, vy)) in enumerate(_oblique_spheres(speed, angle, radius), start=1):
        lines += [f"create_atoms 1 single {x!r} {y!r} 0 units box",
                  f"set atom {k} diameter {2 * radius!r} density {density!r} vx {vx!r} vy {vy!r}"]  # fmt: skip
    lines += [
        "pair_style granular", f"pair_coeff * * {law}", f"neighbor {0.5 * radius!r} bin",
        "neigh_modify delay 0 every 1 check yes", "fix 1 all nve/sphere", f"timestep {dt!r}", "thermo 0",
        f"run {steps}", f"variable gap equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-{2 * radius!r}",
        f'print "${{gap}}" file {name}.gap',
    ]  # fmt: skip
    return "\n".join(lines) + "\n"


def _liggghts_deck(radius, density, speed, angle, dt, steps, name):
    lines = [
        "atom_style granular", "atom_modify map array", "boundary f f f", "newton off", "communicate single vel yes",
        "units si", "hard_particles yes", "region box block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box",
        "create_box 1 box", f"neighbor {0.5 * radius!r} bin", "neigh_modify delay 0",
        *(line for line in SJKR_POWDER.splitlines() if line.startswith("fix m")),
        "pair_style gran model hertz tangential history cohesion sjkr", "pair_coeff * *", f"timestep {dt!r}",
    ]  # fmt: skip
    for k, ((x, y), (vx, vy)) in enumerate(_oblique_spheres(speed, angle, radius), start=1):
        lines += [f"create_atoms 1 single {x!r} {y!r} 0", f"set atom {k} diameter {2 * radius!r} density {density!r}",
                  f"group g{k} id {k}", f"velocity g{k} set {vx!r} {vy!r} 0"]  # fmt: skip
    lines += [
        "fix integr all nve/sphere", "thermo 0", f"run {steps}",
        f"variable gap equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-{2 * radius!r}", f'print "${{gap}}" file {name}.gap',
    ]  # fmt: skip
    return "\n".join(lines) + "\n"


LONG_AFTER = 20  # contact times: a run still in contact then has stuck


def _stuck_and_rebounding(pair):
    """The largest angle dtcalc says sticks and the largest it says rebounds."""
    stuck = pair["stuck_angles"]
    return stuck[-1], stuck[0] - 5.0


@requires("lammps")
@pytest.mark.slow
@pytest.mark.parametrize("name", ["dmt", "jkr"])
def test_lammps_keeps_in_contact_where_dtcalc_says_it_sticks_and_parts_where_it_rebounds(
    dtcalc, tmp_path, name
):
    _assert_lammps_agrees(dtcalc, tmp_path, name, LMP, TSUJI)


@pytest.mark.lammps
@pytest.mark.slow
@pytest.mark.skipif(not LMP_2025.is_file(), reason=f"LAMMPS 2025 NOT INSTALLED ({LMP_2025}): no cross-check")
@pytest.mark.parametrize("name", ["dmt", "jkr"])
def test_lammps_2025_keeps_in_contact_where_dtcalc_says_it_sticks_and_parts_where_it_rebounds(
    dtcalc, tmp_path, name
):
    _assert_lammps_agrees(dtcalc, tmp_path, name, LMP_2025, MASS_VELOCITY)


def _assert_lammps_agrees(dtcalc, tmp_path, name, binary, coefficients):
    pair, _ = _check(dtcalc, tmp_path, _two_spheres(name, coefficients=coefficients), f"in.{name}")
    sticks, rebounds = _stuck_and_rebounding(pair)
    dt = pair["contact_time"] / 400
    steps = int(LONG_AFTER * pair["contact_time"] / dt)
    law = f"{name} {coefficients}"
    for angle, stays in ((sticks, True), (rebounds, False), (5.0, False)):
        deck = _lammps_deck(law, 0.005, 2500.0, 0.1, angle, dt, steps, f"in.{angle:g}")
        gap = _engine_gap(binary, tmp_path, deck, f"in.{angle:g}")
        assert (gap < 0) is stays, (angle, gap)


@requires("liggghts")
@pytest.mark.slow
def test_liggghts_keeps_in_contact_where_dtcalc_says_it_sticks_and_parts_where_it_rebounds(dtcalc, tmp_path):
    pair, _ = _check(dtcalc, tmp_path, SJKR_POWDER, "in.sjkr")
    sticks, rebounds = _stuck_and_rebounding(pair)
    speed = float(json.loads(dtcalc("check", str(tmp_path / "in.sjkr"), "-f", "json", "-q").stdout)["velocity"])
    dt = pair["contact_time"] / 400
    steps = int(LONG_AFTER * pair["contact_time"] / dt)
    for angle, stays in ((sticks, True), (rebounds, False), (5.0, False)):
        deck = _liggghts_deck(1e-4, 1500.0, speed, angle, dt, steps, f"in.{angle:g}")
        gap = _engine_gap(LIGGGHTS, tmp_path, deck, f"in.{angle:g}")
        assert (gap < 0) is stays, (angle, gap)


@pytest.mark.slow
def test_more_than_a_quarter_of_the_angles_left_out_makes_the_verdict_undefined(dtcalc, monkeypatch):
    # an angle left out is not a pass: a pair whose converged collision is found at fewer than three quarters of
    # its angles has no verdict (null, said, exit 3); up to a quarter left out it is judged at the others
    from dtcalc.check import tangential
    from dtcalc.studies.tangential import AngleJudge

    left_out = {"count": 0}

    def prepare(self):
        judge = yield from original(self)
        judge.converged_by_angle[: left_out["count"]] = False  # the first angles' references "did not converge"
        return judge

    original = AngleJudge.prepare
    monkeypatch.setattr(AngleJudge, "prepare", prepare)
    path = "tests/decks/cohesion.liggghts"
    assert tangential.UNDEFINED_FROM == 4
    results = {}
    for count in (1, 2):  # of 4 angles: a quarter, and a half
        left_out["count"] = count
        run = dtcalc("check", path, "--angles", "20,40,60,80", "-f", "json", "-q")
        results[count] = run
    quarter, half = results[1], results[2]
    assert quarter.exit_code in (0, 1), quarter.stderr
    (pair,) = json.loads(quarter.stdout)["pairs"]
    assert pair["unconverged_angles"] == [20.0] and pair["judged"] is not None
    assert half.exit_code == 3, half.stderr
    data = json.loads(half.stdout)
    (pair,) = data["pairs"]
    assert pair["unconverged_angles"] == [20.0, 40.0] and pair["judged"] is None and pair["rebound_error"] is None
    assert data["passed"] is None  # (the deck's verdict is undefined with it)
    assert "undefined" in half.stderr


class _NeverEnding:
    """Lanes whose contact never ends (the lane driver's protocol): each lane's stuck flag and step recorded."""

    def __init__(self, n):
        self.index = np.arange(n)
        self.stuck_at = np.zeros(n, dtype=np.int64)
        self._stuck = None

    count = property(lambda self: self.index.size)
    kick = drift = force = lambda self: None

    def ended(self, step):
        return None

    def stick(self, mask):
        self._stuck = mask

    def finish(self, done, step):
        assert self._stuck is not None and np.array_equal(done, self._stuck)  # (only stuck lanes end here)
        self.stuck_at[self.index[done]] = step
        self.index = self.index[~done]

    def check_finite(self, step):
        pass


def test_the_lane_driver_drops_each_lane_that_outlasts_its_own_patience_and_runs_the_others_on():
    from dtcalc.sim.lanes import STICK_AFTER, drive

    lanes = _NeverEnding(3)
    estimates = np.array([10.0, 40.0, 20.0])
    drive(lanes, "verlet", max_steps=10**6, steps_needed=estimates, stick="jkr")  # (no exception: each lane sticks)
    # a lane is stuck at the first step past STICK_AFTER times its own estimate, the others run on
    assert list(lanes.stuck_at) == [int(STICK_AFTER * e) + 1 for e in estimates]
