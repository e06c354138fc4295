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
        run = dtcalc("check", str(path))
        assert run.exit_code in (0, 1, 2), (path.read_bytes(), run)
        assert "Traceback" not in run.stderr, (path.read_bytes(), run.stderr)
        if run.exit_code == 2:
            assert ONE_LINE.fullmatch(run.stderr), (path.read_bytes(), run.stderr)
            assert run.stderr.startswith(f"dtcalc check: error: {tmp_path}"), run.stderr  # the deck or its include


def test_mutated_decks_are_judged_or_refused_in_one_line(dtcalc, tmp_path):
    run_mutants(dtcalc, tmp_path, 48, seed=15)


@pytest.mark.slow
def test_many_mutated_decks(dtcalc, tmp_path):
    run_mutants(dtcalc, tmp_path, 120, seed=1515)
