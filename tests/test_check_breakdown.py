"""``check --pair A-B``: one pair's verdict angle by angle, at the deck's step and at the recommended one."""

from __future__ import annotations

import json
import shlex
from pathlib import Path

import pytest
from conftest import check_once

HOPPER = str(Path(__file__).parent / "decks" / "hopper.liggghts")  # one particle class, one cylinder wall
ANGLES = ("--angles", "20,50,80")  # three angles keep the runs short


def _breakdown(*args):
    run = check_once(HOPPER, "-f", "json", *ANGLES, *args)
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout)


def test_the_largest_judged_error_of_the_rows_is_the_pairs_own_at_both_steps():
    data = _breakdown("--pair", "1-1")
    pair, rows = data["pairs"][0], data["pair_angles"]["angles"]
    assert [r["angle"] for r in rows] == [0.0, 20.0, 50.0, 80.0]
    assert rows[0]["judged"] == pair["alpha"]  # head on: the normal verdict
    assert max(r["judged"] for r in rows if r["judged"] is not None) == pytest.approx(pair["judged"], rel=1e-12)
    assert max(r["judged_recommended"] for r in rows if r["judged_recommended"] is not None) == pytest.approx(
        pair["alpha_recommended"], rel=1e-12
    )
    worst = max(rows[1:], key=lambda r: r["judged"] if r["judged"] is not None else -1.0)
    assert worst["angle"] == pair["governing_angle"]
    assert data["pair_angles"]["dt"] == data["timestep"]
    assert data["pair_angles"]["dt_recommended"] == data["recommended_dt"]


@pytest.mark.slow
def test_each_angle_row_is_what_the_pairs_verify_command_gives_at_that_angle(dtcalc):
    """An independent path: verify runs the pair's collision at one angle with its own references."""
    data = _breakdown("--pair", "1-1")
    command = shlex.split(data["pairs"][0]["verify_command"])[1:]
    at = command.index("--angle")
    for row in data["pair_angles"]["angles"][1:]:
        if not row["converged"]:
            continue
        command[at + 1] = repr(row["angle"])
        run = dtcalc(*command, "-f", "json", "-q")
        assert run.exit_code in (0, 1), run.stderr
        verified = json.loads(run.stdout)
        assert verified["rebound_error"] == pytest.approx(row["rebound_error"], rel=1e-9), row["angle"]
        assert verified["alpha_tangential"] == pytest.approx(row["alpha_tangential"], rel=1e-9), row["angle"]


@pytest.mark.parametrize("text", ["hop-1", "1 – hop", "1:2.8MM-HOP (zcylinder)"])
def test_a_pair_is_named_by_its_labels_or_its_type_and_wall_alone_in_either_order(text):
    data = _breakdown("--pair", text, "--no-friction")  # (naming a pair does not depend on its friction)
    wall = data["pairs"][1]
    assert (wall["a"], wall["b"]) == ("1:2.8mm", "hop(zcylinder)")
    assert data["pair_angles"]["pair"] == "1:2.8mm – hop(zcylinder)"


def test_a_pair_the_deck_does_not_have_is_refused_naming_the_option_and_the_pairs(dtcalc):
    run = dtcalc("check", HOPPER, "--pair", "1-2")
    assert run.exit_code == 2
    assert run.stdout == ""
    line = run.stderr.strip()
    assert "\n" not in line and "Traceback" not in line
    assert "--pair: 1-2 is not allowed" in line and "1:2.8mm-1:2.8mm, 1:2.8mm-hop(zcylinder)" in line


def test_without_friction_the_breakdown_is_the_head_on_row_alone():
    data = _breakdown("--pair", "1-1", "--no-friction")
    rows = data["pair_angles"]["angles"]
    assert data["pair_angles"]["friction_judged"] is False
    assert [r["angle"] for r in rows] == [0.0]
    assert rows[0]["judged"] == data["pairs"][0]["judged"]


def test_the_table_prints_the_breakdown_below_the_deck_and_json_has_null_without_the_option():
    run = check_once(HOPPER, *ANGLES, "--pair", "1-1", "--no-friction")
    assert "1:2.8mm – 1:2.8mm, by impact angle" in run.stdout
    assert "the columns at the deck's step 50 µs" in run.stdout
    assert "│    0° │" in run.stdout
    assert _breakdown()["pair_angles"] is None


CONVEYOR = str(Path(__file__).parent / "decks" / "conveyor.liggghts")  # soft grains: ε at 65° sets the step


def _verify_at(dtcalc, command: str, angle: float, dt: float) -> dict:
    words = shlex.split(command)[1:]
    words[words.index("--angle") + 1] = repr(angle)
    words[words.index("--dt") + 1] = repr(dt)
    run = dtcalc(*words, "-f", "json", "-q")
    assert run.exit_code in (0, 1), run.stderr
    return json.loads(run.stdout)


@pytest.mark.slow
def test_the_angle_and_measure_named_as_setting_the_accuracy_step_pass_at_it_and_miss_just_above(dtcalc):
    """The scan answers the last grid step before its first miss, 0.5 % above: verify, with its own references,
    finds the named measure at the named angle within the target at the step and above it 0.5 % higher."""
    data = json.loads(check_once(CONVEYOR, "-f", "json").stdout)
    g = data["governing"]
    assert (g["accuracy_governing_measure"], g["accuracy_governing_angle"]) == ("rebound", 65.0)
    assert g["tangential_shared_with"] is None  # simulated on its own collision: its verify command is exact
    assert "(by ε at 65°)" in check_once(CONVEYOR).stdout
    at = _verify_at(dtcalc, g["verify_command"], 65.0, g["dt_solved"])
    above = _verify_at(dtcalc, g["verify_command"], 65.0, g["dt_solved"] * 1.005)
    assert at["rebound_error"] <= data["error"] < above["rebound_error"]


@pytest.mark.slow
def test_a_step_set_head_on_is_named_so_and_alpha_misses_just_above_it(dtcalc):
    data = _breakdown()
    g = data["governing"]
    assert (g["accuracy_governing_measure"], g["accuracy_governing_angle"]) == ("normal", 0.0)
    assert "(head-on α)" in check_once(HOPPER, *ANGLES).stdout
    at = _verify_at(dtcalc, g["verify_command"], 0.0, g["dt_solved"])
    above = _verify_at(dtcalc, g["verify_command"], 0.0, g["dt_solved"] * 1.005)
    assert at["alpha_sim"] <= data["error"] < above["alpha_sim"]
