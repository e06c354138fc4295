"""The restitution LAMMPS' own damped Hertz laws give the paper's steel balls.

    python benchmarks/engine_restitution.py

Two equal balls (R = 3 cm, ρ = 8000 kg/m³, E = 210 GPa, ν = 0.3) head-on at 0.5 m/s, a fine step
(t_c/2000), run until apart, in LAMMPS itself (tests/engines.py): `pair_style granular
hertz/material … damping tsuji` for e = 0.6 and 0.75 (its η(e) is a fitted polynomial), and
`gran/hertz/history` (kn = (4/3)E*) for γn from the pour example's 50–100 up; then the pour
example's own law (examples/pour/in.pour.2d: kn 4000, γn 100, d = 1, ρ = 1, reduced units) at two
speeds. Results: docs/contact-laws.md.
"""

from __future__ import annotations

import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from engines import LammpsRun, Sphere, run_lammps_batch

R, RHO, E, NU, V = 0.03, 8000.0, 210e9, 0.3, 0.5


def pair(radius=R, density=RHO, v=V):
    a = Sphere(radius, density, (-radius, 0, 0), (v / 2, 0, 0))
    b = Sphere(radius, density, (radius, 0, 0), (-v / 2, 0, 0))
    return (a, b)


def run(lines, bodies, dt, steps):
    return LammpsRun(lines, bodies, dt, steps, until_separated=True)


def restitution(states, v=V):
    return (states[1].velocity[0] - states[0].velocity[0]) / v


def main():
    m = 4 / 3 * math.pi * R**3 * RHO / 2
    e_star = E / (2 * (1 - NU**2))
    contact = 2.868 * (m**2 / (e_star**2 * (R / 2) * V)) ** 0.2  # Hertz contact time
    dt = contact / 2000
    steps = int(1.3 * contact / dt)
    tsuji = (0.6, 0.75)
    gammas = (50.0, 100.0, 1e4, 1e5)
    kn = 4 / 3 * e_star
    granular = "hertz/material {E!r} {e!r} {NU!r} tangential linear_nohistory 0 0 damping tsuji"
    runs = [
        run(("pair_style granular", "pair_coeff * * " + granular.format(E=E, e=e, NU=NU)), pair(), dt, steps)
        for e in tsuji
    ]
    runs += [
        run((f"pair_style gran/hertz/history {kn!r} NULL {g!r} NULL 0.5 0", "pair_coeff * *"), pair(), dt, steps)
        for g in gammas
    ]
    speeds = (1.0, 3.0)
    pour = ("pair_style gran/hertz/history 4000.0 NULL 100.0 NULL 0.5 0", "pair_coeff * *")
    runs += [run(pour, pair(0.5, 1.0, v), 1e-4, 200000) for v in speeds]
    with tempfile.TemporaryDirectory() as tmp:
        results = run_lammps_batch(Path(tmp), runs)
    print(f"steel balls, v = {V} m/s, t_c = {contact * 1e6:.1f} us, dt = t_c/2000")
    for e, states in zip(tsuji, results, strict=False):
        print(f"  granular hertz/material ... damping tsuji, e = {e}: restitution {restitution(states):.4f}")
    for g, states in zip(gammas, results[len(tsuji) :], strict=False):
        print(f"  gran/hertz/history (4/3)E* NULL {g:g} NULL 0.5 0: restitution {restitution(states):.6f}")
    print("examples/pour/in.pour.2d's law (kn 4000, gamma_n 100, d 1, rho 1):")
    for v, states in zip(speeds, results[len(tsuji) + len(gammas) :], strict=True):
        print(f"  v = {v}: restitution {restitution(states, v):.4f}")


if __name__ == "__main__":
    main()
