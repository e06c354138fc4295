"""Plain-text formats of one number: ``--format value`` (the number alone), ``--format lammps``
(a ``timestep`` line of an input deck) and ``--format liggghts`` (that line and a ``fix
check/timestep/gran`` that guards it). Shell scripts call dtcalc in loops: nothing here imports
more than the standard library."""

from __future__ import annotations


def value_text(value: float | None) -> str:
    """A number alone, every digit (the shortest repr that round-trips); nothing for None."""
    return "" if value is None else f"{value!r}\n"


def lammps_text(dt: float | None, comment: str, unit: str = "s") -> str:
    """A LAMMPS/LIGGGHTS ``timestep`` input line; the comment gives its unit and says where it comes from."""
    return "" if dt is None else f"timestep {dt!r}  # {unit}; {comment}\n"


LIGGGHTS_CHECK_EVERY = 1000  # nevery of the fix, as LIGGGHTS' own examples


def fraction_above(ratio: float) -> float:
    """``ratio`` rounded up to three significant digits: the fraction at which a step of exactly ``ratio``
    times the time still passes."""
    import math

    scale = 10.0 ** (math.floor(math.log10(ratio)) - 2)
    return math.ceil(round(ratio / scale, 6)) * scale  # (0.4 stays 0.4, not 0.401 from 400.00000000000006)


def liggghts_text(dt, comment: str, unit: str, rayleigh_time, hertz_time, vmax=None) -> str:
    """``timestep`` and a ``fix check/timestep/gran nevery fraction_r fraction_h [vmax v]`` line whose fractions
    are the step's own of the Rayleigh and the Hertz time (rounded up): LIGGGHTS then warns as soon as a run
    holds particles or speeds the step was not judged for. Without the times (a deck of bare springs: no
    Young's modulus for the fix to read) the timestep line alone."""
    if dt is None:
        return ""
    if rayleigh_time is None or hertz_time is None:
        return lammps_text(dt, comment, unit)
    fraction_r = fraction_above(dt / rayleigh_time)
    fraction_h = fraction_above(dt / hertz_time)
    guard = f"fix ts_check all check/timestep/gran {LIGGGHTS_CHECK_EVERY} {fraction_r:.3g} {fraction_h:.3g}"
    if vmax is not None:
        guard += f" vmax {vmax:.6g}"
    return (
        lammps_text(dt, comment, unit)
        + f"{guard}  # warns above the step's own fractions of the Rayleigh and Hertz times\n"
    )
