"""One exception family for dtcalc, and the exit statuses the command line maps them to.

Every error the core raises on purpose is a :class:`DtcalcError` and also an instance of
the builtin exception it resembles (``InvalidInput`` is a ``ValueError``), so Python code
can catch either. The command line translates them once (``dtcalc.cli``): one line on
stderr naming the command, and the exit status of :class:`ExitStatus`.
"""

from __future__ import annotations

import enum
import math


class ExitStatus(enum.IntEnum):
    """Exit statuses of the ``dtcalc`` command; ``description`` is the man page's text."""

    def __new__(cls, value: int, description: str):
        member = int.__new__(cls, value)
        member._value_ = value
        member.description = description
        return member

    SUCCESS = 0, "Success (verify: the simulated error is within the target)."
    CHECK_FAILED = (
        1,
        "A check failed: verify found the simulated error above the target (or the step above the stability "
        "limit), solve found no step that meets it, or check found a pair of the deck above it (check "
        "--exit-zero exits 0 instead).",
    )
    BAD_INPUT = (
        2,
        "Bad usage or input: one line on stderr names the command, the option (or file and line) and what is "
        "allowed; nothing on stdout, no file written.",
    )
    SIMULATION_FAILED = (
        3,
        "The simulation could not finish: the step budget (--max-steps) would be exceeded, or the state became "
        "non-finite (a step far above the stability limit); or check's verdict of a pair is undefined (the "
        "converged collision not found at more than a quarter of its impact angles).",
    )
    INTERRUPTED = 130, "Interrupted (Ctrl-C; 128 + SIGINT): files being written are removed, never left truncated."


class DtcalcError(Exception):
    """Base of every error dtcalc raises on purpose; ``exit_status`` is what the command line exits with."""

    exit_status = ExitStatus.BAD_INPUT


class InvalidInput(ValueError, DtcalcError):
    """An input quantity is outside its allowed range or cannot be read.

    ``quantity`` names the input (a parameter name, e.g. ``radius_b``), ``value`` is what was
    given (the user's own text where there was one), ``allowed`` says what is accepted, with
    its unit.
    """

    def __init__(self, quantity: str, value: object, allowed: str):
        self.quantity = quantity
        # a value read from text (dtcalc.units.Given) is named by the text the user typed
        self.value = getattr(value, "text", value)
        self.allowed = allowed
        super().__init__(self.message())

    def message(self, name: str | None = None) -> str:
        """The message with the input called ``name`` (the CLI passes the option, e.g. ``--radius-b``)."""
        return f"{name or self.quantity}: {self.value!s} is not allowed; {self.allowed}"

    def __str__(self) -> str:
        return self.message()


class ConflictingInputs(InvalidInput):
    """Inputs that do not go together: ``quantity`` names the one refused, ``allowed`` says why (the CLI
    names its option)."""

    def __init__(self, quantity: str, reason: str):
        super().__init__(quantity, "given", reason)


class BadInputFile(ValueError, DtcalcError):
    """A malformed input file (a CSV of particle classes); ``line`` counts from 1."""

    def __init__(self, source: str, line: int, message: str):
        self.source = source
        self.line = line
        self.message = message
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"{self.source}:{self.line}: {self.message}"


class FileNotWritable(OSError, DtcalcError):
    """An output file cannot be written where it was asked for (``path``; ``reason`` in words)."""

    def __init__(self, path: str, reason: str):
        self.path = path
        self.reason = reason
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"cannot write {self.path}: {self.reason}"


class OutOfNumericRange(ArithmeticError, DtcalcError):
    """The inputs are so extreme that a result under- or overflows double precision."""

    def __init__(self, what: str = "a result"):
        self.what = what
        super().__init__(str(self))

    def __str__(self) -> str:
        return (
            f"{self.what} is outside the range of double precision for these inputs; "
            "check the radius, density, moduli and velocity (and their units)"
        )


class SimulationError(RuntimeError, DtcalcError):
    """The collision simulation could not finish."""

    exit_status = ExitStatus.SIMULATION_FAILED


class StepBudgetExceeded(SimulationError):
    """The collision needs more steps than the budget allows."""

    def __init__(self, steps_needed: float, max_steps: int, *, during_run: bool = False):
        self.steps_needed = steps_needed
        self.max_steps = max_steps
        self.during_run = during_run
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.during_run:
            return (
                f"the collision did not end within {self.max_steps:,} steps; "
                "raise the budget (--max-steps, or max_steps= in Python) or use a larger step"
            )
        return (
            f"the collision would take about {self.steps_needed:,.0f} steps, more than the "
            f"budget of {self.max_steps:,}; raise the budget (--max-steps, or max_steps= in Python) to at least "
            f"{math.ceil(self.steps_needed)} or use a larger step"
        )


class BodiesStick(SimulationError):
    """A cohesive contact that does not end: the bodies stick, and there is no rebound to judge."""

    def __init__(self, steps: int, law: str, turned_back: bool = False):
        self.steps = steps
        self.law = law
        self.turned_back = turned_back  # (the bodies moved apart and came back together, still in contact)
        super().__init__(str(self))

    def __str__(self) -> str:
        how = (
            f"the bodies turned back towards each other after {self.steps:,} steps, still in contact"
            if self.turned_back
            else f"the contact had not ended after {self.steps:,} steps, many times its estimated duration"
        )
        return (
            f"{how}: with the {self.law} law's cohesion the bodies stick at this impact speed, so there is no "
            "rebound to judge (give a faster impact, or less cohesion)"
        )


class NonFiniteState(SimulationError):
    """The integrated state overflowed: the step is far above the stability limit."""

    def __init__(self, dt: float, step: int):
        self.dt = dt
        self.step = step
        super().__init__(str(self))

    def __str__(self) -> str:
        return (
            f"the simulation became non-finite at step {self.step} with dt = {self.dt:.6g} s; "
            "the step is far above the stability limit of the contact"
        )


__all__ = [
    "BadInputFile",
    "BodiesStick",
    "DtcalcError",
    "ExitStatus",
    "FileNotWritable",
    "InvalidInput",
    "NonFiniteState",
    "OutOfNumericRange",
    "SimulationError",
    "StepBudgetExceeded",
]
