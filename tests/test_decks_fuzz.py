"""Mutated real decks: whatever a deck says, check answers with a judgement or one line naming file:line.

The decks are Debian's lammps-examples granular decks and tests/decks/*; each mutation deletes, doubles or
cuts a line short, makes a number nan, −1, 0 or 1e400, or drops garbage bytes into the text."""

import random
import re
import shutil
from pathlib import Path

import pytest

DECKS = Path(__file__).resolve().parent / "decks"
EXAMPLES = Path("/usr/share/lammps/examples")
SOURCES = sorted(DECKS.glob("*.l*")) + sorted(
    p for folder in ("granular", "granregion", "pour") for p in (EXAMPLES / folder).glob("in.*")
)
NUMBER = re.compile(r"(?<![\w.])-?\d+\.?\d*(?:[eE][+-]?\d+)?(?![\w.])")
ONE_LINE = re.compile(r"dtcalc check: error: [^\n]+:\d+: [^\n]+\n")


def mutate(text: str, rng: random.Random) -> bytes:
    lines = text.splitlines()
    i = rng.randrange(len(lines))
    kind = rng.choice(("delete", "double", "cut", "number", "number", "garbage"))
    if kind == "delete":
        del lines[i]
    elif kind == "double":
        lines.insert(i, lines[i])
    elif kind == "cut":
        lines[i] = lines[i][: rng.randrange(len(lines[i]) + 1)]
    elif kind == "number":
        numbered = [k for k, line in enumerate(lines) if NUMBER.search(line) and not line.lstrip().startswith("#")]
        i = rng.choice(numbered)
        found = list(NUMBER.finditer(lines[i]))
        m = rng.choice(found)
        lines[i] = lines[i][: m.start()] + rng.choice(("nan", "-1", "0", "1e400", "-1e400")) + lines[i][m.end() :]
    else:
        data = "\n".join(lines).encode()
        k = rng.randrange(len(data) + 1)
        return data[:k] + bytes(rng.randrange(256) for _ in range(rng.randrange(1, 12))) + data[k:]
    return "\n".join(lines).encode() + b"\n"


def run_mutants(dtcalc, tmp_path, count: int, seed: int):
    for source in DECKS.iterdir():
        shutil.copy(source, tmp_path / source.name)  # includes and data files beside the mutants
    rng = random.Random(seed)
    sources = [s for s in SOURCES if s.is_file()]
    for n in range(count):
        source = sources[n % len(sources)]
        path = tmp_path / f"mutant{n}.{source.name}"
        path.write_bytes(mutate(source.read_text(), rng))
        # reading is fuzzed; friction is judged elsewhere
        assert_one_line_or_judged(dtcalc("check", str(path), "--no-friction"), path, tmp_path)


# mutations pinned (each once escaped a reader as a traceback or a message without file:line)
PINNED = [
    ("pour/in.pour", "fix\t\tzlower all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 &\n\t\tzplane 0.0 2000.0",
     "fix\t\tzlower all wall/gran hooke/history 2000.0 NUL"),  # the line cut short: an IndexError once
    ("pour/in.pour", "pair_coeff\t* *", "pair_coeff\t*"),
    ("granregion/in.granregion.box", "diam one 1.0", "diam one"),
    ("granregion/in.granregion.box", "4000.0 NULL 100.0 NULL 0.5 1 region", "4000.0 NULL 100.0 NULL 0.5 region"),
    ("granular/in.pour.flatwall", "hertz/material 1e5 1e3 0.3 tangential", "hertz/material 1e5 1e3 tangential"),
    ("granular/in.pour.drum", "fix             ins1 all pour 2000 1 1234", "fix             ins1 all pour"),
]  # fmt: skip
DECK_PINNED = [
    ("mill.liggghts", "radius constant ${rsmall}", "radius constant nan"),
    ("drop.lammps", "diameter 0.004 density 2500", "diameter 0.004 density -1"),
    ("pour.lammps", "diam poly 2 0.5 0.3 1.0 0.7", "diam poly 2 0.5"),
    ("pour.lammps", "variable k index 2e6", "variable k index 2"),  # an overdamped spring
    ("pour.lammps", "timestep 1e-5", "timestep 1e400"),
    ("drop.lammps", "timestep 1e-7", "timestep 1e300"),  # the simulation becomes non-finite
    ("drop.lammps", "timestep 1e-7", "timestep 1e-300"),  # more steps than the budget
    ("hopper.liggghts", "zcylinder 0.15 0 0", "zcylinder"),
    ("drop.lammps", "pair_coeff * *", "pair_coeff 2 2"),  # a granular pair without coefficients
]


def assert_one_line_or_judged(run, path, tmp_path):
    assert run.exit_code in (0, 1, 2), (path.read_bytes(), run)
    assert "Traceback" not in run.stderr, (path.read_bytes(), run.stderr)
    if run.exit_code == 2:
        assert ONE_LINE.fullmatch(run.stderr), (path.read_bytes(), run.stderr)
        assert run.stderr.startswith(f"dtcalc check: error: {tmp_path}"), run.stderr  # the deck or its include


@pytest.mark.parametrize(
    ("source", "old", "new"), PINNED + DECK_PINNED, ids=[f"{p[0]}:{p[2][-12:]}" for p in PINNED + DECK_PINNED]
)
def test_pinned_mutations(dtcalc, tmp_path, source, old, new):
    for deck in DECKS.iterdir():
        shutil.copy(deck, tmp_path / deck.name)
    origin = DECKS / source if (DECKS / source).is_file() else EXAMPLES / source
    if not origin.is_file():
        pytest.skip(f"LAMMPS-EXAMPLES NOT INSTALLED: {origin} was not read")  # (CI installs them: test_deck)
    text = origin.read_text()
    assert old in text, old
    path = tmp_path / f"mutant.{origin.name}"
    path.write_text(text.replace(old, new, 1))
    assert_one_line_or_judged(dtcalc("check", str(path), "--no-friction"), path, tmp_path)


@pytest.mark.slow  # (the longest of the quick round)
def test_mutated_decks_are_judged_or_refused_in_one_line(dtcalc, tmp_path):
    run_mutants(dtcalc, tmp_path, 48, seed=15)


@pytest.mark.slow
def test_many_mutated_decks(dtcalc, tmp_path):
    run_mutants(dtcalc, tmp_path, 120, seed=1515)
