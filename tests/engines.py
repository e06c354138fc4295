"""Runners of real DEM engines for two-body cross-checks (LAMMPS and LIGGGHTS, `fix nve/sphere`).

One place for the decks that put two spheres (or one sphere and a plane wall) into a real engine,
run them with velocity Verlet and read back each sphere's velocity and angular velocity to 17
significant digits. The tests write the contact law as the engine's own lines (a ``pair_style``
and its ``pair_coeff``, a ``fix wall/gran`` law) so that no coefficient is translated on the way.

Missing binaries: a test marked with :func:`needs` is skipped, loudly, where the engine is not
installed — except in CI (``CI`` set), where a missing engine is an error.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest

LMP = shutil.which("lmp") or shutil.which("lmp_serial")
LIGGGHTS = shutil.which("liggghts")
BINARIES = {"lammps": LMP, "liggghts": LIGGGHTS}


def needs(engine: str):
    """The marks of a test that runs ``engine`` ("lammps" or "liggghts"): its marker, and a loud skip
    where the binary is missing (an error in CI)."""
    binary = BINARIES[engine]
    if binary is None and os.environ.get("CI"):
        raise RuntimeError(f"{engine} is not installed, but CI must run the cross-checks against it")
    skip = pytest.mark.skipif(
        binary is None, reason=f"{engine.upper()} NOT INSTALLED: the cross-check against a real engine did not run"
    )
    return [getattr(pytest.mark, engine), skip]


def requires(engine: str):
    """A decorator: the marks of :func:`needs` on one test."""

    def decorate(test):
        for mark in needs(engine):
            test = mark(test)
        return test

    return decorate


@dataclass(frozen=True)
class Sphere:
    """A sphere at the start of a run: radius (m), density (kg/m³), position, velocity (m/s), spin (rad/s)."""

    radius: float
    density: float
    position: tuple = (0.0, 0.0, 0.0)
    velocity: tuple = (0.0, 0.0, 0.0)
    omega: tuple = (0.0, 0.0, 0.0)

    @property
    def mass(self) -> float:
        return 4.0 / 3.0 * 3.141592653589793 * self.radius**3 * self.density


@dataclass(frozen=True)
class State:
    """A sphere at the end of a run, as the engine printed it."""

    velocity: tuple
    omega: tuple
    step: int | None = None  # the step the run ended at (LAMMPS)


# Open MPI's start-up probes transports a single-process run does not use (0.4 s → 0.2 s a run)
ENGINE_ENV = dict(os.environ, OMPI_MCA_pml="ob1", OMPI_MCA_btl="self,vader", OMPI_MCA_mtl="^ofi")
_ENV = ENGINE_ENV


def _run(binary: str, tmp_path: Path, deck: str, name: str, screen: bool = False) -> subprocess.CompletedProcess:
    (tmp_path / name).write_text(deck)
    args = [binary, "-in", name, "-log", "none"] + ([] if screen else ["-screen", "none"])
    proc = subprocess.run(args, cwd=tmp_path, capture_output=True, text=True, errors="replace", timeout=300, env=_ENV)
    assert proc.returncode == 0, f"{binary} failed:\n{deck}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


# ---------------------------------------------------------------- LAMMPS

_LAMMPS_HEAD = """\
units {units}
atom_style sphere
atom_modify map array
dimension 3
boundary f f f
region box block -{box!r} {box!r} -{box!r} {box!r} -{box!r} {box!r}
create_box {ntypes} box
"""

_VALUES = ("vx", "vy", "vz")


@dataclass(frozen=True)
class LammpsRun:
    """One LAMMPS run of ``spheres`` (``fix nve/sphere``, step ``dt``, ``steps`` steps).

    ``pair_lines``: the ``pair_style`` line and its ``pair_coeff`` line(s), verbatim. ``wall``: the
    law of a ``fix wall/gran`` plane normal to x at x = ``wall_plane`` (e.g. ``"granular hooke 1e5 0
    tangential linear_nohistory 0 0"`` or ``"hooke/history 1e5 NULL 0 NULL 0.5 1"``). ``types``: the
    atom type of each sphere (default all 1); ``ntypes`` those of the box, ``box`` its half width,
    ``units`` its ``units``. With ``until_separated`` the run stops (``fix halt``) at the first step
    after the bodies have met at which they are apart and receding, at most ``steps``.
    """

    pair_lines: tuple
    spheres: tuple
    dt: float
    steps: int
    wall: str | None = None
    wall_plane: float = 0.0
    until_separated: bool = False
    types: tuple | None = None
    units: str = "si"  # a deck's own units (lj: the same numbers, LAMMPS' granular forces have no unit constants)
    ntypes: int | None = None  # atom types of the box (default: the largest of ``types``)
    box: float = 2.0  # the box's half width
    wall_region: str | None = None  # a `region wreg …` line: the wall is `fix wall/gran/region … region wreg`
    head: tuple = ()  # lines before the run's own (a deck's variables its law's words use)

    def deck(self, out: Path) -> str:
        spheres = self.spheres
        types = self.types or [1] * len(spheres)
        lines = [*self.head, _LAMMPS_HEAD.format(ntypes=self.ntypes or max(types), units=self.units, box=self.box)]
        for k, (s, t) in enumerate(zip(spheres, types, strict=True), start=1):
            x, y, z = s.position
            vx, vy, vz = s.velocity
            wx, wy, wz = s.omega
            lines.append(f"create_atoms {t} single {x!r} {y!r} {z!r}")
            lines.append(f"set atom {k} diameter {2 * s.radius!r} density {s.density!r}")
            lines.append(f"set atom {k} vx {vx!r} vy {vy!r} vz {vz!r}")
            lines.append(f"set atom {k} omega {wx!r} {wy!r} {wz!r}")
        lines += list(self.pair_lines)
        if self.wall is not None and self.wall_region is not None:
            lines += [self.wall_region, f"fix wall all wall/gran/region {self.wall} region wreg"]
        elif self.wall is not None:
            lines.append(f"fix wall all wall/gran {self.wall} xplane NULL {self.wall_plane!r}")
        skin = 0.5 * min(s.radius for s in spheres)
        lines += [
            "comm_modify vel yes",
            f"neighbor {skin!r} bin",
            "neigh_modify delay 0 every 1 check yes",
            "fix move all nve/sphere",
            f"timestep {self.dt!r}",
            "compute om all property/atom omegax omegay omegaz",
        ]
        n = len(spheres)
        keep = []
        for k in range(1, n + 1):
            for c in range(3):
                lines.append(f"variable w{k}{c} equal c_om[{k}][{c + 1}]")
                keep.append(f"v_w{k}{c}")
        lines.append(f"fix keep all ave/time 1 1 1 {' '.join(keep)}")
        if self.until_separated:
            lines += _halt_lines(n, self.wall is not None, self.wall_plane, spheres)
        lines += ["thermo_style custom step", "thermo 0", f"run {self.steps}"]
        words = []
        for k in range(1, n + 1):
            words += [f"$({v}[{k}]:%.17g)" for v in _VALUES]
        words += [f"$(f_keep[{i}]:%.17g)" for i in range(1, 3 * n + 1)]
        lines.append('variable result string "' + " ".join(words[: 3 * n]) + '"')
        lines.append('print "RESULT ${result} ' + " ".join(words[3 * n :]) + f' $(step)" file {out.name}')
        return "\n".join(lines) + "\n"


def run_lammps_batch(tmp_path: Path, runs: list[LammpsRun]) -> list[list[State]]:
    """Run each of ``runs`` in one LAMMPS process (``clear`` between them: LAMMPS' start-up is most
    of a short run's time); each run's final states."""
    outs = [tmp_path / f"result-{i}.txt" for i in range(len(runs))]
    deck = "clear\n".join(run.deck(out) for run, out in zip(runs, outs, strict=True))
    _run(LMP, tmp_path, deck, "in.lammps", screen=True)
    results = []
    for run, out in zip(runs, outs, strict=True):
        n = len(run.spheres)
        values = [float(x) for x in out.read_text().split()[1:]]
        assert len(values) == 6 * n + 1
        step = int(values[-1])
        results.append(
            [
                State(tuple(values[3 * k : 3 * k + 3]), tuple(values[3 * n + 3 * k : 3 * n + 3 * k + 3]), step)
                for k in range(n)
            ]
        )
    return results


def run_lammps(tmp_path: Path, pair_lines, spheres, dt: float, steps: int, **options) -> list[State]:
    """One :class:`LammpsRun` (same arguments); its final states."""
    if isinstance(pair_lines, str):
        pair_lines = [pair_lines]
    return run_lammps_batch(tmp_path, [LammpsRun(tuple(pair_lines), tuple(spheres), dt, steps, **options)])[0]


def _halt_lines(n, wall, wall_plane, spheres):
    """Stop once the bodies have met and then separate again (relative normal velocity > 0, no
    overlap): a fix halt on an equal-style variable."""
    if wall:
        s = spheres[0]
        gap = f"({wall_plane!r}-x[1]-{s.radius!r})"
        receding = f"(vx[1]*({wall_plane!r}-x[1]) < 0)"
    else:
        a, b = spheres[0], spheres[1]
        gap = f"(sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)-{a.radius + b.radius!r})"
        receding = "((vx[2]-vx[1])*(x[2]-x[1])+(vy[2]-vy[1])*(y[2]-y[1])+(vz[2]-vz[1])*(z[2]-z[1]) > 0)"
    return [
        f'variable done equal "({gap} > 0) * {receding} * (step > 1)"',
        "fix halt all halt 1 v_done > 0.5 error continue",
    ]


# ---------------------------------------------------------------- LIGGGHTS

LIGGGHTS_HEAD = """\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
hard_particles yes
region box block -2 2 -2 2 -2 2 units box
create_box 2 box
neighbor {skin!r} bin
neigh_modify delay 0
"""


def liggghts_materials(
    youngs: tuple,
    poisson: tuple,
    restitution: float,
    friction: float,
    cohesion_energy: float | None = None,
    characteristic_velocity: float | None = None,
) -> list[str]:
    """``property/global`` lines for two atom types (a, and b — a sphere or the wall)."""
    e, mu = repr(restitution), repr(friction)
    lines = [
        f"fix m1 all property/global youngsModulus peratomtype {youngs[0]!r} {youngs[1]!r}",
        f"fix m2 all property/global poissonsRatio peratomtype {poisson[0]!r} {poisson[1]!r}",
        f"fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}",
        f"fix m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}",
    ]
    if cohesion_energy is not None:
        c = repr(cohesion_energy)
        lines.append(f"fix m5 all property/global cohesionEnergyDensity peratomtypepair 2 {c} {c} {c} {c}")
    if characteristic_velocity is not None:
        lines.append(f"fix m6 all property/global characteristicVelocity scalar {characteristic_velocity!r}")
    return lines


@dataclass(frozen=True)
class LiggghtsRun:
    """One LIGGGHTS 3.8 run of ``spheres`` (``fix nve/sphere``) for ``steps`` steps.

    ``model``: what follows ``pair_style gran`` (e.g. ``"model hertz tangential history cohesion
    sjkr"``); the same model is given to a primitive wall ``xplane`` at x = ``wall_plane`` of atom
    type 2 when ``wall_plane`` is set (then ``spheres`` is the one sphere, of type 1). Sphere k is
    of type k. LIGGGHTS' ``set`` has no omega: spheres start without spin here.
    """

    model: str
    materials: tuple
    spheres: tuple
    dt: float
    steps: int
    wall_plane: float | None = None

    def deck(self) -> tuple[str, list[str]]:
        spheres = self.spheres
        assert all(s.omega == (0.0, 0.0, 0.0) for s in spheres), "LIGGGHTS 3.8 cannot set an initial spin"
        skin = 0.5 * min(s.radius for s in spheres)
        lines = [LIGGGHTS_HEAD.format(skin=skin), *self.materials]
        lines += [f"pair_style gran {self.model}", "pair_coeff * *", f"timestep {self.dt!r}"]
        if self.wall_plane is not None:
            lines.append(f"fix wall all wall/gran {self.model} primitive type 2 xplane {self.wall_plane!r}")
        for k, s in enumerate(spheres, start=1):
            x, y, z = s.position
            vx, vy, vz = s.velocity
            lines += [
                f"create_atoms {k} single {x!r} {y!r} {z!r}",
                f"set atom {k} diameter {2 * s.radius!r} density {s.density!r}",
                f"group g{k} id {k}",
                f"velocity g{k} set {vx!r} {vy!r} {vz!r}",
            ]
        lines += ["fix integr all nve/sphere", "compute om all property/atom omegax omegay omegaz"]
        names = []
        for k in range(1, len(spheres) + 1):
            for v in _VALUES:
                lines.append(f"variable {v}{k} equal {v}[{k}]")
                names.append(f"v_{v}{k}")
            for c in range(3):
                lines.append(f"variable w{k}{c} equal c_om[{k}][{c + 1}]")
                names.append(f"v_w{k}{c}")
        lines += [
            f"thermo {self.steps}",
            "thermo_style custom step " + " ".join(names),
            "thermo_modify format float %.17g",
            f"run {self.steps}",
        ]
        return "\n".join(lines) + "\n", [name[2:] for name in names]


def run_liggghts_batch(tmp_path: Path, runs: list[LiggghtsRun]) -> list[list[State]]:
    """Run each of ``runs`` in one LIGGGHTS process (``clear`` between them); each run's final
    states, read from its last thermo line."""
    decks = [run.deck() for run in runs]
    proc = _run(LIGGGHTS, tmp_path, "clear\n".join(d for d, _ in decks), "in.liggghts", screen=True)
    out = proc.stdout.splitlines()
    results, at = [], 0
    for run, (_, names) in zip(runs, decks, strict=True):
        at = next(i for i in range(at, len(out)) if out[i].split() == ["Step", *names])
        row = out[at + 2].split()
        assert int(row[0]) == run.steps, row
        values = [float(x) for x in row[1:]]
        n = len(run.spheres)
        results.append(
            [State(tuple(values[6 * k : 6 * k + 3]), tuple(values[6 * k + 3 : 6 * k + 6])) for k in range(n)]
        )
        at += 3
    return results


def run_liggghts(tmp_path: Path, model: str, materials, spheres, dt: float, steps: int, **options) -> list[State]:
    """One :class:`LiggghtsRun` (same arguments); its final states."""
    return run_liggghts_batch(tmp_path, [LiggghtsRun(model, tuple(materials), tuple(spheres), dt, steps, **options)])[0]
