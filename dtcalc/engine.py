"""The head-on two-body collision the paper's formulas were fitted to.

The relative coordinate is integrated: δ is the overlap (m, positive in
contact), u = δ̇ (m/s), and m*·δ̈ = −Fⁿ(δ, u) with

- linear:        Fⁿ = k·δ + c·u            (eqs 6, 8, 9)
- Hertz–Mindlin: Fⁿ = k·δ^{3/2} + c·δ^{1/4}·u   (eqs 6, 13, 14)

while δ > 0, and no force otherwise. Many collisions ("lanes") run at once as
numpy arrays: each lane may have its own step, onset phase, impact velocity and
contact law; lanes that have ended are dropped as they end.

Integrators (a(δ, u) = −Fⁿ/m*):

- ``euler``: δ ← δ + u·Δt, u ← u + a(δ_old, u_old)·Δt (the paper's eqs 1–4);
- ``symplectic-euler``: u ← u + a(δ, u)·Δt, then δ ← δ + u·Δt;
- ``verlet``: velocity Verlet as LAMMPS/LIGGGHTS ``fix nve/sphere``: u ← u + a·Δt/2,
  δ ← δ + u·Δt, a ← a(δ, u) with the half-step u, u ← u + a·Δt/2.

Start: δ = −φ·v·Δt, u = v (φ = 0: surfaces touching). End (``overlap``): the
first step after which δ ≤ 0; (``force``): as soon as the total force would be
attractive the contact ends and no force acts any more.
"""

from __future__ import annotations

import numpy as np

from ._record import Record
from .bodies import Pair
from .errors import InvalidInput, NonFiniteState, OutOfNumericRange, StepBudgetExceeded
from .limits import check, check_count
from .models import MODELS, Law, check_force_end, power_law

INTEGRATORS = ("euler", "symplectic-euler", "verlet")
CONTACT_ENDS = ("overlap", "force")
DEFAULT_MAX_STEPS = 1_000_000
LANE_STEPS_PER_SECOND = 5e7  # a rough rate of the engine on one core, for work estimates


def check_integrator(integrator: str) -> str:
    if integrator not in INTEGRATORS:
        raise InvalidInput("integrator", integrator, f"it must be one of {', '.join(INTEGRATORS)}")
    return integrator


def check_contact_end(contact_end: str) -> str:
    if contact_end not in CONTACT_ENDS:
        raise InvalidInput("contact_end", contact_end, "it must be 'overlap' or 'force'")
    return contact_end


def ContactLaw(model: str, stiffness, damping, effective_mass, restitution) -> Law:
    """The paper's law from its coefficients: Fⁿ = stiffness·δ^p + damping·δ^q·u with p = 1, q = 0
    (linear) or p = 3/2, q = 1/4 (Hertz); fields may be per-lane arrays
    (:func:`dtcalc.models.power_law`)."""
    return power_law(model, stiffness, damping, effective_mass, restitution)


def contact_law(model: str, pair: Pair, restitution, *, stiffness=None) -> Law:
    """The paper's contact law of ``model`` for ``pair``; floats, or arrays (one value per lane) in the
    bodies, ``restitution`` and ``stiffness``.

    Linear: ``stiffness`` is the effective Kⁿ (N/m, eq 8) if given, else the Kⁿ whose
    damped contact lasts the eq 12 contact time (reading notes); damping eq 9.
    Hertz–Mindlin: eqs 13 and 14.
    """
    from .relations import paper_law

    return paper_law(model, pair, restitution, stiffness=stiffness)


def estimated_duration(law: Law, velocity):
    """An estimate (s) of the contact duration, for the step budget and progress."""
    return law.duration(velocity)


def stability_limit(law: Law, velocity):
    """The largest stable step (s) of the contact for velocity Verlet (and symplectic Euler).

    Δt_crit = (2/ω)(√(1 + ξ²) − ξ) with the stiffest the contact gets, the tangent stiffness at the
    peak overlap of an undamped impact at ``velocity``, and the damping ratio there: for the linear
    model ω₀ = √(Kⁿ/m*) and ξ; for Hertz–Mindlin (3/2)·k·√δ_max and ξ·√(5/6). Explicit Euler is less
    stable still: above this step no integrator gives a meaningful collision.
    """
    return law.stability_limit(velocity)


class Collisions(Record):
    """Results per lane (arrays).

    ``restitution_sim`` ζ_sim = −u_end/v (eq 19); ``alpha`` α = |ζ − ζ_sim|/ζ·100 (eq 20, %);
    ``steps_in_contact``: steps whose end state was in contact (δ > 0 and force not ended);
    ``contact_duration``: from the moment the surfaces meet (φ·Δt) to the end of the
    step at which contact ended, s; ``velocity_after``: u_end (m/s, negative = separating).
    """

    _fields = (
        "restitution_sim",
        "alpha",
        "steps_in_contact",
        "contact_duration",
        "velocity_after",
        "dt",
        "onset_phase",
    )
    __slots__ = _fields


def collide(
    law: ContactLaw,
    velocity,
    dt,
    *,
    integrator: str = "verlet",
    onset_phase=0.0,
    contact_end: str = "overlap",
    max_steps: int = DEFAULT_MAX_STEPS,
    progress=None,
    target_restitution=None,
) -> Collisions:
    """Run one collision per lane.

    Parameters
    ----------
    law : ContactLaw
        The normal force law (:func:`contact_law`); its fields may be per-lane arrays.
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
    check_integrator(integrator)
    check_contact_end(contact_end)
    check_force_end(law, contact_end)
    check_count("max_steps", max_steps)

    power = law.power_form
    k, p, c, q = power if power is not None else (0.0, None, 0.0, None)
    zeta = law.restitution if target_restitution is None else target_restitution
    zeta = np.nan if zeta is None else zeta
    arrays = np.broadcast_arrays(
        np.asarray(velocity, dtype=float),
        np.asarray(dt, dtype=float),
        np.asarray(onset_phase, dtype=float),
        np.asarray(k, dtype=float),
        np.asarray(c, dtype=float),
        np.asarray(law.effective_mass, dtype=float),
        np.asarray(zeta, dtype=float),
    )
    v, dt, phase, k, c, m, zeta = (np.array(a, dtype=float).reshape(-1) for a in arrays)
    check("velocity", v)
    check("dt", dt)
    check("onset_phase", phase)

    with np.errstate(all="ignore"):
        duration = estimated_duration(law, v) * np.ones_like(dt)
        steps_needed = duration / dt + 2
    if not np.all(np.isfinite(duration) & (duration > 0)):
        raise OutOfNumericRange("the estimated contact duration")
    worst = float(np.max(steps_needed))
    if worst > max_steps:
        raise StepBudgetExceeded(worst, max_steps)

    with np.errstate(all="ignore"):
        n = v.size
        delta = -phase * v * dt  # the gap φ·v·Δt before the surfaces meet
        u = v.copy()
        end_step = np.zeros(n, dtype=np.int64)
        u_end = np.zeros(n)
        ended_in_contact = np.zeros(n, dtype=np.int64)  # 1 where the force end stopped a lane with δ > 0

        # Per-lane coefficients of the acceleration a = -(k·δ^p + c·δ^q·u)/m.
        k_over_m = k / m
        c_over_m = c / m
        force_end = contact_end == "force"
        lanes = np.arange(n)
        total_work = float(np.sum(steps_needed))
        last_report = 0.0
        if progress is not None:
            progress(0.0, total_work)

        kernel = _PowerKernel(p, q, k_over_m, c_over_m) if power is not None else _LawKernel(law, m)
        state = _Integrator(integrator, kernel, force_end, law.end_overlap, delta, u, dt)
        step = 0
        while lanes.size:
            step += 1
            if step > max_steps:
                raise StepBudgetExceeded(step, max_steps, during_run=True)
            ended = state.advance()
            if step == 1:
                continue  # every lane is in contact after the first step (δ = (1 − φ)·v·Δt > 0)
            if ended is not None:
                idx = lanes[ended]
                end_step[idx] = step
                u_end[idx] = state.u[ended]
                if force_end:
                    ended_in_contact[idx] = state.delta[ended] > 0
                keep = ~ended
                lanes = lanes[keep]
                state.keep(keep)
            if state.non_finite:
                bad = lanes[~(np.isfinite(state.u) & np.isfinite(state.delta))][0]
                raise NonFiniteState(float(dt[bad]), step)
            if step % 256 == 0:
                if not np.all(np.isfinite(state.u)):
                    bad = lanes[~np.isfinite(state.u)][0]
                    raise NonFiniteState(float(dt[bad]), step)
                if progress is not None:
                    done_work = total_work - float(np.sum(np.maximum(steps_needed[lanes] - step, 0)))
                    if done_work - last_report > 0.01 * total_work:
                        progress(done_work / total_work, total_work)
                        last_report = done_work
        if progress is not None:
            progress(1.0, total_work)

    if not np.all(np.isfinite(u_end)):
        bad = int(np.flatnonzero(~np.isfinite(u_end))[0])
        raise NonFiniteState(float(dt[bad]), int(end_step[bad]))
    restitution_sim = -u_end / v
    alpha = np.abs(zeta - restitution_sim) / zeta * 100.0  # eq 20 (NaN where the law sets no ζ)
    # Steps whose end state was in contact: 1 … end_step−1, plus the last if the force end
    # stopped it with δ > 0.
    steps_in_contact = end_step - 1 + ended_in_contact
    contact_duration = (end_step - phase) * dt
    return Collisions(restitution_sim, alpha, steps_in_contact, contact_duration, u_end, dt, phase)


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
        np.maximum(delta, 0.0, out=t1)
        if p == 1.5 and q == 0.25:  # the paper's Hertz–Mindlin (eqs 13, 14)
            np.sqrt(t1, out=t1)  # δ^{1/2}
            np.sqrt(t1, out=t2)  # δ^{1/4}
            np.multiply(t1, delta, out=t1)  # δ^{3/2}
            np.multiply(t1, self._kk, out=t1)
            np.multiply(t2, u, out=t2)
            np.multiply(t2, self._ck, out=t2)
            np.add(t1, t2, out=out)
            return  # δ^{1/4} = 0 out of contact, so both terms vanish there
        if p == 1.0 and q == 0.0:  # the linear spring–dashpot (eqs 6, 8, 9)
            np.multiply(t1, self._kk, out=t2)
            np.multiply(u, self._ck, out=out)
            np.greater(delta, 0.0, out=self._mask)
            np.multiply(out, self._mask, out=out)  # the dashpot acts only in contact
            np.add(out, t2, out=out)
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

    def __init__(self, law, effective_mass):
        self.law = law
        self.inverse_mass = 1.0 / effective_mass

    def prepare(self, kick):
        self._scale = -self.inverse_mass * kick

    def keep(self, keep):
        self._scale = self._scale[keep]
        self.inverse_mass = self.inverse_mass[keep]

    def __call__(self, delta, u, out, touched):
        out[:] = self.law.force(delta, u, touched=touched) * self._scale


class _Integrator:
    """The lanes' state and one step of the chosen scheme, in place on numpy arrays."""

    def __init__(self, scheme, kernel, force_end, end_overlap, delta, u, dt):
        self.scheme = scheme
        self.kernel = kernel
        self.force_end = force_end
        self.end_overlap = end_overlap  # contact ends at δ ≤ this (0; JKR: the pull-off distance)
        self.delta = delta
        self.u = u
        self.dt = dt
        self._a = np.zeros(delta.size)  # last acceleration times the kick factor (verlet: Δt/2; others: Δt)
        kernel.prepare(0.5 * dt if scheme == "verlet" else dt)
        self._t1 = np.empty(delta.size)
        self.non_finite = False
        self.touched = scheme == "verlet"  # verlet's first force is after the first drift, in contact

    def keep(self, keep):
        for name in ("delta", "u", "dt", "_a"):
            setattr(self, name, getattr(self, name)[keep])
        self.kernel.keep(keep)
        self._t1 = np.empty(self.delta.size)

    def advance(self):
        """One step for every lane; returns the mask of lanes that ended, or None."""
        delta, u, dt, a = self.delta, self.u, self.dt, self._a
        if self.scheme == "verlet":
            np.add(u, a, out=u)  # half kick with the last acceleration
            np.multiply(u, dt, out=self._t1)
            np.add(delta, self._t1, out=delta)  # drift
            self.kernel(delta, u, a, self.touched)  # new force: new overlap, half-step velocity
            attractive = self._clamp_attractive(a)
            np.add(u, a, out=u)  # half kick
        elif self.scheme == "symplectic-euler":
            self.kernel(delta, u, a, self.touched)
            attractive = self._clamp_attractive(a)
            np.add(u, a, out=u)
            np.multiply(u, dt, out=self._t1)
            np.add(delta, self._t1, out=delta)
        else:  # explicit Euler: both updates from the old state
            self.kernel(delta, u, a, self.touched)
            attractive = self._clamp_attractive(a)
            np.multiply(u, dt, out=self._t1)
            np.add(delta, self._t1, out=delta)
            np.add(u, a, out=u)
        self.touched = True
        lowest = delta.min()
        if not lowest > self.end_overlap:
            if lowest != lowest:  # NaN: the state overflowed
                self.non_finite = True
                return None
            ended = delta <= self.end_overlap
            if attractive is not None:
                ended |= attractive
            return ended
        return attractive

    def _clamp_attractive(self, a):
        """With the force end: zero an attractive force and return where it was, else None."""
        if not self.force_end or a.max() <= 0.0:
            return None
        attractive = a > 0.0  # a > 0 pulls the bodies together: Fⁿ < 0
        a[attractive] = 0.0
        return attractive


def body_velocities_after(pair: Pair, velocity_a, velocity_b, collisions: Collisions):
    """The bodies' velocities (m/s, along the line from a to b) after the collision.

    a moves towards b at ``velocity_a``, b at ``velocity_b`` (v = velocity_a − velocity_b);
    the relative velocity changes from v to u_end, momentum is shared by the mass ratio.
    """
    m_a, m_b = pair.a.mass, pair.b.mass
    dv = collisions.velocity_after - (velocity_a - velocity_b)  # change of the approach velocity
    if pair.b_is_fixed:
        return velocity_a + dv, np.full_like(dv, velocity_b)
    return velocity_a + m_b / (m_a + m_b) * dv, velocity_b - m_a / (m_a + m_b) * dv


__all__ = [
    "CONTACT_ENDS",
    "DEFAULT_MAX_STEPS",
    "INTEGRATORS",
    "MODELS",
    "Collisions",
    "ContactLaw",
    "body_velocities_after",
    "collide",
    "contact_law",
    "estimated_duration",
    "stability_limit",
]
