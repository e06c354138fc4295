"""A corpus of decks written the way users write them (tests/corpus/): each one runs in its engine, and
`check` judges it (or refuses it for its physics) with the main figures of its verdict asserted here.

The expected figures come from the physics, not from dtcalc: a pair judged without friction has no
α_t; a step is compared with the Rayleigh time or the contact time computed here from the deck's numbers."""

from __future__ import annotations

import json
import math
import re
import shlex
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import check_once
from engines import ENGINE_ENV, LIGGGHTS, requires
from test_deck import EXAMPLES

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


def test_coarse_graining_scales_hooke_stiffness_and_the_skin_as_liggghts_pfm_does(dtcalc, tmp_path):
    # LIGGGHTS-PFM global_properties.cpp: kn → F·kn (createKn), gamman → gamman/F (createGamman); the grains F·r
    text = (CORPUS / "chute_hooke_stiffness.liggghts").read_text()
    path = tmp_path / "in.cg"
    path.write_text(text.replace("units\t\tsi\n", "units\t\tsi\ncoarsegraining\t2.0 model_check warn\n", 1))
    data = json.loads(dtcalc("check", str(path), "-f", "json", "--no-friction").stdout)
    mass = 2500 * 4 / 3 * math.pi * 0.004**3  # radius 2 × 2 mm
    for pair, m_eff in zip(data["pairs"], (mass / 2, mass), strict=True):
        kn, gamman = 2 * 2.0e5, 500 / 2  # F = kn·δ − m*·gamman·v_n
        omega = math.sqrt(kn / m_eff - (gamman / 2) ** 2)
        assert pair["contact_time"] == pytest.approx(math.pi / omega, rel=1e-3)
        assert pair["restitution"] == pytest.approx(math.exp(-gamman / 2 * math.pi / omega), rel=1e-3)
    assert "kn·F, gamman/F" in " ".join(data["notes"])
    # neighbor → F·skin: a skin of 30 µm under 2·v·Δt (about 52 µm here) is warned about, 60 µm is not
    text = (CORPUS / "hopper_coarse_grained.liggghts").read_text().replace("neighbor\t0.004 bin", "neighbor\t3e-5 bin")
    for cg, warned in (("coarsegraining\t2.0", False), ("#", True)):
        path.write_text(text.replace("coarsegraining\t2.0", cg))
        data = json.loads(dtcalc("check", str(path), "-f", "json", "--no-friction").stdout)
        assert any("neighbour skin" in w for w in data["warnings"]) is warned, data["warnings"]


def test_coarse_graining_leaves_read_data_diameters_as_written(dtcalc, tmp_path):
    # LIGGGHTS-PFM atom_vec_sphere.cpp data_atom: radius = 0.5·diameter, no cg (only templates and set scale)
    decks = Path(__file__).resolve().parent / "decks"
    shutil.copy(decks / "beads.data", tmp_path / "beads.data")
    text = (decks / "data.liggghts").read_text().replace("units si\n", "units si\ncoarsegraining 2.0\n", 1)
    (tmp_path / "in.data").write_text(text)
    data = json.loads(dtcalc("check", str(tmp_path / "in.data"), "-f", "json", "--no-friction").stdout)
    assert [p["radius_a"] for p in data["pairs"]] == [0.0015]  # beads.data: diameters 3 mm


def test_coarse_graining_with_cohesion_is_warned_about_as_liggghts_pfm_does(dtcalc, tmp_path):
    text = (CORPUS / "uniaxial_servo.liggghts").read_text()  # cohesion sjkr (its energy density 0)
    path = tmp_path / "in.cg"
    path.write_text(text.replace("units\t\tsi\n", "units\t\tsi\ncoarsegraining\t2.0 model_check warn\n", 1))
    data = json.loads(dtcalc("check", str(path), "-f", "json", "--no-friction").stdout)
    assert any("coarsegraining with cohesion sjkr: LIGGGHTS-PFM calls these models inconsistent" in w
               for w in data["warnings"])  # fmt: skip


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


@pytest.mark.slow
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


# lj decks (no units command is lj too): the project's, and Debian's granular and pour examples
LJ_DECKS = [
    ("decks/lj.liggghts", ()),  # friction judged: the commands are oblique impacts
    ("pour/in.pour", ()),
    ("pour/in.pour.2d", ()),
    ("granular/in.pour.flatwall", ("--no-friction",)),  # jkr and hertz/material, lj
    ("granregion/in.granregion.box", ("--no-friction",)),
]
# what verify says of an SI number it finds implausible, or out of the paper's (SI) range: false in lj units
SI_NOTES = re.compile(r"unusual|forget the unit|the paper studied|\bm/s\b|kg/m|\bPa\b|\d m\b|µs|\bms\b")


@pytest.mark.parametrize(
    ("name", "extra"), [pytest.param(*d, marks=[pytest.mark.slow] * (d[0] != "decks/lj.liggghts")) for d in LJ_DECKS]
)
@pytest.mark.slow
def test_the_verify_command_of_an_lj_deck_says_its_units_and_reproduces_its_numbers(dtcalc, monkeypatch, name, extra):
    where = Path(__file__).resolve().parent if name.startswith("decks/") else EXAMPLES
    if not (where / name).is_file():
        pytest.fail(f"{where / name} is missing: the lj decks must be judged")  # CI installs lammps-examples
    monkeypatch.chdir((where / name).parent)
    run = check_once(Path(name).name, "-f", "json", "-q", *extra)
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    assert data["units"] == "lj"
    commands = [p for p in data["pairs"] if p["verify_command"] is not None]
    assert commands
    for pair in commands:
        words = shlex.split(pair["verify_command"])
        assert words[:2] == ["dtcalc", "verify"] and words[words.index("--units") + 1] == "lj"
        assert "--youngs" not in words or pair["rayleigh_time"] is not None  # a modulus only where the deck gives one
        got = dtcalc(*words[1:], "-f", "json")
        assert got.exit_code in (0, 1), got.stderr  # the verdict at the deck's step, not an error
        assert not SI_NOTES.search(got.stderr), (pair["verify_command"], got.stderr)
        sim = json.loads(got.stdout)
        if "--angle" in words:  # the oblique impact where the pair's ε is worst
            assert sim["rebound_error"] == pytest.approx(pair["rebound_error"], rel=1e-9)
            at = words.index("--angle")
            words[at + 1] = "0"
            sim = json.loads(dtcalc(*words[1:], "-f", "json").stdout)
        assert sim["alpha_sim"] == pytest.approx(pair["alpha"], rel=1e-9, abs=1e-12)
    table = dtcalc(*shlex.split(commands[0]["verify_command"])[1:])
    assert "lj units: every number above is in the deck's own units" in table.stdout


STL_DECKS = {  # deck: (its mesh's top under the insertion region, the region's top, the insertion speed)
    # bin_mm.stl: a 100 mm bin, its base at z = 0 mm; `scale 0.001 move 0. 0. 0.2`: the base at 0.2 m (its walls,
    # up to 0.3 m, stand beside the insertion region, not under it)
    "bin_fill_stl.liggghts": (0.2, 0.6, 0.0),
    # plate_upright_binary.stl: a binary STL, a plate in the x-z plane; `rotate axis 1. 0. 0. angle 90.` lays it
    # flat at z = 0 (z' = y·sin φ + z·cos φ, 1e-10 off 0 with LIGGGHTS' π = 3.14159265), `move 0. 0. 0.05`
    # lifts it, `scale 2.0` doubles every coordinate: z = 0.1 m
    "chute_plate_binary_stl.liggghts": (0.1, 0.4, 0.5),
}


@pytest.mark.parametrize("name", sorted(STL_DECKS))
def test_the_free_fall_ends_at_the_first_mesh_under_the_insertion_region(dtcalc, name):
    floor, top, inserted = STL_DECKS[name]
    data, _ = check(dtcalc, name, "--no-friction")
    assert data["velocity"] == pytest.approx(math.sqrt(inserted**2 + 2 * 9.81 * (top - floor)), rel=1e-8)
    mesh = "bin" if name.startswith("bin") else "plate"
    assert f"to the mesh {mesh} (its highest point under the region) below it, {top - floor:g} m" in (
        data["velocity_source"]
    )


@requires("liggghts")
@pytest.mark.parametrize("name", sorted(STL_DECKS))
def test_liggghts_places_the_mesh_where_the_free_fall_ends(tmp_path, name):
    # LIGGGHTS 3.8 itself reads the STL (binary too) and applies scale, move and rotate: its own dump of the mesh
    floor, *_ = STL_DECKS[name]
    deck = (CORPUS / name).read_text().replace("run\t\t1000", "dump\t\tdm all mesh/stl 1 placed_*.stl\nrun\t\t1")
    shutil.copytree(CORPUS / "meshes", tmp_path / "meshes")
    (tmp_path / "in.deck").write_text(deck)
    # (its screen on: LIGGGHTS 3.8's mesh fixes print to it unchecked, and crash with -screen none)
    proc = subprocess.run([LIGGGHTS, "-in", "in.deck", "-log", "none"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=120, env=ENGINE_ENV)  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-2000:]
    z = [float(line.split()[3]) for line in (tmp_path / "placed_0.stl").read_text().splitlines()
         if line.strip().startswith("vertex")]  # fmt: skip
    # the facets under the insertion region are the lowest ones: the bin's base, the plate
    assert min(z) == pytest.approx(floor, abs=1e-6)


def test_a_mesh_whose_placement_is_not_read_says_why_and_the_fall_ends_at_the_floor(dtcalc, tmp_path):
    text = (CORPUS / "bin_fill_stl.liggghts").read_text()
    shutil.copytree(CORPUS / "meshes", tmp_path / "meshes")
    for change, why in [
        ("scale 0.001", "scale 0.001 rotate axis 0. 0. 2. angle 45."),  # LIGGGHTS would stretch it too
        ("type 2 scale", "region feed type 2 scale"),
    ]:
        path = tmp_path / "in.bin"
        path.write_text(text.replace(change, why))
        run = dtcalc("check", str(path), "-f", "json", "--no-friction")
        data = json.loads(run.stdout)
        assert data["velocity"] == pytest.approx(math.sqrt(2 * 9.81 * 0.6), rel=1e-12)  # to the floor, z = 0
        assert "to the wall floor(zplane) below it, 0.6 m" in data["velocity_source"]
    path.write_text(text.replace("primitive type 2 zplane 0.0", "primitive type 2 xplane -0.1").replace(
        "scale 0.001", "scale 0.001 rotate axis 0. 0. 2. angle 45."))  # fmt: skip
    source = json.loads(dtcalc("check", str(path), "-f", "json", "--no-friction").stdout)["velocity_source"]
    assert "to the domain floor (no plane wall below it; mesh bin: rotate axis 0. 0. 2. is not a unit vector" in source
