"""verify, solve, oblique and figure with friction: the tangential error of a step (dtcalc/oblique_study.py)."""

import csv
import io
import json
import math

import numpy as np
import pytest
from conftest import STEEL

from dtcalc import hertz_step
from dtcalc.engine import contact_law
from dtcalc.oblique import collide_oblique, tangential_law
from dtcalc.oblique_study import Impact, reference, rigid_limit
from dtcalc.studies import Obliquity, onset_phase_values, solve, verify

HERTZ = ["hertz", "-r", "3cm", "-v", "0.5"]
KEYS = [
    "angle", "friction", "alpha_tangential", "alpha_tangential_mean", "tangential_impulse", "tangential_impulse_ref",
    "tangential_restitution", "rebound_angle",
    *(f"{b}_{q}{r}" for b in "ab" for q in ("velocity_normal", "velocity_tangential", "spin") for r in ("", "_ref")),
]  # fmt: skip


def test_verify_reports_the_tangential_error_beside_its_reference(dtcalc):
    run = dtcalc("verify", *HERTZ, "--angle", "10", "--friction", "0.3", "-i", "verlet", "-f", "json")
    data = json.loads(run.stdout)
    for key in KEYS:
        assert key in data, key
    assert data["tangential_judged"] is True
    alpha_t = abs(data["tangential_impulse"] - data["tangential_impulse_ref"]) / abs(data["tangential_impulse_ref"])
    assert data["alpha_tangential"] == pytest.approx(100 * alpha_t, rel=1e-12)
    assert 1.6 < data["alpha_tangential"] < 4.1  # at the paper's own step the spin is a few % off
    assert data["alpha_sim"] < 0.2  # while the normal error is 0.15 %
    assert data["alpha_judged"] == max(data["alpha_sim"], data["alpha_tangential"])
    assert data["a_spin"] == data["b_spin"] and data["a_spin"] < 0  # equal balls, turned alike
    assert data["reference_agreement"] < 1e-4
    # the bodies' momenta: equal and opposite in the centre-of-mass frame
    assert data["a_velocity_tangential"] == pytest.approx(-data["b_velocity_tangential"], rel=1e-12)
    assert run.exit_code == 0  # 2.7 % ≤ 5 %
    value = dtcalc("verify", *HERTZ, "--angle", "10", "--friction", "0.3", "-i", "verlet", "-f", "value").stdout
    assert float(value) == data["alpha_judged"]


def test_the_verdict_is_the_worse_of_the_two(dtcalc):
    # at the normal-only 5 % step the spin of a 15° impact is tens of percent off: exit 1
    run = dtcalc("verify", *HERTZ, "--dt", "34.4us", "--angle", "15", "--friction", "0.3", "-i", "verlet", "-f", "json")
    data = json.loads(run.stdout)
    assert data["alpha_sim"] < 5 < data["alpha_tangential"]
    assert run.exit_code == 1


def test_without_friction_nothing_tangential_is_judged_and_it_is_said(dtcalc, monkeypatch):
    monkeypatch.setenv("COLUMNS", "300")
    for command in (["verify", *HERTZ], ["solve", *HERTZ, "--onset-phases", "2"]):
        run = dtcalc(*command)
        assert "tangential response (friction, the spin a collision gives) was not judged" in run.stdout
        assert json.loads(dtcalc(*command, "-f", "json").stdout)["tangential_judged"] is False
    # an angle without friction only lowers the normal speed
    oblique = json.loads(dtcalc("verify", *HERTZ, "--angle", "60", "-f", "json").stdout)
    head_on = json.loads(dtcalc("verify", "hertz", "-r", "3cm", "-v", "0.25", "-f", "json").stdout)
    assert oblique["alpha_sim"] == pytest.approx(head_on["alpha_sim"], rel=1e-12)  # v·cos 60° = 0.25 to rounding
    assert oblique["tangential_judged"] is False


def test_the_tangential_error_is_the_spins_error():
    # J_t on a is m*·Δw_t and I·Δω = −r·J_t: the spin after errs by the same fraction as the impulse
    result = verify("hertz", STEEL, velocity=0.5, integrator="verlet", obliquity=Obliquity(angle=20.0, friction=0.3))
    data = result.as_dict()
    spin_error = abs(data["a_spin"] - data["a_spin_ref"]) / abs(data["a_spin_ref"]) * 100
    # equal to about 1 %: the torque's lever R − δ/2 follows the overlap, which the step resolves too
    assert spin_error == pytest.approx(data["alpha_tangential"], rel=1e-2)


@pytest.mark.slow
def test_solve_with_friction_meets_the_target_at_the_governing_angle():
    phases = 8
    result = solve("hertz", STEEL, velocity=0.5, onset_phases=phases, obliquity=Obliquity(friction=0.3))
    assert result.found and result.dt < result.dt_normal_only
    law = contact_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    angles = np.array(result.angles)
    contact = hertz_step(STEEL, velocity=0.5).contact_time
    refs = reference(law, tangential, STEEL, [Impact(0.5, float(a), 0.0, 0.0) for a in angles], contact)
    ref_impulse = np.array([float(r.result.tangential_impulse[0]) for r in refs])
    ref_normal = np.array([-float(r.result.normal_after[0]) for r in refs]) / (0.5 * np.cos(np.radians(angles)))

    def judged(dt):
        onsets = np.tile(onset_phase_values(phases), angles.size)
        r = collide_oblique(law, tangential, STEEL, 0.5, np.repeat(angles, phases), dt, onset_phase=onsets)
        # the normal error against the converged e_n where the tangential response is judged, eq 20 elsewhere
        e_n = r.restitution_sim.reshape(angles.size, phases)
        alpha = np.where(
            (ref_impulse != 0)[:, None],
            np.abs(e_n - ref_normal[:, None]) / ref_normal[:, None] * 100,
            r.alpha.reshape(angles.size, phases),
        )
        impulse = r.tangential_impulse.reshape(angles.size, phases)
        safe = np.where(ref_impulse != 0, np.abs(ref_impulse), 1.0)[:, None]
        alpha_t = np.where(ref_impulse[:, None] != 0, np.abs(impulse - ref_impulse[:, None]) / safe * 100, 0.0)
        return np.maximum(alpha, alpha_t).max(axis=1)

    at_dt, above = judged(result.dt), judged(result.dt_exceeds)
    assert at_dt.max() <= 5.0  # the step meets the target at every angle and phase
    assert result.dt_exceeds <= result.dt * 1.0011  # and at most 0.11 % more
    assert above.max() > 5.0  # exceeds it somewhere: at the governing angle
    assert above[list(angles).index(result.governing_angle)] == above.max()


def test_solve_with_friction_from_the_command_line(dtcalc):
    run = dtcalc("solve", *HERTZ, "--friction", "0.3", "--angles", "0,10,30", "--onset-phases", "2", "-f", "json")
    data = json.loads(run.stdout)
    assert run.exit_code == 0
    assert data["angles"] == [0.0, 10.0, 30.0] and data["governing_angle"] in data["angles"]
    assert data["dt"] < data["dt_normal_only"]
    assert data["tangential_judged"] is True


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["verify", *HERTZ, "--angle", "90"], "--angle"),
        (["verify", *HERTZ, "--angle", "-5"], "--angle"),
        (["verify", *HERTZ, "--friction", "-0.1"], "--friction"),
        (["solve", *HERTZ, "--friction", "0.3", "--angles", "0,95"], "--angles"),
        (["solve", *HERTZ, "--friction", "0.3", "--angles", "0,x"], "--angles"),
        (["verify", *HERTZ, "--sliding", "edem"], "--sliding"),
        (["oblique", *HERTZ], "--friction"),
    ],
)
def test_bad_oblique_input_is_one_line(dtcalc, args, named):
    run = dtcalc(*args)
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1
    assert named in run.stderr


def test_the_oblique_study(dtcalc):
    run = dtcalc("oblique", *HERTZ, "--friction", "0.3", "--angles", "0,20,70", "-f", "json")
    data = json.loads(run.stdout)
    assert [row["angle"] for row in data["angles"]] == [0.0, 20.0, 70.0]
    head_on, twenty, seventy = data["angles"]
    assert head_on["alpha_tangential"] is None and head_on["tangential_impulse"] == 0.0
    # at 70° the contact slides: near μ·(1 + e_n)·m*·v_n of the rigid impact, a few % more because the
    # overlap end's attractive pull near the end also rubs (μ·|Fⁿ|) and LIGGGHTS damps while the spring loads
    v_n = 0.5 * math.cos(math.radians(70.0))
    sliding = -0.3 * (1 + seventy["normal_restitution_ref"]) * v_n * STEEL.effective_mass
    assert 1.0 < seventy["tangential_impulse_ref"] / sliding < 1.04
    rigid = rigid_limit(STEEL, Impact(0.5, 70.0, 0.0, 0.0), 0.75, 0.3)
    assert rigid["sliding"] and seventy["tangential_impulse_rigid"] == rigid["tangential_impulse"]
    assert twenty["alpha_tangential"] > 0
    table = dtcalc("oblique", *HERTZ, "--friction", "0.3", "--angles", "0,20,70").stdout
    assert "conv." in table and "rigid" in table and max(len(line) for line in table.splitlines()) <= 80


def test_rigid_limit_sticks_below_and_slides_above_the_critical_angle():
    # tan θ = (7/2)·μ·(1 + e) separates sticking from sliding for solid spheres
    critical = math.degrees(math.atan(3.5 * 0.3 * 1.75))
    below, above = (rigid_limit(STEEL, Impact(1.0, critical + d, 0.0, 0.0), 0.75, 0.3) for d in (-1, 1))
    assert not below["sliding"] and above["sliding"]
    assert below["tangential_impulse"] == pytest.approx(
        -2 / 7 * STEEL.effective_mass * math.sin(math.radians(critical - 1))
    )


def test_figure_oblique_csv_and_png(dtcalc, tmp_path):
    run = dtcalc("figure", "oblique")
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert len(rows) == 18 and list(rows[0]) == [
        "angle",
        "alpha",
        "alpha_tangential",
        "psi1",
        "psi2",
        "psi2_ref",
        "psi2_rigid",
    ]
    # at solve's normal-only step the spin of a 5–20° impact is tens of percent off, the normal error ≤ 5 %
    small = [float(r["alpha_tangential"]) for r in rows if 5 <= float(r["angle"]) <= 20]
    assert min(small) > 10 and all(float(r["alpha"]) <= 5 for r in rows)
    pytest.importorskip("matplotlib")
    from dtcalc.plotting import draw_figure
    from dtcalc.studies import figure

    fig = draw_figure(figure("oblique"))
    left, right = fig.axes
    assert "θ (°)" in left.get_xlabel() and "(%)" in left.get_ylabel()
    assert "Ψ₁" in right.get_xlabel() and "Ψ₂" in right.get_ylabel()
    labels = [t.get_text() for t in right.get_legend().get_texts()]
    assert labels == ["simulated at the step", "converged in the step", "rigid body, Coulomb"]


def test_the_normal_error_of_an_oblique_impact_is_against_the_converged_collision(dtcalc):
    # with friction the converged e_n of a grazing impact departs from ζ (the normal turns): 0.722 at 85°;
    # judged against ζ that physics would be a 3.7 % "error" at any step, and no step would meet 3 %
    data = json.loads(
        dtcalc("verify", *HERTZ, "--angle", "85", "--friction", "0.3", "-i", "verlet", "-f", "json").stdout
    )
    assert data["normal_restitution_ref"] == pytest.approx(0.722, abs=0.001)
    assert data["alpha_eq20"] > 3.5 and data["alpha_sim"] < 0.1
    run = dtcalc(
        "solve", *HERTZ, "--friction", "0.3", "--angles", "60,85", "--error", "3", "--onset-phases", "2", "-f", "json"
    )
    assert run.exit_code == 0 and json.loads(run.stdout)["dt"] > 0
