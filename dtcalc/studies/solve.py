"""solve: the largest step within the target, every step of the scan below it too; the oblique study.

α(C_ΔT) is rugged, so no smooth root finder is used: C_ΔT is scanned upward on a geometric grid
0.5 % apart from ``c_min`` to the first point exceeding the target (in batches of collisions), and
the answer is the grid point before it. There is no bisection afterwards: a step bisected inside the
last bracket would be an answer above steps never simulated, and the promise is that the answer and
every step of the grid below it meet the target.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import DEFAULT_RESTITUTION, Pair
from ..errors import InvalidInput
from ..limits import check
from ..relations import (
    DEFAULT_ERROR,
    pair_rayleigh_time,
)
from ..sim.headon import DEFAULT_MAX_STEPS
from ..sim.steps import run_steps
from .settings import (
    DEFAULT_RAYLEIGH_LIMIT,
    LOCATE_BATCH,
    LOCATE_PHASES,
    LOCATE_RATIO,
    LOCATE_START,
    OBLIQUE_LANE_COST,
    SAFE_BELOW,
    SCAN_BATCH,
    SOLVE_C_FLOOR,
    SOLVE_C_MAX,
    SOLVE_C_MIN,
    SOLVE_GRID_RATIO,
    SOLVE_INTEGRATOR,
    SOLVE_PHASES,
    STEP_OVERHEAD,
    Obliquity,
    Simulation,
    _pair_and_law,
    _Work,
    onset_phase_values,
    simulation_of,
)


class Solution(Record):
    """The largest step found whose simulated error (worst over onset phases) stays within the target.

    Beside it, for judging it: the Rayleigh time of the particles (eq 12) and the stability
    limit of the contact (s).
    """

    _fields = (
        "paper",
        "integrator",
        "contact_end",
        "onset_phases",
        "error",
        "dt",
        "dt_exceeds",
        "alpha_at_dt",
        "alpha_at_dt_exceeds",
        "c_min",
        "c_max",
        "grid_points",
        "law",
        "velocity",
        "rayleigh_time",
        "stability_limit",
        "friction",
        "angles",
        "governing_angle",
        "dt_normal_only",
        "grid_ratio",
        "scan_start",
        "rayleigh_limit",
        "references_converged",
        "unconverged_angles",
        "governing_measure",
        "tangential_criterion",
        "tangential_stability_limit",
    )
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "friction": 0.0,
        "angles": None,
        "governing_angle": None,
        "dt_normal_only": None,
        "grid_ratio": None,
        "scan_start": None,
        "rayleigh_limit": DEFAULT_RAYLEIGH_LIMIT,
        "references_converged": True,
        "unconverged_angles": (),
        "governing_measure": None,
        "tangential_criterion": None,
        "tangential_stability_limit": None,
    }

    @property
    def dt_accuracy(self):
        """The answer: the largest step of the scan within the target (s), uncapped."""
        return self.dt

    @property
    def limits(self) -> dict:
        """The candidates of the recommended step by what sets them (s)."""
        out = {"accuracy": self.dt, "stability": self.stability_limit}
        if self.tangential_stability_limit is not None:
            out["tangential_stability"] = self.tangential_stability_limit
        if self.rayleigh_limit is not None and self.rayleigh_time:
            out["rayleigh"] = self.rayleigh_limit * self.rayleigh_time
        return out

    @property
    def limit(self):
        """What governs the recommended step: "accuracy", "rayleigh", "stability" or (with friction)
        "tangential_stability"."""
        if self.dt is None:
            return None
        limits = self.limits
        return min(limits, key=lambda k: (limits[k], k != "accuracy"))

    @property
    def dt_recommended(self):
        """min(accuracy step, F·T_R, stability limit) (s)."""
        return None if self.dt is None else self.limits[self.limit]

    @property
    def tangential_judged(self) -> bool:
        return self.angles is not None

    @property
    def found(self) -> bool:
        return self.dt is not None

    @property
    def c_dt(self):
        return None if self.dt is None else self.dt / self.paper.contact_time

    @property
    def steps_per_contact(self):
        return None if self.dt is None else self.paper.contact_time / self.dt

    @property
    def ratio_to_paper(self):
        return None if self.dt is None or self.paper.dt is None else self.dt / self.paper.dt

    @property
    def rayleigh_fraction(self):
        return None if self.dt is None else self.dt / self.rayleigh_time

    @property
    def stability_fraction(self):
        return None if self.dt is None else self.dt / self.stability_limit

    def as_dict(self) -> dict:
        return {
            **_pair_and_law(self.paper, self.law, self.velocity),
            "integrator": self.integrator,
            "contact_end": self.contact_end,
            "onset_phases": self.onset_phases,
            "error": self.error,
            "contact_time": self.paper.contact_time,
            "contact_time_equation": self.paper.contact_time_equation,
            "dt": self.dt,
            "dt_exceeds": self.dt_exceeds,
            "c_dt": self.c_dt,
            "steps_per_contact": self.steps_per_contact,
            "alpha_sim": self.alpha_at_dt,
            "alpha_sim_exceeds": self.alpha_at_dt_exceeds,
            "dt_paper": self.paper.dt,
            "equation": self.paper.equation,
            "ratio_to_paper": self.ratio_to_paper,
            "rayleigh_time": self.rayleigh_time,
            "rayleigh_fraction": self.rayleigh_fraction,
            "stability_limit": self.stability_limit,
            "stability_fraction": self.stability_fraction,
            "c_min": self.c_min,
            "c_max": self.c_max,
            "grid_points": self.grid_points,
            "grid_ratio": self.grid_ratio,
            "scan_start": self.scan_start,
            "dt_accuracy": self.dt_accuracy,
            "dt_recommended": self.dt_recommended,
            "rayleigh_limit": self.rayleigh_limit,
            "limit": self.limit,
            "friction": self.friction,
            "tangential_judged": self.tangential_judged,
            **(
                {
                    "angles": list(self.angles),
                    "governing_angle": self.governing_angle,
                    "governing_measure": self.governing_measure,
                    "tangential_criterion": self.tangential_criterion,
                    "tangential_stability_limit": self.tangential_stability_limit,
                    "dt_normal_only": self.dt_normal_only,
                    "references_converged": self.references_converged,
                    "unconverged_angles": list(self.unconverged_angles),
                }
                if self.tangential_judged
                else {}
            ),
        }


def solve(
    model: str | None = None,
    pair: Pair | None = None,
    *,
    error: float = DEFAULT_ERROR,
    velocity: float | None = None,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = SOLVE_INTEGRATOR,
    contact_end: str = "overlap",
    onset_phases: int = SOLVE_PHASES,
    stiffness: float | None = None,
    c_min: float = SOLVE_C_MIN,
    c_max: float = SOLVE_C_MAX,
    obliquity: Obliquity | None = None,
    angles=None,
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    rayleigh_limit: float | None = DEFAULT_RAYLEIGH_LIMIT,
    oblique_normal: bool = True,
    judge=None,
    safe_below: float | None = None,
    parts=None,
    simulation: Simulation | None = None,
    normal_only: bool = True,
) -> Solution:
    """The largest Δt whose simulated α, worst over ``onset_phases`` onset phases, is ≤ ``error``,
    with every step of the scan below it within ``error`` too (the scan: the module's docstring).

    Parameters
    ----------
    model, pair : {"linear", "hertz", "dmt", "jkr"}, Pair
        The normal part of the contact law (the paper fitted its steps to linear and hertz) and the
        colliding bodies.
    error, velocity, restitution : float
        The error target α (%), the relative impact velocity (m/s; optional, required for ``hertz``), ζ in (0, 1].
    integrator : {"euler", "symplectic-euler", "verlet"}
        The integrator your code runs (default: velocity Verlet).
    onset_phases : int
        N: the contact onsets φ = k/N whose worst error must stay within the target.
    stiffness : float, optional
        Linear model: the effective Kⁿ, N/m; C_ΔT is then relative to its damped half period.
    c_min, c_max : float
        The scanned range of C_ΔT.
    obliquity : Obliquity, optional
        With friction, the step must also keep the tangential error α_t within ``error``: the
        worst of max(α, α_t) over the onset phases and over ``angles`` (degrees; default 0, 5, …,
        85) is judged (:func:`_solve_oblique`). ``oblique_normal=False`` judges α_t alone over the
        angles (``check`` judges the normal half head-on, by the normal-only step); ``normal_only=False``
        skips the head-on scan whose step is reported beside the answer (``dt_normal_only``: None).
    rayleigh_limit : float or None
        F of the recommended step min(Δt, F·T_R, stability limit) reported beside the answer
        (None: no Rayleigh cap).
    parts : dtcalc.models.Parts, optional
        The damping, cohesion and surface energy of another law than the paper's: the scan is then
        against that law's undamped contact duration and its converged restitution.
    simulation : Simulation, optional
        All the settings of the collision at once (its onset phases are those judged), in the place of
        ``model``, ``pair``, ``error``, ``velocity``, ``restitution``, ``integrator``, ``contact_end``,
        ``onset_phases``, ``stiffness``, ``obliquity``, ``max_steps``, ``progress`` and ``parts``.

    Returns
    -------
    Solution
        ``dt`` (s; None when even ``c_min`` exceeds the target), ``dt_exceeds``, ``c_dt``,
        ``ratio_to_paper``, ``dt_recommended``, and the Rayleigh time and stability limit beside them.

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 19–23 (the error of a step); the scan is dtcalc's.
    """
    sim = simulation_of(
        solve, simulation, lambda: onset_phase_values(onset_phases), model=model, pair=pair, error=error,
        velocity=velocity, restitution=restitution, integrator=integrator, contact_end=contact_end,
        onset_phases=onset_phases, stiffness=stiffness, obliquity=obliquity, max_steps=max_steps, progress=progress,
        parts=parts,
    )  # fmt: skip
    return _solve_simulation(
        sim, angles, c_min, c_max, rayleigh_limit, oblique_normal, judge, safe_below or SAFE_BELOW, normal_only
    )


def _solve_simulation(
    sim: Simulation, angles, c_min, c_max, rayleigh_limit, oblique_normal, judge, safe_below, normal_only
) -> Solution:
    """:func:`solve` of the settings ``sim``, the scan's range checked: head-on, or with friction."""
    sim = _angles_scanned(sim)
    check("c_min", c_min)
    check("c_max", c_max)
    if c_max <= c_min:
        raise InvalidInput("c_max", c_max, f"it must be larger than the smallest C_dt of the scan ({c_min:g})")
    if rayleigh_limit is not None:
        check("rayleigh_limit", rayleigh_limit)
    if sim.obliquity is not None and sim.obliquity.friction > 0:
        return _solve_oblique(sim, angles, c_min, c_max, rayleigh_limit, oblique_normal, judge, safe_below, normal_only)
    return _solve_head_on(sim, c_min, c_max, rayleigh_limit)


def _angles_scanned(sim: Simulation) -> Simulation:
    """The simulation of a study that scans its own impact angles: its obliquity held at θ = 0, so the law
    and the paper's step are those of the whole relative speed."""
    if sim.obliquity is None or sim.obliquity.angle == 0:
        return sim
    return sim.replace(obliquity=sim.obliquity.at_angle(0.0))


def _solve_head_on(sim: Simulation, c_min: float, c_max: float, rayleigh_limit: float | None) -> Solution:
    """solve without friction: the 0.5 % grid scanned upward to its first miss, worst over the onset phases
    (:func:`head_on_solve_steps`, run alone)."""
    return run_steps(head_on_solve_steps(sim, c_min, c_max, rayleigh_limit))


def head_on_solve_steps(sim: Simulation, c_min: float = SOLVE_C_MIN, c_max: float = SOLVE_C_MAX,
                        rayleigh_limit: float | None = None):  # fmt: skip
    """:func:`solve` without friction as steps (:mod:`dtcalc.sim.steps`), a batch of grid points a round:
    ``check`` runs the head-on solves of all a deck's kinds of collision together, their lanes pooled."""
    from ..sim.headon import HeadOnJob

    law, velocity, paper, phases = sim.law, sim.normal_speed, sim.paper, sim.phases
    contact_time = paper.contact_time
    grid = solve_grid(c_min, c_max)

    def worst(dts: np.ndarray, report=None):
        job = HeadOnJob(
            law, velocity, np.repeat(dts, phases.size), onset_phase=np.tile(phases, dts.size),
            integrator=sim.integrator, contact_end=sim.contact_end, max_steps=sim.max_steps,
            target_restitution=paper.restitution, progress=report,
        )  # fmt: skip
        (result,) = yield [job]
        return result.alpha.reshape(dts.size, phases.size).max(axis=1), None

    cost = phases.size / grid + STEP_OVERHEAD / grid / SCAN_BATCH  # lane steps of each grid point, overhead shared
    work = _Work(sim.progress, float(np.sum(cost)))
    alphas, i = yield from _scan_upward_steps(
        lambda k, dts: worst(dts, work.stage(float(np.sum(cost[k])))), grid * contact_time, sim.error
    )
    work.done()
    if i == 0 and c_min > SOLVE_C_FLOOR * (1 + 1e-12):  # missed at once: down to the floor before saying none
        return (yield from head_on_solve_steps(sim, SOLVE_C_FLOOR, c_min, rayleigh_limit))
    common = dict(
        paper=paper,
        integrator=sim.integrator,
        contact_end=sim.contact_end,
        onset_phases=phases.size,
        error=sim.error,
        c_min=c_min,
        c_max=c_max,
        grid_points=alphas.size,
        law=law,
        velocity=velocity,
        rayleigh_time=float(pair_rayleigh_time(sim.pair)),
        stability_limit=float(law.stability_limit(velocity)),
        grid_ratio=SOLVE_GRID_RATIO,
        scan_start=float(grid[0] * contact_time),
        rayleigh_limit=rayleigh_limit,
    )
    return _solution(grid * contact_time, alphas, i, None, common)


def _finite(value: float) -> float | None:
    """``value``, or None where it is infinite (a limit that does not apply)."""
    return value if math.isfinite(value) else None


def _solution(dts, alphas, i, governing, common) -> Solution:
    """The Solution of an upward scan: ``i`` the index of its first miss (None: no miss up to the end)."""
    pick = (lambda j: None) if governing is None else (lambda j: float(governing[j]))
    if i == 0:
        return Solution(
            dt=None, dt_exceeds=float(dts[0]), alpha_at_dt=None, alpha_at_dt_exceeds=float(alphas[0]),
            governing_angle=pick(0), **common,
        )  # fmt: skip
    if i is None:
        return Solution(
            dt=float(dts[alphas.size - 1]), dt_exceeds=None, alpha_at_dt=float(alphas[-1]), alpha_at_dt_exceeds=None,
            governing_angle=pick(alphas.size - 1), **common,
        )  # fmt: skip
    return Solution(
        dt=float(dts[i - 1]), dt_exceeds=float(dts[i]), alpha_at_dt=float(alphas[i - 1]),
        alpha_at_dt_exceeds=float(alphas[i]), governing_angle=pick(i), **common,
    )  # fmt: skip


def _scan_upward_steps(evaluate, dts: np.ndarray, error: float, batch: int = SCAN_BATCH):
    """Evaluate ``dts`` upward in batches, as steps (:mod:`dtcalc.sim.steps`): ``evaluate(points, dts[points])``
    returns the steps of a batch, whose outcome is (alphas, extra), until the first miss (α > error). Returns
    the alphas evaluated (up to and including the first miss) and its index (None when there is none), and
    the extras of the batches concatenated if any."""
    alphas = []
    extras = []
    for start in range(0, dts.size, batch):
        points = slice(start, min(start + batch, dts.size))
        a, extra = yield from evaluate(points, dts[points])
        alphas.append(np.asarray(a))
        if extra is not None:
            extras.append(np.asarray(extra))
        over = np.flatnonzero(np.asarray(a) > error)
        if over.size:
            i = start + int(over[0])
            out = np.concatenate(alphas)[: i + 1]
            return (out, i) if not extras else (out, i, np.concatenate(extras)[: i + 1])
    out = np.concatenate(alphas)
    return (out, None) if not extras else (out, None, np.concatenate(extras))


def _locate_steps(evaluate, coarse: np.ndarray, contact_time: float, error: float):
    """The friction solve's locating pass as steps: the first miss of ``evaluate(dts)`` (steps, returning
    the worst α of each step and their angles) upward on the ``coarse`` grid of C_ΔT, from
    :data:`LOCATE_START` (or the grid's start, if higher), :data:`LOCATE_BATCH` points a round; where that
    start misses already, the points below it are scanned too (the answer lies below). Returns the grid
    points judged, from the lowest simulated up to the miss, and the C_ΔT of the miss (None: none).

    The points below the start cost the most (about 1/C_ΔT each). Where the start passes they are left
    out: the pass only places the fine scan, which judges every grid step from a factor ``safe_below``
    below its answer, wherever that is."""

    def scan(part):
        alphas, i, *_ = yield from _scan_upward_steps(lambda k, dts: evaluate(dts), part * contact_time, error,
                                                      batch=LOCATE_BATCH)  # fmt: skip
        return alphas.size, i

    first = min(int(np.searchsorted(coarse, LOCATE_START * (1 - 1e-12))), coarse.size - 1)
    points, i = yield from scan(coarse[first:])
    if i != 0 or first == 0:
        return points, None if i is None else float(coarse[first + i])
    below, j = yield from scan(coarse[:first])  # the start misses: the answer lies below it
    return (below + 1, float(coarse[first])) if j is None else (below, float(coarse[j]))


def _solve_oblique(*args, **kwargs) -> Solution:
    """solve with friction (:func:`_solve_oblique_steps`, run alone)."""
    return run_steps(_solve_oblique_steps(*args, **kwargs))




def friction_solve_steps(
    simulation: Simulation, angles, *, judge=None, safe_below: float = SAFE_BELOW, oblique_normal: bool = True,
    normal_only: bool = True, rayleigh_limit: float | None = None, scan_batch: int = SCAN_BATCH,
):  # fmt: skip
    """:func:`solve` with friction for ``simulation`` (its obliquity gives the friction) as steps
    (:mod:`dtcalc.sim.steps`): ``check`` runs the solves of all a deck's collisions together, the fine scan
    ``scan_batch`` grid points a round (the answer does not depend on it: the scan stops at its first miss)."""
    return _solve_oblique_steps(
        _angles_scanned(simulation), angles, SOLVE_C_MIN, SOLVE_C_MAX, rayleigh_limit, oblique_normal, judge,
        safe_below, normal_only, scan_batch,
    )  # fmt: skip


def _solve_oblique_steps(
    sim: Simulation, angles, c_min: float, c_max: float, rayleigh_limit: float | None, oblique_normal: bool = True,
    judge=None, safe_below: float = SAFE_BELOW, normal_only: bool = True, scan_batch: int = SCAN_BATCH,
):  # fmt: skip
    """solve with friction: the worst max(α, α_t) over onset phases and impact angles (the obliquity of
    ``sim``, held at θ = 0, gives the friction and the spins; ``judge`` an :class:`AngleJudge` built already).

    A locating pass on a 10 % grid with every 8th onset phase (a subset of the judged ones, so a
    miss there is a miss of the full judgement too) finds the first coarse miss from C_ΔT = 0.004
    (below it only where 0.004 misses: :func:`_locate_steps`); the 0.5 % grid is
    then scanned with every phase and angle from a factor :data:`SAFE_BELOW` below that miss
    upward to its first miss, and again from further down until the scan starts at least that
    factor below its answer (or at ``c_min``). The answer and every grid step from the scan's
    start up to it meet the target; below the scan's start the steps were judged on the locating
    pass only."""
    from .tangential import DEFAULT_ANGLES

    law, paper, phases = sim.law, sim.paper, sim.phases
    contact_time = paper.contact_time
    angles = np.array(DEFAULT_ANGLES if angles is None else angles, dtype=float)
    check("angle", angles)
    cost_per_point = angles.size * OBLIQUE_LANE_COST  # head-on lane steps per (grid point, phase), times C_ΔT
    if judge is None:
        judge = yield from _angle_judge(sim, angles, oblique_normal)
    angles = judge.angles  # (its references may come in the round of this solve's first jobs: read at the end)

    # the locating pass: 10 % apart, every 8th phase (under a second: no bar of its own)
    coarse = solve_grid(c_min, c_max, LOCATE_RATIO)
    few = phases[:: max(1, phases.size // LOCATE_PHASES)]
    fine_all = solve_grid(c_min, c_max)
    located, miss = yield from _locate_steps(
        lambda dts: _judged_worst(judge, dts, few), coarse, contact_time, sim.error
    )
    # the fine scan, every phase, from a factor safe_below below the located miss
    start_c = max(c_min, (c_max if miss is None else miss) / safe_below)
    end_c = c_max if miss is None else miss * LOCATE_RATIO
    window = fine_all[(fine_all >= start_c * (1 - 1e-12)) & (fine_all <= end_c)]
    normal_cost = float(np.sum(phases.size / fine_all)) if normal_only else 0.0
    work = _Work(
        sim.progress, float(np.sum((phases.size * cost_per_point + STEP_OVERHEAD / SCAN_BATCH) / window)) + normal_cost
    )
    measures = {}  # a step judged with every phase (s) -> the measure that governs there
    fine, alphas, i, governing = yield from _fine_scan_steps(
        sim, judge, fine_all, start_c, c_min, safe_below, phases.size * cost_per_point, work, scan_batch, measures
    )
    if i == 0 and fine[0] <= c_min * (1 + 1e-12) and c_min > SOLVE_C_FLOOR * (1 + 1e-12):  # missed at once:
        work.done()  # … down to the floor before saying there is none
        return (yield from _solve_oblique_steps(
            sim, angles, SOLVE_C_FLOOR, c_min, rayleigh_limit, oblique_normal, judge, safe_below, normal_only,
            scan_batch,
        ))  # fmt: skip
    # the normal half head-on, at the whole speed (under another law's parts, that law's)
    head_on = normal_only and _solve_head_on(
        sim.replace(obliquity=None, restitution=law.restitution, progress=work.stage(normal_cost)), c_min, c_max,
        rayleigh_limit,
    )
    work.done()
    common = dict(
        paper=paper, integrator=sim.integrator, contact_end=sim.contact_end, onset_phases=phases.size,
        error=sim.error, c_min=c_min, c_max=c_max, law=law, velocity=sim.velocity,
        rayleigh_time=float(pair_rayleigh_time(sim.pair)), stability_limit=float(law.stability_limit(sim.velocity)),
        friction=float(sim.obliquity.friction), angles=tuple(float(a) for a in angles),
        dt_normal_only=head_on.dt if head_on else None, grid_points=located + alphas.size,
        grid_ratio=SOLVE_GRID_RATIO, scan_start=float(fine[0] * contact_time), rayleigh_limit=rayleigh_limit,
        references_converged=judge.converged, unconverged_angles=tuple(judge.unconverged_angles),
        tangential_criterion=judge.criterion,
        tangential_stability_limit=_finite(float(judge.tangential.stability_limit(law, sim.velocity))),
    )  # fmt: skip
    answer_at = 0 if i == 0 else (alphas.size - 1 if i is None else i - 1)  # the answer's grid point (the miss's)
    common["governing_measure"] = measures.get(float(fine[answer_at] * contact_time))
    return _solution(fine * contact_time, alphas, i, governing, common)


def _angle_judge(sim: Simulation, angles, oblique_normal: bool):
    """The :class:`~dtcalc.studies.tangential.AngleJudge` of the obliquity of ``sim`` over ``angles``, its
    references prepared (a generator of their jobs)."""
    from .tangential import AngleJudge

    law, pair, obliquity = sim.law, sim.pair, sim.obliquity
    tangential = obliquity.law(law, pair)
    judge = yield from AngleJudge(
        law, tangential, pair, sim.velocity, angles, sim.paper.contact_time, spin_a=obliquity.spin_a,
        spin_b=obliquity.spin_b, integrator=sim.integrator, contact_end=sim.contact_end, max_steps=sim.max_steps,
        normal=oblique_normal, prepared=False, criterion=obliquity.criterion,
    ).prepare()  # fmt: skip
    return judge


def _judged_worst(judge, dts, phases, report=None, measures=None):
    """The worst max(α, ε) (by the Coulomb criterion max(α, α_t)) of each step over ``phases`` and the judge's
    angles, and the angle governing it (a generator of the judge's jobs); ``report(1.0)`` once they are done.
    ``measures`` (a dict), where given, is told the measure that governs at each step (s)."""
    judgement = yield from judge.judge_steps(dts, phases)
    if report is not None:
        report(1.0)
    if measures is not None:
        measures.update(zip(np.asarray(dts, dtype=float).tolist(), judgement.measure.tolist(), strict=True))
    return judgement.worst, judgement.angle


def _fine_scan_steps(
    sim: Simulation, judge, fine_all, start_c, c_min, safe_below, point_cost, work, scan_batch, measures=None
):  # fmt: skip
    """The fine grid ``fine_all`` scanned with every phase and angle from ``start_c`` upward to its first miss,
    and begun again further down until the scan starts a factor ``safe_below`` below its answer (or at
    ``c_min``); each point simulated once however often it is scanned. ``point_cost``: the head-on lane steps
    of a point (times C_ΔT) for the bar. Returns the grid scanned, its α, the index of its first miss (None:
    none) and the governing angles (a generator of the judge's jobs)."""
    phases, contact_time = sim.phases, sim.paper.contact_time
    judged = {}  # index in fine_all -> (worst α, its angle) of the points the fine scan has simulated

    def fine_worst(first, points, report):
        """The fine grid's points ``first + points`` judged, each simulated once however often it is scanned."""
        index = range(first + points.start, first + points.stop)
        new = [j for j in index if j not in judged]
        if new:
            by_dt, governing = yield from _judged_worst(
                judge, fine_all[new] * contact_time, phases, report, measures
            )
            judged.update(zip(new, zip(by_dt, governing, strict=True), strict=True))
        return np.array([judged[j][0] for j in index]), np.array([judged[j][1] for j in index])

    while True:
        start = int(np.searchsorted(fine_all, start_c * (1 - 1e-12)))
        fine = fine_all[start:]
        cost = (point_cost + STEP_OVERHEAD / SCAN_BATCH) / fine
        alphas, i, governing = yield from _scan_upward_steps(
            lambda k, dts, start=start, cost=cost: fine_worst(start, k, work.stage(float(np.sum(cost[k])))),
            fine * contact_time, sim.error, scan_batch,
        )
        if start == 0:
            break
        if i == 0:  # missed at once: begin further down
            start_c = max(c_min, fine[0] / safe_below)
            continue
        answer = fine[alphas.size - 1 if i is None else i - 1]
        needed = max(c_min, answer / safe_below)  # the promise reaches a factor safe_below below the answer
        if int(np.searchsorted(fine_all, needed * (1 - 1e-12))) < start:
            start_c = needed
            continue
        break
    return fine, alphas, i, governing


def oblique(
    model: str | None = None,
    pair: Pair | None = None,
    *,
    velocity: float | None = None,
    obliquity: Obliquity | None = None,
    angles=None,
    dt: float | None = None,
    error: float = DEFAULT_ERROR,
    restitution: float = DEFAULT_RESTITUTION,
    integrator: str = SOLVE_INTEGRATOR,
    contact_end: str = "overlap",
    onset_phases: int = 1,
    stiffness: float | None = None,
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    simulation: Simulation | None = None,
):
    """One step judged over impact angles (default 0, 5, …, 85°): e_n, e_t, rebound angle, spin, α and
    α_t beside the converged collision and the rigid-body Coulomb limit
    (:func:`dtcalc.studies.tangential.angle_table`). ``dt`` defaults to the paper's step for ``error`` at the
    relative speed ``velocity``. ``obliquity`` (required) gives the friction, spins and tangential law;
    ``simulation`` may give every setting but ``angles`` and ``dt`` at once, its obliquity included."""
    from .tangential import DEFAULT_ANGLES, angle_table

    if simulation is None and obliquity is None:
        raise TypeError("oblique() needs the obliquity (its friction), or simulation=")
    sim = simulation_of(
        oblique, simulation, lambda: onset_phase_values(onset_phases), model=model, pair=pair, velocity=velocity,
        obliquity=obliquity, error=error, restitution=restitution, integrator=integrator, contact_end=contact_end,
        onset_phases=onset_phases, stiffness=stiffness, max_steps=max_steps, progress=progress,
    )  # fmt: skip
    friction = 0.0 if sim.obliquity is None else sim.obliquity.friction
    if friction <= 0:
        raise InvalidInput("friction", friction, "the oblique study needs friction: it must be > 0")
    sim = _angles_scanned(sim)
    step_dt = sim.paper.dt if dt is None else check("dt", dt)
    angles = np.array(DEFAULT_ANGLES if angles is None else angles, dtype=float)
    check("angle", angles)
    return angle_table(sim, angles, step_dt)


def solve_grid(c_min: float = SOLVE_C_MIN, c_max: float = SOLVE_C_MAX, ratio: float = SOLVE_GRID_RATIO) -> np.ndarray:
    """The C_ΔT values :func:`solve` scans: geometric, ``ratio`` apart (0.5 %; the friction solve's locating
    pass: :data:`LOCATE_RATIO`), from ``c_min`` up to ``c_max``."""
    count = math.ceil(math.log(c_max / c_min) / math.log(ratio)) + 1
    grid = c_min * ratio ** np.arange(count)
    grid[-1] = min(grid[-1], c_max)
    return grid
