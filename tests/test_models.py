"""Contact models as parts (dtcalc/models/): the registry, each part's exact limits, and every law
reachable from verify and solve. Their dynamics against the engines that define them: test_laws.py."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import STEEL

from dtcalc import Body, InvalidInput, Pair
from dtcalc.errors import BodiesStick
from dtcalc.models import DAMPING_MODELS, MODELS, Parts, make_law
from dtcalc.sim.headon import collide


def test_the_registry_names_every_part():
    assert MODELS == ("linear", "hertz", "dmt", "jkr")
    assert DAMPING_MODELS == ("restitution", "velocity", "mass_velocity", "viscoelastic", "tsuji")


def test_the_papers_two_laws_are_power_laws_with_their_exponents():
    assert make_law("hertz", STEEL, restitution=0.75).power_form[1::2] == (1.5, 0.25)  # eqs 13, 14
    linear = make_law("linear", STEEL, restitution=0.75, stiffness=1e6)
    assert linear.power_form[1::2] == (1.0, 0.0)  # eqs 6, 9
    assert linear.restitution_exact


@pytest.mark.parametrize(
    ("model", "damping", "exponent"),
    [("linear", "velocity", 0.0), ("linear", "viscoelastic", 0.5), ("hertz", "viscoelastic", 0.5),
     ("hertz", "mass_velocity", 0.0), ("hertz", "tsuji", 0.25), ("linear", "tsuji", 0.0)],
)  # fmt: skip
def test_the_damping_follows_the_normal_part_as_lammps_writes_it(model, damping, exponent):
    # pair_granular.cpp: damp_normal = 1, m*, a·m* (a = √(R*δ)), √(m*·knfac) with knfac = Fⁿₑ/δ
    coeff = {"restitution": 0.6} if damping == "tsuji" else {"damping_coefficient": 2.0}
    law = make_law(model, STEEL, stiffness=1e6 if model == "linear" else 5e9, damping=damping, **coeff)
    assert law.damping_exponent == exponent
    assert not law.restitution_exact


def test_jkr_without_surface_energy_is_hertz():
    delta = np.array([1e-7, 1e-6, 1e-5])
    hertz = make_law("hertz", STEEL, damping="velocity", damping_coefficient=0.0).normal.elastic_force(delta)
    jkr = make_law("jkr", STEEL, surface_energy=1e-12, damping="velocity", damping_coefficient=0.0)
    np.testing.assert_allclose(jkr.normal.elastic_force(delta), hertz, rtol=1e-5)
    assert jkr.end_overlap < 0  # the neck holds below δ = 0


def test_jkr_pull_off_force_is_three_halves_pi_gamma_r_at_the_minimum():
    # the textbook JKR pull-off under load control: F = −(3/2)·π·(2γ)·R* = −3πγR* (Johnson 1971)
    law = make_law("jkr", STEEL, surface_energy=0.5, damping="velocity", damping_coefficient=0.0)
    delta = np.linspace(law.end_overlap, 0.0, 20001)
    assert float(np.min(law.normal.elastic_force(delta))) == pytest.approx(-law.normal.pulloff_force(), rel=1e-6)
    assert law.normal.pulloff_force() == pytest.approx(3 * math.pi * 0.5 * STEEL.effective_radius)


def test_dmt_pulls_with_four_pi_gamma_r_while_in_contact_only():
    law = make_law("dmt", STEEL, surface_energy=0.2, damping="velocity", damping_coefficient=0.0)
    f = law.force(np.array([1e-12, -1e-9]), np.zeros(2))
    assert f[0] == pytest.approx(-4 * math.pi * 0.2 * STEEL.effective_radius, rel=1e-6)
    assert f[1] == 0.0  # contact begins and ends at δ = 0


@pytest.mark.parametrize("radii", [(0.03, 0.03), (0.03, 0.01)])
def test_sjkr_area_is_that_of_the_circle_where_the_spheres_cut(radii):
    ra, rb = radii
    pair = Pair(Body(ra), Body(rb))
    law = make_law("hertz", pair, restitution=0.75, cohesion="sjkr", cohesion_energy_density=1.0)
    delta = 1e-4
    d = ra + rb - delta
    chord_squared = (4 * d * d * ra * ra - (d * d - rb * rb + ra * ra) ** 2) / (4 * d * d)  # circle–circle
    assert law.cohesion.area(delta) == pytest.approx(math.pi * chord_squared, rel=1e-12)


def test_a_cohesive_contact_that_sticks_is_said_to_and_stops():
    law = make_law("hertz", STEEL, restitution=0.5, cohesion="sjkr", cohesion_energy_density=3e8)
    with pytest.raises(BodiesStick, match="stick"):
        collide(law, 0.001, 1e-6)


def test_force_end_is_refused_where_the_normal_part_attracts():
    law = make_law("jkr", STEEL, surface_energy=0.1, damping="viscoelastic", damping_coefficient=1.0)
    with pytest.raises(InvalidInput, match="attracts by design"):
        collide(law, 0.5, 1e-6, contact_end="force")


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [(dict(model="dmt"), "surface energy"), (dict(model="hertz", damping="velocity"), "needs its coefficient"),
     (dict(model="jkr", surface_energy=0.1, restitution=0.75), "no restitution damping"),
     (dict(model="linear", stiffness=1e6, damping="tsuji"), "takes the restitution")],
)  # fmt: skip
def test_a_law_missing_a_coefficient_is_refused_naming_it(kwargs, match):
    model = kwargs.pop("model")
    with pytest.raises(InvalidInput, match=match):
        make_law(model, STEEL, **kwargs)


def test_parts_know_when_they_are_the_papers():
    assert Parts().are_the_papers("hertz")
    assert Parts(damping="restitution").are_the_papers("linear", stiffness=1e6)
    assert not Parts().are_the_papers("hertz", stiffness=5e9)  # LAMMPS' hertz kn
    assert not Parts(damping="tsuji").are_the_papers("hertz")
    assert not Parts().are_the_papers("jkr")


# ----------------------------------------------------------------- by hand: verify and solve


def test_a_law_the_paper_did_not_fit_needs_a_step_to_verify(dtcalc):
    run = dtcalc("verify", "hertz", "-r", "3cm", "-v", "0.5", "--damping", "tsuji")
    assert run.exit_code == 2
    assert "the paper fitted no step to the hertz law" in run.stderr and run.stdout == ""


def test_tsuji_is_judged_against_the_restitution_it_gives(dtcalc):
    # LAMMPS' tsuji polynomial gives e = 0.699 for a deck's 0.6 (measured with LAMMPS: docs/contact-laws.md)
    run = dtcalc("verify", "hertz", "-r", "3cm", "-v", "0.5", "--damping", "tsuji", "--restitution", "0.6",
                 "--dt", "2us", "--integrator", "verlet", "-f", "json")  # fmt: skip
    data = json.loads(run.stdout)
    assert run.exit_code == 0
    assert data["restitution"] == 0.6 and round(data["restitution_converged"], 3) == 0.699
    assert data["alpha_sim"] == pytest.approx(
        abs(data["restitution_converged"] - data["restitution_sim"]) / data["restitution_converged"] * 100
    )
    assert data["alpha_predicted"] is None and data["dt_paper"] is None


@pytest.mark.parametrize(
    "law",
    [
        ["hertz", "--stiffness", "2e9", "--damping", "viscoelastic", "--damping-coefficient", "1e5"],
        ["linear", "--stiffness", "2e6", "--damping", "mass_velocity", "--damping-coefficient", "200"],
        ["linear", "--stiffness", "2e6", "--damping", "velocity", "--damping-coefficient", "15"],
        ["jkr", "--surface-energy", "500", "--damping", "viscoelastic", "--damping-coefficient", "1e6"],
        ["dmt", "--surface-energy", "50", "--damping", "viscoelastic", "--damping-coefficient", "1e6"],
        ["hertz", "--restitution", "0.7", "--cohesion", "sjkr", "--cohesion-energy-density", "3e6"],
    ],
    ids=["gran-hertz-history", "gran-hooke-history", "granular-hooke", "jkr", "dmt", "sjkr"],
)
def test_every_law_solves_and_its_step_verifies(dtcalc, law):
    base = ["-r", "3cm", "-v", "0.5", "--onset-phases", "8"]
    solved = dtcalc("solve", *law, *base, "-f", "json")
    assert solved.exit_code == 0, solved.stderr
    dt = json.loads(solved.stdout)["dt"]
    checked = dtcalc("verify", *law, *base, "--dt", repr(dt), "--integrator", "verlet", "-f", "json")
    data = json.loads(checked.stdout)
    assert checked.exit_code == 0 and data["passed"] and data["alpha_sim"] <= 5.0
    assert data["restitution_agreement"] < 1e-4  # the reference converged
