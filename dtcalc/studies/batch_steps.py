"""batch's steps: each class's accuracy step for the integrator it runs, solved as ``solve`` solves it, and
the recommended step with the Rayleigh cap.

For the paper's two laws the simulated error α of the head-on collision depends on the restitution, the
integrator, the contact end, the onset phases and C_ΔT = Δt/ΔT alone (the contact time ΔT carries every
length, mass, modulus and the speed: eq 12's stiffness from ΔT, eq 17's Hertz time scale). So the classes
of one model and one restitution share one solve, run on the first of them, and each class gets the grid
point of C_ΔT that solve answers times its own ΔT: the step ``dtcalc solve`` prints for that class alone,
to the digit. The solves of all the groups run together, their collisions pooled
(:func:`dtcalc.sim.steps.run_together`).
"""

from __future__ import annotations

import numpy as np

from ..bodies import Body, FixedBody, Pair, Wall
from ..relations import MODELS, pair_rayleigh_time, paper_law
from .settings import SOLVE_C_MAX, SOLVE_C_MIN, Simulation, onset_phase_values
from .solve import head_on_solve_steps, solve_grid

BODY = ("radius", "density", "youngs", "poisson")
LIMIT_NAMES = ("accuracy", "stability", "rayleigh")  # solve's order, which breaks ties


def column(classes, name: str) -> np.ndarray:
    """Column ``name`` with one value per row (a column the table lacks: its default, repeated)."""
    return np.broadcast_to(classes.values[name], (len(classes),))


def pair_of(classes, rows, *, fixed_b: bool = False, wall: str | None = None) -> Pair:
    """The pair of the classes ``rows`` (an index array: bodies of arrays; an int: of floats): each class
    against an equal free ball, a fixed one (``fixed_b``) or a wall, ``"rigid"`` or of its own material."""
    scalar = isinstance(rows, (int, np.integer))
    value = (lambda name: float(column(classes, name)[rows])) if scalar else (lambda name: column(classes, name)[rows])
    body = Body(*(value(name) for name in BODY))
    if wall == "rigid":
        return Pair(body, Wall())
    if wall == "same":
        return Pair(body, Wall(youngs=value("youngs"), poisson=value("poisson")))
    return Pair(body, FixedBody(*(value(name) for name in BODY))) if fixed_b else Pair(body)


class Groups:
    """The classes of one model and one restitution: ``of_row`` the group of each row, ``first`` the row
    each group is solved on."""

    def __init__(self, classes):
        keys = np.stack([classes.models.astype(float), column(classes, "restitution").astype(float)])
        _, first, inverse = np.unique(keys, axis=1, return_index=True, return_inverse=True)
        self.first = first.astype(np.int64)
        self.of_row = np.asarray(inverse).reshape(-1)

    def __len__(self) -> int:
        return int(self.first.size)


class _SharedBar:
    """One progress callback over the solves of many groups: it reports once every solve has said its
    estimated work (each says so before its first collision), the sum of what each has done."""

    def __init__(self, progress, count: int):
        self.progress = progress
        self.totals = [None] * count
        self.done = [0.0] * count

    def part(self, k: int):
        if self.progress is None:
            return None

        def report(fraction, total):
            self.totals[k] = float(total)
            self.done[k] = float(fraction) * float(total)
            if None not in self.totals:
                whole = sum(self.totals)
                self.progress(min(1.0, sum(self.done) / whole), whole)

        return report


def solve_groups(classes, groups: Groups, settings: dict, rayleigh_limit, progress=None) -> list:
    """The :class:`~dtcalc.studies.solve.Solution` of each group, solved on its first row, all together.
    ``settings``: integrator, contact_end, onset_phases, max_steps and error."""
    from ..sim.steps import run_together

    bar = _SharedBar(progress, len(groups))
    phases = onset_phase_values(settings["onset_phases"])
    velocity = column(classes, "velocity")
    studies = []
    for k, row in enumerate(groups.first.tolist()):
        sim = Simulation(
            model=MODELS[int(classes.models[row])], pair=pair_of(classes, row, fixed_b=settings["fixed_b"]),
            integrator=settings["integrator"], restitution=float(column(classes, "restitution")[row]),
            velocity=float(velocity[row]), error=settings["error"], contact_end=settings["contact_end"],
            phases=phases, max_steps=settings["max_steps"], progress=bar.part(k),
        )  # fmt: skip
        studies.append(head_on_solve_steps(sim, SOLVE_C_MIN, SOLVE_C_MAX, rayleigh_limit))
    return run_together(studies)


def grid_point(solution, dt) -> float:
    """The C_ΔT of solve's grid that gave the step ``dt`` of ``solution`` (NaN for None): a class's own step
    is this times its contact time, as solve computes it."""
    if dt is None:
        return float("nan")
    grid = solve_grid(solution.c_min, solution.c_max)
    return float(grid[int(np.argmin(np.abs(grid - dt / solution.paper.contact_time)))])


def shared_columns(groups: Groups, solutions) -> dict:
    """Per row: C_ΔT of the answer and of the nearest step above it, and α at each (NaN where none)."""

    def per_row(values):
        return np.array(values, dtype=float)[groups.of_row]

    return {
        "c_accuracy": per_row([grid_point(s, s.dt) for s in solutions]),
        "c_exceeds": per_row([grid_point(s, s.dt_exceeds) for s in solutions]),
        "alpha_sim": per_row([np.nan if s.alpha_at_dt is None else s.alpha_at_dt for s in solutions]),
        "alpha_sim_exceeds": per_row(
            [np.nan if s.alpha_at_dt_exceeds is None else s.alpha_at_dt_exceeds for s in solutions]
        ),
    }


def stability_limits(classes, pair_rows) -> np.ndarray:
    """The stability limit of each row's contact law (s), one law per model, as solve reports it."""
    n = len(classes)
    out = np.empty(n)
    restitution, velocity = column(classes, "restitution"), column(classes, "velocity")
    for code in np.unique(classes.models).tolist():
        rows = np.flatnonzero(classes.models == code)
        law = paper_law(MODELS[code], pair_rows(rows), restitution[rows])
        out[rows] = np.broadcast_to(law.stability_limit(velocity[rows]), (rows.size,))
    return out


def recommended(dt, stability, rayleigh_time, rayleigh_limit):
    """(recommended step, what governs it) per row: min(dt, stability limit, F·T_R), ties to the accuracy
    step first, as solve breaks them; no step where ``dt`` is NaN ("" governs)."""
    cap = np.full_like(dt, np.inf) if rayleigh_limit is None else rayleigh_limit * rayleigh_time
    candidates = np.stack([dt, stability, np.broadcast_to(cap, dt.shape)])
    step = candidates.min(axis=0)
    which = np.argmax(candidates == step, axis=0)  # the first candidate equal to the minimum
    limit = np.array(LIMIT_NAMES, dtype=object)[which]
    limit[np.isnan(dt)] = ""
    return step, limit


def accuracy_and_recommended(classes, shared: dict, contact_time, pair_rows, rayleigh_limit) -> dict:
    """The accuracy step of each row from its group's C_ΔT and its own ``contact_time``, and the recommended
    step beside the Rayleigh time and the stability limit of ``pair_rows(rows)`` (the pair of those rows)."""
    dt = shared["c_accuracy"] * contact_time
    rayleigh_time = np.broadcast_to(pair_rayleigh_time(pair_rows(np.arange(len(classes)))), dt.shape)
    stability = stability_limits(classes, pair_rows)
    step, limit = recommended(dt, stability, rayleigh_time, rayleigh_limit)
    return {
        "dt": dt,
        "dt_exceeds": shared["c_exceeds"] * contact_time,
        "rayleigh_time": np.asarray(rayleigh_time, dtype=float),
        "stability_limit": stability,
        "dt_recommended": step,
        "limit": limit,
    }


def verified_alpha(classes, dt, settings: dict, progress=None) -> np.ndarray:
    """The simulated α (%) of each row's own collision at its step ``dt``, worst over the onset phases: one
    engine call per model, a lane per row and phase (``--verify``: a check of the sharing)."""
    from ..sim.headon import collide

    phases = onset_phase_values(settings["onset_phases"])
    restitution, velocity = column(classes, "restitution"), column(classes, "velocity")
    alpha = np.full(len(classes), np.nan)
    for code in np.unique(classes.models).tolist():
        rows = np.flatnonzero((classes.models == code) & np.isfinite(dt))
        if not rows.size:
            continue
        lanes = np.repeat(rows, phases.size)
        law = paper_law(MODELS[code], pair_of(classes, lanes, fixed_b=settings["fixed_b"]), restitution[lanes])
        result = collide(
            law, velocity[lanes], dt[lanes], integrator=settings["integrator"],
            onset_phase=np.tile(phases, rows.size), contact_end=settings["contact_end"],
            max_steps=settings["max_steps"], target_restitution=restitution[lanes], progress=progress,
        )  # fmt: skip
        alpha[rows] = np.asarray(result.alpha).reshape(rows.size, phases.size).max(axis=1)
    return alpha
