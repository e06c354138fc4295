"""A corpus of decks written the way users write them (tests/corpus/): each one runs in its engine, and
`check` judges it (or refuses it for its physics) with the main figures of its verdict asserted here.

The expected figures come from the physics, not from dtcalc: a pair judged without friction has no
α_t; a step is compared with the Rayleigh time or the contact time computed here from the deck's numbers."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

CORPUS = Path(__file__).resolve().parent / "corpus"


def check(dtcalc, name, *extra):
    run = dtcalc("check", str(CORPUS / name), "-f", "json", *extra)
    assert run.exit_code in (0, 1), run.stderr
    assert "Traceback" not in run.stderr
    return json.loads(run.stdout), run.stderr


def refused(dtcalc, name, *extra):
    run = dtcalc("check", str(CORPUS / name), *extra)
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1, run.stderr
    assert "Traceback" not in run.stderr
    return run.stderr


def rayleigh_time(radius, density, youngs, poisson):
    """T_R = π·R·√(ρ/G)/(0.1631ν + 0.8766), G = E/(2(1 + ν))."""
    shear = youngs / (2 * (1 + poisson))
    return math.pi * radius * math.sqrt(density / shear) / (0.1631 * poisson + 0.8766)


def test_a_liggghts_law_without_tangential_runs_no_friction_and_is_judged_so(dtcalc):
    # pair_style gran model hertz / wall/gran model hertz …: no tangential keyword (contact_models.cpp: off)
    data, _ = check(dtcalc, "kiln_no_tangential.liggghts")
    assert data["friction_judged"] is False
    assert [p["alpha_tangential"] for p in data["pairs"]] == [None, None]
    assert all(p["friction"] == 0.5 for p in data["pairs"])  # the deck's μ, which the engine never applies
    notes = " ".join(data["notes"])
    assert "kiln_no_tangential.liggghts:23: pair_style gran has no tangential keyword" in notes
    assert "kiln_no_tangential.liggghts:30: wall/gran has no tangential keyword" in notes
    assert "judged without friction" in notes
    assert data["timestep"] == 1e-5
    t_r = rayleigh_time(0.0025, 2500, 5e6, 0.45)
    assert data["pairs"][0]["rayleigh_time"] == pytest.approx(t_r, rel=1e-3)
    assert data["passed"] is True  # the normal collision alone, at 10 µs ≈ 0.07 T_R: passes, as the engine runs it


def test_a_liggghts_wall_without_tangential_runs_none_though_the_pair_style_has_one(dtcalc):
    data, _ = check(dtcalc, "drum_wall_no_tangential.liggghts")
    particles, drum = data["pairs"]
    assert drum["b"] == "drum(xcylinder)" and drum["alpha_tangential"] is None
    assert particles["alpha_tangential"] is not None and particles["alpha_tangential"] > 5  # friction judged there
    assert data["friction_judged"] is True
    assert "drum_wall_no_tangential.liggghts:30: wall/gran has no tangential keyword" in " ".join(data["notes"])


def test_a_lammps_two_sphere_deck_with_thermo_variables_is_read(dtcalc):
    # variable v1 equal vx[1], c_ke, time, dt*1e6, round(2e-4/dt), lx/2: used in thermo, fix print, print and run
    data, _ = check(dtcalc, "two_spheres_thermo.lammps", "--no-friction")  # (what is read; friction: below)
    assert data["timestep"] == 1e-7
    # set atom 1 vx 0.5, set atom 2 vx -0.5: they close at 1 m/s
    assert data["velocity"] == pytest.approx(1.0, rel=1e-12)
    assert "set … vx vy vz" in data["velocity_source"]
    (pair,) = data["pairs"]
    assert pair["radius_a"] == pytest.approx(0.005, rel=1e-12)
    # LAMMPS 29 Sep 2021 ran this deck (printing vx[1] every 10 steps): contact from 40 µs to 182–183 µs
    assert pair["contact_time"] == pytest.approx(142.5e-6, abs=1.5e-6)
    assert "fix print" in data["ignored"] and "print" in data["ignored"]


PER_ATOM = """units si
atom_style sphere
atom_modify map array
region box block -1 1 -1 1 -1 1 units box
create_box 1 box
create_atoms 1 single 0 0 0 units box
variable v1 equal vx[1]
variable r equal 0.01*(1+v_v1)
set type 1 diameter ${r}
set type 1 density 2500
pair_style gran/hooke 1e5 NULL 10 NULL 0.5 0
pair_coeff * *
timestep 1e-6
run 10
"""


def test_a_value_dtcalc_reads_that_depends_on_a_per_atom_value_is_refused_naming_the_chain(dtcalc, tmp_path):
    path = tmp_path / "in.peratom"
    path.write_text(PER_ATOM)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stderr.count("\n") == 1, run.stderr
    assert "in.peratom:9: set: v_r → v_v1: vx[1] is a per-atom or vector value" in run.stderr
    assert "dtcalc reads this command and needs that value" in run.stderr


BOX = """units si
atom_style sphere
region box block 0 0.2 -0.1 0.1 0 0.4 units box
create_box 1 box
variable half equal lx/2
variable n equal atoms
create_atoms 1 single $(xlo+v_half) 0 $(zhi-0.1) units box
variable d equal 0.002*(v_n+1)
set type 1 diameter ${d} density 2500
timestep 1e-6
variable steps equal floor(1e-3/dt)
run ${steps}
variable t equal time
variable rho equal 2500*(1+step/v_steps)
set type 1 density ${rho}
pair_style gran/hooke 1e5 NULL 10 NULL 0.5 0
pair_coeff * *
"""


def test_thermo_keywords_known_before_a_run_are_evaluated(tmp_path):
    from dtcalc.decks import read_deck

    path = tmp_path / "in.box"
    path.write_text(BOX)
    deck = read_deck(BOX, path)
    (cls,) = deck.classes
    assert cls.radius == pytest.approx(0.002, rel=1e-12)  # evaluated at the set: atoms = 1, d = 0.004
    assert cls.density == pytest.approx(5000, rel=1e-12)  # after run 1000 steps: step/v_steps = 1


def test_set_density_disc_and_mass_give_the_particles_their_mass(dtcalc):
    data, _ = check(dtcalc, "disc_drop_2d.lammps", "--no-friction")  # (what is read; friction: below)
    pairs = {(p["a"], p["b"]): p for p in data["pairs"]}
    small, large = ("1:2mm", "1:2mm"), ("2:4mm", "2:4mm")
    assert set(pairs) == {small, ("1:2mm", "2:4mm"), ("1:2mm", "floor(wall)"), large, ("2:4mm", "floor(wall)")}
    # gran/hooke/history kn = 2000 N/m, γn = 50 1/s: a damped spring of m* = m/2, half a period
    for key, mass in ((small, 2.5 * math.pi * 0.002**2), (large, 1.0e-4)):  # density/disc 2.5 kg/m²; mass 1e-4 kg
        m_eff = mass / 2
        expected = math.pi / math.sqrt(2000 / m_eff - (50 / 2) ** 2)
        assert pairs[key]["contact_time"] == pytest.approx(expected, rel=1e-3)
    notes = " ".join(data["notes"])
    assert "set … density/disc" in notes and "set … mass" in notes
    assert data["velocity_source"].startswith("set … vx vy vz 2 m/s")  # set atom 2 vy -2.0


def test_a_diameter_without_a_density_says_what_is_missing(dtcalc, tmp_path):
    text = (CORPUS / "disc_drop_2d.lammps").read_text().replace("set\t\ttype 2 mass 1.0e-4\n", "")
    path = tmp_path / "in.nomass"
    path.write_text(text)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stderr.count("\n") == 1, run.stderr
    assert "in.nomass:15: type 2: its diameter is set here, but no set … density, density/disc or mass" in run.stderr


def test_latin1_bytes_in_comments_are_comments(dtcalc):
    raw = (CORPUS / "latin1_comments.liggghts").read_bytes()
    assert b"\xe9" in raw and b"\xe9" in raw.split(b"#")[-1]  # the deck's é, inside comments
    data, _ = check(dtcalc, "latin1_comments.liggghts")
    assert data["timestep"] == 5e-6
    for pair in data["pairs"]:
        assert pair["rayleigh_time"] == pytest.approx(rayleigh_time(0.001, 2500, 1e7, 0.3), rel=1e-3)


def test_a_byte_that_is_not_utf8_outside_a_comment_is_refused_naming_the_line(dtcalc, tmp_path):
    raw = (CORPUS / "latin1_comments.liggghts").read_bytes().replace(b"region ins ", b"region ins\xe9 ")
    path = tmp_path / "in.bad"
    path.write_bytes(raw)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stderr.count("\n") == 1, run.stderr
    assert "in.bad:24: the byte 0xe9 is not UTF-8 text, outside a comment" in run.stderr
    include = tmp_path / "in.main"
    include.write_text("units si\ninclude in.bad\n")
    run = dtcalc("check", str(include))
    assert run.exit_code == 2 and "in.bad:24: the byte 0xe9" in run.stderr


def test_a_servo_mesh_is_a_wall_and_a_zero_cohesion_energy_is_cohesionless(dtcalc):
    data, _ = check(dtcalc, "uniaxial_servo.liggghts")
    walls = [p["b"] for p in data["pairs"] if p["radius_b"] is None]
    assert walls == ["bottom(zplane)", "plate(mesh)"]  # fix plate … mesh/surface/stress/servo, meshes plate
    assert "mesh/surface/stress/servo vel_max 0.05 m/s" in data["velocity_source"]
    assert "cohesionEnergyDensity 0 for types 1–1, 1–2, 2–2" in " ".join(data["notes"])
    t_r = rayleigh_time(0.002, 2500, 5e6, 0.25)
    for pair in data["pairs"]:
        assert pair["model"] == "hertz" and pair["sticks"] in (False, None)
        assert pair["rayleigh_time"] == pytest.approx(t_r, rel=1e-3)


def test_coarse_graining_judges_the_grains_the_engine_simulates(dtcalc):
    data, _ = check(dtcalc, "hopper_coarse_grained.liggghts")
    for pair in data["pairs"]:
        assert pair["radius_a"] == pytest.approx(0.003, rel=1e-12)  # 2 × the template's 1.5 mm
    assert data["pairs"][0]["rayleigh_time"] == pytest.approx(rayleigh_time(0.003, 2500, 1e7, 0.3), rel=1e-3)
    assert "coarsegraining 2: LIGGGHTS-PFM simulates grains of 2·r" in " ".join(data["notes"])


def test_the_free_fall_ends_at_the_first_wall_below_the_insertion_region(dtcalc):
    data, _ = check(dtcalc, "settling_bed_tall_box.liggghts")  # a 455 m box; the beads fall from z = 0.04 m
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 9.81 * 0.04), rel=1e-12)
    assert (
        "free fall from the top of the insertion region ins to the wall floor(zplane) below it, 0.04 m"
        in (data["velocity_source"])
    )
    assert not any("free-fall estimate" in w for w in data["warnings"])


def test_an_estimated_speed_above_30_m_s_is_warned_about_and_a_given_one_is_not(dtcalc, tmp_path):
    text = (CORPUS / "settling_bed_tall_box.liggghts").read_text()
    text = text.replace("0.018 0.002 0.04 units box", "0.018 400 450 units box")  # inserted 450 m up
    path = tmp_path / "in.tall"
    path.write_text(text)
    run = dtcalc("check", str(path), "-f", "json", "--no-friction")  # (the speed and its warning: no α_t needed)
    data = json.loads(run.stdout)
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 9.81 * 450), rel=1e-12)
    assert any("comes from a free-fall estimate and is above 30 m/s" in w for w in data["warnings"])
    run = dtcalc("check", str(path), "-f", "json", "--velocity", "40", "--no-friction")
    assert not any("free-fall estimate" in w for w in json.loads(run.stdout)["warnings"])


@pytest.mark.slow  # (three decks judged with friction)
def test_a_verify_command_carries_only_what_the_deck_gives(dtcalc):
    # gran/hertz/history and gran/hooke/history give springs, no Young's modulus or Poisson's ratio
    for name in ("two_spheres_thermo.lammps", "disc_drop_2d.lammps"):
        data, _ = check(dtcalc, name)
        for pair in data["pairs"]:
            words = pair["verify_command"].split()
            assert "--youngs" not in words and "--poisson" not in words and "--youngs-b" not in words
            assert "--stiffness" in words
    data, _ = check(dtcalc, "latin1_comments.liggghts")  # LIGGGHTS hertz: E and ν are the deck's
    words = data["pairs"][0]["verify_command"].split()
    assert words[words.index("--youngs") + 1] == "10000000.0"


def test_liggghts_hooke_stiffness_is_the_spring_and_dashpot_the_deck_gives(dtcalc):
    data, _ = check(dtcalc, "chute_hooke_stiffness.liggghts")
    mass = 2500 * 4 / 3 * math.pi * 0.002**3
    for pair, m_eff in zip(data["pairs"], (mass / 2, mass), strict=True):  # bead–bead, bead–base
        # normal_model_hooke_stiffness.h: F = kn·δ − m*·gamman·v_n, kn = 2e5 N/m, gamman = 500 1/s
        omega = math.sqrt(2.0e5 / m_eff - (500 / 2) ** 2)
        assert pair["contact_time"] == pytest.approx(math.pi / omega, rel=1e-3)
        assert pair["restitution"] == pytest.approx(math.exp(-250 * math.pi / omega), rel=1e-3)
        assert pair["rayleigh_time"] is None  # no Young's modulus in the deck
        words = pair["verify_command"].split()
        assert float(words[words.index("--tangential-stiffness") + 1]) == pytest.approx(2.0 / 7.0 * 2.0e5)
        assert float(words[words.index("--tangential-damping") + 1]) == pytest.approx(250 * m_eff, rel=1e-12)
    assert data["friction_judged"] is True


@pytest.mark.slow  # (judged with friction: the deck's one check)
def test_lammps_2025_coeff_restitution_damping_and_heat_keywords(dtcalc):
    # pair_coeff * * hertz/material 1e6 0.8 0.4 … damping coeff_restitution heat area 5.0
    data, _ = check(dtcalc, "restitution_2025.lammps")
    (pair,) = data["pairs"]
    assert data["velocity"] == pytest.approx(2.0, rel=1e-12)  # velocity a1 set 0 0 1.0, a2 set 0 0 -1.0
    # gran_sub_mod_damping.cpp: the damping that gives e = 0.8 for Hertz (−√5·ln e/√(π² + ln²e)·√(m*·Fn/δ))
    assert pair["restitution"] == pytest.approx(0.8, rel=1e-5)
    assert "heat transfer (pair granular heat)" in data["ignored"] and "fix heat/flow" in data["ignored"]
    e_star = 1e6 / (2 * (1 - 0.4**2))  # LAMMPS' E_mix of two equal materials, the paper's E*
    m_eff, r_eff = 2500 * 4 / 3 * math.pi * 0.002**3 / 2, 0.001
    t_hertz = 2.8683 * (m_eff**2 / (r_eff * e_star**2 * 2.0)) ** 0.2  # undamped Hertz contact time at 2 m/s
    assert pair["contact_time"] == pytest.approx(t_hertz, rel=0.05)  # damped at e = 0.8: a few % longer


def test_a_poisson_ratio_of_one_half_is_read_and_its_rayleigh_time_is_finite(dtcalc):
    data, _ = check(dtcalc, "hydrogel_nu_half.liggghts")
    t_r = math.pi * 0.004 * math.sqrt(3 * 1050 / 1e5) / (0.1631 * 0.5 + 0.8766)  # G = E/3
    assert rayleigh_time(0.004, 1050, 1e5, 0.5) == pytest.approx(t_r, rel=1e-12)
    for pair in data["pairs"]:
        assert pair["rayleigh_time"] == pytest.approx(t_r, rel=1e-3)
    assert "Poisson's ratio 0.5 (incompressible)" in " ".join(data["notes"])
