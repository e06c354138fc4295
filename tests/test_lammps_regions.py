"""Curved region walls (``fix wall/gran/region``) against LAMMPS itself: a sphere meets one surface of a region
head on, along its normal, at the deck's step, and LAMMPS' restitution is the one dtcalc simulates for that
pair with the curvature dtcalc reads from the region (``verify … --wall --wall-radius R_w``)."""

from __future__ import annotations

import json
import math
import shlex

import pytest
from engines import LIGGGHTS, LMP, _run, requires
from test_deck import EXAMPLES

from dtcalc.decks.regions import read_region, surfaces_of

HERTZ_HISTORY = "hertz/history 1e5 NULL 100.0 NULL 0.0 1"  # kn kt γn γt μ dampflag (friction off: head on)
DRUM_LAW = "granular hertz/material 1e5 0.1 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji"  # in.pour.drum's

DECK = """units lj
atom_style sphere
boundary f f f
region box block -30 30 -30 30 -30 30
create_box 1 box
pair_style gran/hertz/history 1e5 NULL 100.0 NULL 0.0 1
pair_coeff * *
{region}
region ins block -1 1 -1 1 -1 1
fix ins all pour 10 1 1 region ins diam one {diameter!r} dens 1.0 1.0 vel 0 0 0 0 -{speed!r}
fix w all wall/gran/region {law} region wreg
timestep {dt!r}
"""

# (region line, where the sphere starts: the surface's point, the outward normal of the contact, R_w expected)
SURFACES = {
    "cylinder inside": ("region wreg cylinder z 0 0 15 -5 5 side in", -30.0),
    "cylinder outside": ("region wreg cylinder z 0 0 15 -5 5 side out", 30.0),
    "sphere inside": ("region wreg sphere 0 0 0 15 side in", -15.0),
    "sphere outside": ("region wreg sphere 0 0 0 15 side out", 15.0),
}


def _lammps_restitution(tmp_path, region, law, inside, radius, v, dt, steps, wall_x=15.0, head=()):
    """A sphere of ``radius`` meets the region's curved surface at x = ``wall_x`` head on along x at ``v`` (from
    inside or outside), ``steps`` steps of ``dt`` (a number, or the deck's own words); ``head``: lines before
    the law (a deck's variables)."""
    x0 = math.nextafter(wall_x - radius, -math.inf) if inside else math.nextafter(wall_x + radius, math.inf)
    vx = v if inside else -v  # one ulp from touching, moving onto the surface
    lines = [*head, "units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
             "region box block -30 30 -30 30 -30 30", "create_box 1 box",
             f"create_atoms 1 single {x0!r} 0.0 0.0 units box",
             f"set atom 1 diameter {2 * radius!r} density 1.0", f"set atom 1 vx {vx!r} vy 0.0 vz 0.0",
             "pair_style gran/hertz/history 1e5 NULL 100.0 NULL 0.0 1", "pair_coeff * *", region,
             f"fix w all wall/gran/region {law} region wreg", "comm_modify vel yes", f"neighbor {0.5 * radius!r} bin",
             "neigh_modify delay 0 every 1 check yes", "fix move all nve/sphere",
             f"timestep {dt if isinstance(dt, str) else repr(dt)}", "thermo_style custom step", "thermo 0",
             f"run {steps}", 'print "RESULT $(vx[1]:%.17g)" file result.txt', "run 20",
             'print "RESULT $(vx[1]:%.17g)" file later.txt']  # fmt: skip
    _run(LMP, tmp_path, "\n".join(lines) + "\n", "in.region", screen=True)
    e, later = (-float((tmp_path / f).read_text().split()[1]) / vx for f in ("result.txt", "later.txt"))
    assert e == later, "still in contact at the end of the run"
    return e


def _checked(dtcalc, monkeypatch, tmp_path, region, law, diameter, speed, dt):
    (tmp_path / "in.deck").write_text(DECK.format(region=region, law=law, diameter=diameter, speed=speed, dt=dt))
    monkeypatch.chdir(tmp_path)
    run = dtcalc("check", "in.deck", "-f", "json", "--no-friction", "--velocity", str(speed))
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout)


def _restitution_of_command(dtcalc, command: str) -> float:
    words = shlex.split(command)[1:]
    at = words.index("--onset-phases")
    words[at : at + 2] = ["--onset-phase", "0"]
    run = dtcalc(*words, "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout)["restitution_sim"]


def test_each_region_passes_the_curvature_lammps_sources_give():
    # region_cylinder.cpp: ∓2·radius on the side, 0 (flat) on the caps; region_sphere.cpp: ∓radius; a union's
    # sub-regions each with its own side, flipped under a compound `side out`; open faces are not met
    regions = {}
    for line in (
        "c cylinder z 0 0 10 0 20 side in",
        "o cylinder z 0 0 2 0 10 side in open 1 open 2",
        "s sphere 0 0 0 4 side out",
        "b block 2 18 9 11 0 4 side out",
        "u union 2 c s",
        "x intersect 2 c b side out",
        "k cone z 0 0 2 20 10 50 side in",
    ):
        words = line.split()
        regions[words[0]] = read_region(words, None)

    def length(word, what):
        return float(word)

    def curvatures(name):
        return [s.curvature for s in surfaces_of(regions, name, length)]

    assert curvatures("c") == [-20.0, None]
    assert curvatures("o") == [-4.0]
    assert curvatures("s") == [4.0]
    assert curvatures("u") == [-20.0, None, 4.0]
    assert curvatures("x") == [20.0, None, None]  # side out: the cylinder met from outside, the block from inside
    # a cone: −2·(local radius), judged at its narrowest end (the largest R*), inside and outside alike
    assert curvatures("k") == [-4.0, -40.0, None]
    words = "k cone z 0 0 20 2 10 50 side out open 1 open 2".split()
    regions["k"] = read_region(words, None)
    assert curvatures("k") == [-4.0, -40.0]
    regions["p"] = read_region("p prism 0 1 0 1 0 1 0 0 0".split(), None)
    with pytest.raises(ValueError, match="prism"):
        surfaces_of(regions, "p", length)


@requires("lammps")
@pytest.mark.parametrize("surface", sorted(SURFACES))
@pytest.mark.parametrize("law", [HERTZ_HISTORY, DRUM_LAW], ids=["hertz-history", "drum-hertz-material"])
def test_lammps_gives_the_restitution_dtcalc_simulates_on_a_curved_region_wall(
    dtcalc, monkeypatch, tmp_path, surface, law
):
    region, expected_radius = SURFACES[surface]
    diameter, speed, dt = 1.0, 1.0, 0.002
    data = _checked(dtcalc, monkeypatch, tmp_path, region, law, diameter, speed, dt)
    (pair,) = [p for p in data["pairs"] if p["radius_b"] is None and "flat" not in p["b"]]  # the caps: flat
    command = pair["verify_command"]
    words = shlex.split(command)
    assert float(words[words.index("--wall-radius") + 1]) == expected_radius, command
    steps = math.ceil(3.0 * pair["contact_time"] / dt) + 20
    e_lammps = _lammps_restitution(tmp_path, region, law, "inside" in surface, diameter / 2, speed, dt, steps)
    e_dtcalc = _restitution_of_command(dtcalc, command)
    assert e_dtcalc == pytest.approx(e_lammps, rel=1e-10), (surface, e_dtcalc, e_lammps)
    # the curvature matters: the same wall flat gives another restitution (here 1e-4 apart or more)
    flat = words[: words.index("--wall-radius")] + words[words.index("--wall-radius") + 2 :]
    assert _restitution_of_command(dtcalc, shlex.join(flat)) != pytest.approx(e_lammps, rel=1e-5)


@requires("lammps")
@pytest.mark.skipif(not EXAMPLES.is_dir(), reason="LAMMPS-EXAMPLES NOT INSTALLED: the real decks were not read")
def test_lammps_gives_the_restitution_dtcalc_simulates_for_the_mixers_curved_wall(dtcalc, monkeypatch, tmp_path):
    # in.granregion.mixer: its hertz/history wall law against its drum (cylinder r = 10, inside: R_w = −20) at the
    # deck's impact speed; LAMMPS runs the deck's own variable lines, law words and `timestep ${dt}` verbatim
    from test_check_commands import _deck_lines

    path = EXAMPLES / "granregion" / "in.granregion.mixer"
    monkeypatch.chdir(path.parent)
    data = json.loads(dtcalc("check", path.name, "-f", "json", "--no-friction", "-q").stdout)
    (pair,) = [p for p in data["pairs"] if "cylinder r=10, inside" in p["b"]]
    words = shlex.split(pair["verify_command"])
    assert float(words[words.index("--wall-radius") + 1]) == -20.0
    lines = _deck_lines(path)
    head = [line for line in lines if line.startswith("variable ")]
    fix = next(line.split() for line in lines if line.startswith("fix mixwall "))
    law = " ".join(fix[fix.index("wall/gran/region") + 1 : fix.index("region")])
    steps = math.ceil(3.0 * pair["contact_time"] / data["timestep"]) + 20
    region = "region wreg cylinder z 0 0 10 -5 5 side in units box"
    e_lammps = _lammps_restitution(tmp_path, region, law, True, pair["radius_a"], data["velocity"], "${dt}", steps,
                                   wall_x=10.0, head=head)  # fmt: skip
    e_dtcalc = _restitution_of_command(dtcalc, pair["verify_command"])
    assert e_dtcalc == pytest.approx(e_lammps, rel=1e-10), (e_dtcalc, e_lammps)


def _cone_run(tmp_path, side: str, r_local: float, radius: float, v: float, dt: float, steps: int) -> float:
    """A sphere meets the side of the cone z 0 0 2 20 −10 30 head on along the side's normal, where the cone's
    radius is ``r_local``, from inside or outside; the restitution along that normal."""
    rlo, rhi, lo, hi = 2.0, 20.0, -10.0, 30.0
    slant = math.hypot(rhi - rlo, hi - lo)
    nx, nz = (hi - lo) / slant, -(rhi - rlo) / slant  # the side's outward normal in the x–z plane
    z = lo + (r_local - rlo) * (hi - lo) / (rhi - rlo)
    s = 1.0 if side == "in" else -1.0
    x0, z0 = r_local - s * nx * radius * (1 + 1e-15), z - s * nz * radius * (1 + 1e-15)
    lines = ["units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
             "region box block -30 30 -30 30 -30 30", "create_box 1 box", f"create_atoms 1 single {x0!r} 0.0 {z0!r}",
             f"set atom 1 diameter {2 * radius!r} density 1.0",
             f"set atom 1 vx {s * v * nx!r} vy 0.0 vz {s * v * nz!r}",
             "pair_style gran/hertz/history 1e5 NULL 100.0 NULL 0.0 1", "pair_coeff * *",
             f"region wreg cone z 0 0 {rlo!r} {rhi!r} {lo!r} {hi!r} side {side}",
             f"fix w all wall/gran/region {HERTZ_HISTORY} region wreg", "comm_modify vel yes",
             f"neighbor {0.5 * radius!r} bin", "neigh_modify delay 0 every 1 check yes", "fix move all nve/sphere",
             f"timestep {dt!r}", "thermo_style custom step", "thermo 0", f"run {steps}",
             'print "RESULT $(vx[1]:%.17g) $(vz[1]:%.17g)" file result.txt']  # fmt: skip
    _run(LMP, tmp_path, "\n".join(lines) + "\n", "in.cone", screen=True)
    vx, vz = (float(w) for w in (tmp_path / "result.txt").read_text().split()[1:3])
    return -(vx * nx + vz * nz) / (s * v)


@requires("lammps")
@pytest.mark.parametrize("side", ["in", "out"])
@pytest.mark.parametrize("r_local", [11.0, 17.75])
def test_lammps_passes_a_cones_side_minus_twice_its_local_radius_inside_and_out(
    dtcalc, monkeypatch, tmp_path, side, r_local
):
    # region_cone.cpp: −2·(local radius) from inside and from outside alike (LAMMPS' sign); dtcalc judges the cone's
    # two ends (R_w = −4 and −40 here); the narrow end's command at R_w = −2·r_local is LAMMPS' run there
    region = f"region wreg cone z 0 0 2 20 -10 30 side {side}"
    diameter, speed, dt = 1.0, 1.0, 0.001
    data = _checked(dtcalc, monkeypatch, tmp_path, region, HERTZ_HISTORY, diameter, speed, dt)
    narrow, wide = [p for p in data["pairs"] if p["radius_b"] is None and "flat" not in p["b"]]
    assert "narrow end (lo) r=2" in narrow["b"] and "wide end (hi) r=20" in wide["b"], (narrow["b"], wide["b"])
    assert "--wall-radius -40.0" in wide["verify_command"]
    assert narrow["contact_time"] < wide["contact_time"]  # the larger R*: the stiffer spring, the shorter contact
    pair = narrow
    words = shlex.split(pair["verify_command"])
    at = words.index("--wall-radius") + 1
    assert float(words[at]) == -4.0
    words[at] = repr(-2.0 * r_local)
    steps = math.ceil(3.0 * pair["contact_time"] / dt) + 20
    e_lammps = _cone_run(tmp_path, side, r_local, diameter / 2, speed, dt, steps)
    e_dtcalc = _restitution_of_command(dtcalc, shlex.join(words))
    assert e_dtcalc == pytest.approx(e_lammps, rel=1e-10), (side, r_local, e_dtcalc, e_lammps)


FRICTION_LAW = "hertz/history 1e5 NULL 100.0 NULL 0.5 1"  # μ = 0.5, dampflag 1


def _oblique_run(tmp_path, law, radius, vn, vt, tangential_axis, dt, steps):
    """A sphere meets the inside of the cylinder z 0 0 15 at x = 15 with (vn along x, vt along ``tangential_axis``);
    its final velocity and spin."""
    x0 = math.nextafter(15.0 - radius, -math.inf)
    v = {"x": vn, "y": 0.0, "z": 0.0}
    v[tangential_axis] = vt
    lines = ["units lj", "atom_style sphere", "atom_modify map array", "boundary f f f",
             "region box block -30 30 -30 30 -30 30", "create_box 1 box", f"create_atoms 1 single {x0!r} 0.0 0.0",
             f"set atom 1 diameter {2 * radius!r} density 1.0",
             f"set atom 1 vx {v['x']!r} vy {v['y']!r} vz {v['z']!r}",
             "pair_style gran/hertz/history 1e5 NULL 100.0 NULL 0.0 1", "pair_coeff * *",
             "region wreg cylinder z 0 0 15 -50 50 side in", f"fix w all wall/gran/region {law} region wreg",
             "comm_modify vel yes", f"neighbor {0.5 * radius!r} bin", "neigh_modify delay 0 every 1 check yes",
             "fix move all nve/sphere", f"timestep {dt!r}", "compute om all property/atom omegax omegay omegaz",
             "variable wx equal c_om[1][1]", "variable wy equal c_om[1][2]", "variable wz equal c_om[1][3]",
             "fix keep all ave/time 1 1 1 v_wx v_wy v_wz", "thermo_style custom step", "thermo 0", f"run {steps}",
             'print "RESULT $(vx[1]:%.17g) $(vy[1]:%.17g) $(vz[1]:%.17g) $(f_keep[1]:%.17g) $(f_keep[2]:%.17g) '
             '$(f_keep[3]:%.17g) $(x[1]:%.17g) $(y[1]:%.17g)" file result.txt']  # fmt: skip
    _run(LMP, tmp_path, "\n".join(lines) + "\n", "in.oblique", screen=True)
    return [float(w) for w in (tmp_path / "result.txt").read_text().split()[1:]]


def _curved_pair_law(tmp_path, dtcalc, monkeypatch, speed, dt):
    from dtcalc.check import pair_tangential, pairs_of
    from dtcalc.decks import read_deck

    region = "region wreg cylinder z 0 0 15 -50 50 side in"
    path = tmp_path / "in.deck"
    path.write_text(DECK.format(region=region, law=FRICTION_LAW, diameter=1.0, speed=speed, dt=dt))
    (c,) = [c for c in pairs_of(read_deck(path.read_text(), path)) if c.pair.is_wall and not c.pair.b.is_flat]
    assert c.pair.b.radius == -30.0
    return c, c.law, pair_tangential(c, c.law).law(c.law, c.pair)


@requires("lammps")
@pytest.mark.parametrize("angle", [30.0, 70.0])  # a contact that sticks, then slides; one that slides throughout
def test_lammps_gives_the_tangential_response_dtcalc_simulates_along_a_cylinders_axis(
    dtcalc, monkeypatch, tmp_path, angle
):
    # sliding along the axis of a cylinder the contact normal does not turn: LAMMPS' collision is dtcalc's planar
    # one with R* = R·R_w/(R + R_w) in the normal and tangential parts alike (the lever arm the particle's R)
    from dtcalc.sim.oblique import collide_oblique

    speed, dt = 1.0, 0.002
    c, law, tangential = _curved_pair_law(tmp_path, dtcalc, monkeypatch, speed, dt)
    vn, vt = speed * math.cos(math.radians(angle)), speed * math.sin(math.radians(angle))
    steps = math.ceil(3.0 * float(law.duration(speed)) / dt) + 20
    _vx, vy, vz, wx, wy, wz, _x, _y = _oblique_run(tmp_path, FRICTION_LAW, 0.5, vn, vt, "z", dt, steps)
    assert (vy, wx, wz) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)  # the collision stayed in the x–z plane
    r = collide_oblique(law, tangential, c.pair, speed, angle, dt, onset_phase=0.0, contact_end=c.contact_end)
    assert float(r.tangential_after[0]) == pytest.approx(vz, rel=1e-9, abs=1e-12)
    assert float(r.spin_a[0]) == pytest.approx(-wy, rel=1e-9, abs=1e-12)  # dtcalc's z = n₀ × t₀ = x × z = −y
    assert abs(vz - vt) > 1e-3 * speed  # friction acted


def _created_height(proc) -> float:
    """The z extent of the domain an engine's ``create_box`` reports ("Created orthogonal box = (…) to (…)")."""
    created = next(line for line in proc.stdout.splitlines() if "Created orthogonal box" in line)
    lo, hi = (float(part.strip(" ()").split()[2]) for part in created.split("=")[1].split(" to "))
    return hi - lo


LATTICES = [("lj", "fcc 0.8"), ("lj", "sc 0.5"), ("lj", "diamond 0.5"), ("lj", "none 2.0"), ("si", "sc 0.01"),
            ("si", "bcc 0.02 spacing 2 2 2"), ("si", "fcc 0.01 origin 0.5 0.5 0.5")]  # fmt: skip


@requires("lammps")
@pytest.mark.parametrize(("units", "lattice"), LATTICES, ids=[f"{u}-{x.split()[0]}" for u, x in LATTICES])
def test_lammps_scales_a_region_in_lattice_units_as_dtcalc_reads_it(tmp_path, units, lattice):
    # the domain a region in lattice units (LAMMPS' default) spans under each lattice: LAMMPS' box against
    # the height dtcalc reads (lattice.cpp: in lj units the scale is a reduced density)
    from dtcalc.decks import read_deck

    lines = [f"units {units}", "atom_style sphere", f"lattice {lattice}", "region box block -3 3 -3 3 0 10",
             "create_box 1 box"]  # fmt: skip
    height = _created_height(_run(LMP, tmp_path, "\n".join(lines) + "\n", "in.lattice", screen=True))
    deck = "\n".join([*lines, "pair_style gran/hertz/history 1e5 NULL 100.0 NULL 0.0 1", "pair_coeff * *",
                      "create_atoms 1 single 0 0 1", "set atom 1 diameter 0.5 density 1.0",
                      "timestep 0.001"])  # fmt: skip
    assert read_deck(deck).height[0] == pytest.approx(height, rel=1e-7)  # (LAMMPS prints 8 digits)
    assert height != pytest.approx(10.0, rel=1e-3)  # (every lattice here scales)


@requires("lammps")
def test_lammps_gives_the_restitution_dtcalc_simulates_on_a_region_wall_in_lattice_units(dtcalc, monkeypatch,
                                                                                         tmp_path):  # fmt: skip
    # under `lattice none 2.0` the cylinder of radius 7.5 (lattice units, LAMMPS' default) is 15 σ: R_w = −30
    region = "lattice none 2.0\nregion wreg cylinder z 0 0 7.5 -2.5 2.5 side in"
    diameter, speed, dt = 1.0, 1.0, 0.002
    data = _checked(dtcalc, monkeypatch, tmp_path, region, HERTZ_HISTORY, diameter, speed, dt)
    (pair,) = [p for p in data["pairs"] if p["radius_b"] is None and "flat" not in p["b"]]
    command = pair["verify_command"]
    words = shlex.split(command)
    assert float(words[words.index("--wall-radius") + 1]) == -30.0, command
    steps = math.ceil(3.0 * pair["contact_time"] / dt) + 20
    e_lammps = _lammps_restitution(tmp_path, region.splitlines()[1], HERTZ_HISTORY, True, diameter / 2, speed, dt,
                                   steps, head=("lattice none 2.0",))  # fmt: skip
    assert _restitution_of_command(dtcalc, command) == pytest.approx(e_lammps, rel=1e-10)


@requires("lammps")
def test_lammps_scales_a_rotations_point_in_lattice_units_but_not_a_moves_displacement(tmp_path):
    # what dtcalc's impact speed of a moving region wall relies on: under `lattice none 2.0` a sphere of radius
    # 1 (2 in box units) moved by v_d = step along x holds an atom at x = 3.5 from step 2 to 5 (its centre at d,
    # not 2d); one of radius 0.5 at (2, 0, 0), turned by π a step about (1, 0, 0), holds the origin at step 1
    # only (about (2, 0, 0) in box units: its centre at 4 comes to 0)
    def counts(region, atom):
        lines = ["units lj", "atom_style sphere", "lattice none 2.0", "region box block -10 10 -10 10 -10 10 units box",
                 "create_box 1 box", f"create_atoms 1 single {atom} 0 0 units box", "variable d equal 1.0*step",
                 "variable t equal PI*step", region, "variable c equal count(all,r)", "fix 1 all nve/sphere",
                 "thermo_style custom step v_c", "thermo 1", "run 5"]  # fmt: skip
        proc = _run(LMP, tmp_path, "\n".join(lines) + "\n", "in.moving", screen=True)
        out = proc.stdout.splitlines()
        start = next(k for k, line in enumerate(out) if line.split()[:2] == ["Step", "v_c"]) + 1
        return [int(float(line.split()[1])) for line in out[start : start + 6]]

    assert counts("region r sphere 0 0 0 1 move v_d NULL NULL", 3.5) == [0, 0, 1, 1, 1, 1]
    assert counts("region r sphere 2 0 0 0.5 rotate v_t 1 0 0 0 0 1", 0.0) == [0, 1, 0, 1, 0, 1]


@requires("liggghts")
def test_liggghts_keeps_a_region_in_box_units_unless_it_says_lattice(tmp_path):
    # LIGGGHTS' region.cpp: scaleflag = 0 by default (LAMMPS': the lattice), as dtcalc reads a LIGGGHTS deck
    def height(units):
        lines = ["units si", "atom_style granular", "lattice sc 0.5", f"region b block 0 1 0 1 0 2{units}",
                 "create_box 1 b"]  # fmt: skip
        return _created_height(_run(LIGGGHTS, tmp_path, "\n".join(lines) + "\n", "in.box", screen=True))

    assert height("") == 2.0 and height(" units box") == 2.0 and height(" units lattice") == 1.0
