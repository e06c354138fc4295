"""The oblique collision: the whole Hertz–Mindlin contact, with friction, rotation and spin.

The engine of :mod:`dtcalc.engine` judges the normal half of a contact, head-on. Real
collisions are oblique: the tangential spring of two solid spheres acts on (2/7)·m* once
rotation is counted and oscillates about 1.7 times faster than the normal one. This module
integrates the collision in the plane of impact, vectorised over lanes like the head-on
engine (lanes may differ in angle, step, onset phase and friction).

Geometry (2-D). ``d`` is the vector from the centre of body a to that of b (for a wall:
from a's centre to the wall, along the wall's normal), ``w = v_a − v_b`` the relative
velocity of the centres. At first touch the normal n₀ points from a to b and t₀ along the
relative tangential velocity; spins ω are about z = n₀ × t₀. An impact of speed v at angle θ
from the normal has w = v·(cos θ, sin θ). The normal follows the line of centres at every step
(for a wall it is the wall's). Solid spheres, I = (2/5)·m·R²; a wall or a fixed body neither
moves nor turns. The relative motion is integrated with the effective mass m*, the bodies'
velocities after follow from momentum, as in :func:`dtcalc.engine.body_velocities_after`.

The tangential law, matched operation for operation (signs as in the sources: ``en`` points
from b to a, the "j to i" of the pair styles):

- ``sliding="liggghts"`` (default), LIGGGHTS ``tangential history`` (src/surface_model_default.h,
  src/tangential_model_history.h, src/normal_model_hertz.h; EDEM's Hertz–Mindlin no-slip):
  slip velocity w_c = v_t − (r_a·ω_a + r_b·ω_b)·(ẑ × en) with lever arms r = R − δ/2; the spring
  s ← s + w_c·Δt, then projected onto the current tangent plane; F_t = −k_t·s; if k_t·|s| > μ·|Fⁿ|
  the spring is cut back to μ·|Fⁿ|/k_t and no damping acts, else F_t −= γ_t·w_c.
- ``sliding="lammps"``, LAMMPS ``pair_style granular … tangential mindlin`` (29 Sep 2021,
  src/GRANULAR/pair_granular.cpp): the slip velocity with the full radii; the spring first
  rotated into the tangent plane (its length kept) when its normal part matters
  (|s·en|·k_t > 10⁻¹⁰·μ|Fⁿ|), then s ← s + w_c·Δt; F_t = −k_t·s − γ_t·w_c, and if |F_t| > μ·|Fⁿ|
  the spring is rescaled so that the damped force equals μ·|Fⁿ|. Against a wall (LAMMPS
  src/GRANULAR/fix_wall_gran.cpp) the torque, too, takes the full radius.

Torques on both laws: T = −r·(en × F_t) with r = R − δ/2 (the contact point). The spring is
reset when contact ends. Integrators and the lane driver are the head-on engine's
(:mod:`dtcalc.sim`); ``verlet`` is LAMMPS/LIGGGHTS ``fix nve/sphere``, which kicks the spins
with the torques exactly as the velocities with the forces. Lanes without friction, or head-on
without spin, need no tangential part: they are run by the head-on engine, to the last digit
and at its cost. The default law between two bodies (the paper's Hertz–Mindlin under LIGGGHTS'
rule, what every oblique study runs) has its own lanes, :class:`PairHertzMindlinLanes`: the same
formulas in place, at about 60 % of the cost of :class:`ObliqueLanes` (20,000 lanes), which runs
every other law and rule; against a wall it is :class:`WallHertzMindlinLanes`, the same with the
normal fixed (less than half the general lanes' cost on a deck's walls). The in-place lanes drop
their ended lanes only once they are an eighth of those held (:data:`COMPACT_FROM`); until then
those are kept frozen, at rest in contact with no force, which changes no digit.
"""

from __future__ import annotations

import itertools
import math
import os
from typing import ClassVar

import numpy as np

from .._record import Record
from ..bodies import Pair
from ..errors import NonFiniteState, StepBudgetExceeded
from ..limits import check, check_count
from ..models import Law, check_force_end
from ..models.tangential import TangentialLaw
from . import processes
from .headon import DEFAULT_MAX_STEPS, check_contact_end, collide
from .integrators import KICK_FRACTION, check_integrator
from .lanes import drive

LAMMPS_EPSILON = 1e-10  # pair_granular.cpp: the threshold of its frame update


class ObliqueCollisions(Record):
    """Results per lane (arrays), in the frame of first touch (n₀ from a to b, t₀, spins about z).

    ``normal_after``/``tangential_after``: the relative velocity of the centres w = v_a − v_b after
    the collision (m/s; normal_after < 0 separates); ``spin_a``/``spin_b`` (rad/s);
    ``restitution_sim`` = −w_n,after/w_n,before and ``alpha`` (eq 19, 20); ``tangential_impulse``
    J_t on body a along t₀ (N·s); ``steps_in_contact``; ``contact_duration`` (s);
    ``separation_x``/``separation_y``: d = x_b − x_a when the lane ended (m; for a wall x is the
    distance to it; NaN for the lanes run by the head-on engine).
    """

    _fields = (
        "normal_after",
        "tangential_after",
        "spin_a",
        "spin_b",
        "restitution_sim",
        "alpha",
        "tangential_impulse",
        "steps_in_contact",
        "contact_duration",
        "separation_x",
        "separation_y",
    )
    __slots__ = _fields


def _inertias(pair: Pair):
    """1/I of each body, I = (2/5)·m·R² (0 for a wall or a fixed body)."""
    inv_a = 1.0 / (0.4 * pair.a.mass * pair.a.radius**2)
    if pair.b_is_fixed:
        return inv_a, 0.0
    return inv_a, 1.0 / (0.4 * pair.b.mass * pair.b.radius**2)


class ObliqueJob(Record):
    """The arguments of one :func:`collide_oblique` call, for :func:`collide_oblique_many`."""

    _fields = ("law", "tangential", "pair", "velocity", "angle", "dt", "spin_a", "spin_b", "integrator",
               "onset_phase", "contact_end", "max_steps")  # fmt: skip
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "spin_a": 0.0,
        "spin_b": 0.0,
        "integrator": "verlet",
        "onset_phase": 0.0,
        "contact_end": "overlap",
        "max_steps": DEFAULT_MAX_STEPS,
    }


def collide_oblique(
    law: Law,
    tangential: TangentialLaw,
    pair: Pair,
    velocity,
    angle,
    dt,
    *,
    spin_a=0.0,
    spin_b=0.0,
    integrator: str = "verlet",
    onset_phase=0.0,
    contact_end: str = "overlap",
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
) -> ObliqueCollisions:
    """Run one oblique collision per lane.

    Parameters
    ----------
    law : ContactLaw
        The normal law (:mod:`dtcalc.models`); a float per field.
    tangential : TangentialLaw
        The tangential law (:func:`tangential_law`); its ``friction`` may be per lane.
    pair : Pair
        The bodies (radii, masses and inertias; b may be a wall or a fixed body).
    velocity, angle, dt, onset_phase, spin_a, spin_b : float or array
        Impact speed v (m/s), angle θ from the normal (degrees, [0, 90)), step (s), onset phase
        φ ∈ [0, 1) (the bodies start φ·v·cos θ·Δt apart), initial spins (rad/s); broadcast to lanes.
    integrator, contact_end, max_steps, progress
        As :func:`dtcalc.sim.headon.collide`.

    Returns
    -------
    ObliqueCollisions

    References
    ----------
    LIGGGHTS src/tangential_model_history.h and src/surface_model_default.h; LAMMPS
    src/GRANULAR/pair_granular.cpp (tangential mindlin) and src/fix_nve_sphere.cpp.
    """
    job = ObliqueJob(law, tangential, pair, velocity, angle, dt, spin_a, spin_b, integrator, onset_phase,
                     contact_end, max_steps)  # fmt: skip
    return _run([job], progress)[0]


def collide_oblique_many(jobs) -> list[ObliqueCollisions]:
    """:func:`collide_oblique` for each of ``jobs`` (:class:`ObliqueJob`), the same results to the last
    digit, at the cost of fewer and larger engine calls: the lanes of every job whose law, rule and
    integrator take the same lanes (a law's coefficients, the bodies' radii, masses and inertias per lane)
    run together, at most :data:`MAX_LANES` at once."""
    return _run(list(jobs), None)


COMPACT_FROM = 8  # the in-place lanes drop their ended lanes once they are 1/8 of those they hold
MAX_LANES = 1 << 14  # lanes of one engine call of collide_oblique_many (more run slower a lane: out of the caches)


class _Prepared:
    """A job's lanes broadcast and checked, its results (``out``) filled as its lanes run."""

    def __init__(self, job: ObliqueJob, progress):
        check_integrator(job.integrator)
        check_contact_end(job.contact_end)
        check_count("max_steps", job.max_steps)
        given = [
            np.asarray(x, dtype=float)
            for x in (job.velocity, job.angle, job.dt, job.onset_phase, job.tangential.friction, job.spin_a, job.spin_b)
        ]
        shape = np.broadcast_shapes(*(x.shape for x in given))
        for k, name, limit in ((0, "velocity", None), (2, "dt", None), (3, "onset_phase", None), (1, "angle", None),
                               (4, "friction", None), (5, "spin_a", "spin"), (6, "spin_b", "spin")):  # fmt: skip
            check(name, given[k] if given[k].ndim else float(given[k]), limit)  # (a single value checked once)
        n = math.prod(shape)
        v, theta, dt, phase, mu, wa0, wb0 = (
            np.full(n, float(x)) if x.ndim == 0
            else x.reshape(-1).copy() if x.shape == shape else np.array(np.broadcast_to(x, shape)).reshape(-1)
            for x in given
        )  # fmt: skip
        self.job = job
        rad = np.radians(theta)
        vn0, vt0 = v * np.cos(rad), v * np.sin(rad)
        if job.pair.b_is_fixed:
            wb0 = np.zeros(n)
        self.vn0, self.vt0, self.dt, self.phase, self.mu, self.wa0, self.wb0 = vn0, vt0, dt, phase, mu, wa0, wb0
        self.rows_out, out = _result_rows(n)  # (the rows a call of lanes fills, as one block: _scatter)
        out.update((name, np.empty(n)) for name in ("restitution_sim", "alpha", "tangential_impulse"))
        self.out = out
        head_on = (mu == 0.0) | ((theta == 0.0) & (wa0 == 0.0) & (wb0 == 0.0))
        lanes = np.flatnonzero(head_on)
        if lanes.size:  # no tangential force: the head-on engine, to the last digit
            result = collide(
                job.law,
                vn0[lanes],
                dt[lanes],
                integrator=job.integrator,
                onset_phase=phase[lanes],
                contact_end=job.contact_end,
                max_steps=job.max_steps,
                progress=progress if head_on.all() else None,
            )
            out["normal_after"][lanes] = result.velocity_after
            out["tangential_after"][lanes] = vt0[lanes]
            out["spin_a"][lanes] = wa0[lanes]
            out["spin_b"][lanes] = wb0[lanes]
            out["restitution_sim"][lanes] = result.restitution_sim
            out["alpha"][lanes] = result.alpha
            out["tangential_impulse"][lanes] = 0.0
            out["steps_in_contact"][lanes] = result.steps_in_contact
            out["contact_duration"][lanes] = result.contact_duration
            out["separation_x"][lanes] = np.nan  # the head-on engine integrates the overlap only
            out["separation_y"][lanes] = np.nan
        self.lanes = np.flatnonzero(~head_on)
        self.rows = _rows(self.lanes, n)
        if self.lanes.size:
            check_force_end(job.law, job.contact_end)
            with np.errstate(all="ignore"):
                self.steps_needed = job.law.duration(vn0[self.rows]) / dt[self.rows] + 2
            worst = float(np.max(self.steps_needed))
            if worst > job.max_steps:
                raise StepBudgetExceeded(worst, job.max_steps)
            self.kind = _lanes_kind(job)

    def results(self) -> ObliqueCollisions:
        """The job's results, its oblique lanes' outcome turned into restitution, α and J_t."""
        out, rows, law = self.out, self.rows, self.job.law
        if self.lanes.size:
            zeta = np.asarray(np.nan if law.restitution is None else law.restitution, dtype=float)
            rest = -out["normal_after"][rows] / self.vn0[rows]
            out["restitution_sim"][rows] = rest
            out["alpha"][rows] = np.abs(zeta - rest) / zeta * 100.0  # eq 20
            out["tangential_impulse"][rows] = float(law.effective_mass) * (
                out["tangential_after"][rows] - self.vt0[rows]
            )
        return ObliqueCollisions(**out)


def _lanes_kind(job):
    """(the lanes class, what its lanes must share to run together): a law whose force needs the law
    object itself (a callback) shares its lanes with no other job."""
    law, tangential, pair, contact_end = job.law, job.tangential, job.pair, job.contact_end
    common = (job.integrator, contact_end, job.max_steps)
    if PairHertzMindlinLanes.fits(law, tangential, pair, contact_end):
        return PairHertzMindlinLanes, common
    if WallHertzMindlinLanes.fits(law, tangential, pair, contact_end):
        return WallHertzMindlinLanes, common
    if ObliqueLanes.poolable(law, tangential, contact_end):
        power = law.power_form
        return ObliqueLanes, (*common, float(power[1]), float(power[3]), float(tangential.stiffness_exponent),
                              float(tangential.damping_exponent), float(law.end_overlap), pair.is_wall,
                              tangential.sliding)  # fmt: skip
    return ObliqueLanes, (*common, id(job))


def _run(jobs, progress) -> list[ObliqueCollisions]:
    prepared = [_Prepared(job, progress if len(jobs) == 1 else None) for job in jobs]
    groups: dict[tuple, list[_Prepared]] = {}
    for p in prepared:
        if p.lanes.size:
            groups.setdefault(p.kind, []).append(p)
    calls = []
    for kind, members in groups.items():
        if progress is not None:  # one call, so that one bar runs from 0 to 1
            calls.append((kind, [_Slice(p, p.rows, p.steps_needed) for p in members]))
        else:
            calls.extend((kind, chunk) for chunk in _chunks(members))
    done = _in_workers(calls) if progress is None else [(kind[0], members, None) for kind, members in calls]
    for cls, members, results in done:
        _scatter(members, _drive(cls, members, progress) if results is None else results)
    return [p.results() for p in prepared]


PARALLEL_FROM = 5e6  # lane steps of a round of calls from which they are shared out among worker processes
MIN_SPLIT_LANES = 1024  # a call split for an even share keeps at least this many lanes


def _in_workers(calls) -> list:
    """``calls`` (lanes kind, members) as (lanes class, members, results), shared out among forked worker
    processes where the round is large enough to gain by it and this system forks (results None where not,
    or where a worker failed: the caller runs those). A call of more than its share of the round's work is
    split into calls of fewer lanes first; the calls of one kind that a process runs are merged into one
    (:func:`_shares`). This process runs one share itself; a process that ends its share first takes the
    calls another has not begun, its cheapest first (:func:`~dtcalc.sim.processes.share_out`: the estimates
    of the calls' costs miss by a third either way on a busy machine). The lanes are independent, so the
    results are those of one process to the last digit."""
    count = processes.workers()
    total = sum(_work(kind[0], members) for kind, members in calls)
    if count < 2 or total < PARALLEL_FROM or not hasattr(os, "fork"):
        return [(cls, members, None) for cls, members in _shares(calls, 1)[0]]
    share = total / (2 * count)  # no call whose lanes' work is more than half a worker's share, …
    pieces = [math.ceil(_work(kind[0], members, own_steps=0.0) / share) for kind, members in calls]
    calls = [piece for call, n in zip(calls, pieces, strict=True) for piece in _split(call, n)]
    # (… its own steps, which every piece pays again, left out: a call that has many steps but few lanes stays whole)
    shares = _shares(calls, count)
    merged = [call for mine in shares for call in mine]
    bounds = list(itertools.accumulate((len(mine) for mine in shares), initial=0))
    cost = [_work(cls, members) for cls, members in merged]
    queues = [sorted(range(start, stop), key=lambda k: -cost[k]) for start, stop in itertools.pairwise(bounds)]
    # (each process's calls in merged, costliest first: one that ends early takes the others' last)
    results = processes.share_out(queues, lambda k: _drive(*merged[k], None))
    return [(cls, members, results.get(k)) for k, (cls, members) in enumerate(merged)]


def _shares(calls, count: int) -> list:
    """``calls`` (lanes kind, members) shared out among ``count`` processes as lists of (lanes class, members):
    the costliest first, each to the process whose work it raises least. A process runs the calls of one
    kind it is given as one call (up to :data:`MAX_LANES` lanes), the longer one's steps carrying the shorter
    ones' lanes, so a call of a kind held already adds only its lanes' work and the steps it runs beyond."""
    loads = [0.0] * count
    held = [{} for _ in range(count)]  # per process: kind -> the calls it runs, each [lanes, steps, members]
    for kind, members in sorted(calls, key=lambda call: -_work(call[0][0], call[1])):
        lanes, steps = sum(m.size for m in members), _steps(members)
        best = None
        for j in range(count):
            last = held[j].get(kind, [None])[-1]
            joins = last is not None and last[0] + lanes <= MAX_LANES
            added = _work(kind[0], members, own_steps=max(0.0, steps - last[1]) if joins else steps)
            if best is None or loads[j] + added < best[0]:
                best = (loads[j] + added, j, joins)
        load, j, joins = best
        loads[j] = load
        if joins:
            last = held[j][kind][-1]
            last[0], last[1] = last[0] + lanes, max(last[1], steps)
            last[2].extend(members)
        else:
            held[j].setdefault(kind, []).append([lanes, steps, list(members)])
    return [[(kind[0], call[2]) for kind, mine in share.items() for call in mine] for share in held]


def _steps(members) -> float:
    """The estimated steps of a call: those of its longest lane."""
    return max(m.longest for m in members)


def _lane_steps(members) -> float:
    """The estimated steps of a call's lanes, summed."""
    return sum(m.lane_steps for m in members)


def _work(cls, members, own_steps=None) -> float:
    """The estimated cost of a call of ``cls`` lanes, in lane steps of :class:`PairHertzMindlinLanes`: its
    lanes' steps and, for each step of its own (``own_steps``, else those of its longest lane),
    ``cls.STEP_COST`` lane steps, both weighted by ``cls.LANE_COST``."""
    own = _steps(members) if own_steps is None else own_steps
    return cls.LANE_COST * (_lane_steps(members) + cls.STEP_COST * own)


def _split(call, pieces: int) -> list:
    """``call`` as ``pieces`` calls of consecutive lanes (of at least :data:`MIN_SPLIT_LANES` each)."""
    kind, members = call
    lanes = sum(m.size for m in members)
    pieces = max(1, min(pieces, lanes // MIN_SPLIT_LANES))
    if pieces == 1:
        return [call]
    rows = np.concatenate([np.arange(m.vn0.size)[m.rows] for m in members])
    owner = np.concatenate([np.full(m.size, k) for k, m in enumerate(members)])
    steps = np.concatenate([m.steps_needed for m in members])
    out = []
    for part in np.array_split(np.arange(lanes), pieces):
        slices = []
        for mine in np.split(part, np.flatnonzero(np.diff(owner[part])) + 1):  # (a run of lanes per member)
            slices.append(_Slice(members[owner[mine[0]]].prepared, _contiguous(rows[mine]), steps[mine]))
        out.append((kind, slices))
    return out


def _chunks(members):
    """The lanes of ``members`` in calls of lanes of like lengths: a call per octave of the estimated
    steps (lanes that end within a factor two of each other, so that few calls drop lanes at many steps),
    at most :data:`MAX_LANES` lanes a call."""
    steps = np.concatenate([p.steps_needed for p in members])
    owner = np.concatenate([np.full(p.lanes.size, k) for k, p in enumerate(members)])
    local = np.concatenate([np.arange(p.lanes.size) for p in members])
    octave = np.floor(np.log2(np.maximum(steps, 1.0)))
    order = np.argsort(octave, kind="stable")  # (by octave, then as concatenated: by job, then lane)
    bounds = np.flatnonzero(np.diff(octave[order])) + 1
    for part in np.split(order, bounds):
        for start in range(0, part.size, MAX_LANES):
            lanes = part[start : start + MAX_LANES]
            chunk = []
            for run in np.split(lanes, np.flatnonzero(np.diff(owner[lanes])) + 1):  # (sorted: a run per job)
                mine = local[run]
                p = members[owner[run[0]]]
                chunk.append(_Slice(p, _contiguous(p.lanes[mine]), p.steps_needed[mine]))
            yield chunk


def _contiguous(rows):
    """``rows`` (increasing) as a slice where they are consecutive, so that reading and writing them copies a
    block (no index), else as they are."""
    return slice(int(rows[0]), int(rows[-1]) + 1) if rows[-1] - rows[0] + 1 == rows.size else rows


class _Slice:
    """Some of a prepared job's oblique lanes: ``rows`` their index in the job's arrays."""

    def __init__(self, prepared, rows, steps_needed):
        self.prepared, self.job, self.rows, self.steps_needed = prepared, prepared.job, rows, steps_needed
        self.vn0 = prepared.vn0
        self.size = rows.size if isinstance(rows, np.ndarray) else len(range(self.vn0.size)[rows])
        # (the estimated steps of its longest lane, and of all summed, which sharing out a round reads often)
        self.longest, self.lane_steps = float(np.max(steps_needed)), float(np.sum(steps_needed))

    def piece(self, name):
        """These lanes of the job's per-lane array ``name``."""
        return getattr(self.prepared, name)[self.rows]


def _drive(cls, members, progress) -> tuple:
    """Run the lanes of ``members`` (:class:`_Slice` of jobs of one lanes kind) as one engine call; their
    results, for :func:`_scatter`: the block of :data:`RESULT_ROWS` and the steps in contact."""
    first = members[0].job
    with np.errstate(all="ignore"):
        state = cls(members)
        drive(
            state,
            first.integrator,
            max_steps=first.max_steps,
            steps_needed=np.concatenate([p.steps_needed for p in members]),
            progress=progress,
            stick=first.law.name if first.law.cohesive else None,
        )
    return state.block, state.results["steps_in_contact"]


RESULT_ROWS = ("normal_after", "tangential_after", "spin_a", "spin_b", "contact_duration", "separation_x",
               "separation_y")  # fmt: skip  # the results a call of lanes gives, as the rows of one array
_SEPARATION = slice(RESULT_ROWS.index("separation_x"), RESULT_ROWS.index("separation_y") + 1)


def _result_rows(n):
    """The results of ``n`` lanes to fill: the rows of :data:`RESULT_ROWS` as one array (a call's results are
    sent back and scattered into its jobs' as one block), and all of them by name, those rows as views."""
    block = np.empty((len(RESULT_ROWS), n))
    results = dict(zip(RESULT_ROWS, block, strict=True))
    results["steps_in_contact"] = np.zeros(n, dtype=np.int64)
    return block, results


def _scatter(members, results):
    """The results of a call (its block of :data:`RESULT_ROWS` and its steps in contact), each member's into
    its job's."""
    block, steps = results
    start = 0
    for p in members:
        stop = start + p.size
        rows, out = p.rows, p.prepared.rows_out
        if isinstance(rows, slice):  # consecutive rows: one block copied
            out[:, rows] = block[:, start:stop]
        else:  # (row by row: an index over two axes costs half as much again)
            for to, row in zip(out, block, strict=True):
                to[rows] = row[start:stop]
        p.prepared.out["steps_in_contact"][rows] = steps[start:stop]
        start = stop


def _per_lane(members, value_of):
    """The concatenation over ``members`` of ``value_of(job)`` broadcast to each job's lanes (before their
    selection: a value may be per lane of the job)."""
    parts = []
    for p in members:
        value = np.asarray(value_of(p.job), dtype=float)
        parts.append(np.full(p.size, float(value)) if value.ndim == 0 else np.broadcast_to(value, p.vn0.shape)[p.rows])
    return np.concatenate(parts)


def _set_coefficient(lanes, name, values):
    """``lanes.name``: a float where every lane has the same value (a multiplication reads no array), else
    the array, named in ``lanes.per_lane`` (compacted with the lanes as they end)."""
    values = np.asarray(values, dtype=float).reshape(-1)
    if values.size and np.all(values == values[0]):
        setattr(lanes, name, float(values[0]))
    else:
        setattr(lanes, name, np.array(values))
        lanes.per_lane.append(name)


def _concatenated(members, name):
    return np.concatenate([p.piece(name) for p in members])


def _rows(lanes, n):
    """``lanes`` as an index of arrays of ``n`` lanes: a slice where it takes them all (no copy by index)."""
    return slice(None) if lanes.size == n else lanes


def _power(pos, exponent, root, touching):
    """δ^exponent (0 out of contact), with the square roots already at hand."""
    if exponent == 0.0:
        return touching
    if exponent == 0.5 and root is not None:
        return root
    if exponent == 0.25 and root is not None:
        return np.sqrt(root)
    return pos**exponent


class ObliqueLanes:
    """The lanes' relative position d (from a's centre to b's), velocity w = v_a − v_b, spins and
    tangential springs, advanced in place and dropped as their contact ends; the forces of the
    normal law and of the tangential part (see the module's notes)."""

    FIELDS = ("lanes", "dx", "dy", "wx", "wy", "oa", "ob", "sx", "sy", "st", "enx_last", "eny_last", "dt", "h",
              "phase", "mu", "kt0", "ct0", "ax", "ay", "aa", "ab")  # fmt: skip
    LANE_COST = 3.0  # a lane step costs about three of PairHertzMindlinLanes' (for sharing out work: _work)
    STEP_COST = 3000.0  # an engine step costs about as much as this many of its lane steps, whatever its lanes

    @staticmethod
    def poolable(law, tangential, contact_end) -> bool:
        """Whether these lanes' forces need nothing of the law but its power form's coefficients, so that
        jobs of different coefficients, bodies and frictions may run as lanes of one call."""
        return (
            law.power_form is not None and not tangential.on_contact_radius
            and tangential.normal_damping_factor is None and law.coulomb_offset is None and law.cohesion is None
        )  # fmt: skip

    def __init__(self, members):
        first = members[0].job
        law, tangential, pair, integrator, contact_end = (
            first.law, first.tangential, first.pair, first.integrator, first.contact_end
        )  # (what the lanes share: see _lanes_kind)
        self.law = law
        self.power = law.power_form
        self.per_lane = []  # the coefficients that differ between lanes (the others are floats)
        if self.power is not None:
            self.p, self.q = float(self.power[1]), float(self.power[3])
            _set_coefficient(self, "k", _per_lane(members, lambda job: job.law.power_form[0]))
            _set_coefficient(self, "c", _per_lane(members, lambda job: job.law.power_form[2]))
        self.pt, self.qt = float(tangential.stiffness_exponent), float(tangential.damping_exponent)
        self.end = law.end_overlap
        self.coulomb_offset = law.coulomb_offset
        self.wall = pair.is_wall
        _set_coefficient(self, "ra", _per_lane(members, lambda job: job.pair.a.radius))
        _set_coefficient(self, "rb", _per_lane(members, lambda job: 0.0 if self.wall else job.pair.b.radius))
        _set_coefficient(self, "radsum", self.ra + self.rb)
        _set_coefficient(self, "m", _per_lane(members, lambda job: job.law.effective_mass))
        _set_coefficient(self, "inv_ia", _per_lane(members, lambda job: _inertias(job.pair)[0]))
        _set_coefficient(self, "inv_ib", _per_lane(members, lambda job: _inertias(job.pair)[1]))
        self.gran = tangential.sliding.startswith("gran")  # LAMMPS gran/*: LAMMPS' cut, LIGGGHTS' projection
        self.lammps = tangential.sliding != "liggghts"
        self.lammps_wall = self.lammps and self.wall
        self.full_lever = self.gran  # gran/*: the torque with the full radius, pairs and walls alike
        self.on_contact_radius = tangential.on_contact_radius
        self.normal_damping_factor = tangential.normal_damping_factor
        self.cohesion = law.cohesion  # LIGGGHTS: the cohesion force is no part of the Coulomb limit
        self.clamp = contact_end == "force" and law.cohesion is not None  # LIGGGHTS' limitForce before cohesion
        self.force_end = contact_end == "force" and not self.clamp
        self.nohistory = tangential.sliding.endswith("nohistory")  # a capped dashpot, no spring
        vn0, vt0, phase = (_concatenated(members, name) for name in ("vn0", "vt0", "phase"))
        n = vn0.size
        self.lanes = np.arange(n)
        self.dt = _concatenated(members, "dt")
        self.h = self.dt * KICK_FRACTION[integrator]
        self.phase = phase
        self.dx = self.radsum + phase * vn0 * self.dt  # the gap φ·v_n·Δt before first touch
        self.dy = np.zeros(n)
        self.wx = vn0
        self.wy = vt0
        self.oa = _concatenated(members, "wa0")
        self.ob = _concatenated(members, "wb0")
        self.sx = np.zeros(n)
        self.sy = np.zeros(n)
        self.st = np.zeros(n)  # the LIGGGHTS spring along the tangent t = ẑ × en (it lies in the plane)
        self.enx_last = np.full(n, -1.0)  # the normal of the last force (from b to a; at first touch −x)
        self.eny_last = np.zeros(n)
        self.mu = _concatenated(members, "mu")
        self.kt0 = _per_lane(members, lambda job: job.tangential.stiffness)
        self.ct0 = _per_lane(members, lambda job: job.tangential.damping)
        self.ax, self.ay, self.aa, self.ab = (np.zeros(n) for _ in range(4))
        self.touched = False
        self.separated = None  # ~touching at the last force, while the positions have not moved since
        self.attractive = None
        self.block, self.results = _result_rows(n)
        self._index = np.arange(n)  # each running lane's row in the results
        if not self.lammps:
            self.force = self._force_in_the_plane

    @property
    def count(self) -> int:
        return self.lanes.size

    def kick(self):
        h = self.h
        self.wx += self.ax * h
        self.wy += self.ay * h
        self.oa += self.aa * h
        self.ob += self.ab * h

    def drift(self):
        self.dx -= self.wx * self.dt
        self.dy -= self.wy * self.dt
        self.separated = None

    def force(self):
        """The accelerations of the relative motion and of the spins at the current d, w, ω, with LAMMPS'
        Coulomb cut (the damped force rescaled to μ|Fⁿ|); updates the springs. LIGGGHTS' rule is
        :meth:`_force_in_the_plane`."""
        if self.wall:
            r = self.dx
            enx, eny = -1.0, 0.0  # from the wall to a
            vn = -self.wx
            vtx, vty = 0.0, self.wy
        else:
            r = np.hypot(self.dx, self.dy)
            enx, eny = -self.dx / r, -self.dy / r  # from b to a
            vn = self.wx * enx + self.wy * eny
            vtx, vty = self.wx - vn * enx, self.wy - vn * eny
        delta = self.radsum - r
        fn, root, touching, pos = self._normal_force(delta, vn)
        kt, gt = self._tangential_coefficients(delta, pos, root, touching)
        fn_coulomb = self._coulomb_force(fn, delta)
        ended = ~touching
        attractive = (fn < 0.0) if self.force_end else None
        if attractive is not None:
            ended = ended | attractive
        half = 0.5 * delta
        cra = self.ra - half
        crb = self.rb - half
        lever = self.ra * self.oa + self.rb * self.ob  # LAMMPS: the slip with the full radii
        wcx = vtx + lever * eny  # w_c = v_t − lever·(ẑ × en), ẑ × en = (−en_y, en_x)
        wcy = vty - lever * enx
        fcrit = self.mu * np.abs(fn_coulomb)
        sx, sy = self.sx, self.sy
        dt = self.dt
        if self.nohistory:  # a dashpot capped at μ|Fⁿ|: F_t = −min(μ|Fⁿ|, γ_t|w_c|)·w_c/|w_c|
            slip = np.hypot(wcx, wcy)
            capped = np.minimum(fcrit, gt * slip) / np.where(slip != 0.0, slip, 1.0)
            ftx, fty = -capped * wcx, -capped * wcy
        elif self.gran:  # gran/*/history: s += w_c·Δt, then projected (its length not kept)
            sx = sx + wcx * dt
            sy = sy + wcy * dt
            rsht = sx * enx + sy * eny
            sx = sx - rsht * enx
            sy = sy - rsht * eny
        else:  # LAMMPS granular
            rsht = sx * enx + sy * eny
            rotate = np.abs(rsht) * kt > LAMMPS_EPSILON * fcrit
            if rotate.any():  # into the tangent plane, keeping the spring's length
                mag = np.hypot(sx, sy)
                px, py = sx - rsht * enx, sy - rsht * eny
                prj = np.hypot(px, py)
                scale = np.where(prj > 0, mag / np.where(prj > 0, prj, 1.0), 0.0)
                sx = np.where(rotate, px * scale, sx)
                sy = np.where(rotate, py * scale, sy)
            sx = sx + wcx * dt
            sy = sy + wcy * dt
        if not self.nohistory:
            ftx, fty, sx, sy = self._lammps_cut(kt, gt, sx, sy, wcx, wcy, fcrit)

        if ended.any():  # no force, and a fresh spring, out of contact (and after the force end)
            on = ~ended
            fn = fn * on
            ftx, fty = ftx * on, fty * on
            sx, sy = sx * on, sy * on
        self.sx, self.sy = sx, sy
        m = self.m
        self.ax = (fn * enx + ftx) / m  # on body a
        self.ay = (fn * eny + fty) / m
        tor = enx * fty - eny * ftx  # (en × F_t)·z
        arm = self.ra if self.lammps_wall or self.full_lever else cra  # LAMMPS' walls: the full radius
        self.aa = -arm * tor * self.inv_ia
        self.ab = -(self.rb if self.full_lever else crb) * tor * self.inv_ib
        self.separated = ~touching
        self.attractive = attractive

    def _normal_force(self, delta, vn):
        """(Fⁿ, √δ or None, touching) of the normal law at the overlap δ and the normal velocity vn."""
        touched, self.touched = self.touched, True  # (before the first force the surfaces have not met)
        touching = delta > (self.end if touched else 0.0)  # (JKR's neck holds below δ = 0)
        pos = np.maximum(delta, 0.0)
        if self.power is None:
            return self.law.force(delta, -vn, touched=touched, clamp=self.clamp), np.sqrt(pos), touching, pos
        k, p, c, q = self.k, self.p, self.c, self.q
        if p == 1.5 and q == 0.25:  # eqs 13, 14: k·δ^{3/2} + c·δ^{1/4}·δ̇, δ̇ = −vn
            root = np.sqrt(pos)
            return k * pos * root - c * np.sqrt(root) * vn, root, touching, pos
        if p == 1.0 and q == 0.0:
            return (k * pos - c * vn) * touching, None, touching, pos  # eqs 6, 8, 9 (the dashpot in contact)
        root = np.sqrt(pos)
        return (k * pos**p - c * (pos**q if q else touching) * vn) * touching, root, touching, pos

    @staticmethod
    def _lammps_cut(kt, gt, sx, sy, wcx, wcy, fcrit):
        """F_t = −k_t·s − γ_t·w_c, and where |F_t| > μ|Fⁿ| the spring rescaled so that the damped force
        is μ|Fⁿ| (pair_granular.cpp; pair_gran_hooke_history.cpp writes the same)."""
        ftx, fty = -kt * sx - gt * wcx, -kt * sy - gt * wcy
        ft = np.hypot(ftx, fty)
        slide = ft > fcrit
        if slide.any():
            held = slide & (np.hypot(sx, sy) != 0.0)
            ratio = np.where(slide, fcrit / np.where(slide, ft, 1.0), 1.0)
            ktsafe = np.where(kt > 0, kt, 1.0)
            sx = np.where(held, -(ratio * ftx + gt * wcx) / ktsafe, sx)
            sy = np.where(held, -(ratio * fty + gt * wcy) / ktsafe, sy)
            ftx = np.where(slide, ftx * ratio * held, ftx)
            fty = np.where(slide, fty * ratio * held, fty)
        return ftx, fty, sx, sy

    def _tangential_coefficients(self, delta, pos, root, touching):
        """(k_t, γ_t) at the overlap δ."""
        if self.on_contact_radius:  # LAMMPS' mindlin on a JKR contact: k_t = kt·a
            kt = np.where(touching, self.kt0 * self.law.normal.contact_radius(delta), 0.0)
        else:
            kt = self.kt0 * _power(pos, self.pt, root, touching)
        if self.normal_damping_factor is not None:  # x·Cⁿ(δ) of a normal part that is no power law
            gt = np.where(touching, self.normal_damping_factor * self.law.damping_force_coefficient(delta), 0.0)
        else:
            gt = self.ct0 * _power(pos, self.qt, root, touching)
        return kt, gt

    def _coulomb_force(self, fn, delta):
        """The normal force whose μ·|…| bounds the tangential one."""
        if self.coulomb_offset is not None:  # LAMMPS' DMT and JKR: |Fⁿₑ + 2·F_pull-off|
            return np.where(fn != 0.0, self.law.normal.elastic_force(delta) + self.coulomb_offset, 0.0)
        if self.cohesion is not None:  # LIGGGHTS adds its cohesion after the Coulomb cut
            return fn - self.cohesion.force(delta) * (delta > 0.0)
        return fn

    def _force_in_the_plane(self):
        """LIGGGHTS' ``tangential history`` with the spring kept as its component along the tangent.

        In the plane of impact the tangent plane of a contact is the line t = ẑ × en, and LIGGGHTS'
        spring, projected onto it at every step, lies along t: s = s_t·t. The update s ← P(s + w_c·Δt)
        is then s_t ← s_t·(t_old·t) + (w_c·t)·Δt, the force F_t = (−k_t·s_t − γ_t·w_c,t)·t and the
        torque's (en × F_t)·ẑ is F_t's component itself: the operations of the vector form, fewer."""
        if self.wall:
            r = self.dx
            enx, eny = -1.0, 0.0  # from the wall to a
            vn = -self.wx
            wt = -self.wy  # w·t, t = ẑ × en = (0, −1)
            turn = None
        else:
            r = np.hypot(self.dx, self.dy)
            inverse = -1.0 / r
            enx, eny = self.dx * inverse, self.dy * inverse  # from b to a
            vn = self.wx * enx + self.wy * eny
            wt = self.wy * enx - self.wx * eny  # w·t, t = (−en_y, en_x)
            turn = enx * self.enx_last + eny * self.eny_last  # t_old·t = en_old·en
            self.enx_last, self.eny_last = enx, eny
        delta = self.radsum - r
        fn, root, touching, pos = self._normal_force(delta, vn)
        kt, gt = self._tangential_coefficients(delta, pos, root, touching)
        fcrit = self.mu * np.abs(self._coulomb_force(fn, delta))
        half = 0.5 * delta
        cra = self.ra - half
        crb = self.rb - half
        wct = wt - (cra * self.oa + crb * self.ob)  # w_c·t, w_c = v_t − (r_a·ω_a + r_b·ω_b)·t
        st = wct * self.dt
        st += self.st if turn is None else self.st * turn
        spring = kt * np.abs(st)
        slide = spring > fcrit  # Coulomb: the spring force alone against μ|Fⁿ|
        if slide.any():
            ratio = np.where(slide, fcrit / np.where(slide, spring, 1.0), 1.0)
            st *= ratio  # cut back to μ|Fⁿ|/k_t while sliding (s = −F_t/k_t)
            ft = -kt * st - gt * wct * ~slide  # no damping while sliding
        else:
            ft = -kt * st - gt * wct
        attractive = (fn < 0.0) if self.force_end else None
        separated = None
        if delta.min() <= self.end or attractive is not None:
            separated = ~touching
            ended = separated if attractive is None else separated | attractive
            if ended.any():  # no force, and a fresh spring, out of contact (and after the force end)
                on = ~ended
                fn, ft, st = fn * on, ft * on, st * on
        self.st = st
        fn_m, ft_m = fn / self.m, ft / self.m
        self.ax = fn_m * enx - ft_m * eny  # on body a: Fⁿ·en + F_t·t
        self.ay = fn_m * eny + ft_m * enx
        self.aa = cra * ft * -self.inv_ia  # T = −r·(en × F_t)·ẑ = −r·F_t
        self.ab = crb * ft * -self.inv_ib
        self.separated = separated if separated is not None else np.zeros(delta.shape, dtype=bool)
        self.attractive = attractive

    def _apart(self):
        """Where the surfaces are apart now (past the end of contact)."""
        if self.separated is not None:
            return self.separated
        r = self.dx if self.wall else np.hypot(self.dx, self.dy)
        return self.radsum - r <= self.end

    def ended(self, step):
        if not np.all(np.isfinite(self.wx)):
            raise NonFiniteState(float(self.dt[~np.isfinite(self.wx)][0]), step)
        ended = self._apart()
        if self.attractive is not None:
            ended = ended | self.attractive
        return ended if ended.any() else None

    def finish(self, done, step):
        rows = self._index[done]
        res = self.results
        res["normal_after"][rows] = self.wx[done]
        res["tangential_after"][rows] = self.wy[done]
        res["spin_a"][rows] = self.oa[done]
        res["spin_b"][rows] = self.ob[done]
        # the steps whose end state was in contact (a force end may stop a lane with δ > 0)
        still_overlapping = ~self._apart()[done] if self.force_end else False
        res["steps_in_contact"][rows] = step - 1 + still_overlapping
        res["contact_duration"][rows] = (step - self.phase[done]) * self.dt[done]
        res["separation_x"][rows] = self.dx[done]
        res["separation_y"][rows] = self.dy[done]
        keep = ~done
        self._index = self._index[keep]
        for name in (*self.FIELDS, *self.per_lane):
            setattr(self, name, getattr(self, name)[keep])
        if self.separated is not None:
            self.separated = self.separated[keep]
        if self.attractive is not None:
            self.attractive = self.attractive[keep]

    def check_finite(self, step):
        bad = ~(np.isfinite(self.wx) & np.isfinite(self.dx))
        if bad.any():
            raise NonFiniteState(float(self.dt[bad][0]), step)


# The in-place lanes' ufuncs, bound once and given their output by position: a step makes some fifty calls,
# and the lookup of ``np.name`` and the keyword ``out=`` cost as much as a small operation's work.
_add, _subtract, _multiply, _divide, _sqrt, _abs = np.add, np.subtract, np.multiply, np.divide, np.sqrt, np.abs
_less_equal, _negative, _fmin = np.less_equal, np.negative, np.fmin
_minimum, _any = np.minimum.reduce, np.logical_or.reduce
_count_nonzero = np.count_nonzero


SCALARS_FROM = 4096  # lanes from which a constant operand stays a float (an array of it is memory a step reads)


def _lane_constants(n, *values):
    """Each of ``values`` (a float, or an array of one per lane) as an array of ``n`` lanes where a call's
    overhead outweighs its work (under :data:`SCALARS_FROM` lanes: a float operand costs a small operation's
    work again), else as given."""
    if n >= SCALARS_FROM:
        return values
    return tuple(np.full(n, value) if np.ndim(value) == 0 else value for value in values)


def _slide(stick, fcrit, spring, sigma, ones) -> bool:
    """LIGGGHTS' Coulomb cut in place, where the lanes do not ``stick`` (the spring force k_t|s_t| within μ|Fⁿ|):
    the spring σ cut back by μ|Fⁿ|/(k_t|s_t|) (``spring`` is used up). Whether any lane slides (then the
    damping is to be multiplied with ``stick``: no damping while sliding). A lane out of contact (NaN, zeroed
    after) counts as sliding, which changes none of the others."""
    if _count_nonzero(stick) == stick.size:
        return False
    ratio = _divide(fcrit, spring, spring)
    _fmin(ratio, ones, ratio)  # μ|Fⁿ|/(k_t|s_t|) where sliding, else 1 (also for 0/0)
    _multiply(sigma, ratio, sigma)  # cut back to μ|Fⁿ|/k_t while sliding
    return True


def _the_default_law(law, tangential, contact_end) -> bool:
    """Whether the law is the paper's Hertz–Mindlin (eqs 13, 14) under LIGGGHTS' ``tangential history``
    (k_t ∝ √δ, γ_t ∝ δ^{1/4}) and nothing else, ending with the overlap: the in-place lanes' law."""
    power = law.power_form
    return (
        tangential.sliding == "liggghts" and contact_end == "overlap"
        and power is not None and (float(power[1]), float(power[3])) == (1.5, 0.25)
        and (float(tangential.stiffness_exponent), float(tangential.damping_exponent)) == (0.5, 0.25)
        and not tangential.on_contact_radius and tangential.normal_damping_factor is None
        and law.coulomb_offset is None and law.cohesion is None and law.end_overlap == 0.0
    )  # fmt: skip


class PairHertzMindlinLanes:
    """:meth:`ObliqueLanes._force_in_the_plane` for the default law of every oblique study — the
    paper's Hertz–Mindlin between two bodies (eqs 13, 14) under LIGGGHTS' ``tangential history``
    (k_t ∝ √δ, γ_t ∝ δ^{1/4}) — in place on preallocated buffers: the same formulas in fewer passes
    over the lanes.

    - The state as rows of stacked arrays (d, v and a themselves rows of one, ``motion``): d = (d_x, d_y)
      of shape (2, lanes), (w_x, w_y, ω_a, ω_b) of shape (4, lanes) and their accelerations likewise,
      so one kick is one numpy call and a pair of components (n = −d/|d|, the lever arms R − δ/2, the
      products of d, w and en with each other) one call.
    - The lanes that end are recorded once, when the call's last lane ends: each step in which some end
      only takes their state.
    - The velocities kept as what they move in one step, w·Δt and ω·Δt, so a drift is one
      subtraction, d ← d − w·Δt, and the constants folded per lane: a force is kept as the change of
      w·Δt in a kick, F·h·Δt/m* (k·h·Δt/m*, c·h/m* against v_n·Δt, γ_t·h/m* against w_c·t·Δt), the
      spring as σ = −s_t, so σ ← σ·(t_old·t) − w_c·t·Δt and F_t·h·Δt/m* = (k_t·h·Δt/m*)·σ −
      (γ_t·h/m*)·w_c·t·Δt, and the torques as F_t's times −r·m*/I.
    - δ itself under the roots: a lane out of contact (δ < 0) gets NaN forces, zeroed with its spring
      at the same step as the other engine zeroes them, so no clamp δ⁺ = max(δ, 0) is needed.
    - No mask indexing while all lanes are in contact; sliding lanes are cut by a ratio
      min(μ|Fⁿ|/(k_t|s_t|), 1) and undamped by a multiplication.
    """

    LANE_COST = 1.0  # the unit of the work shared out among worker processes (_work)
    STEP_COST = 3000.0  # an engine step costs about as much as this many lane steps, whatever its lanes

    @staticmethod
    def fits(law, tangential, pair, contact_end) -> bool:
        """Whether these lanes are this law's (else :class:`ObliqueLanes` runs them)."""
        return not pair.is_wall and _the_default_law(law, tangential, contact_end)

    def __init__(self, members):
        integrator = members[0].job.integrator
        vn0, vt0, phase, wa0, wb0 = (_concatenated(members, name) for name in ("vn0", "vt0", "phase", "wa0", "wb0"))
        n = vn0.size
        m = _per_lane(members, lambda job: job.law.effective_mass)
        self.lanes = np.arange(n)
        self.per_lane = []  # the names of the coefficients that differ between lanes (the others are floats)
        ra = _per_lane(members, lambda job: job.pair.a.radius)
        rb = _per_lane(members, lambda job: job.pair.b.radius)
        _set_coefficient(self, "radsum", ra + rb)
        self.arms = np.array([ra, rb])  # the lever arms are R − δ/2
        inv_i = [_per_lane(members, lambda job, body=body: _inertias(job.pair)[body]) for body in (0, 1)]
        self.gains = np.array([-m * inv_i[0], -m * inv_i[1]])  # T·h/I = −r·(F_t·h/m*)·m*/I
        self.phase = phase
        folded = self._fold(members, m, integrator)
        self.coef = np.array([folded["k_h"], folded["c_h"], folded["kt_h"], folded["gt_h"]])  # (kc, ktg: _views)
        self.motion = np.zeros((10, n))  # (d, v, a: _views)
        self._views()
        self.d[0] = self.radsum + phase * vn0 * self.dt  # the gap φ·v_n·Δt before first touch
        self.v[:] = np.array([vn0, vt0, wa0, wb0]) * self.dt  # (w_x, w_y, ω_a, ω_b)·Δt
        self.s = np.zeros((3, n))  # (Fⁿ, σ, w_c·t): σ = −s_t, s_t the spring along t = ẑ × en (in the plane)
        self.k = np.zeros((3, n))  # (μ, k_t, γ_t)
        self.k[0] = folded["mu"]
        self.en_old = np.zeros((2, n))  # the normal of the last force (from b to a; at first touch −x)
        self.en_old[0] = -1.0
        self.separated = None  # δ ≤ 0 at the last force, while the positions have not moved since
        self._start(n)

    def _fold(self, members, m, integrator) -> dict:
        """Δt (``self.dt``) and the constants folded per lane (see the class's notes): k·h·Δt/m*, c·h/m*,
        k_t·h·Δt/m*, γ_t·h/m*, and μ, by name."""
        self.dt = _concatenated(members, "dt")
        kick_over_mass = self.dt * (KICK_FRACTION[integrator] / m)  # h/m*
        k = _per_lane(members, lambda job: job.law.power_form[0])
        c = _per_lane(members, lambda job: job.law.power_form[2])
        stiffness = _per_lane(members, lambda job: job.tangential.stiffness)
        damping = _per_lane(members, lambda job: job.tangential.damping)
        return {
            "k_h": k * kick_over_mass * self.dt, "c_h": c * kick_over_mass,
            "kt_h": stiffness * kick_over_mass * self.dt, "gt_h": damping * kick_over_mass,
            "mu": _concatenated(members, "mu"),
        }  # fmt: skip

    def _start(self, n):
        """The results of ``n`` lanes to fill, every lane running, and the scratch buffers."""
        self.block, self.results = _result_rows(n)
        self._index = np.arange(n)  # each running lane's row in the results
        self._alive, self._dead = None, 0  # the lanes ended but not yet dropped (see finish)
        self._ends = []  # per step in which lanes ended: their rows, their d and v stacked, the step (see finish)
        self._dt0, self._phase0 = self.dt, self.phase  # Δt and φ by row in the results (dt and phase are compacted)
        self._at_rest = None  # a frozen lane's motion where R is the same in every lane (see _freeze)
        if np.ndim(self.radsum) == 0:  # (d_x = R/2, all else zero)
            self._at_rest = np.zeros((self.motion.shape[0], 1))
            self._at_rest[0] = 0.5 * self.radsum
        self._buffers(n)

    def _out_of_contact(self, apart, fn, ft, sigma):
        """No force, and a fresh spring, in the lanes ``apart`` (None: none)."""
        if apart is None:
            self.separated = self._none_apart
            return
        np.copyto(fn, 0.0, where=apart)
        np.copyto(ft, 0.0, where=apart)
        np.copyto(sigma, 0.0, where=apart)
        self.separated = apart

    PER_LANE = ("lanes", "dt", "phase")
    STACKED = ("motion", "en_old", "s", "k", "arms", "gains", "coef")
    MOVED = ("normal_after", "tangential_after", "spin_a", "spin_b")  # the results of v's rows

    def _views(self):
        """d = (d_x, d_y), v and a (w·Δt, ω·Δt and their kicks), as the rows of ``motion``, so that one call
        freezes a lane's motion and one takes the ended lanes' (:meth:`finish`); k·h·Δt/m* and c·h/m*
        (``kc``) and k_t·h·Δt/m* and γ_t·h/m* (``ktg``) as the rows of ``coef``."""
        half = (self.motion.shape[0] - 2) // 2
        self.d, self.v, self.a = self.motion[:2], self.motion[2 : 2 + half], self.motion[2 + half :]
        self.kc, self.ktg = self.coef[:2], self.coef[2:]

    def _buffers(self, n):
        self._b1, self._b2 = np.empty((2, n))
        x, rq, p1, p2 = np.empty((4, 2, n))  # pairs of components, or of values one call makes
        p3, ab, ft = rq, p1, p2  # (each holds the latter once the former's values are used up)
        self._en = np.empty((2, n))
        self._stick = np.empty(n, dtype=bool)
        self._none_apart = np.zeros(n, dtype=bool)
        self._constants = _lane_constants(n, -1.0, 0.5, self.radsum, 1.0)  # (−1, ½, R_a + R_b and 1)
        d, v, a, s, k = self.d, self.v, self.a, self.s, self.k
        self._w = v[:2]  # (w_x, w_y)·Δt, what d moves by in a drift
        self._rows = (*d, *v[:2], v[:2], v[2:], a[0], a[1], a[2:], *a[2:], *self.arms)
        # the rows a step reads, as views made once (a view costs as much as a small operation)
        self._normals = tuple((en, *en) for en in (self._en, self.en_old))  # (the one to fill, the last)
        self._pairs = (p1, *p1, p2, *p2, p3, *p3, x, *x, rq, *rq)
        self._coulomb = (s[0], s[1], s[2], s[:2], s[1:], k[1:], k[:2], ab, *ab, ft, *ft)

    @property
    def count(self) -> int:
        return self.lanes.size - self._dead

    def kick(self):
        _add(self.v, self.a, self.v)

    def drift(self):
        _subtract(self.d, self._w, self.d)
        self.separated = None

    def force(self):
        # Buffers reused as their values die, and each operation in place where it can be (it reads
        # and writes memory once), pairs of like operations in one call: the names say what a buffer
        # holds at that point. Every operand of a call is an array of the call's shape (a float
        # operand, a broadcast row or a reversed view costs a small operation's work again).
        b1, b2, d, stick = self._b1, self._b2, self.d, self._stick
        dx, dy, wx, wy, w, spins, ax, ay, a_spins, lever_a, lever_b, arm_a, arm_b = self._rows
        (en, enx, eny), (en_old, eox, eoy) = self._normals  # (en_x, en_y: as the last, next step)
        p1, p1x, p1y, p2, p2x, p2y, p3, p3a, p3b, x, delta, vn, rq, root, quarter = self._pairs
        fn, sigma, wct, fn_sigma, sigma_wct, kt_gt, mu_kt, ab, fcrit, spring, ft2, ft, damping = self._coulomb
        minus_one, halves, radsum, ones = self._constants
        _multiply(d, d, p1)
        r = _add(p1x, p1y, p1x)
        _sqrt(r, r)  # |d|
        inverse = _divide(minus_one, r, b1)
        _multiply(dx, inverse, enx)  # from b to a
        _multiply(dy, inverse, eny)
        _multiply(w, en, p2)
        _add(p2x, p2y, vn)  # w·en·Δt
        _multiply(wy, enx, p2x)
        _multiply(wx, eny, p2y)
        wt = _subtract(p2x, p2y, b2)  # w·t, t = (−en_y, en_x)
        _multiply(en_old, en, en_old)
        turn = _add(eox, eoy, eox)  # t_old·t = en_old·en
        self._normals, self._en, self.en_old = self._normals[::-1], en_old, en
        _subtract(radsum, r, delta)
        self._lowest = lowest = _minimum(delta)
        apart = delta <= 0.0 if not lowest > 0.0 else None  # (or a NaN: see ended)
        _sqrt(delta, root)  # NaN out of contact: zeroed below
        _sqrt(root, quarter)
        half = _multiply(delta, halves, b1)
        _subtract(arm_a, half, lever_a)  # r = R − δ/2, to the contact point
        _subtract(arm_b, half, lever_b)
        levers = a_spins
        _multiply(x, rq, x)  # eqs 13, 14: k·δ^{3/2} + c·δ^{1/4}·δ̇, δ̇ = −v_n, times h·Δt/m*
        _multiply(x, self.kc, x)
        _subtract(delta, vn, fn)
        _multiply(rq, self.ktg, kt_gt)  # k_t ∝ √δ, γ_t ∝ δ^{1/4}, times h·Δt/m* and h/m*
        _multiply(levers, spins, p3)
        _add(p3a, p3b, wct)
        _subtract(wt, wct, wct)  # w_c·t = w·t − (r_a·ω_a + r_b·ω_b)
        _multiply(sigma, turn, sigma)  # s_t ← s_t·(t_old·t) + (w_c·t)·Δt
        _subtract(sigma, wct, sigma)
        _abs(fn_sigma, ab)
        _multiply(ab, mu_kt, ab)  # μ|Fⁿ|, k_t|s_t|
        _less_equal(spring, fcrit, stick)  # Coulomb: the spring force alone against μ|Fⁿ|
        sliding = _slide(stick, fcrit, spring, sigma, ones)
        _multiply(kt_gt, sigma_wct, ft2)  # k_t·σ, γ_t·w_c·t
        if sliding:
            _multiply(damping, stick, damping)  # no damping while sliding
        _subtract(ft, damping, ft)  # F_t = −k_t·s_t − γ_t·w_c·t
        self._out_of_contact(apart, fn, ft, sigma)
        _multiply(enx, fn, ax)  # Fⁿ·en + F_t·t, on body a
        _multiply(eny, fn, ay)
        _multiply(ft, eny, p3a)  # (F_t·en_y, F_t·en_x)
        _multiply(ft, enx, p3b)
        _subtract(ax, p3a, ax)
        _add(ay, p3b, ay)
        _multiply(lever_a, ft, lever_a)  # T = −r·(en × F_t)·ẑ = −r·F_t
        _multiply(lever_b, ft, lever_b)
        _multiply(levers, self.gains, a_spins)

    def _gap(self):
        """δ at the current positions."""
        p1, p1x, p1y = self._pairs[:3]
        _multiply(self.d, self.d, p1)
        return self.radsum - np.sqrt(p1x + p1y)

    def ended(self, step):
        if self.separated is None:  # moved since the last force (euler, symplectic-euler)
            gap = self._gap()
            self._lowest = float(gap.min())
            self.separated = gap <= 0.0
        if not self._lowest > 0.0:
            if self._lowest != self._lowest:  # a NaN overlap: the state overflowed
                self.check_finite(step)
            if _any(self.separated):  # (a frozen lane is never apart: see _freeze)
                return self.separated
        return None

    def finish(self, done, step):
        # the ended lanes' state taken now and written into the results once, when the last lanes end (_record)
        ended = np.flatnonzero(done)  # (indices: one search of the mask for all the arrays)
        taken = np.take(self.motion[: 2 + self.v.shape[0]], ended, axis=1)  # (d, v)
        self._ends.append((self._index[ended], taken, step))
        self._dead += ended.size
        if self._dead == done.size:  # the last lanes: nothing left to keep
            self.lanes, self._alive, self._dead = self.lanes[:0], None, 0
            self._record()
            return None
        if self._dead * COMPACT_FROM < done.size:  # few ended: kept, frozen, until more
            if self._alive is None:
                self._alive = np.ones(done.size, dtype=bool)
            self._alive[ended] = False
            self._freeze(ended)
            return slice(None)
        keep = np.flatnonzero(~done if self._alive is None else self._alive & ~done)
        self._alive, self._dead = None, 0
        self._index = self._index[keep]
        for name in (*self.PER_LANE, *self.per_lane):
            setattr(self, name, getattr(self, name)[keep])
        for name in self.STACKED:
            setattr(self, name, np.take(getattr(self, name), keep, axis=1))
        self._views()
        if self.separated is not None:
            self.separated = self.separated[keep]
        self._buffers(self.lanes.size)
        return keep

    def _record(self):
        """The results of every lane, from the states :meth:`finish` took as they ended: the velocities after
        (w·Δt and ω·Δt over Δt), the steps in contact, the contact's duration (step − φ)·Δt and the separation."""
        rows = np.concatenate([end[0] for end in self._ends])
        taken = np.concatenate([end[1] for end in self._ends], axis=1)
        d, v = taken[:2], taken[2:]
        step = np.repeat([end[2] for end in self._ends], [end[0].size for end in self._ends])
        dt, res, block = self._dt0[rows], self.results, self.block
        block[: len(self.MOVED), rows] = v / dt  # (MOVED: RESULT_ROWS' first rows)
        res["steps_in_contact"][rows] = step - 1
        res["contact_duration"][rows] = (step - self._phase0[rows]) * dt
        block[_SEPARATION, rows] = d
        self._ends = []

    def _freeze(self, lanes):
        """The ended ``lanes``, kept until more have ended, frozen: at rest at half the contact distance (δ > 0,
        never apart, so that no step needs a mask of the lanes out of contact), their spring and their force's
        coefficients zero, so that every force of theirs is exactly zero and they stay where they are."""
        if self._at_rest is not None:
            self.motion[:, lanes] = self._at_rest
        else:
            self.motion[:, lanes] = 0.0
            self.d[0, lanes] = 0.5 * self.radsum[lanes]
        self.s[1, lanes] = 0.0
        self.coef[:, lanes] = 0.0

    def check_finite(self, step):
        bad = ~(np.isfinite(self.v[0]) & np.isfinite(self.d[0]))
        if bad.any():
            raise NonFiniteState(float(self.dt[bad][0]), step)


class WallHertzMindlinLanes(PairHertzMindlinLanes):
    """:class:`PairHertzMindlinLanes` for a sphere against a wall (flat, or curved: its R_w is in the
    law's coefficients), the wall's lanes of :meth:`ObliqueLanes._force_in_the_plane`: the normal is
    fixed, en = −x̂ from the wall to a, so t = ẑ × en = −ŷ does not turn (t_old·t = 1), v_n = −w_x,
    w·t = −w_y, and the wall takes no spin. The state: d = (distance to the wall, tangential position)
    of shape (2, lanes), (w_x, w_y, ω_a)·Δt of shape (3, lanes), the same folded constants."""

    @staticmethod
    def fits(law, tangential, pair, contact_end) -> bool:
        """Whether these lanes are this law's against a wall (else :class:`ObliqueLanes` runs them)."""
        return pair.is_wall and _the_default_law(law, tangential, contact_end)

    def __init__(self, members):
        integrator = members[0].job.integrator
        vn0, vt0, phase, wa0 = (_concatenated(members, name) for name in ("vn0", "vt0", "phase", "wa0"))
        n = vn0.size
        m = _per_lane(members, lambda job: job.law.effective_mass)
        self.lanes = np.arange(n)
        self.per_lane = []  # the names of the coefficients that differ between lanes (the others are floats)
        _set_coefficient(self, "radsum", _per_lane(members, lambda job: job.pair.a.radius))  # (the lever arm too)
        _set_coefficient(self, "gain", -m * _per_lane(members, lambda job: _inertias(job.pair)[0]))
        self.phase = phase
        folded = self._fold(members, m, integrator)
        self.coef = np.array([folded["k_h"], folded["c_h"], folded["kt_h"], folded["gt_h"]])  # (kc, ktg: _views)
        self.motion = np.zeros((8, n))  # (d, v, a: _views)
        self._views()
        self.d[0] = self.radsum + phase * vn0 * self.dt  # the gap φ·v_n·Δt before first touch
        self.v[:] = np.array([vn0, vt0, wa0]) * self.dt  # (w_x, w_y, ω_a)·Δt
        self.s = np.zeros((3, n))  # (Fⁿ, σ, −w_c·t): σ = −s_t, s_t the spring along t = −ŷ
        self.k = np.zeros((3, n))  # (μ, k_t, γ_t)
        self.k[0] = folded["mu"]
        self.separated = None
        self._start(n)
        self.results["spin_b"][:] = 0.0  # (the wall's)

    PER_LANE = ("lanes", "dt", "phase")
    STACKED = ("motion", "s", "k", "coef")
    MOVED = ("normal_after", "tangential_after", "spin_a")
    LANE_COST = 0.5  # a lane step, and an engine step, cost about half those of the pairs' lanes

    def _buffers(self, n):
        self._b1, self._b4, self._b5 = np.empty((3, n))
        rq = np.empty((2, n))
        self._stick = np.empty(n, dtype=bool)
        self._none_apart = np.zeros(n, dtype=bool)
        self._constants = _lane_constants(n, -0.5, self.radsum, self.gain, 1.0)  # (−½, R, −m*/I and 1)
        v, a, s, k = self.v, self.a, self.s, self.k
        self._w = v[:2]  # (w_x, w_y)·Δt, what d moves by in a drift
        self._rows = (v[0], v[1], v[2], a[0], a[1], a[2])
        ab, ft = a[:2], rq  # (a's rows are rewritten last; rq's values are used up before ft's are made)
        self._pairs = (self.d[0], rq, *rq, *self.kc)
        self._coulomb = (s[0], s[1], s[2], s[:2], s[1:], k[1:], k[:2], ab, *ab, ft, *ft)

    def force(self):
        # as PairHertzMindlinLanes.force, en = (−1, 0): the names say what a buffer holds at that point
        b1, b4, b5, stick = self._b1, self._b4, self._b5, self._stick
        wx, wy, spin, ax, ay, a_spin = self._rows
        gap, rq, root, quarter, k_h, c_h = self._pairs
        fn, sigma, wct, fn_sigma, sigma_wct, kt_gt, mu_kt, ab, fcrit, spring, ft2, ft, damping = self._coulomb
        minus_half, radsum, gain, ones = self._constants
        delta = _subtract(radsum, gap, b1)
        self._lowest = lowest = _minimum(delta)
        apart = delta <= 0.0 if not lowest > 0.0 else None  # (or a NaN: see ended)
        _sqrt(delta, root)  # NaN out of contact: zeroed below
        _sqrt(root, quarter)
        lever = _multiply(delta, minus_half, b4)
        _add(lever, radsum, lever)  # r = R − δ/2, to the contact point
        _multiply(delta, root, fn)  # eqs 13, 14, times h·Δt/m*: v_n = −w_x
        _multiply(fn, k_h, fn)
        vn = _multiply(wx, quarter, b5)
        _multiply(vn, c_h, vn)
        _add(fn, vn, fn)
        _multiply(rq, self.ktg, kt_gt)  # k_t ∝ √δ, γ_t ∝ δ^{1/4}, times h·Δt/m* and h/m*
        _multiply(lever, spin, wct)
        _add(wct, wy, wct)  # −w_c·t = w_y + r·ω_a (w·t = −w_y)
        _add(sigma, wct, sigma)  # σ = −s_t ← σ − (w_c·t)·Δt (t does not turn)
        _abs(fn_sigma, ab)
        _multiply(ab, mu_kt, ab)  # μ|Fⁿ|, k_t|s_t|
        _less_equal(spring, fcrit, stick)  # Coulomb: the spring force alone against μ|Fⁿ|
        sliding = _slide(stick, fcrit, spring, sigma, ones)
        _multiply(kt_gt, sigma_wct, ft2)  # k_t·σ, −γ_t·w_c·t
        if sliding:
            _multiply(damping, stick, damping)  # no damping while sliding
        _add(ft, damping, ft)  # F_t = −k_t·s_t − γ_t·w_c·t
        self._out_of_contact(apart, fn, ft, sigma)
        _negative(fn, ax)  # Fⁿ·en + F_t·t on body a, en = −x̂, t = −ŷ
        _negative(ft, ay)
        _multiply(lever, ft, lever)  # T = −r·F_t
        _multiply(lever, gain, a_spin)

    def _gap(self):
        return self.radsum - self.d[0]


__all__ = ["ObliqueCollisions", "ObliqueLanes", "PairHertzMindlinLanes", "WallHertzMindlinLanes", "collide_oblique"]
