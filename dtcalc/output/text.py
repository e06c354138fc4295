"""Plain-text formats of one number: ``--format value`` (the number alone) and ``--format lammps``
(a ``timestep`` line of an input deck). Shell scripts call dtcalc in loops: nothing here imports
more than the standard library."""

from __future__ import annotations


def value_text(value: float | None) -> str:
    """A number alone, every digit (the shortest repr that round-trips); nothing for None."""
    return "" if value is None else f"{value!r}\n"


def lammps_text(dt: float | None, comment: str, unit: str = "s") -> str:
    """A LAMMPS/LIGGGHTS ``timestep`` input line; the comment gives its unit and says where it comes from."""
    return "" if dt is None else f"timestep {dt!r}  # {unit}; {comment}\n"
