"""A corpus of decks written the way users write them (tests/corpus/): each one runs in its engine, and
`check` judges it (or refuses it for its physics) with the main figures of its verdict asserted here.

The expected figures come from the physics, not from dtcalc: a pair judged without friction has no
α_t; a step is compared with the Rayleigh time or the contact time computed here from the deck's numbers."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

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
    data, err = check(dtcalc, "kiln_no_tangential.liggghts")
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
