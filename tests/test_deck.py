"""Input decks (dtcalc/decks/) and `dtcalc check` (dtcalc/check.py)."""

import json
import math
import os
from pathlib import Path

import pytest
from conftest import check_once

from dtcalc.check import check_deck
from dtcalc.decks import Expression, read_deck
from dtcalc.errors import BadInputFile

DECKS = Path(__file__).resolve().parent / "decks"
EXAMPLES = Path("/usr/share/lammps/examples")
REAL = ["granular/in.pour.drum", "granular/in.pour.flatwall", "pour/in.pour", "pour/in.pour.2d",
        "granregion/in.granregion.box", "granregion/in.granregion.funnel", "granregion/in.granregion.mixer"]  # fmt: skip


def options(**values):
    out = []
    for name, value in values.items():
        out += [f"--{name.replace('_', '-')}", str(value)]
    return out


# ---------------------------------------------------------------- real decks no one here wrote

if not EXAMPLES.is_dir() and os.environ.get("CI"):
    raise RuntimeError("lammps-examples is not installed, but CI must judge Debian's real granular decks")


# What each deck gets: judged (exit 0 or 1), or refused (exit 2) for a law or physics reason, named
REAL_OUTCOMES = {
    # lj; hertz/material and jkr pairs, its walls a cylinder from inside (R_w = −30) and flat faces; its 2–2 JKR
    # pair sticks head on at the impact speed: named, not judged
    "granular/in.pour.drum": None,
    "granular/in.pour.flatwall": None,  # lj, jkr and hertz/material pairs, granular walls
    "granregion/in.granregion.box": None,  # lj units, hybrid gran/hooke, a hooke/history region wall
    "granregion/in.granregion.funnel": None,  # si, gran/hertz/history, a cone (both ends) and a cylinder, inside
    "granregion/in.granregion.mixer": None,  # no units (lj), gran/hertz/history, its drum R_w = −20 and flat faces
    "pour/in.pour": None,  # no units command (lj), gran/hooke/history, a hooke/history wall
    "pour/in.pour.2d": None,  # lj, gran/hertz/history
    "pour/in.pour.2d.molecule": "35: fix rigid/small: rigid bodies (molecules of spheres) are not single spheres",
}
REAL = sorted(REAL_OUTCOMES)


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
@pytest.mark.parametrize("name", REAL)
def test_the_lammps_granular_examples_are_judged_or_refused_for_a_law_or_physics_reason(dtcalc, monkeypatch, name):
    monkeypatch.chdir(EXAMPLES)
    run = check_once(name, "-f", "json", "--no-friction")  # (one run a session; their friction: test_check_commands)
    expected = REAL_OUTCOMES[name]
    if expected is None:
        assert run.exit_code in (0, 1), run.stderr
        data = json.loads(run.stdout)
        assert data["units"] == ("si" if name.endswith("funnel") else "lj") and data["pairs"]
        # a pair whose solve finds no step above the scan's start (C_ΔT 0.001) has none, and then no step keeps
        # every pair within the target: nothing is recommended (in.pour.flatwall's JKR pairs)
        assert all((p["dt_solved"] is None or p["dt_solved"] > 0) and (p["sticks"] or p["alpha"] >= 0)
                   for p in data["pairs"])  # fmt: skip
        if any(p["dt_solved"] is None and not p["sticks"] for p in data["pairs"]):
            assert data["recommended_dt"] is None and run.exit_code == 1
        else:
            assert data["recommended_dt"] > 0
    else:
        assert run.exit_code == 2 and run.stdout == ""
        assert run.stderr == f"dtcalc check: error: {name}:{expected}" + run.stderr[len(name) + 22 + len(expected) :]
        assert run.stderr.count("\n") == 1


@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_the_lj_pour_example_is_judged_in_its_own_units(dtcalc, monkeypatch):
    monkeypatch.chdir(EXAMPLES)
    run = check_once("pour/in.pour", "-f", "json", "--no-friction")
    data = json.loads(run.stdout)
    assert "no units command: lj units, the engines' default" in run.stderr
    bead, wall = data["pairs"]
    assert (bead["a"], bead["radius_a"], wall["b"]) == ("1:0.5σ", 0.5, "zlower(wall)")  # fix pour's diam one 1.0
    # g 1.0; the fall from the top of fix pour's region slab (z 15) to the wall zlower (zplane 0.0)
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 1.0 * 15.0), rel=1e-12)
    # kn 2000, γn 50 (lj units), m = π/6 (dens 1, diam 1): the damped half period of the pair's spring
    m = math.pi / 6 / 2
    assert bead["contact_time"] == pytest.approx(math.pi / math.sqrt(2000 / m - 25**2), rel=1e-12)
    table = dtcalc("check", "pour/in.pour", "--no-friction").stdout
    assert "timestep 0.001 τ (lammps, lj units)" in table and "T_R" in table and "(τ)" in table and "σ/τ" in table


# ---------------------------------------------------------------- decks in LIGGGHTS and LAMMPS syntax


def test_the_mill_deck_reads_every_construct():
    deck = read_deck((DECKS / "mill.liggghts").read_text(), DECKS / "mill.liggghts")
    assert deck.engine == "liggghts" and deck.units == "si"
    assert deck.timestep == 2e-6  # variable dt equal $(1.0e-6*2)
    assert [c.label for c in deck.classes] == ["1:15mm", "2:30mm"]  # ${rbig} = 2*${rsmall}
    assert [c.radius for c in deck.classes] == [0.015, 0.03]
    assert [w.label for w in deck.walls] == ["lining(mesh)", "floor(zplane)"] and deck.walls[0].atom_type == 3
    assert deck.restitution[(1, 3)] == 0.6 and deck.restitution[(2, 2)] == 0.75  # a continued 3×3 matrix
    assert deck.friction[(3, 3)] == 0.4
    assert deck.youngs == {1: 210e9, 2: 210e9, 3: 70e9}  # ${E} of a string variable
    assert deck.speeds[0][:1] == (1.0,) and deck.gravity[0] == 9.81 and deck.height[0] == 0.8
    assert str(deck.timestep_where) == f"{DECKS / 'mill.liggghts'}:28"


def test_an_include_and_a_continuous_distribution():
    deck = read_deck((DECKS / "hopper.liggghts").read_text(), DECKS / "hopper.liggghts")
    (pellet,) = deck.classes
    assert pellet.radius == pytest.approx(4e-3 - 3 * 4e-4, rel=1e-12) and "μ − 3σ" in pellet.note
    assert deck.characteristic_velocity == 2.0  # ${vchar} inside the included file
    assert deck.law.model == "hooke" and deck.walls[0].label == "hop(zcylinder)"
    assert "property coefficientRollingFriction (no rolling model)" in deck.ignored


def test_the_numbers_equal_the_single_commands(dtcalc, monkeypatch):
    monkeypatch.chdir(DECKS)
    data = json.loads(check_once("mill.liggghts", "-f", "json", "--no-friction").stdout)
    v = data["velocity"]
    assert v == pytest.approx(math.sqrt(1.0 + 2 * 9.81 * 0.8), rel=1e-15)
    small, wall = data["pairs"][0], data["pairs"][2]
    assert (small["a"], small["b"], wall["b"]) == ("1:15mm", "1:15mm", "lining(mesh)")
    ball = options(radius=0.015, density=7800, youngs=210e9, poisson=0.3, restitution=0.75, velocity=v)
    glass_wall = ["--wall", "--youngs-b", "70e9", "--poisson-b", "0.25"]
    for row, extra, e in ((small, [], 0.75), (wall, glass_wall, 0.6)):
        body = [*ball[:-4], "--restitution", str(e), "--velocity", str(v), *extra]
        verify = json.loads(
            dtcalc(
                "verify", "hertz", *body, "--dt", "2e-6", "-i", "verlet", "--onset-phases", "16", "-f", "json"
            ).stdout
        )
        assert row["alpha"] == verify["alpha_sim"]
        solve = json.loads(dtcalc("solve", "hertz", *body, "--onset-phases", "16", "-f", "json").stdout)
        assert row["dt_solved"] == pytest.approx(solve["dt"], rel=1e-12)
        linear = json.loads(dtcalc("linear", *body, "-f", "json").stdout)
        assert row["rayleigh_time"] == linear["contact_time"]
    # the recommended step: the smallest accuracy step, capped at 0.4 T_R (the deck has no check/timestep/gran)
    accuracy = min(p["dt_solved"] for p in data["pairs"])
    assert data["dt_accuracy"] == accuracy and data["rayleigh_limit"] == 0.4
    rayleigh = 0.4 * min(p["rayleigh_time"] for p in data["pairs"])
    assert data["recommended_dt"] == min(accuracy, rayleigh) and data["limit"] == "rayleigh"
    assert data["governing"] == min(data["pairs"], key=lambda p: p["dt_solved"])
    assert data["passed"] is True and check_once("mill.liggghts", "-f", "json", "--no-friction").exit_code == 0


def test_liggghts_hooke_is_the_linear_spring_of_its_characteristic_velocity(dtcalc, monkeypatch):
    monkeypatch.chdir(DECKS)
    run = dtcalc("check", "hopper.liggghts", "--no-friction", "-f", "json", "-q")
    data = json.loads(run.stdout)
    pellet = data["pairs"][0]
    r, rho, e_mod, nu = pellet["radius_a"], 1200.0, 5e6, 0.45
    m = 4 / 3 * math.pi * r**3 * rho / 2
    y = e_mod / (1 - nu * nu) / 2
    kn = 16 / 15 * math.sqrt(r / 2) * y * (15 * m * 4.0 / (16 * math.sqrt(r / 2) * y)) ** 0.2  # V = 2 m/s
    verify = json.loads(dtcalc("verify", "linear", *options(radius=r, density=rho, youngs=e_mod, poisson=nu,
                                                             restitution=0.5, stiffness=repr(kn), velocity=data["velocity"]),
                               "--dt", "5e-5", "-i", "verlet", "--onset-phases", "16", "-f", "json").stdout)  # fmt: skip
    assert pellet["alpha"] == verify["alpha_sim"] and pellet["alpha"] > 5
    assert run.exit_code == 1  # the deck's step is too coarse for 5 %


def test_a_lammps_deck_with_tsuji_damping_and_a_wall(dtcalc, monkeypatch):
    monkeypatch.chdir(DECKS)
    data = json.loads(check_once("drop.lammps", "-f", "json", "--no-friction").stdout)
    assert data["engine"] == "lammps" and [p["b"] for p in data["pairs"]] == [
        "1:2mm",
        "2:4mm",
        "floor(wall)",
        "2:4mm",
        "floor(wall)",
    ]
    # (the restitution tsuji's e = 0.8 gives: test_front_door's test_tsuji)
    lammps = dtcalc("check", "drop.lammps", "--no-friction", "-f", "lammps").stdout
    # the Rayleigh cap governs here (0.4 T_R below the accuracy step); the comment says so
    assert data["limit"] == "rayleigh"
    assert lammps.startswith(
        f"timestep {data['recommended_dt']!r}  # s; dtcalc check drop.lammps: the rayleigh limit (accuracy governed by"
    )


def test_stdin_equals_the_file(dtcalc, monkeypatch):
    import io
    import sys

    monkeypatch.chdir(DECKS)
    text = (DECKS / "drop.lammps").read_text()
    from_file = json.loads(check_once("drop.lammps", "-f", "json", "--no-friction").stdout)

    class Stdin:
        buffer = io.BytesIO(text.encode())

    monkeypatch.setattr(sys, "stdin", Stdin)
    from_stdin = json.loads(dtcalc("check", "-", "--no-friction", "-f", "json").stdout)
    assert from_stdin["pairs"] == from_file["pairs"] and from_stdin["deck"] == "<stdin>"


# ---------------------------------------------------------------- bad decks: one line, file and line


GOOD = (DECKS / "drop.lammps").read_text()
BAD = [
    ("missing include", GOOD.replace("pair_style granular", "include nowhere.in\npair_style granular"), 11, "cannot read nowhere.in"),
    ("malformed matrix", "units si\nfix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5\n", 2, "4 values expected (an 2×2 matrix)"),
    ("variable loop", "units si\nvariable a equal v_b+1\nvariable b equal v_a*2\ntimestep ${a}\n", 4, "defined through itself"),
    ("undefined variable", "units si\ntimestep ${dt}\n", 2, "variable dt is not defined"),
    ("a 1 MB line", "units si\n" + "x" * 1_000_000 + "\n", 2, "longer than 100,000 characters"),
    ("real units", "units real\n", 1, "units real: dtcalc reads si, cgs and lj units only"),
    ("no step", "units si\n", 1, "no timestep command"),
    ("division by zero", "units si\ntimestep $(1/0)\n", 2, "division by zero"),
    ("a truncated wall (the pour example cut short)", GOOD.replace("fix floor all wall/gran granular hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji zplane 0 NULL", "fix zlower all wall/gran hooke/history 2000.0 NUL"), 13, "fix wall/gran hooke/history: KN KT GAMMAN GAMMAT XMU DAMPFLAG WALLSTYLE … expected, found 2 arguments"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "text", "line", "message"), BAD, ids=[b[0] for b in BAD])
def test_a_bad_deck_is_one_line_with_file_and_line(dtcalc, tmp_path, name, text, line, message):
    path = tmp_path / "in.bad"
    path.write_text(text)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stdout == ""
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr
    assert run.stderr.startswith(f"dtcalc check: error: {path}:{line}: "), run.stderr
    assert message in run.stderr
    with pytest.raises(BadInputFile):
        check_deck(read_deck(text, path), velocity=1.0)


def test_binary_garbage_is_refused(dtcalc, tmp_path):
    path = tmp_path / "garbage.bin"
    path.write_bytes(bytes(range(256)) * 100)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stderr.count("\n") == 1 and f"{path}:1:" in run.stderr


def test_the_expression_grammar():
    values = {"a": 2.0}
    assert Expression("1+2*3", values.get).value() == 7
    assert Expression("(1+2)*3^2", values.get).value() == 27
    assert Expression("-v_a^2 + PI", values.get).value() == pytest.approx(-4 + math.pi)
    assert Expression("sqrt(16)/ln(exp(2))", values.get).value() == 2
    for bad in ("1+", "(1", "__import__('os')", "1 2", "open(1)"):
        with pytest.raises(ValueError):
            Expression(bad, values.get).value()


def test_fixed_particles_are_fixed_bodies(dtcalc, tmp_path):
    # a frozen type (fix freeze on a group of types) is body b held fixed: m* = m_a, as --fixed-b
    text = (
        (DECKS / "drop.lammps")
        .read_text()
        .replace("fix 1 all nve/sphere", "group anchors type 2\nfix hold anchors freeze\nfix 1 all nve/sphere")
    )
    path = tmp_path / "in.frozen"
    path.write_text(text)
    data = json.loads(dtcalc("check", str(path), "--no-friction", "-f", "json", "--velocity", "1").stdout)
    assert [(p["a"], p["b"]) for p in data["pairs"]] == [
        ("1:2mm", "1:2mm"),
        ("1:2mm", "2:4mm (fixed)"),
        ("1:2mm", "floor(wall)"),
    ]
    free = json.loads(dtcalc("check", str(DECKS / "drop.lammps"), "--no-friction", "-f", "json", "--velocity", "1").stdout)
    assert data["pairs"][1]["contact_time"] > free["pairs"][1]["contact_time"]  # m* grows to m_a
    refused = tmp_path / "in.region"
    refused.write_text(text.replace("group anchors type 2", "group anchors region box"))
    run = dtcalc("check", str(refused))
    assert run.exit_code == 2 and "fix freeze on group anchors" in run.stderr


def test_a_cgs_pour_deck_with_a_bare_spring(dtcalc):
    # cgs units, `variable index`, `$k`, gran/hooke/history, a hooke wall, fix pour diam poly … dens …
    data = json.loads(dtcalc("check", str(DECKS / "pour.lammps"), "--no-friction", "-f", "json").stdout)
    bead, wall = data["pairs"]
    assert bead["radius_a"] == pytest.approx(0.0025) and wall["b"] == "zlower(wall)"  # the smallest of the poly sizes
    assert bead["rayleigh_time"] is None  # a spring without a Young's modulus has no Rayleigh time
    # g 981 cm/s²; the fall from the top of fix pour's region slab (15 cm) to the wall zlower (zplane 0.0)
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 9.81 * 0.15), rel=1e-12)
    # kn = 2e6 g/s² = 2000 N/m, γn = 50 /s: eq 9's restitution for ξ = m*γn/(2√(m*·kn))
    m = 4 / 3 * math.pi * 0.0025**3 * 2500 / 2
    xi = m * 50.0 / (2 * math.sqrt(m * 2000.0))
    assert bead["restitution"] == pytest.approx(math.exp(-math.pi * xi / math.sqrt(1 - xi * xi)), rel=1e-12)
    t_c = math.pi / math.sqrt(2000.0 / m - (50.0 / 2) ** 2)  # the damped half period of the spring
    assert bead["contact_time"] == pytest.approx(t_c, rel=1e-12)


@pytest.mark.slow
def test_friction_from_the_deck_is_judged_by_default_and_the_mill_fails_with_it(dtcalc, monkeypatch):
    # before, --friction-from-deck found α_t 7.2 % at the mill's 2 µs and recommended 11.2 µs, above the failing step
    monkeypatch.chdir(DECKS)
    run = check_once("mill.liggghts", "-f", "json")
    data = json.loads(run.stdout)
    assert data["friction_judged"] is True
    assert all(p["alpha_tangential"] is not None and p["alpha_tangential"] >= 0 for p in data["pairs"])
    assert [p["friction"] for p in data["pairs"]][:2] == [0.3, 0.3]  # coefficientFriction 1–1, 1–2
    # judged by the rebound it hands back, the mill's 2 µs is within 1.5 % (α_t, the Coulomb-scaled error at the
    # worst angle, fails it: below); the recommended step is above the deck's
    assert run.exit_code == 0 and data["passed"] is True
    assert max(p["rebound_error"] for p in data["pairs"]) < 1.5
    assert data["recommended_dt"] > data["timestep"]
    assert data["recheck"]["passed"] is True and data["recheck"]["worst"] <= 5
    # the old flag is accepted and changes nothing; --no-friction judges the normal half alone
    assert json.loads(dtcalc("check", "mill.liggghts", "--friction-from-deck", "-f", "json").stdout) == data
    normal = json.loads(check_once("mill.liggghts", "-f", "json", "--no-friction").stdout)
    assert normal["friction_judged"] is False and all(p["alpha_tangential"] is None for p in normal["pairs"])
    # with friction the accuracy step is never larger
    assert data["dt_accuracy"] <= normal["dt_accuracy"]


@pytest.mark.slow
def test_the_mill_fails_by_the_coulomb_criterion_and_its_recommendation_is_below_its_step(dtcalc, monkeypatch):
    # before, --friction-from-deck found α_t 7.2 % at the mill's 2 µs and recommended 11.2 µs, above the failing step
    monkeypatch.chdir(DECKS)
    run = dtcalc("check", "mill.liggghts", "--tangential-criterion", "coulomb", "-f", "json")
    data = json.loads(run.stdout)
    assert run.exit_code == 1 and data["passed"] is False
    assert data["recommended_dt"] < data["timestep"] and data["limit"] == "accuracy"
    assert data["recheck"]["passed"] is True and data["recheck"]["worst"] <= 5


def _with_timestep(tmp_path, name, dt, extra=""):
    """The deck ``name`` (and the files decks read: includes, data files) copied with its timestep line set to ``dt``."""
    for other in [*DECKS.glob("*.include"), *DECKS.glob("*.data")]:
        (tmp_path / other.name).write_text(other.read_text())
    lines = [
        f"timestep {dt!r}" if line.split()[:1] == ["timestep"] else line
        for line in (DECKS / name).read_text().splitlines()
    ]
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n" + extra)
    return path


# The same fact for every deck: the mill's judged whole (with its friction), the others' normal half alone
LONG = ("mill.liggghts", "cohesion.liggghts", "drop.lammps")  # the longest (slow: not in the quick round)
RECHECKED = [pytest.param(name, ("--no-friction",) if name != "mill.liggghts" else (), id=name,
                          marks=[pytest.mark.slow] if name in LONG else [])
             for name in sorted(p.name for p in DECKS.glob("*.l*"))]  # fmt: skip


@pytest.mark.parametrize(("name", "friction"), RECHECKED)
def test_the_recommended_step_passes_its_own_check(dtcalc, monkeypatch, tmp_path, name, friction):
    monkeypatch.chdir(DECKS)
    data = json.loads(check_once(name, "-f", "json", *friction).stdout)
    recommended = data["recommended_dt"]
    assert recommended <= data["dt_accuracy"] and data["recheck"]["passed"] is True
    assert recommended <= min(p["stability_limit"] for p in data["pairs"])
    monkeypatch.chdir(tmp_path)
    again = dtcalc("check", str(_with_timestep(tmp_path, name, recommended)), *friction, "-f", "json", "-q")
    result = json.loads(again.stdout)
    assert result["timestep"] == pytest.approx(recommended, rel=1e-12)
    assert again.exit_code == 0 and result["passed"] is True, [p["judged"] for p in result["pairs"]]
    assert max(p["judged"] for p in result["pairs"]) == pytest.approx(data["recheck"]["worst"], rel=1e-9)


def test_the_decks_own_rayleigh_fraction_caps_the_recommended_step(dtcalc, tmp_path):
    path = _with_timestep(tmp_path, "mill.liggghts", 2e-6, "fix ts all check/timestep/gran 1000 0.1 0.1\n")
    data = json.loads(dtcalc("check", str(path), "--no-friction", "-f", "json", "-q").stdout)
    assert data["rayleigh_limit"] == 0.1 and data["limit"] == "rayleigh"
    assert data["recommended_dt"] == pytest.approx(0.1 * min(p["rayleigh_time"] for p in data["pairs"]), rel=1e-12)
    given = json.loads(dtcalc("check", str(path), "--no-friction", "--rayleigh-limit", "0.3", "-f", "json").stdout)
    assert given["rayleigh_limit"] == 0.3
    uncapped = json.loads(dtcalc("check", str(path), "--no-friction", "--rayleigh-limit", "none", "-f", "json").stdout)
    assert uncapped["rayleigh_limit"] is None and uncapped["limit"] in ("accuracy", "stability", "skin")


def test_an_uncapped_recommendation_above_the_rayleigh_convention_is_warned_about(dtcalc, monkeypatch):
    monkeypatch.chdir(DECKS)
    capped = check_once("drop.lammps", "-f", "json", "--no-friction")
    assert json.loads(capped.stdout)["limit"] == "rayleigh" and "above 0.4" not in capped.stderr
    run = dtcalc("check", "drop.lammps", "--no-friction", "--rayleigh-limit", "none", "-f", "json")
    data = json.loads(run.stdout)
    assert data["rayleigh_limit"] is None and data["limit"] == "accuracy"
    assert "× the smallest Rayleigh time, above 0.4" in run.stderr


@pytest.mark.slow
def test_check_reports_progress_over_its_stages(monkeypatch):
    from dtcalc.check import check_deck
    from dtcalc.decks import read_deck

    monkeypatch.chdir(DECKS)
    calls = []
    deck = read_deck((DECKS / "pour.lammps").read_text(), "pour.lammps")
    check_deck(deck, progress=lambda fraction, steps: calls.append((fraction, steps)))
    fractions = [f for f, _ in calls]
    assert fractions[-1] == 1.0 and fractions == sorted(fractions) and len(set(fractions)) >= 3
    assert calls[0][1] > 0  # the first call carries the estimate the bar decides on


@pytest.mark.slow
def test_the_head_on_solves_beside_the_tangential_half_give_the_same_check(monkeypatch):
    """With worker processes check runs its head-on solves in a worker beside the tangential half: the same
    check to the last digit as in this process alone."""
    from dtcalc.sim import processes

    monkeypatch.chdir(DECKS)
    deck = read_deck((DECKS / "pour.lammps").read_text(), "pour.lammps")
    monkeypatch.setenv("DTCALC_WORKERS", "1")
    here = check_deck(deck)
    monkeypatch.setenv("DTCALC_WORKERS", "2")
    handed = []
    monkeypatch.setattr(processes, "Background", _recorded(processes.Background, handed))
    beside = check_deck(deck)
    processes.shutdown()
    assert [function.__name__ for function in handed] == ["head_on_c_dts"]  # the head-on half ran in a worker
    for field in ("rows", "limits", "dt_recommended", "limit", "recheck", "warnings"):
        assert json.dumps(getattr(here, field), default=str) == json.dumps(getattr(beside, field), default=str)


def _recorded(background, handed):  # (processes.Background, the functions handed it recorded)
    return lambda function, *args: handed.append(function) or background(function, *args)


def _failing_head_on_c_dts(simulations):  # (a module's function: a worker process imports it by name)
    from dtcalc.errors import StepBudgetExceeded

    raise StepBudgetExceeded(2e6, 1_000_000)


@pytest.mark.slow
@pytest.mark.parametrize("workers", ["1", "2"])
def test_an_error_of_the_head_on_half_is_the_one_raised_with_a_worker_or_without(monkeypatch, workers):
    """Where the head-on solves fail, check stops with their error, whether they ran beside the tangential
    half in a worker (whose error is raised here) or before it in this process."""
    import dtcalc.check
    from dtcalc.sim import processes

    monkeypatch.chdir(DECKS)
    monkeypatch.setenv("DTCALC_WORKERS", workers)
    monkeypatch.setattr(dtcalc.check, "head_on_c_dts", _failing_head_on_c_dts)
    handed = []
    monkeypatch.setattr(processes, "Background", _recorded(processes.Background, handed))
    deck = read_deck((DECKS / "pour.lammps").read_text(), "pour.lammps")
    with pytest.raises(BadInputFile, match=r"pour\.lammps:\d+: timestep .*budget of 1,000,000"):
        check_deck(deck)
    processes.shutdown()
    assert bool(handed) == (workers == "2")  # (beside, in a worker, only with workers)


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_an_impact_that_would_overlap_past_the_radii_is_warned_about(dtcalc, monkeypatch):
    # in.pour.flatwall's small hertz beads meet at 24.5 σ/τ: the undamped overlap, 0.655 σ, passes the radius
    # sum (0.5 σ) — in LAMMPS they pass through each other; the step is still judged, and the warning says so
    monkeypatch.chdir(EXAMPLES)
    data = json.loads(check_once("granular/in.pour.flatwall", "-f", "json", "--no-friction").stdout)
    stretched = [w for w in data["warnings"] if "stretched past a collision of spheres" in w]
    assert any(w.startswith("2:0.25σ – 2:0.25σ: ") and "0.655 σ" in w for w in stretched), data["warnings"]


# ---------------------------------------------------------------- the examples with curved region walls


def _wall_radii(data) -> dict:
    """Each wall pair's label → the R_w its verify command carries (None: flat)."""
    out = {}
    for pair in data["pairs"]:
        if pair["radius_b"] is None:
            words = pair["verify_command"].split()
            out[pair["b"]] = float(words[words.index("--wall-radius") + 1]) if "--wall-radius" in words else None
    return out


def _governs(data):
    """The governing pair is the one whose accuracy step is the smallest, and the recommendation is at most it."""
    steps = [p["dt_solved"] for p in data["pairs"]]
    assert data["governing"]["dt_solved"] == min(steps)
    assert 0 < data["recommended_dt"] <= min(steps)


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_the_mixer_is_judged_with_its_drums_curvature_and_its_blades_speed(dtcalc, monkeypatch):
    monkeypatch.chdir(EXAMPLES)
    run = check_once("granregion/in.granregion.mixer", "-f", "json", "--no-friction")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    # region mixer intersect 3 cylreg b1 b2: the drum (cylinder r = 10, inside: R_w = −2r), its caps and the two
    # blades (blocks, side out) flat
    assert _wall_radii(data) == {"mixwall(region cylreg cylinder r=10, inside)": -20.0,
                                 "mixwall(region cylreg cylinder caps, flat; b1 block, flat; b2 block, flat)": None}
    # the blades turn by θ = 2π·step/400000 about (10, 10): their corners (2, 9) are √65 from the axis
    omega = 2 * math.pi / (400000 * data["timestep"])
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 1.0 * 20) + omega * math.sqrt(65), rel=1e-12)
    assert "region b2 rotate" in data["velocity_source"]
    _governs(data)


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_the_funnel_is_judged_at_both_ends_of_its_cone(dtcalc, monkeypatch):
    monkeypatch.chdir(EXAMPLES)
    run = check_once("granregion/in.granregion.funnel", "-f", "json", "--no-friction")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    radii = _wall_radii(data)
    # hopreg = union of the cone (r 2 → 20, inside, open both ends) and the cylinder (r = 2, inside, top open):
    # the cone's narrow end and the cylinder pass the same R_w = −4, the wide end −40, the cylinder's bottom flat;
    # the second hopper3 (line 154, both cylinder ends open) has no flat face; a label it would share names its line
    assert sorted(radii.values(), key=lambda r: (r is None, r)) == [-40.0, -40.0, -4.0, -4.0, None]
    wall_pairs = [p["b"] for p in data["pairs"] if p["radius_b"] is None]
    assert len(set(wall_pairs)) == len(wall_pairs) == 5
    assert [label for label in wall_pairs if "line 154" in label] == [
        "hopper3(region conereg cone's wide end (hi) r=20, inside; line 154)"
    ]
    _governs(data)
    if not data["passed"]:  # the deck's own step is outside the target somewhere: exit 1, said by its pairs
        assert run.exit_code == 1 and any(p["judged"] > data["error"] for p in data["pairs"])


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_a_pair_that_sticks_at_the_impact_speed_is_named_and_the_rest_of_the_deck_judged(dtcalc, monkeypatch):
    # in.pour.drum's 2–2 JKR grains (surface energy 50) stick head on at the impact speed: no rebound, so no error of
    # the step; the deck was refused for them before, now they are named and every other pair is judged
    monkeypatch.chdir(EXAMPLES)
    run = check_once("granular/in.pour.drum", "-f", "json", "--no-friction")
    data = json.loads(run.stdout)
    sticking = [p for p in data["pairs"] if p["sticks"]]
    assert [(p["a"], p["b"], p["model"]) for p in sticking] == [("2:0.25σ", "2:0.25σ", "jkr")]
    (pair,) = sticking
    assert pair["alpha"] is None and pair["judged"] is None and pair["dt_solved"] is None
    assert pair["verify_command"] is None and pair["alpha_recommended"] is None
    others = [p for p in data["pairs"] if not p["sticks"]]
    assert len(others) == len(data["pairs"]) - 1 and all(p["alpha"] > 0 and p["dt_solved"] > 0 for p in others)
    # the recommended step is the other pairs', capped at every pair's stability limit (the sticking one's too)
    assert data["dt_accuracy"] == min(p["dt_solved"] for p in others)
    assert data["limits"]["stability"] == min(p["stability_limit"] for p in data["pairs"])
    assert data["recommended_dt"] == min(data["limits"].values()) and data["recheck"]["passed"] is True
    assert "2:0.25σ – 2:0.25σ: its jkr collision sticks at the impact speed" in run.stderr
    assert "sticks" in dtcalc("check", "granular/in.pour.drum", "--no-friction", "-q").stdout


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_a_deck_whose_every_pair_sticks_is_refused(dtcalc, tmp_path):
    # in.pour.drum with its walls taken out and both pair laws its JKR one: nothing rebounds, nothing to judge
    text = (EXAMPLES / "granular" / "in.pour.drum").read_text()
    hertz = next(line for line in text.splitlines() if line.startswith("pair_coeff") and " hertz/material " in line)
    lines = [line for line in text.replace(hertz, "pair_coeff 1 * jkr 1e5 0.1 0.3 50 tangential mindlin NULL 1.0 0.5 damping tsuji").splitlines()
             if "wall/gran/region" not in line]  # fmt: skip
    (tmp_path / "in.sticky").write_text("\n".join(lines) + "\n")
    run = dtcalc("check", str(tmp_path / "in.sticky"), "--no-friction", "-q")
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1
    assert "in.sticky:45: granular:" in run.stderr and "the bodies stick at this impact speed" in run.stderr


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_the_drums_walls_are_read_and_its_rotation_is_in_the_impact_speed(dtcalc, tmp_path):
    # with in.pour.drum's sticking 2–2 JKR pair the deck's other law, every pair is judged, its walls the drum
    # (cylinder r = 15, inside) and flat faces
    text = (EXAMPLES / "granular" / "in.pour.drum").read_text()
    jkr = next(line for line in text.splitlines() if line.startswith("pair_coeff") and " jkr " in line)
    law = "pair_coeff      2 2 hertz/material 1e5 0.1 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji"
    (tmp_path / "in.drum").write_text(text.replace(jkr, law))
    run = dtcalc("check", str(tmp_path / "in.drum"), "-f", "json", "-q", "--no-friction")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    radii = set(_wall_radii(data).items())
    assert radii == {("3(region curved_wall cylinder r=15, inside)", -30.0),
                     ("3(region curved_wall cylinder caps, flat)", None), ("4(region bottom_wall plane, flat)", None),
                     ("5(region top_wall plane, flat)", None)}  # fmt: skip
    # θ = 2π·elapsed/20000 in the second run: its planes turn about (15, 15) across the 30 × 30 box, corners 15√2
    # away; the free fall is over the box's 30 along y (gravity turned to −y)
    omega = 2 * math.pi / (20000 * data["timestep"])
    assert data["velocity"] == pytest.approx(math.sqrt(2 * 10 * 30) + omega * 15 * math.sqrt(2), rel=1e-12)
    _governs(data)
