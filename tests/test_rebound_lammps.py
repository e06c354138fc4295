"""The rebound error ε read off two LAMMPS runs (Debian's lmp, 29 Sep 2021) of one oblique two-sphere impact,
one at a coarse step and one at the finest step of dtcalc's reference, is dtcalc's ε of that collision
(tests/test_rebound.py holds the LIGGGHTS version).

The law is the corpus deck's own `pair_style gran/hertz/history` line (Hertz with LAMMPS' classic history
spring, dampflag 1), and dtcalc's reading of it is the one `check` prints: the pair's `verify_command`. LAMMPS'
`pair_style granular … tangential mindlin` is not used here: its reference does not converge in the step (its
rule jumps with the step, SPEC's steel impact at 25°), and dtcalc says so rather than give an ε."""

from __future__ import annotations

import json
import math
import shlex
from pathlib import Path

import numpy as np
import pytest
from engines import LammpsRun, Sphere, requires, run_lammps_batch

CORPUS = Path(__file__).resolve().parent / "corpus"
DECK = CORPUS / "two_spheres_thermo.lammps"  # gran/hertz/history 1.0e9 NULL 1.0e4 NULL 0.5 1; d 10 mm, ρ 2500


def _command(dtcalc) -> list[str]:
    """The words of the pair's verify command, as check prints it for the deck."""
    data = json.loads(dtcalc("check", str(DECK), "-f", "json", "-q").stdout)
    (pair,) = data["pairs"]
    words = shlex.split(pair["verify_command"])
    assert words[:2] == ["dtcalc", "verify"] and "--tangential" in words
    return words[1:]


def _set(words: list[str], option: str, *values: str) -> list[str]:
    """``words`` with ``option``'s value(s) replaced (or the option added)."""
    words = list(words)
    if option in words:
        at = words.index(option)
        words[at : at + 2] = [option, *values]
    else:
        words += [option, *values]
    return words


@requires("lammps")
def test_the_rebound_error_is_the_one_two_lammps_runs_give(dtcalc, tmp_path):
    # a 30° impact at 1 m/s at 0.2 of the contact time (ε 0.15 %) and at dtcalc's finest reference step
    angle = 30.0
    pair_style = next(line for line in DECK.read_text().splitlines() if line.startswith("pair_style"))
    radius, density, speed = 0.005, 2500.0, 1.0
    theta = math.radians(angle)
    # a at −R, b at +R on x, touching; (v_a − v_b) = speed·(cos θ, sin θ): the impact at θ from the normal
    va = (0.5 * speed * math.cos(theta), 0.5 * speed * math.sin(theta))
    vb = (-va[0], -va[1])
    spheres = (
        Sphere(radius, density, (-radius, 0.0, 0.0), (*va, 0.0)),
        Sphere(radius, density, (radius, 0.0, 0.0), (*vb, 0.0)),
    )
    contact = 142.5e-6  # the deck's head-on contact at 1 m/s, as LAMMPS ran it (test_corpus); at θ a little longer
    coarse = 0.2 * contact  # about the normal-only 5 % step (C_ΔT ≈ 0.19)
    words = _set(_command(dtcalc), "--angle", repr(angle))
    words = _set(_set(words, "--velocity", repr(speed)), "--dt", repr(coarse))
    words = [w for w in words if w not in ("--onset-phases", "16")]  # touching at the start, as in the runs
    run = dtcalc(*words, "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    data = json.loads(run.stdout)
    assert data["reference_converged"] is True and data["reference_rebound_agreement"] < 1e-3
    rebound = []
    for dt in (coarse, data["reference_dt"]):
        steps = int(1.5 * contact / dt) + 30  # all of the contact and some free flight
        run = LammpsRun((pair_style, "pair_coeff * *"), spheres, dt, steps)
        a, b = run_lammps_batch(tmp_path, [run])[0]
        rebound.append(np.array(a.velocity[:2]) - np.array(b.velocity[:2]))  # v′ along x (n₀) and y (t₀)
    at_dt, finest = rebound
    epsilon = float(np.linalg.norm(at_dt - finest) / np.linalg.norm(finest) * 100)
    assert 0.05 < data["rebound_error"] < 10  # a real error of the step, not the reference's noise
    assert data["rebound_error"] == pytest.approx(epsilon, rel=2e-3)
    # and dtcalc's own run at the coarse step is LAMMPS' (the same law, step for step)
    ours = np.array([data["a_velocity_normal"] - data["b_velocity_normal"],
                     data["a_velocity_tangential"] - data["b_velocity_tangential"]])  # fmt: skip
    np.testing.assert_allclose(ours, at_dt, rtol=0, atol=1e-9 * speed)
