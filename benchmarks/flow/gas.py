"""The cooling granular gas of the flow benchmark: its grains, its initial states, its LIGGGHTS runs.

One seed is one initial state (places and velocities), the same at every step, so that the error of a
step can be taken against the reference step seed by seed. The grains start at random places
(random sequential addition, no overlaps, in a periodic box) with one speed ``speed`` in random
directions, in pairs of opposite velocities (the total momentum is zero to rounding and every grain
has the same speed, so dtcalc reads one impact speed from every seed's data file) and no spin.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
TEMPLATE = HERE / "gas.liggghts"
# Open MPI inside a container: shared memory and loopback only (LIGGGHTS is linked against it)
ENGINE_ENV = dict(os.environ, OMPI_MCA_pml="ob1", OMPI_MCA_btl="self,vader", OMPI_MCA_mtl="^ofi")


@dataclass(frozen=True)
class Grains:
    """The soft grains of the issue: Hertz with LIGGGHTS' ``tangential history``, SI units."""

    youngs: float = 5e6  # Pa
    poisson: float = 0.45
    friction: float = 0.5
    radius: float = 1.5e-3  # m
    density: float = 2500.0  # kg/m³

    @property
    def rayleigh_time(self) -> float:
        """T_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E / (2 (1 + ν)) (s)."""
        shear = self.youngs / (2 * (1 + self.poisson))
        return math.pi * self.radius * math.sqrt(self.density / shear) / (0.1631 * self.poisson + 0.8766)


@dataclass(frozen=True)
class Gas:
    """How many grains, how dense, how fast at the start, and how long and how finely it is watched."""

    grains: int = 1000
    solid_fraction: float = 0.15
    speed: float = 1.0  # m/s, every grain's speed at the start
    duration: float = 0.010  # s: the run ends past this time; the late measures are taken at it
    early: float = 0.002  # s: the spin build-up is measured here
    sample: float = 5e-5  # s: thermo output about this often
    skin: float = 5e-4  # m

    def box(self, grains: Grains) -> float:
        """The side of the cubic periodic box (m)."""
        volume = self.grains * 4 / 3 * math.pi * grains.radius**3
        return (volume / self.solid_fraction) ** (1 / 3)


def initial_state(gas: Gas, grains: Grains, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Positions (grains × 3, m) and velocities (m/s) of one seed."""
    if gas.grains % 2:
        raise ValueError("an even number of grains: they start in pairs of opposite velocities")
    rng = np.random.default_rng(seed)
    side, gap = gas.box(grains), 2.05 * grains.radius
    positions = np.empty((gas.grains, 3))
    placed = 0
    while placed < gas.grains:
        p = rng.uniform(0.0, side, 3)
        d = positions[:placed] - p
        d -= side * np.round(d / side)  # the nearest periodic image
        if placed and np.einsum("ij,ij->i", d, d).min() < gap * gap:
            continue
        positions[placed] = p
        placed += 1
    directions = rng.normal(size=(gas.grains // 2, 3))
    directions /= np.linalg.norm(directions, axis=1)[:, None]
    velocities = np.empty((gas.grains, 3))
    velocities[0::2] = gas.speed * directions
    velocities[1::2] = -gas.speed * directions
    return positions, velocities


def write_data(path: Path, gas: Gas, grains: Grains, seed: int) -> None:
    """A LAMMPS data file (atom style granular: id type diameter density x y z) of one seed."""
    positions, velocities = initial_state(gas, grains, seed)
    side = gas.box(grains)
    lines = [f"cooling granular gas, seed {seed}", "", f"{gas.grains} atoms", "1 atom types", ""]
    lines += [f"0 {side:.17g} {axis}lo {axis}hi" for axis in "xyz"]
    lines += ["", "Atoms # granular", ""]
    d, rho = 2 * grains.radius, grains.density
    lines += [f"{i} 1 {d:.17g} {rho:.17g} {x:.17g} {y:.17g} {z:.17g}" for i, (x, y, z) in enumerate(positions, 1)]
    lines += ["", "Velocities", ""]
    lines += [f"{i} {x:.17g} {y:.17g} {z:.17g} 0 0 0" for i, (x, y, z) in enumerate(velocities, 1)]
    path.write_text("\n".join(lines) + "\n")


def data_name(seed: int) -> str:
    return f"gas_seed{seed}.data"


def write_deck(path: Path, gas: Gas, grains: Grains, restitution: float, dt: float, seed: int) -> tuple[int, int]:
    """The deck of one restitution and step from the template (its data file: ``seed``'s); returns
    (steps run, steps between thermo lines)."""
    steps = math.ceil(gas.duration / dt) + 1
    every = max(1, round(gas.sample / dt))
    values = {
        "YOUNGS": grains.youngs, "POISSON": grains.poisson, "FRICTION": grains.friction,
        "RADIUS": grains.radius, "DENSITY": grains.density, "RESTITUTION": restitution,
        "TIMESTEP": dt, "SKIN": gas.skin,
    }  # fmt: skip
    text = TEMPLATE.read_text()
    for key, value in values.items():
        text = text.replace(f"@{key}@", repr(float(value)))
    text = text.replace("@DATA@", data_name(seed)).replace("@EVERY@", str(every)).replace("@STEPS@", str(steps))
    assert "@" not in text, "a placeholder of the template was not filled"
    path.write_text(text)
    return steps, every


def liggghts() -> str | None:
    return shutil.which("liggghts")


def run_deck(deck: Path, seed: int) -> np.ndarray:
    """Run ``deck`` on ``seed``'s data file; its thermo rows (time s, E_tr J, E_rot J)."""
    binary = liggghts()
    if binary is None:
        raise RuntimeError("the liggghts binary is not on PATH")
    args = [binary, "-in", deck.name, "-log", "none", "-var", "data", data_name(seed)]
    proc = subprocess.run(args, cwd=deck.parent, capture_output=True, text=True, errors="replace", env=ENGINE_ENV)
    if proc.returncode != 0 or "ERROR" in proc.stdout:
        raise RuntimeError(f"liggghts failed on {deck} (seed {seed}):\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    return parse_thermo(proc.stdout)


def parse_thermo(text: str) -> np.ndarray:
    """The rows under the ``Step Time c_translational c_rotational`` header, up to ``Loop time``."""
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if line.split()[:2] == ["Step", "Time"])
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("Loop time"):
            break
        words = line.split()
        if len(words) == 4 and words[0].isdigit():
            rows.append([float(w) for w in words[1:]])
    if len(rows) < 2:
        raise RuntimeError("liggghts printed fewer than two thermo rows")
    return np.array(rows)
