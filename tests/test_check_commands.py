"""Each pair of `dtcalc check` names the `dtcalc verify` command that reproduces its head-on α
(``verify_command``), and LAMMPS' own two-particle run of the judged lammps-examples decks gives the
restitution dtcalc simulates for them."""

from __future__ import annotations

import json
import math
import re
import shlex
from pathlib import Path

import pytest
from conftest import check_once
from engines import LammpsRun, Sphere, requires, run_lammps_batch
from test_deck import DECKS, EXAMPLES

EXAMPLE_DECKS = ["granular/in.pour.drum", "granular/in.pour.flatwall", "granregion/in.granregion.box",
                 "granregion/in.granregion.funnel", "granregion/in.granregion.mixer", "pour/in.pour",
                 "pour/in.pour.2d"]  # fmt: skip
PROJECT_DECKS = sorted(p.name for p in DECKS.iterdir() if p.suffix in (".liggghts", ".lammps"))


def _checked(dtcalc, monkeypatch, where: Path, name: str):
    monkeypatch.chdir(where)
    run = check_once(name, "-f", "json", "--no-friction")  # (one run a session: test_deck reads it too)
    assert run.exit_code in (0, 1), run.stderr  # judged: every deck these tests read is
    return json.loads(run.stdout)


def _verify(dtcalc, command: str, *replace) -> dict:
    words = shlex.split(command)
    assert words[:2] == ["dtcalc", "verify"]
    words = words[1:]
    if replace:  # (option, value) in place of (old option, its value)
        old, new, value = replace
        at = words.index(old)
        words[at : at + 2] = [new, value]
    run = dtcalc(*words, "-f", "json", "-q")
    assert run.exit_code in (0, 1), (command, run.stderr)
    return json.loads(run.stdout)


def _assert_reproduced(dtcalc, data):
    commands = 0
    for pair in data["pairs"]:
        command = pair["verify_command"]
        if command is None:
            continue
        commands += 1
        got = _verify(dtcalc, command)["alpha_sim"]
        assert got == pytest.approx(pair["alpha"], rel=1e-9, abs=1e-12), (pair["a"], pair["b"], command)
    return commands


LONG = ("drop.lammps", "cohesion.liggghts")  # the longest (slow: not in the quick round)


@pytest.mark.parametrize("name", [pytest.param(n, marks=[pytest.mark.slow] * (n in LONG)) for n in PROJECT_DECKS])
def test_every_pair_of_the_project_decks_names_the_verify_command_of_its_alpha(dtcalc, monkeypatch, name):
    data = _checked(dtcalc, monkeypatch, DECKS, name)
    assert _assert_reproduced(dtcalc, data) == sum(not pair["sticks"] for pair in data["pairs"])


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
@pytest.mark.parametrize("name", EXAMPLE_DECKS)
def test_every_pair_of_the_judged_lammps_examples_names_the_verify_command_of_its_alpha(dtcalc, monkeypatch, name):
    data = _checked(dtcalc, monkeypatch, EXAMPLES, name)
    # every pair has one, but one that sticks at the impact speed (in.pour.drum's JKR grains: nothing to reproduce)
    assert _assert_reproduced(dtcalc, data) == sum(not pair["sticks"] for pair in data["pairs"])


@pytest.mark.slow
@pytest.mark.parametrize(
    ("deck", "old", "new"),
    [
        ("drop.lammps", "damping tsuji", "damping tsuji limit_damping"),  # granular: a law of verify's options
        (
            "pour.lammps",
            "NULL 0.5 0",
            "NULL 0.5 0 limit_damping",
        ),  # gran/hooke/history and its wall: the keyword of both
    ],
)
def test_limit_damping_is_the_commands_force_end(dtcalc, monkeypatch, tmp_path, deck, old, new):
    for path in DECKS.iterdir():
        text = path.read_text()
        (tmp_path / path.name).write_text(text.replace(old, new) if path.name == deck else text)
    data = _checked(dtcalc, monkeypatch, tmp_path, deck)
    assert all("--contact-end force" in pair["verify_command"] for pair in data["pairs"])
    assert _assert_reproduced(dtcalc, data) == len(data["pairs"])


def test_a_force_end_on_the_papers_damping_is_judged_against_the_converged_restitution():
    # check judges such a deck law against its converged restitution; verify judges the paper's law against ζ
    # unless told otherwise
    from dtcalc.bodies import Body, Pair
    from dtcalc.check import PairCheck, verify_command
    from dtcalc.models import make_law

    pair = Pair(Body(0.002, 2500.0, 63e9, 0.24))
    law = make_law("hertz", pair, restitution=0.9)
    c = PairCheck("1", "1", pair, "hertz", 0.9, None, 0.0, True, 0.9, law, "force")
    command = verify_command(c, 2.0, 1e-7)
    assert "--judge-against converged" in command and "--contact-end force" in command


# ---------------------------------------------------------------- the restitutions against LAMMPS itself

WALL_STYLES = ("xplane", "yplane", "zplane", "zcylinder", "region")
# What the two-particle run does not reproduce as the deck has it, and why it is still the same collision
RUN_NOTES = {
    "granregion/in.granregion.box": "the region wall (a block's flat face) is run as a plane wall of the same law "
    "words: fix wall/gran/region computes a flat face's contact with fix wall/gran's own force routines",
    "pour/in.pour.2d": "a 2d deck run in 3d: the head-on collision is along x, and `set density` (like fix pour) "
    "gives a sphere's mass 4/3·π·r³·ρ in either dimension",
    "granregion/in.granregion.funnel": "a curved surface is run as a region of the same curvature met head on at "
    "x = 0 (a cone's end as the cylinder of the R_w LAMMPS passes there: the law sees R_w alone), the deck's "
    "variables defined first so that its law's words run verbatim",
    "granregion/in.granregion.mixer": "its drum is run as a cylinder of the same radius met head on at x = 0; its "
    "variables are defined first so that its law's words run verbatim",
}


def _curved_region(pair: dict) -> str | None:
    """A `region wreg` whose surface at x = 0, met along +x, passes the pair's R_w (None: a flat wall)."""
    words = shlex.split(pair["verify_command"])
    if "--wall-radius" not in words:
        return None
    r_w = float(words[words.index("--wall-radius") + 1])
    side = "in" if r_w < 0 else "out"
    if "sphere r=" in pair["b"]:
        r = abs(r_w)
        centre = f"{-r if r_w < 0 else r!r} 0.0 0.0"
        return f"region wreg sphere {centre} {r!r} side {side} units box"
    r = abs(r_w) / 2.0  # a cylinder's side, or a cone's end: R_w = ∓2r
    centre = f"{-r if r_w < 0 else r!r} 0.0"  # its axis along y, the oblique runs' tangential direction: sliding
    return f"region wreg cylinder y {centre} {r!r} -1e6 1e6 side {side} units box"  # along it, the normal stays put


def _deck_lines(path: Path) -> list[str]:
    """The deck's commands, continuations (&) joined and comments dropped."""
    lines, held = [], ""
    for raw in path.read_text().splitlines():
        line = held + raw.split("#", 1)[0].strip()
        if line.endswith("&"):
            held = line[:-1] + " "
            continue
        held = ""
        if line:
            lines.append(" ".join(line.split()))
    return lines


def _lammps_setup(path: Path, pair: dict):
    """(pair lines, wall law words or None, the deck's units) of ``pair``, copied from the deck verbatim."""
    lines = _deck_lines(path)
    units = next((line.split()[1] for line in lines if line.startswith("units ")), "lj")
    pair_lines = [line for line in lines if line.split()[0] in ("pair_style", "pair_coeff")]
    wall = None
    if pair["radius_b"] is None:
        fid = re.match(r"(.+?)\((?:wall|region)\b", pair["b"]).group(1)
        words = next(line.split() for line in lines if line.split()[:2] == ["fix", fid])
        start = next(i for i, w in enumerate(words) if w.startswith("wall/gran")) + 1
        end = next(i for i, w in enumerate(words) if w in WALL_STYLES)
        wall = " ".join(words[start:end])
    used = [*pair_lines, wall or ""]
    assert not any("v_" in line for line in used), f"variables to resolve: {used}"
    return pair_lines, wall, units


def _types(label: str) -> int:
    return int(label.split(":")[0])


def _lammps_run(path: Path, data: dict, pair: dict, steps: int, angle: float = 0.0) -> LammpsRun:
    """The two-particle run of ``pair``: the relative speed v at ``angle`` degrees from the line of centres (x),
    its tangential part along y, no momentum (each body its mass share), or a sphere meeting a wall."""
    pair_lines, wall, units = _lammps_setup(path, pair)
    v, r_a = data["velocity"], pair["radius_a"]
    vn, vt = (v, 0.0) if angle == 0.0 else (v * math.cos(math.radians(angle)), v * math.sin(math.radians(angle)))
    rho_a, rho_b = _densities(pair["verify_command"])
    ntypes = max(_types(p["a"]) for p in data["pairs"])
    box = 8.0 * r_a + v * steps * data["timestep"]  # room for the run (a box of the grains' size: LAMMPS sorts by bins)
    if wall is not None:
        # the sphere touches the plane x = 0 and meets it at v; one ulp away, for LAMMPS' walls count a
        # sphere exactly touching as in contact at δ = 0 and damp it at the setup (docs/contact-laws.md)
        position = (math.nextafter(-r_a, -math.inf), 0.0, 0.0)
        spheres = (Sphere(r_a, rho_a, position=position, velocity=(vn, vt, 0.0)),)
        return LammpsRun(tuple(pair_lines), spheres, data["timestep"], steps, wall=wall, types=(_types(pair["a"]),),
                         units=units, ntypes=ntypes, box=box, wall_region=_curved_region(pair),
                         head=_variables(path))  # fmt: skip
    r_b = pair["radius_b"]
    if angle == 0.0:  # equal and opposite (the head-on runs: equal masses or not, as the restitution needs)
        fa = fb = 0.5
    else:  # no momentum: each body its share of the relative velocity (dtcalc's centre-of-mass frame)
        ma, mb = (4.0 / 3.0 * math.pi * r**3 * rho for r, rho in ((r_a, rho_a), (r_b, rho_b)))
        fa, fb = mb / (ma + mb), ma / (ma + mb)
    spheres = (
        Sphere(r_a, rho_a, position=(-r_a, 0.0, 0.0), velocity=(fa * vn, fa * vt, 0.0)),
        Sphere(r_b, rho_b, position=(r_b, 0.0, 0.0), velocity=(-fb * vn, -fb * vt, 0.0)),
    )
    types = (_types(pair["a"]), _types(pair["b"]))
    return LammpsRun(
        tuple(pair_lines), spheres, data["timestep"], steps, types=types, units=units, ntypes=ntypes, box=box,
        head=_variables(path),
    )


def _variables(path: Path) -> tuple:
    """The deck's equal-style and other value variables, verbatim (its law's ${…} words use them); none that
    read the run (step, atoms)."""
    return tuple(line for line in _deck_lines(path) if line.startswith("variable ") and "step" not in line
                 and " atom " not in line)  # fmt: skip


def _densities(command: str):
    words = shlex.split(command)
    rho_a = float(words[words.index("--density") + 1])
    rho_b = float(words[words.index("--density-b") + 1]) if "--density-b" in words else None
    return rho_a, rho_b


def _lammps_restitution(states, v: float, wall: bool) -> float:
    if wall:
        return -states[0].velocity[0] / v
    return (states[1].velocity[0] - states[0].velocity[0]) / v


def lammps_and_dtcalc(dtcalc, monkeypatch, tmp_path, name):
    """Per pair of the deck: (pair, dtcalc's restitution at phase 0, LAMMPS' restitution)."""
    data = _checked(dtcalc, monkeypatch, EXAMPLES, name)
    runs, out = [], []
    data = {**data, "pairs": [pair for pair in data["pairs"] if not pair["sticks"]]}  # (no rebound: not judged)
    for pair in data["pairs"]:
        steps = math.ceil(3.0 * pair["contact_time"] / data["timestep"]) + 20  # the bodies are apart long before
        run = _lammps_run(EXAMPLES / name, data, pair, steps)
        runs += [run, LammpsRun(**{**run.__dict__, "steps": steps + 20})]  # 20 steps later: the same velocities
    states = run_lammps_batch(tmp_path, runs)
    for k, pair in enumerate(data["pairs"]):
        wall = pair["radius_b"] is None
        v = data["velocity"]
        e_lammps, e_later = (_lammps_restitution(states[2 * k + i], v, wall) for i in (0, 1))
        assert e_lammps == e_later, (pair["a"], pair["b"], "still in contact at the end of the run")
        sim = _verify(dtcalc, pair["verify_command"], "--onset-phases", "--onset-phase", "0")
        out.append((pair, sim["restitution_sim"], e_lammps))
    return out


@requires("lammps")
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
@pytest.mark.parametrize("name", EXAMPLE_DECKS)
def test_lammps_gives_the_restitution_dtcalc_simulates_for_each_pair_of_the_examples(
    dtcalc, monkeypatch, tmp_path, name
):
    # RUN_NOTES: where the run differs in form from the deck (the collision is the same)
    through = set()
    for pair, e_dtcalc, e_lammps in lammps_and_dtcalc(dtcalc, monkeypatch, tmp_path, name):
        if _passes_through(pair, e_lammps):
            through.add((pair["a"], pair["b"]))
            continue
        assert e_dtcalc == pytest.approx(e_lammps, rel=1e-9), (pair["a"], pair["b"], e_dtcalc, e_lammps)
    assert through == PASS_THROUGH.get(name, set())  # not the head-on collision dtcalc simulates: not compared


NUMBERS = ("--radius", "--radius-b", "--density", "--density-b", "--stiffness", "--velocity")
# The pairs of the examples whose spheres pass through each other at the impact speed (see _passes_through)
PASS_THROUGH = {"granular/in.pour.flatwall": {("2:0.25σ", "2:0.25σ")}}


def _passes_through(pair: dict, e_lammps: float) -> str | None:
    """Why LAMMPS' collision is not the head-on one dtcalc simulates, or None: the undamped Hertz overlap
    at the impact speed reaches R_a + R_b, so the centres cross and LAMMPS' line of centres turns round
    (dtcalc's one-dimensional collision goes on compressing)."""
    words = shlex.split(pair["verify_command"])
    if pair["radius_b"] is None or words[2] != "hertz" or "--stiffness" not in words:
        return None
    value = {w: float(words[i + 1]) for i, w in enumerate(words) if w in NUMBERS}
    r_a, r_b = value["--radius"], value["--radius-b"]
    m = [4.0 / 3.0 * math.pi * r**3 * value[d] for r, d in ((r_a, "--density"), (r_b, "--density-b"))]
    k = value["--stiffness"] * math.sqrt(r_a * r_b / (r_a + r_b))
    overlap = (5.0 * m[0] * m[1] / (m[0] + m[1]) * value["--velocity"] ** 2 / (4.0 * k)) ** 0.4
    if overlap < r_a + r_b:
        return None
    return (f"{pair['a']} – {pair['b']}: the undamped overlap {overlap:.3g} exceeds R_a + R_b = {r_a + r_b:g} at the "
            f"impact speed: the spheres pass through each other (LAMMPS' restitution {e_lammps:.4g})")  # fmt: skip


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_in_pour_passes_its_own_check_at_its_recommended_step(dtcalc, monkeypatch, tmp_path):
    # before, its pairs were judged with LIGGGHTS' tangential history instead of gran/hooke/history's own rule
    # (dampflag 0, the spring cut at the Coulomb limit): α_t 139 %, a wall pair whose friction solve found no step,
    # and a re-check that failed at 40 × 0.5 % lowered
    monkeypatch.chdir(EXAMPLES)
    data = json.loads(check_once("pour/in.pour", "-f", "json", "-q").stdout)  # (as the friction tests below)
    recommended = data["recommended_dt"]
    assert data["recheck"]["passed"] is True and data["recheck"]["lowered"] == 0
    assert all(pair["dt_solved"] is not None for pair in data["pairs"])
    lines = [
        f"timestep {recommended!r}" if line.split()[:1] == ["timestep"] else line
        for line in (EXAMPLES / "pour" / "in.pour").read_text().splitlines()
    ]
    (tmp_path / "in.pour").write_text("\n".join(lines) + "\n")
    monkeypatch.chdir(tmp_path)
    again = dtcalc("check", "in.pour", "-f", "json", "-q")
    result = json.loads(again.stdout)
    assert result["timestep"] == pytest.approx(recommended, rel=1e-12)
    assert again.exit_code == 0 and result["passed"] is True, [p["judged"] for p in result["pairs"]]


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_an_angle_whose_onsets_end_on_different_branches_is_unconverged(dtcalc, monkeypatch):
    # in.pour's wall pair under LIGGGHTS' tangential history (not the deck's own rule): at 65° the finest
    # reference step ends on one of two tangential outcomes picked by the onset phase (α_t 17.6 % down to
    # ΔT/33000); the touching start alone called it converged, and the wall's friction solve found no step
    from dtcalc.check import tangential
    from dtcalc.decks.models import TangentialParts

    monkeypatch.setattr(tangential, "pair_tangential", lambda c, law: TangentialParts("history", c.friction))
    monkeypatch.chdir(EXAMPLES / "pour")
    data = json.loads(dtcalc("check", "in.pour", "-f", "json", "-q").stdout)  # (patched: not check_once's)
    wall = next(pair for pair in data["pairs"] if pair["radius_b"] is None)
    assert 65.0 in wall["unconverged_angles"] and wall["dt_solved"] is not None
    assert data["recheck"]["passed"] is True


SIZES_DECK = """units si
atom_style granular
region box block -1 1 -1 1 0 1 units box
create_box 2 box
fix m1 all property/global youngsModulus peratomtype 2.1e11 2.1e11
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.75 0.75 0.75 0.75
fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2e-7
fix grav all gravity 9.81 vector 0 0 -1
fix pts1 all particletemplate/sphere 1 atom_type 1 density constant 7800 radius constant 0.002
fix pts2 all particletemplate/sphere 2 atom_type 2 density constant 7800 radius constant 0.04
fix pdd all particledistribution/discrete 99 2 pts1 0.5 pts2 0.5
"""


def _own_alpha_tangential(dtcalc, pair) -> float:
    """α_t of the pair's own collision: `verify` at every angle of check's, the worst."""
    from dtcalc.check import TANGENTIAL_ANGLES

    angles = [
        _verify(dtcalc, f"{pair['verify_command']} --friction {pair['friction']!r} --angle {angle!r}")
        for angle in TANGENTIAL_ANGLES
    ]
    return max(run["alpha_tangential"] for run in angles)


@pytest.mark.slow  # 51 verify runs, each with its own reference
@pytest.mark.parametrize("share_sizes", [False, True], ids=["own", "share-sizes"])
def test_each_pairs_tangential_error_is_that_of_its_own_collision(dtcalc, monkeypatch, tmp_path, share_sizes):
    # a 2 mm ball on a 40 mm one beside equal balls of the same steel. By default each is judged on its own
    # collision (before, all three shared one); with --share-sizes the three share one (the same law and material
    # pair, other sizes), the small ball on the large one off by 0.38 points of α_t (2.18 against its own 1.80 %)
    (tmp_path / "in.sizes").write_text(SIZES_DECK)
    monkeypatch.chdir(tmp_path)
    extra = ("--share-sizes",) if share_sizes else ()
    data = json.loads(dtcalc("check", "in.sizes", "-f", "json", "-q", *extra).stdout)
    assert [(p["radius_a"], p["radius_b"]) for p in data["pairs"]] == [(0.002, 0.002), (0.002, 0.04), (0.04, 0.04)]
    own = [_own_alpha_tangential(dtcalc, pair) for pair in data["pairs"]]
    if not share_sizes:
        # the equal 40 mm balls are the equal 2 mm ones at 20 times the scale: one simulation, each its own step;
        # their rounding differs (1e-16), and the stick–slip history carries it to ~1e-8 of α_t
        tolerance = {0: 1e-9, 1: 1e-9, 2: 1e-7}
        for k, pair in enumerate(data["pairs"]):
            assert pair["alpha_tangential"] == pytest.approx(own[k], rel=tolerance[k], abs=1e-12), pair["b"]
        assert data["pairs"][0]["alpha_tangential"] != pytest.approx(data["pairs"][1]["alpha_tangential"], rel=0.05)
        assert [p["tangential_shared_with"] for p in data["pairs"]] == [None, None, "1:2mm – 1:2mm"]
    else:
        first = data["pairs"][0]
        assert first["tangential_shared_with"] is None
        assert first["alpha_tangential"] == pytest.approx(own[0], rel=1e-9)
        for k, pair in enumerate(data["pairs"][1:], start=1):
            assert pair["tangential_shared_with"] == f"{first['a']} – {first['b']}"
            assert abs(pair["alpha_tangential"] - own[k]) <= 0.4, (pair["a"], pair["b"], own[k])


# ---------------------------------------------------------------- the tangential half: α_t and LAMMPS' spins

FRICTION_DECKS = ["pour/in.pour", "pour/in.pour.2d", "granular/in.pour.drum", "granular/in.pour.flatwall",
                  "granregion/in.granregion.funnel",
                  "granregion/in.granregion.mixer"]  # the examples with friction; fmt: skip


def _checked_with_friction(dtcalc, monkeypatch, where: Path, name: str):
    monkeypatch.chdir(where)
    run = check_once(name, "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr  # judged: every deck these tests read is
    return json.loads(run.stdout)


def _assert_alpha_t_reproduced(dtcalc, data) -> int:
    """Every command that carries the pair's friction gives its judged tangential error at the angle where it is
    worst (ε; α_t with the Coulomb criterion), and, at --angle 0, its head-on α."""
    commands = 0
    for pair in data["pairs"]:
        command = pair["verify_command"]
        if command is None or "--friction" not in command:
            continue
        if _passes_through(pair, math.nan):
            continue  # the spheres pass through each other: no collision of spheres (warned by check)
        commands += 1
        got = _verify(dtcalc, command)
        judged = "alpha_tangential" if pair["tangential_criterion"] == "coulomb" else "rebound_error"
        assert got["angle"] == pair["governing_angle"]
        assert got[judged] == pytest.approx(pair[judged], rel=1e-9), (pair["a"], pair["b"])
        head_on = _verify(dtcalc, command, "--angle", "--angle", "0")
        assert head_on["alpha_sim"] == pytest.approx(pair["alpha"], rel=1e-9, abs=1e-12), (pair["a"], pair["b"])
    return commands


@pytest.mark.slow
@pytest.mark.parametrize("name", ["limitforce.liggghts", "hopper.liggghts", "drop.lammps", "pour.lammps"])
def test_the_command_of_a_pair_with_friction_gives_its_alpha_t(dtcalc, monkeypatch, name):
    data = _checked_with_friction(dtcalc, monkeypatch, DECKS, name)
    assert data["friction_judged"]
    assert _assert_alpha_t_reproduced(dtcalc, data) >= 1


@pytest.mark.slow  # (a check with friction and a verify for each pair)
def test_by_the_coulomb_criterion_the_command_of_a_pair_gives_its_alpha_t(dtcalc, monkeypatch):
    monkeypatch.setenv("DTCALC_WORKERS", "1")
    run = dtcalc("check", str(DECKS / "hopper.liggghts"), "--tangential-criterion", "coulomb", "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    assert all(p["tangential_criterion"] == "coulomb" for p in data["pairs"] if p["friction"])
    assert all("--tangential-criterion coulomb" in p["verify_command"] for p in data["pairs"] if p["governing_angle"])
    assert _assert_alpha_t_reproduced(dtcalc, data) >= 1


@pytest.mark.slow
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
@pytest.mark.parametrize("name", FRICTION_DECKS)
def test_the_examples_with_friction_name_the_command_of_their_alpha_t(dtcalc, monkeypatch, name):
    data = _checked_with_friction(dtcalc, monkeypatch, EXAMPLES, name)
    assert data["friction_judged"]
    # a recommendation passes its own judgement, or there is none: in.pour.flatwall's JKR pairs (α_t 80 % at 70°)
    # and its 2–2 pair (the spheres pass through each other) have no step within the target, and before, the
    # walls' step was recommended and failed its re-check at 78 %
    if any(pair["dt_solved"] is None and not pair["sticks"] for pair in data["pairs"]):
        assert data["recommended_dt"] is None and data["limit"] is None
    else:
        assert data["recheck"]["passed"] is True
    assert _assert_alpha_t_reproduced(dtcalc, data) >= 1
    for pair in data["pairs"]:  # every pair judged on its own collision carries its oblique command: in.pour.flatwall's
        # JKR pairs too, whose head-on collision at the normal speed of their worst angle (70°) sticks (a pair sharing
        # another's collision, in.granregion.funnel's second hopper3, names that pair's command)
        if pair["friction"] > 0 and pair["alpha_tangential"] is not None and pair["tangential_shared_with"] is None:
            assert "--friction" in pair["verify_command"], pair


def test_a_limit_force_pair_names_its_command(dtcalc, monkeypatch):
    # limitForce on the paper's Hertz law: verify judges it, as check does, against the converged restitution
    data = _checked(dtcalc, monkeypatch, DECKS, "limitforce.liggghts")
    (pair,) = data["pairs"]
    assert "--judge-against converged" in pair["verify_command"]
    assert "--contact-end force" in pair["verify_command"]
    assert _assert_reproduced(dtcalc, data) == 1
    # judged against ζ instead, the same collision gives another α: the option is what makes it the pair's
    against_zeta = _verify(dtcalc, pair["verify_command"], "--judge-against", "--judge-against", "restitution")
    assert against_zeta["alpha_sim"] != pytest.approx(pair["alpha"], rel=1e-3)


def _pair_laws(path: Path):
    """Per pair of the deck as check reads it: (normal law, tangential law or None, contact end)."""
    from dtcalc.check import pair_tangential, pairs_of
    from dtcalc.decks import read_deck
    from dtcalc.relations import paper_law

    out = []
    for c in pairs_of(read_deck(path.read_text(), path)):
        law = c.law if c.law is not None else paper_law(c.model, c.pair, c.restitution, stiffness=c.stiffness)
        parts = pair_tangential(c, law)
        out.append((c, law, None if parts is None else parts.law(law, c.pair)))
    return out


TANGENTIAL_ANGLES = (30.0, 70.0)  # a contact that sticks, then slides; one that slides throughout


NO_EXAMPLES = pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: not read")


@requires("lammps")
@pytest.mark.parametrize(
    ("where", "name"),
    [*(pytest.param(EXAMPLES, n, marks=NO_EXAMPLES, id=n) for n in FRICTION_DECKS), (DECKS, "drop.lammps")],
)
def test_lammps_gives_the_spin_and_tangential_velocity_dtcalc_simulates_for_each_pair_with_friction(
    dtcalc, monkeypatch, tmp_path, where, name
):
    # an oblique impact at the deck's step with its law, units and step: LAMMPS' velocities and spins after it
    # against dtcalc's collision of the law check judges the pair with (its tangential part from the deck)
    from dtcalc.sim.oblique import collide_oblique

    data = _checked(dtcalc, monkeypatch, where, name)
    laws = _pair_laws(where / name)
    assert [(c.a, c.b) for c, _, _ in laws] == [(p["a"], p["b"]) for p in data["pairs"]]
    cases, runs, through = [], [], set()
    for pair, (c, law, tangential) in zip(data["pairs"], laws, strict=True):
        if tangential is None:
            assert pair["friction"] == 0.0, (pair["a"], pair["b"])  # the deck's own μ = 0 (in.pour.2d's walls)
            continue
        if pair["sticks"]:
            continue  # no rebound at the impact speed, not judged (in.pour.drum's JKR grains)
        if _passes_through(pair, math.nan):
            through.add((pair["a"], pair["b"]))
            continue
        steps = math.ceil(3.0 * pair["contact_time"] / data["timestep"]) + 20
        for angle in TANGENTIAL_ANGLES:
            run = _lammps_run(where / name, data, pair, steps, angle)
            runs += [run, LammpsRun(**{**run.__dict__, "steps": steps + 20})]
            cases.append((pair, c, law, tangential, angle))
    assert cases, "no pair with friction"
    states = run_lammps_batch(tmp_path, runs)
    v = data["velocity"]
    for k, (pair, c, law, tangential, angle) in enumerate(cases):
        final, later = states[2 * k], states[2 * k + 1]
        assert [s.velocity for s in final] == [s.velocity for s in later], (pair["a"], pair["b"], "still in contact")
        r = collide_oblique(law, tangential, c.pair, v, angle, data["timestep"], onset_phase=0.0,
                            contact_end=c.contact_end)  # fmt: skip
        wall = pair["radius_b"] is None
        w_t = final[0].velocity[1] - (0.0 if wall else final[1].velocity[1])  # relative, along t₀ (y)
        label = (pair["a"], pair["b"], angle)
        assert float(r.tangential_after[0]) == pytest.approx(w_t, rel=1e-9, abs=1e-9 * v), label
        spins = [(float(r.spin_a[0]), final[0].omega[2], c.pair.a.radius)]
        if not wall:
            spins.append((float(r.spin_b[0]), final[1].omega[2], c.pair.b.radius))
        for got, lammps, radius in spins:
            assert got == pytest.approx(lammps, rel=1e-9, abs=1e-9 * v / radius), label
        assert abs(float(r.tangential_after[0]) - v * math.sin(math.radians(angle))) > 1e-3 * v, label  # friction acted
    assert through == PASS_THROUGH.get(name, set())  # not the collision dtcalc simulates: not compared


@pytest.mark.parametrize(
    ("extra", "option"),
    [
        (["--tangential-damping-ratio", "0.5"], "--tangential-damping-ratio"),  # LAMMPS' xγt, without its part
        (["--tangential", "mindlin", "--tangential-stiffness", "1e9", "--sliding", "liggghts"], "--sliding"),
        (["--tangential", "linear_history", "--tangential-stiffness", "1e5", "--tangential-damping", "3"],
         "--tangential-damping"),
        (["--tangential", "linear_history"], "--tangential-stiffness"),  # kt is the part's own
    ],
)  # fmt: skip
def test_verify_refuses_a_tangential_option_another_part_takes(dtcalc, extra, option):
    run = dtcalc("verify", "hertz", "--radius", "0.01", "--velocity", "1", "--friction", "0.3", "--angle", "30", *extra)
    assert run.exit_code == 2 and run.stdout == "" and run.stderr.count("\n") == 1, run.stderr
    assert f"'{option}'" in run.stderr and "Traceback" not in run.stderr


@pytest.mark.slow  # (the longest of the quick round)
def test_verify_runs_lammps_tangential_parts_as_lammps_tangential_defines_them(dtcalc):
    # --tangential linear_history kt with xγt: the same collision as the part built directly (kt 1e5 N/m,
    # γ_t = 0.5 × the normal dashpot, LAMMPS' cut), not LIGGGHTS' history with its defaults
    from dtcalc import Body, Pair
    from dtcalc.models import make_law
    from dtcalc.models.tangential import lammps_tangential
    from dtcalc.sim.oblique import collide_oblique

    words = ["verify", "linear", "--radius", "0.01", "--stiffness", "1e5", "--damping", "velocity",
             "--damping-coefficient", "2.0", "--velocity", "1", "--dt", "1e-5", "--onset-phase", "0",
             "--integrator", "verlet", "--friction", "0.3", "--angle", "30", "-f", "json", "-q"]  # fmt: skip
    lammps = json.loads(dtcalc(*words, "--tangential", "linear_history", "--tangential-stiffness", "3e4",
                               "--tangential-damping-ratio", "0.5").stdout)  # fmt: skip
    history = json.loads(dtcalc(*words).stdout)
    pair = Pair(Body(0.01), Body(0.01))
    law = make_law("linear", pair, stiffness=1e5, damping="velocity", damping_coefficient=2.0)
    r = collide_oblique(law, lammps_tangential(law, 0.3, model="linear_history", kt=3e4, x_gamma_t=0.5), pair, 1.0,
                        30.0, 1e-5, onset_phase=0.0)  # fmt: skip
    assert lammps["tangential_impulse"] == pytest.approx(float(r.tangential_impulse[0]), rel=1e-12)
    assert history["tangential_impulse"] != pytest.approx(lammps["tangential_impulse"], rel=1e-3)
    assert lammps["sliding"] == "lammps"


def test_the_contact_times_at_the_angles_normal_speeds_are_each_speeds_own_step():
    """check's references take ΔT at each angle's normal speed from one checked step and eq 17 alone: the same
    numbers as the paper's step at each speed, for the paper's two laws and a deck's own."""
    from dtcalc.check import TANGENTIAL_ANGLES as CHECKED_ANGLES
    from dtcalc.check import contact_time_of, contact_times_of

    speeds = [0.8 * math.cos(math.radians(angle)) for angle in CHECKED_ANGLES]
    seen = set()
    for path in sorted(DECKS.glob("*.l*")):
        for c, law, _ in _pair_laws(path):
            times = contact_times_of(c, law, speeds)
            assert times == [contact_time_of(c, law, v) for v in speeds], (path.name, c.a, c.b)
            seen.add("own" if c.law is not None else c.model)
    assert seen == {"hertz", "linear", "own"}
