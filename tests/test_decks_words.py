"""Words, quotes and variables as LAMMPS and LIGGGHTS read them (dtcalc/decks/preprocess.py)."""

import json
from pathlib import Path

import pytest

from dtcalc.decks import read_deck
from dtcalc.errors import BadInputFile

DECKS = Path(__file__).resolve().parent / "decks"
QUOTES = DECKS / "quotes.liggghts"
BASE = (DECKS / "drop.lammps").read_text()


def deck_with(tmp_path, text, name="in.deck"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_quotes_group_words_and_a_hash_inside_them_is_no_comment(dtcalc):
    run = dtcalc("check", str(QUOTES), "--no-friction", "-f", "json")
    assert run.exit_code == 0, run.stderr
    data = json.loads(run.stdout)
    assert data["timestep"] == 2e-6  # variable dt equal "1.0e-6*2"
    assert data["pairs"][0]["radius_a"] == pytest.approx(0.015, rel=1e-15)  # equal 'v_rbase * 1.5', rbase later
    deck = read_deck(QUOTES.read_text(), QUOTES)
    assert deck.youngs == {1: 210e9}  # variable E string "210e9"


def test_the_engines_word_splitting():
    from dtcalc.decks.preprocess import split_words, strip_comment

    assert split_words("print \"a b # c\" 'd e' f") == ["print", "a b # c", "d e", "f"]
    assert split_words('print """x "y" z"""') == ["print", 'x "y" z']
    assert strip_comment('print "a # b" # c') == 'print "a # b" '
    assert strip_comment("print 'it''s' # c") == "print 'it''s' "
    for bad in ('print "open', 'print "a"b'):
        with pytest.raises(ValueError):
            split_words(bad)


def test_a_triple_quote_runs_over_lines(tmp_path):
    text = BASE.replace("run 1000", 'print """one # not a comment\n${dt} two\nthree"""\nrun 1000')
    text = text.replace("timestep 1e-7", "variable dt equal 1e-7\ntimestep ${dt}")
    deck = read_deck(text, deck_with(tmp_path, text))
    assert deck.timestep == 1e-7
    bad = deck_with(tmp_path, 'units si\nprint "unclosed\n', "in.bad")
    with pytest.raises(BadInputFile, match=r"in.bad:2: a quote is not closed"):
        read_deck(bad.read_text(), bad)


def test_dollars_inside_quotes_as_each_engine_substitutes_them(tmp_path):
    # LAMMPS (29 Sep 2021) substitutes inside quotes too: an undefined name in a print is an error there
    text = BASE.replace("run 1000", 'print """x ${undefined} y"""\nrun 1000')
    with pytest.raises(BadInputFile, match="variable undefined is not defined"):
        read_deck(text, deck_with(tmp_path, text))
    # LIGGGHTS 3.8 does not: the print's words stay as written, and the deck is read
    text = QUOTES.read_text().replace('print "${title}', 'print "${undefined} ${title}')
    deck = read_deck(text, deck_with(tmp_path, text, "in.liggghts"))
    assert deck.engine == "liggghts" and deck.timestep == 2e-6


@pytest.mark.parametrize(
    ("definition", "use", "value"),
    [
        ("variable s index 2e-7 3e-7", "${s}", 2e-7),  # the first value
        ("variable s loop 4", "$(v_s*1e-7)", 1e-7),  # a loop starts at 1
        ("variable s loop 3 5", "$(v_s*1e-7)", 3e-7),
        ("variable s world 5e-7 6e-7", "${s}", 5e-7),
        ("variable s universe 4e-7 6e-7", "${s}", 4e-7),
        ("variable s string 3e-7", "${s}", 3e-7),
        ("variable s equal 1e-7*(1+2)", "${s}", 3e-7),
        ("variable s equal 1e-7\nvariable s equal 2e-7", "${s}", 2e-7),  # an equal variable redefined
        ("variable s index 3e-7\nvariable s index 9e-7", "${s}", 3e-7),  # an index variable is defined once
        ("variable s internal 6e-7", "${s}", 6e-7),
        ("variable t equal 1e-7\nvariable s equal v_t*2", "$s", 2e-7),  # $x: a one-letter name
        ("variable s equal 2e-7", "$(v_s:%.3e)", 2e-7),  # an immediate with a format
        ("variable s equal (1>0)*4e-7+(2<1)", "${s}", 4e-7),  # comparisons are 1 or 0
    ],
)
def test_variable_styles(tmp_path, definition, use, value):
    text = BASE.replace("timestep 1e-7", f"{definition}\ntimestep {use}")
    deck = read_deck(text, deck_with(tmp_path, text))
    assert deck.timestep == pytest.approx(value, rel=1e-12)


@pytest.mark.slow
def test_var_on_the_command_line_defines_and_overrides(dtcalc, tmp_path):
    text = BASE.replace("timestep 1e-7", "variable dt index 1e-7\ntimestep ${dt}")
    path = deck_with(tmp_path, text)
    plain = json.loads(dtcalc("check", str(path), "--no-friction", "-f", "json").stdout)
    assert plain["timestep"] == 1e-7
    run = dtcalc("check", str(path), "--var", "dt", "2e-7", "--no-friction", "-f", "json")
    assert json.loads(run.stdout)["timestep"] == 2e-7  # as lmp -var dt 2e-7
    # an undefined variable given on the command line, and an equal variable kept at its --var value
    text = BASE.replace(
        "timestep 1e-7", "variable dt equal 1e-7\ntimestep ${dt}\nfix g2 all gravity ${g} vector 0 0 -1"
    )
    path = deck_with(tmp_path, text, "in.two")
    run = dtcalc("check", str(path), "--var", "dt", "3e-7", "--var", "g", "9.81", "--no-friction", "-f", "json")
    assert run.exit_code == 0, run.stderr
    assert json.loads(run.stdout)["timestep"] == 3e-7
    assert "variable dt: kept at its --var value '3e-7'" in run.stderr


def test_atom_and_python_variables_are_skipped_until_a_read_command_uses_one(dtcalc, tmp_path):
    run = dtcalc("check", str(DECKS / "atomvar.liggghts"), "--no-friction", "-f", "json")
    assert run.exit_code == 0, run.stderr  # `variable zmax atom …` for a dynamic group, a python variable
    text = (DECKS / "atomvar.liggghts").read_text().replace("diameter ${d}", "diameter v_zmax")
    path = deck_with(tmp_path, text)
    run = dtcalc("check", str(path))
    assert run.exit_code == 2 and run.stderr.count("\n") == 1
    assert f"{path}:19: variable zmax is an atom variable (defined at {path}:4)" in run.stderr
    text = (DECKS / "atomvar.liggghts").read_text().replace("timestep 1e-7", "timestep ${hook}")
    run = dtcalc("check", str(deck_with(tmp_path, text, "in.py")))
    assert run.exit_code == 2 and "variable hook is a python variable" in run.stderr


def test_a_variable_defined_through_itself_is_refused(tmp_path):
    for text, line in (("units si\nvariable a equal v_a+1\ntimestep ${a}\n", 3),
                       ("units si\nvariable a equal 2*v_b\nvariable b equal v_a/2\ntimestep $(v_a)\n", 4)):  # fmt: skip
        path = deck_with(tmp_path, text)
        with pytest.raises(BadInputFile, match=f":{line}: .*(defined through itself|not defined)"):
            read_deck(text, path)
