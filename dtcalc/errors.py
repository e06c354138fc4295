"""One exception family for dtcalc, and the exit statuses the CLI maps them to.

Every error the core raises is a :class:`DtcalcError`; the CLI turns each kind
into one line on stderr and the exit status named here.
"""

from __future__ import annotations

import enum
import math


class ExitStatus(enum.IntEnum):
    """Exit statuses of the ``dtcalc`` command (man page: EXIT STATUS)."""

    SUCCESS = 0
    CHECK_FAILED = 1  # verify: the error target was missed; solve: no step found
    BAD_INPUT = 2  # bad usage or input
    SIMULATION_FAILED = 3  # step budget exceeded, or the state became non-finite
    INTERRUPTED = 130  # Ctrl-C (128 + SIGINT); nothing half-written is left behind


class DtcalcError(Exception):
    """Base of every error dtcalc raises on purpose."""

    exit_status = ExitStatus.BAD_INPUT


class InvalidInput(ValueError, DtcalcError):
    """An input quantity is outside its allowed range or cannot be read.

    ``quantity`` names the input (a parameter or option name), ``value`` is what
    was given, ``allowed`` says what is accepted, in words and with its unit.
    """

    exit_status = ExitStatus.BAD_INPUT

    def __init__(self, quantity: str, value: object, allowed: str):
        self.quantity = quantity
        self.value = value
        self.allowed = allowed
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"{self.quantity}: {self.value!s} is not allowed; {self.allowed}"


class OutOfNumericRange(DtcalcError):
    """The inputs are so extreme that a result under- or overflows double precision."""

    exit_status = ExitStatus.BAD_INPUT

    def __init__(self, what: str = "a result"):
        self.what = what
        super().__init__(str(self))

    def __str__(self) -> str:
        return (
            f"{self.what} is outside the range of double precision for these inputs; "
            "check the radius, density, moduli and velocity (and their units)"
        )


class SimulationError(DtcalcError):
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
