"""The deck reader moved to :mod:`dtcalc.decks`; this module re-exports it for older imports."""

from .decks import ContactDescription, Deck, DeckWall, Expression, PairLaw, ParticleClass, Where, read_deck

_Expression = Expression

__all__ = ["ContactDescription", "Deck", "DeckWall", "PairLaw", "ParticleClass", "Where", "read_deck"]
