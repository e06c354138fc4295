"""The one home of deck → law (dtcalc.decks.laws): each pair of a deck read with its law, the expected
figures worked out here by hand from the deck's own numbers (no collision simulated)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from dtcalc.decks import read_deck
from dtcalc.decks.laws import pairs_of

DECKS = Path(__file__).parent / "decks"
DROP = (DECKS / "drop.lammps").read_text()
GRANULAR_LINE = "pair_coeff * * hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji"
WALL_LAW = "hertz/material 63e9 0.8 0.24 tangential mindlin NULL 1.0 0.4 damping tsuji"


def _masses(r_a, r_b, density=2500.0):
    m_a, m_b = (4.0 / 3.0 * math.pi * r**3 * density for r in (r_a, r_b))
    return m_a * m_b / (m_a + m_b)


def _restitution(ratio):
    """ζ of the damping ratio ξ, eq 10: exp(−πξ/√(1 − ξ²))."""
    return math.exp(-math.pi * ratio / math.sqrt(1.0 - ratio * ratio))


def _deck(tmp_path, text):
    path = tmp_path / "in.deck"
    path.write_text(text)
    return read_deck(text, str(path))


def test_every_pair_of_classes_and_every_class_wall_pair_is_read_once():
    deck = read_deck(DROP, str(DECKS / "drop.lammps"))
    labels = sorted((c.pair.is_wall, c.a, c.b) for c in pairs_of(deck))
    # two classes: 1–1, 1–2, 2–2, and each against the floor
    assert [is_wall for is_wall, _, _ in labels] == [False, False, False, True, True]


def test_lammps_hertz_material_with_tsuji_damping_is_the_papers_hertz_at_the_tsuji_restitution():
    # LAMMPS' damping tsuji: c = η(e)·√(m*·k) with η(e) the polynomial fit of LAMMPS' pair granular doc
    # (1.2728 − 4.2783e + …), which is eq 14 with ξ = η/√5; e = 0.8 here. (The granular wall is no paper's
    # law: it mixes the modulus its own way.)
    deck = read_deck(DROP, str(DECKS / "drop.lammps"))
    e = 0.8
    eta = 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6
    spheres = [c for c in pairs_of(deck) if not c.pair.is_wall]
    assert len(spheres) == 3
    for c in spheres:
        assert (c.model, c.stiffness, c.law, c.restitution_deck) == ("hertz", None, None, e)
        assert c.restitution == pytest.approx(_restitution(eta / math.sqrt(5.0)), rel=1e-12)
        assert c.friction == 0.4
        assert (c.pair.a.youngs, c.pair.a.poisson) == (63e9, 0.24)


def test_lammps_hooke_with_velocity_damping_is_the_linear_spring_of_the_decks_kn_and_eta(tmp_path):
    kn, eta = 1e5, 0.05
    line = f"pair_coeff * * hooke {kn:g} {eta:g} tangential linear_history 28571 0.5 0.4 damping velocity"
    text = DROP.replace(GRANULAR_LINE, line).replace(WALL_LAW, line.removeprefix("pair_coeff * * "))
    pairs = pairs_of(_deck(tmp_path, text))
    ones = next(c for c in pairs if not c.pair.is_wall and c.pair.a.radius == c.pair.b.radius == 0.002)
    m = _masses(0.002, 0.002)
    assert (ones.model, ones.stiffness, ones.material) == ("linear", kn, False)
    assert ones.restitution == pytest.approx(_restitution(eta / (2.0 * math.sqrt(m * kn))), rel=1e-12)


def test_gran_hooke_damps_with_the_effective_mass_times_gamma_n(tmp_path):
    kn, gamma_n = 2e5, 50.0
    text = DROP.replace("pair_style granular", f"pair_style gran/hooke {kn:g} NULL {gamma_n:g} NULL 0.5 1")
    wall = f"fix floor all wall/gran hooke {kn:g} NULL {gamma_n:g} NULL 0.5 1"
    text = text.replace(GRANULAR_LINE + "\n", "pair_coeff * *\n")
    text = text.replace("fix floor all wall/gran granular " + WALL_LAW, wall)
    pairs = pairs_of(_deck(tmp_path, text))
    mixed = next(c for c in pairs if not c.pair.is_wall and c.pair.a.radius != c.pair.b.radius)
    m = _masses(0.002, 0.004)
    assert (mixed.model, mixed.stiffness, mixed.friction) == ("linear", kn, 0.5)
    assert mixed.restitution == pytest.approx(_restitution(m * gamma_n / (2.0 * math.sqrt(m * kn))), rel=1e-12)


def test_a_law_none_of_the_papers_two_is_built_whole_and_judged_as_the_decks_own(tmp_path):
    # LAMMPS' hertz (kn given) with damping viscoelastic: no paper's law; its law is built (a deck law)
    line = "pair_coeff * * hertz 1e9 1e3 tangential linear_history 1e6 0.5 0.4 damping viscoelastic"
    text = DROP.replace(GRANULAR_LINE, line)
    pairs = [c for c in pairs_of(_deck(tmp_path, text)) if not c.pair.is_wall]
    for c in pairs:
        assert c.law is not None and c.law.damping_model == "viscoelastic"
        assert float(c.law.normal.exponent) == 1.5
        assert c.model == c.law.name


def test_a_simulation_given_a_finished_law_runs_that_law_and_refuses_the_papers_setting():
    from dtcalc.bodies import Body, Pair
    from dtcalc.errors import InvalidInput
    from dtcalc.models import make_law
    from dtcalc.studies import Simulation

    pair = Pair(Body(0.002, 2500.0, 63e9, 0.24))
    law = make_law("hertz", pair, stiffness=1e9, damping="viscoelastic", damping_coefficient=1e3)
    simulation = Simulation(model="hertz", pair=pair, integrator="verlet", velocity=1.0, given_law=law)
    assert simulation.law is law
    assert simulation.paper.dt is None  # no step of the paper: the law's own times in its place
    with pytest.raises(InvalidInput, match="paper_setting"):
        refused = Simulation(model="hertz", pair=pair, integrator="verlet", velocity=1.0, given_law=law,
                             paper_setting=True)  # fmt: skip
        _ = refused.law


@pytest.mark.parametrize(
    ("tangential", "ratio", "changes", "refused"),
    [
        ("history", 0.5, {}, "tangential_damping_ratio"),
        ("mindlin", None, {"sliding": "liggghts", "stiffness": 1e9}, "sliding"),
        ("mindlin", None, {"damping": 1.0, "stiffness": 1e9}, "tangential_damping"),
        ("linear_history", None, {}, "tangential_stiffness"),
    ],
)
def test_an_oblique_option_that_does_not_go_with_the_tangential_part_is_refused(tangential, ratio, changes, refused):
    from dtcalc.decks.models import obliquity_of
    from dtcalc.errors import ConflictingInputs

    values = {"angle": 30.0, "friction": 0.3, "spin_a": 0.0, "spin_b": 0.0, "sliding": None, "stiffness": None,
              "damping": None, **changes}  # fmt: skip
    with pytest.raises(ConflictingInputs) as raised:
        obliquity_of(tangential, ratio, **values)
    assert raised.value.quantity == refused


def test_a_lammps_tangential_part_makes_the_obliquity_whose_law_is_that_part():
    from dtcalc.decks.models import obliquity_of

    values = {"angle": 30.0, "friction": 0.3, "spin_a": 0.0, "spin_b": 0.0, "sliding": None, "stiffness": 2e5,
              "damping": None}  # fmt: skip
    obliquity = obliquity_of("linear_history", 0.5, **values)
    assert (obliquity.tangential, obliquity.damping_ratio, obliquity.sliding) == ("linear_history", 0.5, "lammps")
    assert obliquity_of("history", None, **values).sliding == "liggghts"
