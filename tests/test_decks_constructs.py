# ruff: noqa: E501  (the decks and their expectations, one per line)
"""What a deck may contain, and what dtcalc does with it: units, ignored and unknown commands, particles
from files, physics refused, LIGGGHTS' own run rules, impact speeds and the laws (dtcalc/decks/)."""

import json
import math
from pathlib import Path

import pytest
from conftest import check_once

from dtcalc.decks import read_deck

DECKS = Path(__file__).resolve().parent / "decks"
DROP = (DECKS / "drop.lammps").read_text()


def check(dtcalc, path, *extra, friction=False):
    """``check``'s JSON and warnings; the normal half alone (--no-friction) unless ``friction``: what these
    tests assert is read from the deck (units, speeds, warnings, pairs and their laws), and the tangential
    simulations would only cost time (the si/cgs test below keeps them: its fact is the whole judgement)."""
    run = check_once(path, "-f", "json", *(() if friction else ("--no-friction",)), *extra)  # (once a session)
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout), run.stderr


def refused(dtcalc, path, *extra):
    run = dtcalc("check", str(path), *extra)
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1, run.stderr
    assert "Traceback" not in run.stderr
    return run.stderr


def deck_with(tmp_path, text, name="in.deck"):
    path = tmp_path / name
    path.write_text(text)
    return path


# ---------------------------------------------------------------- units


@pytest.mark.slow
def test_a_deck_in_si_and_the_same_deck_in_cgs_are_judged_alike(dtcalc):
    si, _ = check(dtcalc, DECKS / "bed_si.liggghts", friction=True)
    cgs, _ = check(dtcalc, DECKS / "bed_cgs.liggghts", friction=True)
    assert (si["units"], cgs["units"]) == ("si", "cgs")
    assert cgs["velocity"] == pytest.approx(si["velocity"], rel=1e-12)  # insertion 50 cm/s, g 981 cm/s², 20 cm
    for a, b in zip(si["pairs"], cgs["pairs"], strict=True):
        for key in ("radius_a", "rayleigh_time", "contact_time", "alpha", "dt_solved", "steps_per_contact"):
            assert b[key] == pytest.approx(a[key], rel=1e-9), key
    assert cgs["recommended_dt"] == pytest.approx(si["recommended_dt"], rel=1e-9)


def test_a_lammps_cgs_deck_converts_every_quantity(tmp_path):
    si = DROP
    cgs = (
        DROP.replace("units si", "units cgs")
        .replace("block -0.1 0.1 -0.1 0.1 0 0.2", "block -10 10 -10 10 0 20")
        .replace("diameter 0.004 density 2500", "diameter 0.4 density 2.5")
        .replace("diameter 0.008 density 2500", "diameter 0.8 density 2.5")
        .replace("63e9", "63e10")
        .replace("gravity 9.81", "gravity 981")
    )
    a, b = read_deck(si, deck_with(tmp_path, si)), read_deck(cgs, deck_with(tmp_path, cgs, "in.cgs"))
    assert [c.radius for c in b.classes] == pytest.approx([c.radius for c in a.classes], rel=1e-12)
    assert [c.density for c in b.classes] == pytest.approx([c.density for c in a.classes], rel=1e-12)
    assert b.type_laws[(1, 1)][1]["youngs"] == pytest.approx(63e9, rel=1e-12)
    assert b.gravity[0] == pytest.approx(9.81) and b.height[0] == pytest.approx(0.2) and b.timestep == 1e-7


def test_an_lj_deck_is_judged_in_its_own_units(dtcalc, tmp_path):
    data, _ = check(dtcalc, DECKS / "lj.liggghts")
    assert data["units"] == "lj" and data["pairs"][0]["a"] == "1:0.5σ"
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 1.0 * 20))  # g = 1 σ/τ², 20 σ
    assert "σ/τ" in data["velocity_source"] and "20 σ" in data["velocity_source"]
    # E and ν are given, so the Rayleigh time is reported (in τ); the LIGGGHTS 1e9 Pa rule is not applied
    assert data["pairs"][0]["rayleigh_time"] > 0 and data["warnings"] == []
    table = dtcalc("check", str(DECKS / "lj.liggghts"), "--no-friction").stdout.replace("\n", " ")
    assert "(liggghts, lj units)" in table and "T_R (τ)" in table and "µs" not in table
    lammps = dtcalc("check", str(DECKS / "lj.liggghts"), "--no-friction", "-f", "lammps").stdout
    assert lammps.startswith("timestep ") and "# τ (lj units);" in lammps
    # one collision in any consistent units: scale σ by 2 and τ by 2 (velocity unchanged); every time doubles
    text = (DECKS / "lj.liggghts").read_text()
    scaled = (text.replace("-10 10 -10 10 0 20", "-20 20 -20 20 0 40").replace("radius constant 0.5", "radius constant 1.0")
              .replace("timestep 0.001", "timestep 0.002").replace("gravity 1.0", "gravity 0.5")
              .replace("density constant 1.0", "density constant 0.25").replace("1e5", "2.5e4"))  # fmt: skip
    # σ' = 2σ, τ' = 2τ: density m/σ³ with m' = 2m → ×1/4; modulus m/(σ τ²) → ×1/4 (×2/(2·4))
    other, _ = check(dtcalc, deck_with(tmp_path, scaled))
    for a, b in zip(data["pairs"], other["pairs"], strict=True):
        assert b["alpha"] == pytest.approx(a["alpha"], rel=1e-9)
        assert b["contact_time"] == pytest.approx(2 * a["contact_time"], rel=1e-9)


def test_no_units_command_is_lj_and_said_so_and_other_units_are_refused(dtcalc, tmp_path):
    text = (DECKS / "lj.liggghts").read_text().replace("units lj\n", "")
    data, stderr = check(dtcalc, deck_with(tmp_path, text))
    assert data["units"] == "lj" and "no units command: lj units, the engines' default" in stderr
    for style in ("real", "metal", "micro", "nano", "electron"):
        path = deck_with(tmp_path, f"units {style}\n", f"in.{style}")
        assert f"{path}:1: units {style}: dtcalc reads si, cgs and lj units only" in refused(dtcalc, path)


# ---------------------------------------------------------------- ignored, unknown, --strict


def test_other_models_properties_and_hooks_are_ignored_in_one_summary_line(dtcalc):
    path = DECKS / "heat_wear.liggghts"
    data, stderr = check(dtcalc, path)
    for name in ("property thermalConductivity", "property thermalCapacity", "property k_finnie",
                 "property coefficientMaxElasticStiffness", "property cohesionEnergyDensity (no cohesion model)",
                 "fix heat/gran", "fix couple/cfd", "thermo_log", "fix nve/sphere", "run"):  # fmt: skip
        assert name in data["ignored"], name
    assert data["warnings"] == [] and "warning" not in stderr
    table = dtcalc("check", str(path), "--no-friction").stdout
    ignored = [line for line in table.replace("\n", " ").split(". ") if line.startswith("ignored")]
    assert len(ignored) == 1 and "thermalConductivity" in ignored[0]


def test_an_unknown_command_is_a_warning_and_strict_refuses_it(dtcalc, tmp_path):
    text = DROP.replace("timestep 1e-7", "frobnicate 3\nfix x all mystery/fix 1\ntimestep 1e-7")
    path = deck_with(tmp_path, text)
    data, stderr = check(dtcalc, path)
    assert f"{path}:17: frobnicate: not known to dtcalc" in stderr
    assert f"{path}:18: fix mystery/fix: not known to dtcalc" in stderr
    assert len(data["warnings"]) == 2 and data["pairs"]
    assert f"{path}:17: frobnicate: not known to dtcalc (--strict" in refused(dtcalc, path, "--strict")


# ---------------------------------------------------------------- particles from files


def test_read_data_reads_types_diameters_densities_and_velocities(dtcalc):
    data, stderr = check(dtcalc, DECKS / "data.liggghts")
    (pair,) = data["pairs"]
    assert pair["radius_a"] == 0.0015  # the smallest diameter of type 1, 3 mm
    assert "read_data beads.data Velocities, the largest 1.5 m/s" in data["velocity_source"]
    assert data["velocity"] == pytest.approx(math.sqrt(1.5**2 + 2 * 9.81 * 0.1), rel=1e-12)  # its box: 0 … 0.1
    assert "3 particles of 1 type(s)" in stderr


def test_read_data_of_another_atom_style_and_a_missing_file_are_refused(dtcalc, tmp_path):
    text = (DECKS / "data.liggghts").read_text()
    path = deck_with(tmp_path, text.replace("read_data beads.data", "read_data nowhere.data"))
    assert f"{path}:5: read_data: cannot read nowhere.data" in refused(dtcalc, path)
    (tmp_path / "beads.data").write_text((DECKS / "beads.data").read_text().replace("Atoms # sphere", "Atoms # atomic"))
    path = deck_with(tmp_path, text, "in.atomic")
    assert "Atoms of style atomic" in refused(dtcalc, path)
    (tmp_path / "beads.data").write_text(
        (DECKS / "beads.data").read_text().replace("1 1 0.004 2500 0 0 0.01", "1 1 0.004")
    )
    assert "an Atoms line of style sphere has 7 columns" in refused(dtcalc, path)


def test_read_restart_judges_the_classes_defined_elsewhere_and_refuses_when_none(dtcalc, tmp_path):
    data, stderr = check(dtcalc, DECKS / "restart.liggghts")
    assert data["pairs"][0]["a"] == "1:2mm"
    assert "read_restart bed.restart: a binary restart; its particles were not read" in stderr
    text = "\n".join(line for line in (DECKS / "restart.liggghts").read_text().splitlines() if "fix p" not in line)
    path = deck_with(tmp_path, text)
    assert f"{path}:4: read_restart: the restart's particles are binary and not read" in refused(dtcalc, path)


# ---------------------------------------------------------------- physics refused in one line


LIGGGHTS = (DECKS / "bed_si.liggghts").read_text()
PHYSICS = [
    ("multisphere", LIGGGHTS.replace("fix integr all nve/sphere", "fix ms all multisphere"), 22, "multisphere clumps"),
    ("multisphere template", LIGGGHTS.replace("particletemplate/sphere", "particletemplate/multisphere"), 18, "multisphere clumps"),
    ("superquadric", LIGGGHTS.replace("atom_style      granular", "atom_style superquadric"), 3, "atom_style superquadric: particles that are not spheres"),
    ("ellipsoid", DROP.replace("atom_style sphere", "atom_style ellipsoid"), 3, "atom_style ellipsoid"),
    ("body", DROP.replace("atom_style sphere", "atom_style body nparticle 2 6"), 3, "atom_style body"),
    ("sph", LIGGGHTS.replace("atom_style      granular", "atom_style sph"), 3, "atom_style sph"),
    ("rigid/small", DROP.replace("fix 1 all nve/sphere", "fix 1 all rigid/small molecule"), 14, "rigid bodies"),
    ("surface multicontact", LIGGGHTS.replace("tangential history\npair_coeff", "tangential history surface multicontact\npair_coeff"), 13, "surface multicontact"),
    ("hooke/hysteresis", LIGGGHTS.replace("model hertz tangential history\npair_coeff", "model hooke/hysteresis tangential history\npair_coeff"), 13, "hooke/hysteresis: a hysteretic"),
    ("fix adapt diameter", DROP.replace("fix 1 all nve/sphere", "fix grow all adapt 1 atom diameter v_d"), 14, "sizes change during the run"),
    ("fix grow", DROP.replace("fix 1 all nve/sphere", "fix g all grow 1"), 14, "sizes change during the run"),
    ("missing include", DROP.replace("run 1000", "include nowhere.in"), 18, "include: cannot read nowhere.in"),
    ("malformed matrix", LIGGGHTS.replace("peratomtypepair 2 0.9 0.8 0.8 0.7", "peratomtypepair 2 0.9 0.8 0.8"), 11, "4 values expected"),
    ("asymmetric matrix", LIGGGHTS.replace("peratomtypepair 2 0.9 0.8 0.8 0.7", "peratomtypepair 2 0.9 0.8 0.1 0.7"), 11, "not symmetric"),
    ("self-defined variable", DROP.replace("timestep 1e-7", "variable a equal 2*v_a\ntimestep ${a}"), 18, "defined through itself"),
    ("over-long line", DROP + "print " + "x" * 200_000 + "\n", 19, "longer than 100,000 characters"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "text", "line", "message"), PHYSICS, ids=[p[0] for p in PHYSICS])
def test_physics_that_cannot_be_judged_is_refused_in_one_line(dtcalc, tmp_path, name, text, line, message):
    (tmp_path / "half.in").write_text("fix x all gravity 9.81 &\n")
    path = deck_with(tmp_path, text)
    stderr = refused(dtcalc, path)
    assert stderr.startswith(f"dtcalc check: error: {path}:{line}: ") and message in stderr, stderr


def test_an_include_that_is_not_a_deck_on_its_own_is_refused(dtcalc, tmp_path):
    (tmp_path / "half.in").write_text("fix x all gravity 9.81 &\n")
    path = deck_with(tmp_path, DROP.replace("run 1000", "include half.in"))
    stderr = refused(dtcalc, path)
    assert f"{tmp_path / 'half.in'}:1: the included file ends inside a continued line" in stderr


def test_binary_input_and_a_binary_include_are_refused(dtcalc, tmp_path):
    (tmp_path / "blob.in").write_bytes(b"\x00\x01\x02" * 100)
    path = deck_with(tmp_path, DROP.replace("run 1000", "include blob.in"))
    assert "include blob.in: the file is binary" in refused(dtcalc, path)


# ---------------------------------------------------------------- LIGGGHTS' own run rules, warned


def test_a_hard_modulus_without_hard_particles_is_warned_about(dtcalc, tmp_path):
    data, stderr = check(dtcalc, DECKS / "bed_si.liggghts")
    assert data["warnings"] == []  # hard_particles yes
    path = deck_with(tmp_path, LIGGGHTS.replace("hard_particles  yes\n", ""))
    data, stderr = check(dtcalc, path)
    assert f"{path}:8: youngsModulus 7e+10 Pa > 1e9 Pa without `hard_particles yes`" in stderr
    assert "youngsModulus <= 1e9 required" in data["warnings"][0]
    # the same rule in cgs (LIGGGHTS: 1e10 Ba), and the soft one (5e6 Pa) without `soft_particles yes`
    path = deck_with(tmp_path, (DECKS / "bed_cgs.liggghts").read_text().replace("hard_particles  yes\n", ""), "in.cgs")
    assert "youngsModulus 7e+10 Pa > 1e9 Pa" in check(dtcalc, path)[1]
    soft = LIGGGHTS.replace("6.3e10 7.0e10", "1e6 7.0e6")
    data, stderr = check(dtcalc, deck_with(tmp_path, soft, "in.soft"))
    assert "youngsModulus 1e+06 Pa < 5e6 Pa without `soft_particles yes`" in stderr
    data, stderr = check(
        dtcalc, deck_with(tmp_path, soft.replace("hard_particles  yes", "soft_particles yes"), "in.ok")
    )
    assert data["warnings"] == []


def test_the_skin_test_of_check_timestep_gran(dtcalc):
    data, stderr = check(dtcalc, DECKS / "moving.liggghts")
    assert "moving.liggghts:6: neighbour skin 1e-06 m ≤ 2·v·Δt" in stderr
    assert any("neighbour skin" in w for w in data["warnings"])
    data, _ = check(dtcalc, DECKS / "bed_si.liggghts")
    assert not any("neighbour skin" in w for w in data["warnings"])  # 2 mm ≫ 2·2 m/s·0.2 µs


# ---------------------------------------------------------------- impact speeds


def speed_of(path) -> tuple[float, str]:
    """The impact speed check takes from the deck, and where it came from: the deck read, no simulation."""
    from dtcalc.check.pairs import estimate_velocity

    return estimate_velocity(read_deck(Path(path).read_text(), Path(path)))


def test_speeds_of_moving_walls_and_where_each_came_from(dtcalc, tmp_path):
    velocity, source = speed_of(DECKS / "moving.liggghts")
    wiggle = 2 * math.pi * 0.002 / 0.02
    free = math.sqrt(0.3**2 + 2 * 9.81 * 0.1)
    assert velocity == pytest.approx(free + wiggle, rel=1e-12)
    assert "insertion speed 0.3 m/s" in source
    assert "move/mesh wiggle, 2πA/T 0.628319 m/s (" in source
    text = DROP.replace("zplane 0 NULL", "zplane 0 NULL wiggle z 0.001 0.01")
    velocity, source = speed_of(deck_with(tmp_path, text))
    assert "wall wiggle, 2πA/T" in source
    assert velocity == pytest.approx(math.sqrt(2 * 9.81 * 0.2) + 2 * math.pi * 0.1, rel=1e-12)
    text = DROP.replace("zplane 0 NULL", "zplane 0 NULL shear x 3.0")
    velocity, source = speed_of(deck_with(tmp_path, text, "in.shear"))
    assert "wall shear 3 m/s" in source
    # check reports the speed it judged at and its source: the deck's, or the one given
    data, _ = check(dtcalc, deck_with(tmp_path, text, "in.shear"))
    assert (data["velocity"], data["velocity_source"]) == (velocity, source)
    data, _ = check(dtcalc, deck_with(tmp_path, text, "in.shear"), "--velocity", "2")
    assert (data["velocity"], data["velocity_source"]) == (2.0, "--velocity")
    text = DROP.replace("run 1000", "velocity all set 0 0 -3\nrun 1000")
    velocity, source = speed_of(deck_with(tmp_path, text, "in.vset"))
    assert velocity == pytest.approx(math.sqrt(9 + 2 * 9.81 * 0.2), rel=1e-12)
    assert source.startswith("velocity set 3 m/s (")


def test_an_if_is_not_followed_and_said_so(dtcalc, tmp_path):
    text = DROP.replace("run 1000", 'if "1 > 0" then "timestep 1e-6"\nrun 1000')
    path = deck_with(tmp_path, text)
    data, stderr = check(dtcalc, path)
    assert data["timestep"] == 1e-7 and f"{path}:18: if: dtcalc does not follow the branches" in stderr
    assert "if: dtcalc does not follow" in refused(dtcalc, path, "--strict")


# ---------------------------------------------------------------- laws: read whole, refused from one place


def test_laws_are_read_into_an_engine_neutral_description(tmp_path):
    from dtcalc.decks import ContactDescription

    text = DROP.replace(
        "pair_coeff * * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji",
        "pair_coeff 1 1 hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji\n"
        "pair_coeff 1 2 jkr 63e9 0.5 0.24 0.05 damping viscoelastic tangential linear_history 1e5 0.5 0.3 "
        "rolling sds 1e3 1e3 0.1 twisting marshall\n"
        "pair_coeff 2 2 dmt 63e9 0.5 0.24 0.05 damping mass_velocity tangential linear_nohistory 0.5 0.3",
    )
    deck = read_deck(text, deck_with(tmp_path, text))
    tsuji, jkr, dmt = deck.contacts[(1, 1)], deck.contacts[(1, 2)], deck.contacts[(2, 2)]
    assert isinstance(jkr, ContactDescription)
    assert (tsuji.normal, tsuji.damping, tsuji.damping_coefficient, tsuji.tangential) == (
        "hertz/material",
        "tsuji",
        0.8,
        "mindlin",
    )
    assert tsuji.normal_coefficients == {"youngs": 63e9, "poisson": 0.24} and tsuji.friction == 0.4
    assert (jkr.normal, jkr.cohesion, jkr.normal_coefficients["surface_energy"]) == ("jkr", "jkr", 0.05)
    assert jkr.tangential_coefficients == {"kt": 1e5, "damping_ratio": 0.5, "friction": 0.3}
    assert jkr.not_judged == ("rolling sds", "twisting marshall") and deck.not_judged == (
        "rolling sds",
        "twisting marshall",
    )
    assert (dmt.damping, dmt.tangential, dmt.friction) == ("mass_velocity", "linear_nohistory", 0.3)
    # LAMMPS gran/hertz/history, NULL defaults as the engine: kt = 2/7·kn, γt = ½γn
    text = DROP.replace("pair_style granular", "pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 1").replace(
        "pair_coeff * * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji", "pair_coeff * *"
    )
    deck = read_deck(text, deck_with(tmp_path, text, "in.hh"))
    law = deck.contacts[(1, 1)]
    assert (law.normal, law.normal_coefficients, law.damping, law.damping_coefficient) == (
        "hertz/history",
        {"kn": 4000.0},
        "mass_velocity",
        100.0,
    )
    assert law.tangential_coefficients == {"kt": pytest.approx(4000 * 2 / 7), "gammat": 50.0, "dampflag": 1}
    cohesive = read_deck((DECKS / "cohesion.liggghts").read_text(), DECKS / "cohesion.liggghts")
    law = cohesive.contacts[(1, 1)]
    assert (law.normal, law.cohesion, law.cohesion_energy_density, law.not_judged) == ("hertz", "sjkr", 3e4, ("rolling_friction epsd2",))  # fmt: skip


# Laws the paper's two do not express: judged, each as its engine defines it (dtcalc.decks.models)
LAWS = [
    ("gran/hertz/history", DROP.replace("pair_style granular", "pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 1").replace("pair_coeff * * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji", "pair_coeff * *"), "hertz"),
    ("hertz with kn", DROP.replace("hertz/material 63e9 0.8 0.24 tangential", "hertz 1e6 0.5 tangential", 1), "hertz"),
    ("jkr", DROP.replace("hertz/material 63e9 0.8 0.24 tangential", "jkr 63e9 0.8 0.24 0.1 tangential", 1), "jkr"),
    ("damping velocity on hertz", DROP.replace("damping tsuji\n", "damping velocity\n", 1), "hertz"),
    ("sjkr", (DECKS / "cohesion.liggghts").read_text(), "hertz+sjkr"),
]  # fmt: skip


SLOW_LAWS = ("gran/hertz/history", "jkr")  # the longest simulations: not in the quick round


@pytest.mark.parametrize(
    ("name", "text", "law"),
    [pytest.param(*law, id=law[0], marks=[pytest.mark.slow] if law[0] in SLOW_LAWS else []) for law in LAWS],
)
@pytest.mark.slow
def test_the_laws_the_paper_has_no_fit_for_are_judged(dtcalc, tmp_path, name, text, law):
    path = deck_with(tmp_path, text)
    run = dtcalc("check", str(path), "--no-friction", "-f", "json")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    assert law in {p["model"] for p in data["pairs"]}
    judged = [p for p in data["pairs"] if p["model"] == law]
    assert all(0 < p["restitution"] <= 1 and p["alpha"] >= 0 for p in judged)  # against its converged restitution
    assert data["recommended_dt"] > 0


def test_a_cohesive_deck_whose_particles_stick_is_refused_saying_so(dtcalc, tmp_path):
    text = (DECKS / "cohesion.liggghts").read_text().replace("peratomtypepair 1 3e4", "peratomtypepair 1 3e5")
    path = deck_with(tmp_path, text)
    stderr = refused(dtcalc, path)
    assert stderr.startswith(f"dtcalc check: error: {path}:13: ") and "stick" in stderr, stderr


REGION_FLOOR = "fix floor all wall/gran/region granular hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji region cup"  # fmt: skip
PLANE_FLOOR = "fix floor all wall/gran granular hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji zplane 0 NULL"  # fmt: skip


@pytest.mark.slow
def test_a_hertzian_region_walls_flat_face_is_the_plane_wall_and_its_curved_side_its_own_pair(dtcalc, tmp_path):
    # a block's faces are flat (LAMMPS passes R_w = 0 for them): the same pair as the plane wall of the same law;
    # a cylinder's side is a second pair with R_w = −2r (region_cylinder.cpp), judged with R* = R·R_w/(R + R_w)
    plane, _ = check(dtcalc, deck_with(tmp_path, DROP, "in.plane"))
    block = DROP.replace(PLANE_FLOOR, "region cup block -0.1 0.1 -0.1 0.1 0 0.2\n" + REGION_FLOOR)
    boxed, _ = check(dtcalc, deck_with(tmp_path, block, "in.block"))
    walls = [p for p in plane["pairs"] if p["radius_b"] is None]
    faces = [p for p in boxed["pairs"] if p["radius_b"] is None]
    assert [p["b"] for p in faces] == ["floor(region cup block, flat)"] * len(walls)
    assert [(p["a"], p["alpha"], p["verify_command"]) for p in faces] == [
        (p["a"], p["alpha"], p["verify_command"]) for p in walls
    ]
    wall = walls[0]
    cylinder = DROP.replace(PLANE_FLOOR, "region cup cylinder z 0 0 0.1 0 0.2\n" + REGION_FLOOR)
    cup, _ = check(dtcalc, deck_with(tmp_path, cylinder, "in.cup"))
    surfaces = {p["b"]: p for p in cup["pairs"] if p["radius_b"] is None and p["a"] == wall["a"]}
    assert sorted(surfaces) == ["floor(region cup cylinder caps, flat)", "floor(region cup cylinder r=0.1, inside)"]
    side = surfaces["floor(region cup cylinder r=0.1, inside)"]
    assert "--wall-radius -0.2" in side["verify_command"] and side["alpha"] != wall["alpha"]


def test_a_hertzian_region_wall_on_a_region_whose_curvature_is_not_read_is_refused(dtcalc, tmp_path):
    text = DROP.replace(PLANE_FLOOR, "region cup prism 0 1 0 1 0 1 0 0 0\n" + REGION_FLOOR)
    path = deck_with(tmp_path, text)
    stderr = refused(dtcalc, path)
    assert stderr.startswith(f"dtcalc check: error: {path}:14: cannot be judged: ") and "prism" in stderr, stderr


def test_a_concave_region_narrower_than_the_particles_is_refused(dtcalc, tmp_path):
    # a cylinder of radius r passes R_w = −2r: 2 × 0.1 mm against spheres of radius 2 mm and 4 mm, where the
    # effective radius R·R_w/(R + R_w) is negative
    text = DROP.replace(PLANE_FLOOR, "region cup cylinder z 0 0 1e-4 0 0.2\n" + REGION_FLOOR)
    stderr = refused(dtcalc, deck_with(tmp_path, text))
    assert "cannot be judged" in stderr and "R* = R·R_w/(R + R_w) is negative" in stderr, stderr


def test_hybrid_with_one_granular_sub_style_is_that_style(dtcalc, tmp_path):
    plain = (DECKS / "pour.lammps").read_text()
    hybrid = plain.replace("pair_style gran/hooke/history", "pair_style hybrid gran/hooke/history").replace(
        "pair_coeff * *", "pair_coeff * * gran/hooke/history"
    )
    a, _ = check(dtcalc, deck_with(tmp_path, plain))
    b, _ = check(dtcalc, deck_with(tmp_path, hybrid, "in.hybrid"))
    assert a["pairs"] == b["pairs"]
    two = hybrid.replace("hybrid gran/hooke/history", "hybrid gran/hooke 1 NULL 1 NULL 0.5 0 gran/hooke/history")
    assert "one granular sub-style expected, found 2" in refused(dtcalc, deck_with(tmp_path, two, "in.two"))


def test_liggghts_legacy_style_names_and_a_conveyor_belt(dtcalc):
    data, _ = check(dtcalc, DECKS / "conveyor.liggghts")
    assert [(p["a"], p["b"], p["model"]) for p in data["pairs"]][:3] == [
        ("1:15mm", "1:15mm", "hertz"),
        ("1:15mm", "1:25mm", "hertz"),
        ("1:15mm", "bin(mesh)", "hertz"),
    ]
    assert "mesh surface_vel 5 m/s" in data["velocity_source"]  # the belt moves under the particles
    free = math.sqrt(1.0 + 2 * 9.81 * 0.55)
    assert data["velocity"] == pytest.approx(free + 5.0, rel=1e-12)
    deck = read_deck((DECKS / "conveyor.liggghts").read_text(), DECKS / "conveyor.liggghts")
    assert deck.law.model == "hertz" and deck.contacts[(1, 1)].tangential == "history"


@pytest.mark.parametrize("style", ["discrete/numberbased", "discrete/massbased"])
def test_distributions_by_number_or_by_mass(dtcalc, tmp_path, style):
    text = LIGGGHTS.replace("particledistribution/discrete", f"particledistribution/{style}")
    data, _ = check(dtcalc, deck_with(tmp_path, text))
    assert data["pairs"][0]["a"] == "1:1.5mm"


def test_liggghts_limit_force_is_read_and_judged_with_the_force_end(dtcalc):
    # limitForce keeps the normal force ≥ 0: the dashpot no longer pulls, so the rebound is faster than the
    # deck's e (0.5); the pair is judged against that converged restitution, the force end's
    path = DECKS / "limitforce.liggghts"
    data = json.loads(dtcalc("check", str(path), "--no-friction", "-f", "json", "-q").stdout)
    (pair,) = data["pairs"]
    assert pair["restitution_deck"] == 0.5 and pair["restitution"] > 0.54


GRAN_LINE = "pair_coeff * * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji"


@pytest.mark.parametrize(
    ("style", "coeff", "expected"),
    [
        # gran/*: kt NULL = 2/7·kn, γt NULL = ½γn, dampflag 0: no tangential dashpot; LAMMPS' gran cut (pair_gran_*.cpp)
        ("gran/hooke/history 2000.0 NULL 50.0 NULL 0.5 0", "* *", ("linear_history", 0.5, 2000.0 * 2 / 7, 0.0, "gran")),
        ("gran/hooke/history 2000.0 500.0 50.0 10.0 0.4 1", "* *", ("linear_history", 0.4, 500.0, 0.2, "gran")),
        ("gran/hooke/history 2000.0 NULL 50.0 NULL 0.4 1", "* *", ("linear_history", 0.4, 2000.0 * 2 / 7, 0.5, "gran")),
        ("gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 1", "* *", ("mindlin", 0.5, 4000.0 * 2 / 7, 0.5, "gran")),
        ("gran/hooke 2000.0 NULL 50.0 NULL 0.5 1", "* *", ("linear_nohistory", 0.5, 2000.0 * 2 / 7, 0.5, "gran")),
        # granular: kt and xγt as written; mindlin NULL: 8·G with G = E/(4(2 − ν)(1 + ν)) (pair_granular.cpp)
        ("granular", "* * hooke 1e5 0.3 tangential linear_history 3e4 0.7 0.2", ("linear_history", 0.2, 3e4, 0.7, "lammps")),
        ("granular", "* * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji",
         ("mindlin", 0.4, 8 * 63e9 / (4 * (2 - 0.24) * (1 + 0.24)), 1.0, "lammps")),
    ],
)  # fmt: skip
def test_a_lammps_pairs_tangential_part_is_the_decks(tmp_path, style, coeff, expected):
    from dtcalc.check import pair_tangential, pairs_of

    text = DROP.replace("pair_style granular", f"pair_style {style}").replace(GRAN_LINE, f"pair_coeff {coeff}")
    deck = read_deck(text, deck_with(tmp_path, text))
    pairs = [c for c in pairs_of(deck) if not c.pair.is_wall]
    assert pairs
    for c in pairs:
        parts = pair_tangential(c, c.law)
        got = (parts.model, parts.friction, parts.stiffness, parts.damping_ratio, parts.sliding)
        assert got[:2] == expected[:2] and got[4] == expected[4], got
        assert got[2:4] == pytest.approx(expected[2:4], rel=1e-12), got


def test_liggghts_hooke_takes_its_tangential_spring_and_dashpot_from_the_normal_ones(dtcalc):
    # LIGGGHTS' tangential history with model hooke: k_t = kn and γ_t = γn (normal_model_hooke.h), not the
    # linear spring's (2/7)·kn of LAMMPS
    from dtcalc.check import pair_tangential, pairs_of
    from dtcalc.relations import paper_law

    path = DECKS / "hopper.liggghts"  # pair_style gran model hooke tangential history
    deck = read_deck(path.read_text(), path)
    for c in pairs_of(deck):
        law = c.law if c.law is not None else paper_law(c.model, c.pair, c.restitution, stiffness=c.stiffness)
        parts = pair_tangential(c, law)
        assert parts.model == "history" and parts.sliding == "liggghts"
        assert (parts.stiffness, parts.damping) == (pytest.approx(float(law.stiffness)), pytest.approx(float(law.damping)))


# ---------------------------------------------------------------- regions in lattice units

REGION_CUP = "region cup cylinder z 0 0 0.1 0 0.2\n" + REGION_FLOOR


@pytest.mark.slow
def test_a_lammps_region_in_lattice_units_is_scaled_by_the_lattice_spacing(dtcalc, tmp_path):
    # LAMMPS' regions are in lattice units unless `units box` (region.cpp), under `lattice none 1` by default:
    # under `lattice sc 0.5` (si: the spacing is the scale) the cylinder's radius 0.1 is 0.05 m (R_w = −0.1) and
    # the domain 0.1 m high; in box units nothing is scaled
    lattice = DROP.replace("region box", "lattice sc 0.5\nregion box").replace(PLANE_FLOOR, REGION_CUP)
    scaled, _ = check(dtcalc, deck_with(tmp_path, lattice, "in.lattice"))
    assert read_deck(lattice).height[0] == 0.1
    sides = {p["b"]: p["verify_command"] for p in scaled["pairs"] if "inside" in p["b"]}
    assert set(sides) == {"floor(region cup cylinder r=0.05, inside)"}
    assert all("--wall-radius -0.1 " in command for command in sides.values()), sides
    boxed = lattice.replace("0 0.2\n", "0 0.2 units box\n")
    assert boxed.count("units box") == 2
    unscaled, _ = check(dtcalc, deck_with(tmp_path, boxed, "in.boxed"))
    plain, _ = check(dtcalc, deck_with(tmp_path, DROP.replace(PLANE_FLOOR, REGION_CUP), "in.plain"))
    assert read_deck(boxed).height[0] == 0.2
    assert [p["verify_command"] for p in unscaled["pairs"]] == [p["verify_command"] for p in plain["pairs"]]


def test_a_region_in_lattice_units_under_a_lattice_whose_spacing_is_not_read_is_refused(dtcalc, tmp_path):
    # hcp's spacing differs by axis (a, √3·a, √(8/3)·a): refused at the region's line, naming the lattice's
    text = DROP.replace("region box", "lattice hcp 0.01\nregion box")
    path = deck_with(tmp_path, text)
    stderr = refused(dtcalc, path)
    assert stderr.startswith(f"dtcalc check: error: {path}:6: region box: its lengths are in lattice units"), stderr
    assert f"`lattice hcp 0.01` ({path}:5)" in stderr and "`units box`" in stderr, stderr
    oriented = DROP.replace("region box", "lattice sc 0.01 orient x 1 1 0 orient y -1 1 0 orient z 0 0 1\nregion box")
    assert "whose spacing dtcalc does not read" in refused(dtcalc, deck_with(tmp_path, oriented, "in.oriented"))
    boxed = text.replace("0 0.2\n", "0 0.2 units box\n")
    assert read_deck(boxed).height[0] == 0.2


def test_liggghts_regions_are_in_box_units_unless_they_say_lattice():
    # LIGGGHTS' region.cpp: scaleflag = 0 unless `units lattice` (LAMMPS' default is the lattice)
    bed = (DECKS / "bed_si.liggghts").read_text()
    line = next(x for x in bed.splitlines() if x.startswith("region ") and x.endswith(" units box"))
    plain = bed.replace(line, "lattice sc 0.5\n" + line.removesuffix(" units box"))
    in_lattice = bed.replace(line, "lattice sc 0.5\n" + line.replace(" units box", " units lattice"))
    assert read_deck(bed).height[0] == read_deck(plain).height[0] == 0.2
    assert read_deck(in_lattice).height[0] == 0.1


def test_a_moving_region_in_lattice_units_turns_its_scaled_lengths_but_moves_in_box_units():
    # LAMMPS' region.cpp scales a rotation's point with the region's lengths, not a move's displacement
    # variables (measured with count(all, region) under `lattice none 2.0`): a wall turning at ω = 1 rad/s meets
    # particles at ω·r of its scaled radius, a moving one at its variables' own rate
    def wall_speeds(region, lattice=""):
        text = DROP.replace(PLANE_FLOOR, f"variable d equal 1e-8*step\nvariable t equal 1e-7*step\n{region}\n"
                                         + REGION_FLOOR)  # fmt: skip
        text = text.replace("region box", f"{lattice}\nregion box")
        return [s[0] for s in read_deck(text).speeds if s[2] == "wall"]

    turning = "region cup cylinder z 0 0 0.1 0 0.2 rotate v_t 0 0 0 0 0 1"
    assert wall_speeds(turning) == [pytest.approx(0.1, rel=1e-9)]
    assert wall_speeds(turning, "lattice sc 0.5") == [pytest.approx(0.05, rel=1e-9)]
    moving = "region cup sphere 0 0 0.1 0.05 move v_d NULL NULL"
    assert wall_speeds(moving) == wall_speeds(moving, "lattice sc 0.5") == [pytest.approx(0.1, rel=1e-9)]
