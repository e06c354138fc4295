"""verify, solve, oblique and figure with friction: the tangential error of a step (dtcalc/studies/tangential.py)."""

import csv
import io
import json
import math

import numpy as np
import pytest
from conftest import STEEL

from dtcalc import hertz_step
from dtcalc.models.tangential import tangential_law
from dtcalc.relations import paper_law
from dtcalc.sim.oblique import collide_oblique
from dtcalc.studies import Obliquity, onset_phase_values, solve, verify
from dtcalc.studies.tangential import Impact, reference, rigid_limit

HERTZ = ["hertz", "-r", "3cm", "-v", "0.5"]
KEYS = [
    "angle", "friction", "alpha_tangential", "alpha_tangential_mean", "tangential_impulse", "tangential_impulse_ref",
    "tangential_restitution", "rebound_angle", "spin_error", "normal_impulse_ref", "rebound_error",
    "rebound_error_mean", "tangential_criterion", "governing_measure",
    *(f"{b}_{q}{r}" for b in "ab" for q in ("velocity_normal", "velocity_tangential", "spin") for r in ("", "_ref")),
]  # fmt: skip


def test_verify_reports_the_tangential_error_beside_its_reference(dtcalc):
    run = dtcalc("verify", *HERTZ, "--angle", "10", "--friction", "0.3", "-i", "verlet", "-f", "json")
    data = json.loads(run.stdout)
    for key in KEYS:
        assert key in data, key
    assert data["tangential_judged"] is True
    # α_t: the error of the tangential impulse on the Coulomb scale μ·|J_n(ref)|
    delta = abs(data["tangential_impulse"] - data["tangential_impulse_ref"])
    assert data["alpha_tangential"] == pytest.approx(100 * delta / (0.3 * abs(data["normal_impulse_ref"])), rel=1e-12)
    # J_n(ref) = m*·(w_n,after − v_n): the normal impulse on a
    v_n = 0.5 * math.cos(math.radians(10))
    j_n = STEEL.effective_mass * (-data["normal_restitution_ref"] * v_n - v_n)
    assert data["normal_impulse_ref"] == pytest.approx(j_n, rel=1e-12)
    # the spin error is the relative error of the impulse, reported, not judged
    assert data["spin_error"] == pytest.approx(100 * delta / abs(data["tangential_impulse_ref"]), rel=1e-12)
    assert 1.6 < data["spin_error"] < 4.1  # at the paper's own step the spin is a few % off
    assert data["alpha_tangential"] < 0.2  # a small fraction of what friction can do
    assert data["alpha_sim"] < 0.2  # and the normal error is 0.15 %
    assert data["alpha_judged"] == max(data["alpha_sim"], data["rebound_error"])  # (ε: tests/test_rebound.py)
    assert data["a_spin"] == data["b_spin"] and data["a_spin"] < 0  # equal balls, turned alike
    assert data["reference_agreement"] < 1e-4
    # the bodies' momenta: equal and opposite in the centre-of-mass frame
    assert data["a_velocity_tangential"] == pytest.approx(-data["b_velocity_tangential"], rel=1e-12)
    assert run.exit_code == 0  # 2.7 % ≤ 5 %
    value = dtcalc("verify", *HERTZ, "--angle", "10", "--friction", "0.3", "-i", "verlet", "-f", "value").stdout
    assert float(value) == data["alpha_judged"]


def test_the_verdict_is_the_worse_of_the_two(dtcalc):
    # at the normal-only 5 % step a 20° impact's tangential impulse is 5.5 % of μ·|J_n| off (the spin 39 %): by the
    # Coulomb criterion, exit 1
    run = dtcalc(
        "verify", *HERTZ, "--dt", "34.4us", "--angle", "20", "--friction", "0.3", "-i", "verlet", "--onset-phases",
        "64", "--tangential-criterion", "coulomb", "-f", "json",
    )  # fmt: skip
    data = json.loads(run.stdout)
    assert data["alpha_sim"] < 5 < data["alpha_tangential"] < data["spin_error"]
    assert run.exit_code == 1


def test_the_tangential_error_is_bounded_head_on_where_the_spin_error_diverges(dtcalc):
    # at a fixed 5 µs step the relative error of the impulse grows as θ → 0 (10 % at 1°); α_t does not
    data = json.loads(
        dtcalc("oblique", *HERTZ, "--friction", "0.3", "--dt", "5us", "--angles", "0,1,2,5,10", "-f", "json").stdout
    )
    rows = {row["angle"]: row for row in data["angles"]}
    assert rows[0.0]["alpha_tangential"] == 0.0 and rows[0.0]["spin_error"] is None
    assert rows[1.0]["spin_error"] > 10 > rows[2.0]["spin_error"] > 5 > rows[5.0]["spin_error"] > 1.8
    assert all(rows[a]["alpha_tangential"] < 0.13 for a in (1.0, 2.0, 5.0, 10.0))


def test_the_tangential_error_reads_off_the_normalised_recoil():
    # α_t = (2/7)·100·|ΔΨ₂|, Ψ₂ = w_after/(μ(1 + e_n)v_n) (Maw, Barber and Fawcett): for solid spheres the
    # contact point's slip changes by (7/2)·J_t/m*, and μ(1 + e_n)v_n·m* = μ|J_n|
    from dtcalc.studies.tangential import slip_velocity

    for angle, dt in ((5.0, 5e-6), (20.0, 2.5e-5), (60.0, 1e-5)):
        data = verify(
            "hertz", STEEL, velocity=0.5, integrator="verlet", dt=dt, obliquity=Obliquity(angle=angle, friction=0.3)
        ).as_dict()
        v_n = 0.5 * math.cos(math.radians(angle))
        scale = 0.3 * (1 + data["normal_restitution_ref"]) * v_n
        w = slip_velocity(STEEL, data["a_velocity_tangential"] * 2, data["a_spin"], data["b_spin"])
        w_ref = slip_velocity(STEEL, data["a_velocity_tangential_ref"] * 2, data["a_spin_ref"], data["b_spin_ref"])
        # to 0.1 %: the torque's lever arm R − δ/2 follows the overlap, the slip after is read with R
        assert data["alpha_tangential"] == pytest.approx(2 / 7 * 100 * abs(w - w_ref) / scale, rel=1e-3)


@pytest.mark.slow  # (the longest of the quick round)
def test_an_unconverged_reference_is_said_and_gives_no_verdict(dtcalc):
    # LAMMPS' mindlin rule jumps with the step: the reference's halvings disagree by over 1 % of μ·|J_n|, so α_t
    # (the Coulomb criterion) has no verdict; the rebound's halvings agree to 0.84 % of |v′|, within 1 %
    args = (
        "verify", *HERTZ, "--sliding", "lammps", "--angle", "25", "--dt", "20ns", "--friction", "0.3", "-i", "verlet",
        "--tangential-criterion", "coulomb",
    )  # fmt: skip
    run = dtcalc(*args, "-f", "json")
    data = json.loads(run.stdout)
    assert run.exit_code == 3
    assert data["reference_converged"] is False and data["reference_agreement"] > 0.01
    assert data["alpha_tangential"] is None and data["alpha_judged"] is None and data["passed"] is False
    assert "converged collision was not found" in run.stderr and run.stderr.count("was not found") == 1
    table = dtcalc(*args).stdout
    assert "NOT converged" in table and "(converged)" not in table
    by_rebound = json.loads(dtcalc(*args[:-2], "-f", "json").stdout)
    assert 0.005 < by_rebound["reference_rebound_agreement"] < 0.01 and by_rebound["reference_converged"] is True
    assert by_rebound["alpha_tangential"] is None and by_rebound["alpha_judged"] == by_rebound["rebound_error"]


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
    assert spin_error == pytest.approx(data["spin_error"], rel=1e-2)


def _judge(result, phases, criterion="rebound"):
    """max(α, ε) (``criterion`` coulomb: max(α, α_t)) at each step of ``dts`` (rows) and angle (columns), as solve
    judges it, independently."""
    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    angles = np.array(result.angles)
    contact = hertz_step(STEEL, velocity=0.5).contact_time
    refs = reference(law, tangential, STEEL, [Impact(0.5, float(a), 0.0, 0.0) for a in angles], contact)
    ref_impulse = np.array([float(r.result.tangential_impulse[0]) for r in refs])
    v_n = 0.5 * np.cos(np.radians(angles))
    ref_normal = np.array([-float(r.result.normal_after[0]) for r in refs]) / v_n
    coulomb = 0.3 * STEEL.effective_mass * (1 + ref_normal) * v_n  # μ·|J_n(ref)|

    def judged(dts):
        dts = np.atleast_1d(dts)
        n_d, n_a = dts.size, angles.size
        onsets = np.tile(onset_phase_values(phases), n_d * n_a)
        r = collide_oblique(
            law, tangential, STEEL, 0.5, np.tile(np.repeat(angles, phases), n_d), np.repeat(dts, n_a * phases),
            onset_phase=onsets,
        )  # fmt: skip
        # the normal error against the converged e_n where the tangential response is judged, eq 20 head-on
        e_n = r.restitution_sim.reshape(n_d, n_a, phases)
        alpha = np.where(
            (ref_impulse != 0)[None, :, None],
            np.abs(e_n - ref_normal[None, :, None]) / ref_normal[None, :, None] * 100,
            r.alpha.reshape(n_d, n_a, phases),
        )
        impulse = r.tangential_impulse.reshape(n_d, n_a, phases)
        alpha_t = np.abs(impulse - ref_impulse[None, :, None]) / coulomb[None, :, None] * 100
        # ε: the relative velocity after, along n₀ and t₀, against the converged one's (head-on: eq 20's α)
        after = np.stack([r.normal_after, r.tangential_after]).reshape(2, n_d, n_a, phases)
        after_ref = np.array([[float(x.result.normal_after[0]), float(x.result.tangential_after[0])] for x in refs]).T
        change = np.linalg.norm(after - after_ref[:, None, :, None], axis=0)
        epsilon = change / np.linalg.norm(after_ref, axis=0)[None, :, None] * 100
        epsilon = np.where((ref_impulse != 0)[None, :, None], epsilon, alpha)
        return np.maximum(alpha, alpha_t if criterion == "coulomb" else epsilon).max(axis=2)

    return judged


@pytest.mark.slow
@pytest.mark.parametrize("criterion", ["rebound", "coulomb"])
def test_solve_with_friction_meets_the_target_at_every_grid_step_below(criterion):
    phases = 8
    obliquity = Obliquity(friction=0.3, criterion=criterion)
    result = solve("hertz", STEEL, velocity=0.5, onset_phases=phases, obliquity=obliquity)
    assert result.found and result.dt < result.dt_normal_only
    judged = _judge(result, phases, criterion)
    (above,) = judged(result.dt_exceeds)
    assert result.dt_exceeds / result.dt == pytest.approx(1.005, rel=1e-9)  # the next step of the 0.5 % grid
    assert above.max() > 5.0  # exceeds it somewhere: at the governing angle
    assert above[list(result.angles).index(result.governing_angle)] == above.max()
    # the promise: the answer and every step of the 0.5 % grid below it, down to the scan's start, within 5 %
    count = round(math.log(result.dt / result.scan_start) / math.log(1.005)) + 1
    grid = result.scan_start * 1.005 ** np.arange(count)
    assert grid[-1] == pytest.approx(result.dt, rel=1e-9) and result.scan_start <= result.dt / 2 * 1.0051
    assert judged(grid).max() <= 5.0


@pytest.mark.slow
def test_small_angles_change_solves_answer_only_as_physics_does():
    # with α_t on the Coulomb scale the smallest angle of the grid no longer governs: angles below 5° (where the
    # relative error of the impulse diverges) change the answer little (before: 1.97 µs → 0.41 µs with 0.5°)
    phases = 8
    default = solve("hertz", STEEL, velocity=0.5, onset_phases=phases, obliquity=Obliquity(friction=0.3))
    fine = solve(
        "hertz", STEEL, velocity=0.5, onset_phases=phases, obliquity=Obliquity(friction=0.3),
        angles=[0.1, 0.5, 1, 2, *range(0, 90, 5)],
    )  # fmt: skip
    assert fine.dt == pytest.approx(default.dt, rel=0.05)
    assert fine.governing_angle >= 5


def test_solve_with_friction_from_the_command_line(dtcalc):
    run = dtcalc("solve", *HERTZ, "--friction", "0.3", "--angles", "0,10,30", "--onset-phases", "2", "-f", "json")
    data = json.loads(run.stdout)
    assert run.exit_code == 0
    assert data["angles"] == [0.0, 10.0, 30.0] and data["governing_angle"] in data["angles"]
    assert data["dt"] <= data["dt_normal_only"] and data["tangential_criterion"] == "rebound"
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
    # head-on nothing tangential happens, at any step: α_t is 0 (the spin error, of a zero impulse, undefined)
    assert head_on["alpha_tangential"] == 0.0 and head_on["tangential_impulse"] == 0.0
    assert head_on["spin_error"] is None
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


@pytest.mark.slow
def test_figure_oblique_csv_and_png(dtcalc, tmp_path):
    run = dtcalc("figure", "oblique")
    rows = list(csv.DictReader(io.StringIO(run.stdout)))
    assert len(rows) == 18 and list(rows[0]) == [
        "angle",
        "alpha",
        "alpha_tangential",
        "spin_error",
        "psi1",
        "psi2",
        "psi2_ref",
        "psi2_rigid",
        "rebound_error",  # the judged measure, appended: the columns before it keep their places
    ]
    assert float(rows[0]["angle"]) == 0.0 and float(rows[0]["rebound_error"]) == float(rows[0]["alpha"])  # eq 20's α
    assert all(float(r["rebound_error"]) != float(r["alpha"]) for r in rows if float(r["angle"]) >= 45)
    # at solve's normal-only step the spin of a 5–20° impact is over 10 % off, the normal error ≤ 5 %; on the
    # Coulomb scale the tangential impulse is 0.4–3.4 % off (touching start)
    small = [r for r in rows if 5 <= float(r["angle"]) <= 20]
    assert min(float(r["spin_error"]) for r in small) > 10 and all(float(r["alpha"]) <= 5 for r in rows)
    assert max(float(r["alpha_tangential"]) for r in small) < 5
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


def test_the_normal_error_is_never_negative_where_the_bodies_still_close_along_the_first_normal(dtcalc):
    # in.pour.2d's grains at 85°: over the long, soft contact the line of centres turns so far that the
    # converged collision still closes along the first normal (e_n,ref < 0); α against it is |Δe|/|e_ref|
    grains = ["--radius", "0.25", "--density", "1", "--radius-b", "0.25", "--density-b", "1", "--damping",
              "viscoelastic", "--damping-coefficient", "100", "--stiffness", "4000", "--velocity", "10", "--dt",
              "0.001", "-i", "verlet", "--onset-phases", "16", "--friction", "0.5", "--angle", "85", "--tangential",
              "mindlin", "--tangential-damping-ratio", "0", "--sliding", "gran", "--tangential-stiffness", "1142.857"]
    data = json.loads(dtcalc("verify", "hertz", *grains, "-f", "json").stdout)
    ref, sim = data["normal_restitution_ref"], data["restitution_sim"]
    assert ref < 0 and sim < 0
    assert data["alpha_sim"] == pytest.approx(abs(sim - ref) / abs(ref) * 100.0, rel=1e-9) and data["alpha_sim"] > 0
    assert data["alpha_sim_mean"] >= 0


def test_a_cohesive_collision_that_turns_back_while_in_contact_is_found_stuck_at_once(dtcalc):
    # in.pour.flatwall's JKR grains head on at 24.5·cos 70° σ/τ: they move apart, and turn back together still in
    # contact, so they can never part (the energy only falls, the attraction rises outward up to the neck's end);
    # found there, not after 50 times the contact's estimated steps (400,000 at the reference's ΔT/8000)
    grains = ["jkr", "--radius", "0.25", "--density", "1", "--youngs", "1000", "--radius-b", "0.25", "--density-b",
              "1", "--youngs-b", "1000", "--damping", "viscoelastic", "--damping-coefficient", "50", "--stiffness",
              "732.6007326007326", "--surface-energy", "10", "--dt", "0.001", "-q"]  # fmt: skip
    run = dtcalc("verify", *grains, "--velocity", str(24.49489742783178 * math.cos(math.radians(70.0))))
    assert run.exit_code == 3 and run.stdout == "" and run.stderr.count("\n") == 1  # (no verdict: exit 3)
    assert "the bodies turned back towards each other after" in run.stderr
    assert "stick at this impact speed" in run.stderr
    steps = int(run.stderr.split("after ")[1].split(" steps")[0].replace(",", ""))
    assert steps < 3 * 8000


@pytest.mark.slow
def test_an_oblique_impact_of_a_cohesive_law_is_judged_where_its_head_on_collision_sticks(dtcalc):
    # in.pour.flatwall's JKR grains at 70°: at the normal speed v·cos θ the head-on collision sticks (no rebound,
    # no converged restitution), the oblique one separates, and is judged against its own converged collision
    grains = ["jkr", "--radius", "0.25", "--density", "1", "--youngs", "1000", "--radius-b", "0.25", "--density-b",
              "1", "--youngs-b", "1000", "--damping", "viscoelastic", "--damping-coefficient", "50", "--stiffness",
              "732.6007326007326", "--surface-energy", "10", "--dt", "0.001", "-i", "verlet", "--onset-phases", "16",
              "-q"]  # fmt: skip
    oblique = dtcalc("verify", *grains, "--velocity", "24.49489742783178", "--friction", "0.5", "--angle", "70",
                     "--tangential", "mindlin", "--tangential-damping-ratio", "1", "--sliding", "lammps",
                     "--tangential-stiffness", "800", "-f", "json")  # fmt: skip
    data = json.loads(oblique.stdout)
    assert data["restitution_converged"] is None and data["reference_converged"] is True  # (none head-on)
    assert data["alpha_tangential"] == pytest.approx(80.319, abs=0.001)  # check's α_t of the pair (the worst, 70°)


def _recorder():
    calls = []
    return calls, lambda fraction, lane_steps: calls.append((fraction, lane_steps))


@pytest.mark.parametrize("angle", [0.0, 10.0])
def test_verify_reports_progress_over_every_integrator(angle):
    # one bar over the reference and all three integrators, its estimate counting steps, not lanes
    calls, progress = _recorder()
    obliquity = Obliquity(angle=angle, friction=0.3)
    verify("hertz", STEEL, velocity=0.5, dt=1e-7, onset_phases=4, obliquity=obliquity, progress=progress)
    fractions = [f for f, _ in calls]
    assert fractions[0] == 0.0 and fractions[-1] == 1.0 and fractions == sorted(fractions)
    steps = hertz_step(STEEL, velocity=0.5 * math.cos(math.radians(angle))).contact_time / 1e-7 * 4
    assert calls[0][1] >= 3 * steps * 0.9  # three integrators' lane steps at least
    assert len(set(fractions)) >= 4


def test_solve_with_friction_reports_progress():
    calls, progress = _recorder()
    solve(
        "hertz", STEEL, velocity=0.5, onset_phases=2, obliquity=Obliquity(friction=0.3), angles=[10, 40],
        progress=progress,
    )  # fmt: skip
    fractions = [f for f, _ in calls]
    assert fractions[-1] == 1.0 and fractions == sorted(fractions) and len(set(fractions)) > 5


def test_a_judgement_run_in_the_round_of_its_references_is_the_judgement_run_after_them():
    """``lockstep`` sends a round's results in the order given, so a judge's references and a judgement (whose
    lanes need no reference, whose α_t does) run as one round, as check judges the deck's step."""
    from dtcalc.sim.steps import _collide, lockstep, run_steps
    from dtcalc.studies.tangential import AngleJudge

    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    contact_time = float(law.duration(0.5))
    dts, phases = [contact_time / 40, contact_time / 25], onset_phase_values(4)

    def judge():
        return AngleJudge(law, tangential, STEEL, 0.5, [10.0, 40.0], contact_time, prepared=False, normal=False)

    after = judge()
    run_steps(after.prepare())
    expected = run_steps(after.judge_steps(dts, phases))
    together = judge()
    steps = lockstep([together.prepare(), together.judge_steps(dts, phases)])
    rounds, jobs = 0, next(steps)
    with pytest.raises(StopIteration) as done:
        while True:
            rounds += 1
            jobs = steps.send(_collide(jobs))
    prepared, judged = done.value.value
    assert rounds == 1
    assert prepared is together
    for mine, theirs in zip(judged, expected, strict=True):
        np.testing.assert_array_equal(mine, theirs)
    assert float(np.max(expected[0])) > 0.0  # (α_t judged against a reference, not against nothing)


def test_pairs_judged_at_one_step_share_its_lanes_and_each_gets_the_judgement_of_its_own():
    """check judges a kind's pairs at their own steps; pairs at the same step (a class against walls of one law)
    are simulated once, and each pair's judgement is that of the step judged on its own."""
    from dtcalc.check.tangential import _judged_once
    from dtcalc.sim.steps import run_steps
    from dtcalc.studies.tangential import AngleJudge

    law = paper_law("hertz", STEEL, 0.75)
    tangential = tangential_law(law, STEEL, 0.3)
    contact_time = float(law.duration(0.5))
    judge = AngleJudge(law, tangential, STEEL, 0.5, [10.0, 40.0], contact_time, normal=False)
    phases = onset_phase_values(4)
    dts = np.array([contact_time / 25, contact_time / 40, contact_time / 25, contact_time / 40, contact_time / 60])
    steps = _judged_once(judge, dts, phases)
    (job,) = next(steps)
    assert np.unique(job.dt).size == 3 and np.size(job.dt) == 3 * 2 * 4  # three steps, 2 angles, 4 phases
    shared = run_steps(_judged_once(judge, dts, phases))
    alone = [judge.judge([dt], phases) for dt in dts]
    for k, own in enumerate(alone):
        for mine, theirs in zip(shared, own, strict=True):  # (per step; the per-angle fields per step and angle)
            assert np.array_equal(mine[k], theirs[0])
    assert shared.worst[0] != shared.worst[1]  # (two steps, two judgements: not one copied to all)
