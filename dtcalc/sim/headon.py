"""The head-on two-body collision the paper's formulas were fitted to.

The relative coordinate is integrated: δ is the overlap (m, positive in
contact), u = δ̇ (m/s), and m*·δ̈ = −Fⁿ(δ, u) with

Fⁿ of the :class:`~dtcalc.models.Law`: for the paper's two models

- linear:        Fⁿ = k·δ + c·u            (eqs 6, 8, 9)
- Hertz–Mindlin: Fⁿ = k·δ^{3/2} + c·δ^{1/4}·u   (eqs 6, 13, 14)

while δ > 0 (a JKR neck: down to its pull-off distance), and no force otherwise. Many collisions
("lanes") run at once as numpy arrays: each lane may have its own step, onset phase, impact velocity and
contact law; lanes that have ended are dropped as they end.

The integrators are :mod:`dtcalc.sim.integrators`' (a(δ, u) = −Fⁿ/m*; a kick is u ← u + a·h, a
drift δ ← δ + u·Δt), the driver :mod:`dtcalc.sim.lanes`'.

Start: δ = −φ·v·Δt, u = v (φ = 0: surfaces touching). End (``overlap``): the
first step after which δ ≤ 0; (``force``): as soon as the total force would be
attractive the contact ends and no force acts any more.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from .._record import Record
from ..errors import BodiesStick, InvalidInput, NonFiniteState, OutOfNumericRange, StepBudgetExceeded
from ..limits import check, check_count
from ..models import Law, check_force_end
from .integrators import KICK_FRACTION, check_integrator
from .lanes import drive

CONTACT_ENDS = ("overlap", "force")
DEFAULT_MAX_STEPS = 1_000_000


def check_contact_end(contact_end: str) -> str:
    if contact_end not in CONTACT_ENDS:
        raise InvalidInput("contact_end", contact_end, "it must be 'overlap' or 'force'")
    return contact_end


class Collisions(Record):
    """Results per lane (arrays).

    ``restitution_sim`` ζ_sim = −u_end/v (eq 19); ``alpha`` α = |ζ − ζ_sim|/ζ·100 (eq 20, %);
    ``steps_in_contact``: steps whose end state was in contact (δ > 0 and force not ended);
    ``contact_duration``: from the moment the surfaces meet (φ·Δt) to the end of the
    step at which contact ended, s; ``velocity_after``: u_end (m/s, negative = separating);
    ``peak_overlap``: the largest δ at the end of a step (m); ``peak_normal_force``: the largest normal
    force the engine applied, spring and dashpot (N; 0 if it only pulled).
    """

    _fields = (
        "restitution_sim",
        "alpha",
        "steps_in_contact",
        "contact_duration",
        "velocity_after",
        "dt",
        "onset_phase",
        "peak_overlap",
        "peak_normal_force",
    )
    __slots__ = _fields


def collide(
    law: Law,
    velocity,
    dt,
    *,
    integrator: str = "verlet",
    onset_phase=0.0,
    contact_end: str = "overlap",
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    target_restitution=None,
    peaks: bool = False,
) -> Collisions:
    """Run one collision per lane.

    Parameters
    ----------
    law : Law
        The normal force law (:mod:`dtcalc.models`); its fields may be per-lane arrays.
    velocity : float or array
        The relative impact velocity v, m/s.
    dt : float or array
        The time step Δt, s.
    integrator : {"euler", "symplectic-euler", "verlet"}
        ``verlet`` is velocity Verlet as LAMMPS/LIGGGHTS ``fix nve/sphere``.
    onset_phase : float or array
        φ in [0, 1): the bodies start φ·v·Δt apart, so contact begins between two steps.
    contact_end : {"overlap", "force"}
        End contact when the overlap returns to 0, or as soon as the force would attract.
    max_steps : int
        The budget of steps per collision.
    progress : callable, optional
        Called as ``progress(done_fraction, lane_steps)`` before the run and now and then
        during it; ``lane_steps`` is the estimated work of the whole run.
    target_restitution : float, optional
        The ζ that α is judged against (eq 20); default the law's own. A law whose restitution is an
        output of its coefficients is judged against its converged collision's.
    peaks : bool
        Keep each lane's peak overlap and peak normal force (two more operations a step: NaN without).

    ``velocity``, ``dt``, ``onset_phase`` and the law's fields broadcast to a common lane count.

    Returns
    -------
    Collisions
        Per-lane arrays: ζ_sim (eq 19), α (eq 20, %), steps in contact, contact duration (s).

    Raises
    ------
    StepBudgetExceeded
        Before simulating, when the estimated duration needs more than ``max_steps`` steps
        (or when a lane has not ended by then).
    NonFiniteState
        When the state overflows (a step far above the stability limit).

    References
    ----------
    Ghasemi, Mousavi and Banisi, eqs 1–4, 6, 8–10, 13, 14, 19, 20; velocity Verlet as in LAMMPS
    src/fix_nve_sphere.cpp.
    """
    job = HeadOnJob(law, velocity, dt, onset_phase, integrator, contact_end, max_steps, target_restitution,
                    peaks=peaks)  # fmt: skip
    return _run(job, _Lanes(job), progress)


class HeadOnJob(Record):
    """The arguments of one :func:`collide` call, for :func:`collide_many`."""

    _fields = ("law", "velocity", "dt", "onset_phase", "integrator", "contact_end", "max_steps",
               "target_restitution", "progress", "peaks")  # fmt: skip
    __slots__ = _fields
    _defaults: ClassVar[dict] = {
        "onset_phase": 0.0,
        "integrator": "verlet",
        "contact_end": "overlap",
        "max_steps": DEFAULT_MAX_STEPS,
        "target_restitution": None,
        "progress": None,  # (reported where the job runs alone)
        "peaks": False,
    }


def collide_many(jobs, meter=None) -> list[Collisions]:
    """:func:`collide` for each of ``jobs`` (:class:`HeadOnJob`), the same results to the last digit, at the
    cost of fewer engine calls: the jobs whose laws are power laws of the same exponents and no other part
    (the paper's two laws), under the same integrator, contact end and step budget, run as lanes of one
    call, each lane with its own coefficients; a :class:`~dtcalc.sim.steps.Meter` is told their work as it is done."""
    jobs = list(jobs)
    prepared = [_Lanes(job) for job in jobs]
    groups: dict[tuple, list[int]] = {}
    for k, job in enumerate(jobs):
        law = job.law
        pools = law.power_form is not None and law.cohesion is None and not law.cohesive
        key = (job.integrator, job.contact_end, job.max_steps, float(law.end_overlap), law.name, job.peaks,
               *(law.power_form[1::2] if pools else (id(job),)))  # fmt: skip
        groups.setdefault(key, []).append(k)
    results = [None] * len(jobs)
    for members in groups.values():
        first = jobs[members[0]]
        lanes = _Lanes.together([prepared[k] for k in members])
        alone = first.progress if len(members) == 1 else None
        together = _run(first, lanes, alone if alone is not None or meter is None else meter.part())
        start = 0
        for k in members:
            stop = start + prepared[k].v.size
            results[k] = Collisions(*(getattr(together, name)[start:stop] for name in Collisions._fields))
            start = stop
    return results


class _Lanes:
    """A job's lanes broadcast and checked: v, Δt, φ, the power law's k and c, m*, the ζ judged against and
    the estimated steps of each (several jobs' joined: :meth:`together`)."""

    FIELDS = ("v", "dt", "phase", "k", "c", "m", "zeta", "steps_needed")

    def __init__(self, job: HeadOnJob):
        law = job.law
        check_integrator(job.integrator)
        check_contact_end(job.contact_end)
        check_force_end(law, job.contact_end)
        check_count("max_steps", job.max_steps)
        power = law.power_form
        k, c = (power[0], power[2]) if power is not None else (0.0, 0.0)
        zeta = law.restitution if job.target_restitution is None else job.target_restitution
        zeta = np.nan if zeta is None else zeta
        arrays = np.broadcast_arrays(
            np.asarray(job.velocity, dtype=float),
            np.asarray(job.dt, dtype=float),
            np.asarray(job.onset_phase, dtype=float),
            np.asarray(k, dtype=float),
            np.asarray(c, dtype=float),
            np.asarray(law.effective_mass, dtype=float),
            np.asarray(zeta, dtype=float),
        )
        self.v, self.dt, self.phase, self.k, self.c, self.m, self.zeta = (
            np.array(a, dtype=float).reshape(-1) for a in arrays
        )
        check("velocity", self.v)
        check("dt", self.dt)
        check("onset_phase", self.phase)
        with np.errstate(all="ignore"):
            duration = law.duration(self.v) * np.ones_like(self.dt)
            self.steps_needed = duration / self.dt + 2
        if not np.all(np.isfinite(duration) & (duration > 0)):
            raise OutOfNumericRange("the estimated contact duration")
        worst = float(np.max(self.steps_needed))
        if worst > job.max_steps:
            raise StepBudgetExceeded(worst, job.max_steps)

    @classmethod
    def together(cls, parts):
        if len(parts) == 1:
            return parts[0]
        joined = cls.__new__(cls)
        for name in cls.FIELDS:
            setattr(joined, name, np.concatenate([getattr(part, name) for part in parts]))
        return joined


def _run(job: HeadOnJob, lanes: _Lanes, progress) -> Collisions:
    """The collisions of ``lanes`` under the form of ``job``'s law (its coefficients: the lanes') and its
    integrator, contact end and step budget."""
    law, integrator, contact_end, max_steps = job.law, job.integrator, job.contact_end, job.max_steps
    power = law.power_form
    p, q = (power[1], power[3]) if power is not None else (None, None)
    v, dt, phase, k, c, m, zeta = lanes.v, lanes.dt, lanes.phase, lanes.k, lanes.c, lanes.m, lanes.zeta
    steps_needed = lanes.steps_needed
    with np.errstate(all="ignore"):
        # Per-lane coefficients of the acceleration a = -(k·δ^p + c·δ^q·u)/m.
        clamp = contact_end == "force" and law.cohesion is not None  # LIGGGHTS' limitForce before cohesion
        kernel = _PowerKernel(p, q, k / m, c / m) if power is not None else _LawKernel(law, m, clamp)
        force_end = contact_end == "force" and not clamp
        stick = law.name if law.cohesive else None
        lanes = HeadOnLanes(kernel, integrator, force_end, law.end_overlap, v, dt, phase, stick=stick, peaks=job.peaks)
        drive(lanes, integrator, max_steps=max_steps, steps_needed=steps_needed, progress=progress, stick=stick)

    u_end, end_step = lanes.u_end, lanes.end_step
    if not np.all(np.isfinite(u_end)):
        bad = int(np.flatnonzero(~np.isfinite(u_end))[0])
        raise NonFiniteState(float(dt[bad]), int(end_step[bad]))
    restitution_sim = -u_end / v
    alpha = np.abs(zeta - restitution_sim) / zeta * 100.0  # eq 20 (NaN where the law sets no ζ)
    # Steps whose end state was in contact: 1 … end_step−1, plus the last if the force end
    # stopped it with δ > 0.
    steps_in_contact = end_step - 1 + lanes.ended_in_contact
    contact_duration = (end_step - phase) * dt
    # the largest force: the lanes' most negative a·kick, a = −Fⁿ/m*, kick = the integrator's fraction of Δt
    peak_force = -lanes.peak_kick * m / (KICK_FRACTION[integrator] * dt)
    return Collisions(restitution_sim, alpha, steps_in_contact, contact_duration, u_end, dt, phase,
                      lanes.peak_overlap, peak_force)  # fmt: skip


# The hot loop's ufuncs, bound once and given their output by position (the lookup of ``np.name`` and the
# keyword ``out=`` cost as much as a small operation's work, at every step).
_add, _multiply, _sqrt, _greater = np.add, np.multiply, np.sqrt, np.greater
_fmax, _fmin = np.fmax, np.fmin
_minimum = np.minimum.reduce


class _PowerKernel:
    """a(δ, u)·kick of Fⁿ = k·δ^p + c·δ^q·u, written in place with a few numpy operations; the
    exponents of the paper's laws (1, 0) and (3/2, 1/4) and LAMMPS' (3/2, 1/2), (1, 1/2), (3/2, 0)
    each by square roots, any other by powers."""

    def __init__(self, p, q, k_over_m, c_over_m):
        self.p, self.q = p, q
        self.k_over_m, self.c_over_m = k_over_m, c_over_m

    def prepare(self, kick):
        # acceleration times the kick factor: a·kick = −(k/m·kick)·δ^p − (c/m·kick)·δ^q·u
        self._kk = -self.k_over_m * kick
        self._ck = -self.c_over_m * kick
        self._scratch(self._kk.size)

    def _scratch(self, n):
        self._t1 = np.empty(n)
        self._t2 = np.empty(n)
        self._mask = np.empty(n, dtype=bool)

    def keep(self, keep):
        self._kk, self._ck = self._kk[keep], self._ck[keep]
        self._scratch(self._kk.size)

    def __call__(self, delta, u, out, touched):
        """out ← a(δ, u)·kick, zero where δ ≤ 0."""
        t1, t2 = self._t1, self._t2
        p, q = self.p, self.q
        np.maximum(delta, 0.0, out=t1)  # (np.maximum takes its output by keyword only)
        if p == 1.5 and q == 0.25:  # the paper's Hertz–Mindlin (eqs 13, 14)
            _sqrt(t1, t1)  # δ^{1/2}
            _sqrt(t1, t2)  # δ^{1/4}
            _multiply(t1, delta, t1)  # δ^{3/2}
            _multiply(t1, self._kk, t1)
            _multiply(t2, u, t2)
            _multiply(t2, self._ck, t2)
            _add(t1, t2, out)
            return  # δ^{1/4} = 0 out of contact, so both terms vanish there
        if p == 1.0 and q == 0.0:  # the linear spring–dashpot (eqs 6, 8, 9)
            _multiply(t1, self._kk, t2)
            _multiply(u, self._ck, out)
            _greater(delta, 0.0, self._mask)
            _multiply(out, self._mask, out)  # the dashpot acts only in contact
            _add(out, t2, out)
            return
        # δ^q·u into t2, then δ^p·(k/m·kick) into t1
        if q == 0.0:
            np.greater(delta, 0.0, out=self._mask)
            np.multiply(u, self._mask, out=t2)
        else:
            np.power(t1, q, out=t2) if q not in (0.5, 0.25) else np.sqrt(t1, out=t2)
            if q == 0.25:
                np.sqrt(t2, out=t2)
            np.multiply(t2, u, out=t2)
        np.multiply(t2, self._ck, out=t2)
        if p == 1.5:
            np.sqrt(t1, out=out)
            np.multiply(out, t1, out=t1)
        elif p != 1.0:
            np.power(t1, p, out=t1)
        np.multiply(t1, self._kk, out=t1)
        np.add(t1, t2, out=out)


class _LawKernel:
    """a(δ, u)·kick of a law that is no sum of powers (cohesion, JKR): its own force."""

    def __init__(self, law, effective_mass, clamp=False):
        self.law = law
        self.clamp = clamp
        self.inverse_mass = 1.0 / effective_mass

    def prepare(self, kick):
        self._scale = -self.inverse_mass * kick

    def keep(self, keep):
        self._scale = self._scale[keep]
        self.inverse_mass = self.inverse_mass[keep]

    def __call__(self, delta, u, out, touched):
        out[:] = self.law.force(delta, u, touched=touched, clamp=self.clamp) * self._scale


class HeadOnLanes:
    """The lanes' overlap δ and its rate u, advanced in place on numpy arrays, and their results."""

    def __init__(self, kernel, integrator, force_end, end_overlap, velocity, dt, phase, stick=None, peaks=False):
        n = velocity.size
        # a cohesive law (named by ``stick``): bodies that moved apart and turn back together while still in
        # contact have stuck. At the turn u = 0, so the force is the conservative one and attractive; the
        # energy only falls from there (damping), and the attraction rises outward up to the end of contact:
        # the bodies can never again reach it.
        self.stick = stick
        self.receded = np.zeros(n, dtype=bool) if stick is not None else None
        self.kernel = kernel
        self.force_end = force_end
        self.end_overlap = end_overlap  # contact ends at δ ≤ this (0; JKR: the pull-off distance)
        self.lanes = np.arange(n)
        self.delta = -phase * velocity * dt  # the gap φ·v·Δt before the surfaces meet
        self.u = velocity.copy()
        self.dt = dt
        self.all_dt = dt
        self._a = np.zeros(n)  # the last acceleration times the kick factor
        kernel.prepare(KICK_FRACTION[integrator] * dt)
        self._t1 = np.empty(n)
        self.attractive = None
        self.touched = False  # before the first force, the surfaces have not met (JKR's neck)
        self.end_step = np.zeros(n, dtype=np.int64)
        self.u_end = np.zeros(n)
        self.ended_in_contact = np.zeros(n, dtype=np.int64)  # 1 where the force end stopped a lane with δ > 0
        self._peak = self.delta.copy()  # the running largest δ and most negative a·kick of each lane running
        self._peak_kick = np.zeros(n)
        self.peak_overlap = np.full(n, np.nan)  # … of each lane, recorded as it ends (NaN: not kept)
        self.peak_kick = np.full(n, np.nan)
        self.keeps_peaks = peaks
        if peaks:  # (the operations that keep them, in the step only where asked for)
            self.drift, self.force = self._drift_and_peak, self._force_and_peak

    @property
    def count(self) -> int:
        return self.lanes.size

    def kick(self):
        _add(self.u, self._a, self.u)

    def drift(self):
        _multiply(self.u, self.dt, self._t1)
        _add(self.delta, self._t1, self.delta)

    def _drift_and_peak(self):
        HeadOnLanes.drift(self)
        _fmax(self._peak, self.delta, self._peak)

    def _force_and_peak(self):
        HeadOnLanes.force(self)
        _fmin(self._peak_kick, self._a, self._peak_kick)

    def force(self):
        a = self._a
        self.kernel(self.delta, self.u, a, self.touched or self.delta.min() > 0.0)
        self.touched = True
        self.attractive = None
        if self.force_end and a.max() > 0.0:  # a > 0 pulls the bodies together: Fⁿ < 0
            self.attractive = a > 0.0
            a[self.attractive] = 0.0

    def ended(self, step):
        if self.stick is not None:
            np.logical_or(self.receded, self.u < 0.0, out=self.receded)
            if np.any(self.receded & (self.u > 0.0)):
                raise BodiesStick(step, self.stick, turned_back=True)
        lowest = _minimum(self.delta)
        if lowest > self.end_overlap:
            return self.attractive
        if lowest != lowest:  # NaN: the state overflowed
            bad = self.lanes[~(np.isfinite(self.u) & np.isfinite(self.delta))][0]
            raise NonFiniteState(float(self.all_dt[bad]), step)
        ended = self.delta <= self.end_overlap
        if self.attractive is not None:
            ended |= self.attractive
        return ended

    def finish(self, ended, step):
        idx = self.lanes[ended]
        self.end_step[idx] = step
        self.u_end[idx] = self.u[ended]
        if self.keeps_peaks:
            self.peak_overlap[idx] = self._peak[ended]
            self.peak_kick[idx] = self._peak_kick[ended]
        if self.force_end:
            self.ended_in_contact[idx] = self.delta[ended] > 0
        keep = ~ended
        self.lanes = self.lanes[keep]
        kept = ("delta", "u", "dt", "_a", "_peak", "_peak_kick")
        for name in (*kept, *(("receded",) if self.stick is not None else ())):
            setattr(self, name, getattr(self, name)[keep])
        self.kernel.keep(keep)
        self._t1 = np.empty(self.delta.size)

    def check_finite(self, step):
        if not np.all(np.isfinite(self.u)):
            bad = self.lanes[~np.isfinite(self.u)][0]
            raise NonFiniteState(float(self.all_dt[bad]), step)


def body_velocities_after(pair, velocity_a, velocity_b, collisions: Collisions):
    """The bodies' velocities (m/s, along the line from a to b) after the collision.

    a moves towards b at ``velocity_a``, b at ``velocity_b`` (v = velocity_a − velocity_b);
    the relative velocity changes from v to u_end, momentum is shared by the mass ratio.
    """
    m_a, m_b = pair.a.mass, pair.b.mass
    dv = collisions.velocity_after - (velocity_a - velocity_b)  # change of the approach velocity
    if pair.b_is_fixed:
        return velocity_a + dv, np.full_like(dv, velocity_b)
    return velocity_a + m_b / (m_a + m_b) * dv, velocity_b - m_a / (m_a + m_b) * dv


__all__ = ["CONTACT_ENDS", "DEFAULT_MAX_STEPS", "Collisions", "HeadOnLanes", "body_velocities_after", "collide"]
