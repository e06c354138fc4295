"""Cross-check of the engine against LAMMPS, a real DEM engine.

Two spheres, ``atom_style sphere``, ``fix nve/sphere`` (velocity Verlet) and
``pair_style granular`` with ``hooke K η ... damping velocity`` (the linear
spring–dashpot with η = Cⁿ) or ``hertz/material E 0 ν ... damping velocity``
(undamped Hertz), surfaces touching at t = 0. dtcalc's ``verlet`` lanes must give
LAMMPS' velocities after the collision to 1e-9 relative. Also: the force end against
``limit_damping``, and damped Hertz dynamics against ``damping tsuji`` (same force form
as eq 14, another coefficient).

Installed by ``.ci/run`` (``apt-get install lammps``); skipped, loudly, only
where the ``lmp`` binary is missing outside CI.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from engines import LammpsRun, Sphere, needs, run_lammps_batch

from dtcalc import Body, Pair, hertz_step, linear_step
from dtcalc.models import power_law
from dtcalc.relations import paper_law
from dtcalc.sim.headon import body_velocities_after, collide

pytestmark = needs("lammps")


def lammps_runs(pair: Pair, coeff: str, va: float, vb: float, steps_and_counts) -> list[LammpsRun]:
    """The runs of ``pair`` (a at −R_a, b at +R_b on x: touching) with ``pair_style granular`` ``coeff``."""
    a, b = pair.a, pair.b
    spheres = (
        Sphere(a.radius, a.density, (-a.radius, 0.0, 0.0), (va, 0.0, 0.0)),
        Sphere(b.radius, b.density, (b.radius, 0.0, 0.0), (vb, 0.0, 0.0)),
    )
    lines = ("pair_style granular", f"pair_coeff * * {coeff}")
    return [LammpsRun(lines, spheres, float(dt), steps) for dt, steps in steps_and_counts]


CASES = [
    ("equal steel spheres", Body(0.03), Body(0.03), 0.25, -0.25),
    ("unequal spheres", Body(0.03), Body(0.015, density=2500, youngs=70e9, poisson=0.22), 0.6, -0.2),
]
FRACTIONS = [1e-3, 5e-3, 0.02, 0.05, 0.1]  # C_ΔT from fine to coarse


def check(tmp_path, model, pair, law, va, vb, base_time, coeff=None, contact_end="overlap"):
    v = va - vb
    steps = base_time * np.array(FRACTIONS)
    ours = collide(law, v, steps, integrator="verlet", contact_end=contact_end)
    ua, ub = body_velocities_after(pair, va, vb, ours)
    counts = [int(2.5 * float(np.max(law.duration(v))) / dt) + 20 for dt in steps]
    if coeff is None:
        if model == "linear":
            coeff = f"hooke {law.stiffness!r} {law.damping!r} tangential linear_nohistory 0 0 damping velocity"
        else:
            coeff = (
                f"hertz/material {pair.a.youngs!r} 0 {pair.a.poisson!r} tangential linear_nohistory 0 0 "
                "damping velocity"
            )
    results = run_lammps_batch(tmp_path, lammps_runs(pair, coeff, va, vb, zip(steps, counts, strict=True)))
    for i, (a_after, b_after) in enumerate(results):
        la, lb = a_after.velocity[0], b_after.velocity[0]
        assert ua[i] == pytest.approx(la, rel=1e-9), f"body a at C_dt = {FRACTIONS[i]}"
        assert ub[i] == pytest.approx(lb, rel=1e-9), f"body b at C_dt = {FRACTIONS[i]}"
        assert -ours.velocity_after[i] == pytest.approx(lb - la, rel=1e-9), "rebound velocity"


@pytest.mark.parametrize(("name", "a", "b", "va", "vb"), CASES, ids=[c[0] for c in CASES])
@pytest.mark.parametrize("restitution", [0.75, 0.3])
def test_linear_spring_dashpot_matches_lammps(tmp_path, name, a, b, va, vb, restitution):
    pair = Pair(a, b)
    law = paper_law("linear", pair, restitution)
    check(tmp_path, "linear", pair, law, va, vb, linear_step(pair).contact_time)


@pytest.mark.parametrize("restitution", [0.5, 0.3])
def test_force_end_matches_lammps_limit_damping(tmp_path, restitution):
    # --contact-end force: no attractive force, the bodies separate freely (LAMMPS limit_damping)
    pair = Pair(Body(0.03))
    law = paper_law("linear", pair, restitution)
    coeff = f"hooke {law.stiffness!r} {law.damping!r} tangential linear_nohistory 0 0 damping velocity limit_damping"
    check(tmp_path, "linear", pair, law, 0.25, -0.25, linear_step(pair).contact_time, coeff, contact_end="force")


@pytest.mark.parametrize(("name", "a", "b", "va", "vb"), CASES[:1], ids=[CASES[0][0]])
def test_undamped_hertz_matches_lammps(tmp_path, name, a, b, va, vb):
    # hertz/material takes one E and ν per type: the pair is of one material.
    pair = Pair(a, b)
    law = paper_law("hertz", pair, 1.0)
    check(tmp_path, "hertz", pair, law, va, vb, hertz_step(pair, velocity=va - vb).contact_time)


def test_undamped_hertz_unequal_radii_matches_lammps(tmp_path):
    pair = Pair(Body(0.03), Body(0.012))
    law = paper_law("hertz", pair, 1.0)
    check(tmp_path, "hertz", pair, law, 0.8, -0.1, hertz_step(pair, velocity=0.9).contact_time)


def tsuji_alpha(e):
    """LAMMPS' damping tsuji: η = α(e)·√(m*·k_n), k_n = (4/3)E*·√(R*δ)."""
    return 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6


@pytest.mark.parametrize("contact_end", ["overlap", "force"])
@pytest.mark.parametrize("e", [0.6, 0.9])
def test_damped_hertz_matches_lammps_tsuji(tmp_path, contact_end, e):
    # This LAMMPS build has no restitution-calibrated Hertz damping, but its tsuji damping has the
    # form of eq 14, c·δ^{1/4}·δ', with c = α(e)·√(m*·(4/3)E*√R*) instead of ξ√5·√(...): the engine's
    # damped Hertz dynamics (and its force end, as limit_damping) are checked with that coefficient.
    pair = Pair(Body(0.03))
    k = 4 / 3 * pair.effective_modulus * math.sqrt(pair.effective_radius)
    law = power_law("hertz", k, tsuji_alpha(e) * math.sqrt(pair.effective_mass * k), pair.effective_mass, e)
    coeff = f"hertz/material {pair.a.youngs!r} {e!r} {pair.a.poisson!r} tangential linear_nohistory 0 0 damping tsuji"
    if contact_end == "force":
        coeff += " limit_damping"
    check(
        tmp_path,
        "hertz",
        pair,
        law,
        0.25,
        -0.25,
        hertz_step(pair, velocity=0.5).contact_time,
        coeff,
        contact_end=contact_end,
    )


def test_lammps_tsuji_of_0_8_rebounds_at_the_restitution_check_says_it_gives(tmp_path):
    # drop.lammps' glass beads under `damping tsuji` with e = 0.8: `dtcalc check` says the law gives e = 0.8534
    # (test_front_door, by hand); LAMMPS' own head-on collision at a fine step rebounds at it
    pair = Pair(Body(0.002, density=2500, youngs=63e9, poisson=0.24))
    coeff = "hertz/material 63e9 0.8 0.24 tangential linear_nohistory 0 0 damping tsuji"
    contact = hertz_step(pair, velocity=1.0).contact_time
    dt = contact / 2000
    (run,) = lammps_runs(pair, coeff, 0.5, -0.5, [(dt, 6000)])
    ((a, b),) = run_lammps_batch(tmp_path, [replace(run, box=0.05)])  # (a box of the beads' size: LAMMPS' bins)
    assert (b.velocity[0] - a.velocity[0]) / 1.0 == pytest.approx(0.8534, abs=5e-5)
