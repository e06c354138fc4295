"""Reading a LIGGGHTS or LAMMPS input deck: what the time step of a DEM run depends on.

:func:`read_deck` returns a :class:`Deck` of plain records — the particle classes, the walls, the
contact laws (:class:`ContactDescription`, engine-neutral), the step, the gravity and the speeds —
each value with the file and line it came from. The package reads in layers:

- :mod:`.preprocess`: lines, ``&`` continuation, comments, words as the engines split them (quotes),
  ``include``, variables and their substitution, expressions (a grammar of its own, never ``eval``);
- :mod:`.reader`: the commands both engines share, and the lists of what is ignored and refused;
  :mod:`.state`: what the engine knows between commands (thermo keywords before a run, set speeds, the fall);
- :mod:`.liggghts` and :mod:`.lammps`: each engine's own commands; :mod:`.datafile`: ``read_data``;
- :mod:`.laws`: which laws ``check`` can judge today.

A command in neither the read nor the ignored list is warned about (``strict``: refused); physics
dtcalc cannot judge is refused (:class:`~dtcalc.errors.BadInputFile`, naming file, line and why).
"""

from __future__ import annotations

import re
from pathlib import Path

from .lammps import LammpsCommands
from .laws import not_yet_judged, refuse_not_yet_judged
from .liggghts import LiggghtsCommands
from .preprocess import Expression, deck_text, split_words
from .reader import DeckReader
from .records import ContactDescription, Deck, DeckWall, PairLaw, ParticleClass, Where


class _Reader(LiggghtsCommands, LammpsCommands, DeckReader):
    """Both engines' commands over the shared ones; the engine is the pair style's."""

    pair_contact = None

    def finish_engine(self):
        if self.pair_style.engine == "liggghts":
            self.check_liggghts()
        elif self.pair_style.model == "granular":
            types = sorted({c.atom_type for c in self.classes})
            self.resolve_pair_coeffs(types)
            for i in types:
                for j in types[types.index(i) :]:
                    if (i, j) not in self.granular_coeffs:
                        self.fail(self.pair_style.where, f"pair_style granular: no pair_coeff for types {i} {j}")
        elif self.pair_style.model != "granular" and self.pair_contact is not None and not self.contacts:
            types = {c.atom_type for c in self.classes}
            for i in types:
                for j in types:
                    if i <= j:
                        self.contacts[(i, j)] = self.pair_contact


# commands only LIGGGHTS has: a deck with one of them is read with LIGGGHTS' rules for quotes
LIGGGHTS_HINT = re.compile(
    r"^\s*(?:fix\s+\S+\s+\S+\s+(?:property/global|particletemplate/|particledistribution/|mesh/surface|insert/)"
    r"|pair_style\s+gran(?:\s|$)|hard_particles\s|coarsegraining\s)",
    re.M,
)


def read_deck(
    text: str, path: str | Path | None = None, *, variables: dict[str, str] | None = None, strict: bool = False
) -> Deck:
    """The deck ``text`` (read from ``path``, whose folder includes are relative to; None: stdin).

    ``variables``: NAME → VALUE, as ``lmp -var NAME VALUE`` (defined first, kept over the deck's own);
    ``strict``: refuse a command dtcalc does not know instead of warning about it."""
    file = None if path is None else Path(path)
    liggghts = LIGGGHTS_HINT.search(text) is not None
    reader = _Reader("<stdin>" if file is None else str(file), variables, strict, liggghts)
    for where, words in reader.pre.lines(file, text):
        reader.command(where, words)
    return reader.finish()


__all__ = [
    "ContactDescription",
    "Deck",
    "DeckWall",
    "Expression",
    "PairLaw",
    "ParticleClass",
    "Where",
    "deck_text",
    "not_yet_judged",
    "read_deck",
    "refuse_not_yet_judged",
    "split_words",
]
