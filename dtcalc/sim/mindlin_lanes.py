"""The in-place lanes of the default law (the paper's Hertz–Mindlin under LIGGGHTS' rule, what every oblique
study runs): :class:`PairHertzMindlinLanes` between two bodies, :class:`WallHertzMindlinLanes` against a
wall (the normal fixed). The same formulas as :class:`~dtcalc.sim.oblique_lanes.ObliqueLanes`, at about 60 %
of its cost between two bodies and less than half against a wall; they drop their ended lanes only once
they are an eighth of those held (:data:`~dtcalc.sim.oblique_lanes.COMPACT_FROM`), keeping them frozen until
then, which changes no digit.
"""

from __future__ import annotations

import numpy as np

from ..errors import NonFiniteState
from .integrators import KICK_FRACTION
from .oblique_lanes import (
    _SEPARATION,
    COMPACT_FROM,
    _abs,
    _add,
    _any,
    _concatenated,
    _divide,
    _fmax,
    _inertias,
    _lane_constants,
    _less_equal,
    _minimum,
    _multiply,
    _negative,
    _per_lane,
    _result_rows,
    _set_coefficient,
    _slide,
    _sqrt,
    _subtract,
    _the_default_law,
)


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
        self._newtons = 1.0 / (kick_over_mass * self.dt)  # N per unit of a kept force F·h·Δt/m*, by row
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
        self._peak, self._peak_fn = np.zeros(n), np.zeros(n)  # the running largest δ and F·h·Δt/m* of each lane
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

    PER_LANE = ("lanes", "dt", "phase", "_peak", "_peak_fn")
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
        _fmax(self._peak, delta, self._peak)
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
        _fmax(self._peak_fn, fn, self._peak_fn)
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
        self._ends.append((self._index[ended], taken, step, self._peak[ended], self._peak_fn[ended]))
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
        res["peak_overlap"][rows] = np.concatenate([end[3] for end in self._ends])
        res["peak_normal_force"][rows] = np.concatenate([end[4] for end in self._ends]) * self._newtons[rows]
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

    PER_LANE = ("lanes", "dt", "phase", "_peak", "_peak_fn")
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
        _fmax(self._peak, delta, self._peak)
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
        _fmax(self._peak_fn, fn, self._peak_fn)
        _negative(fn, ax)  # Fⁿ·en + F_t·t on body a, en = −x̂, t = −ŷ
        _negative(ft, ay)
        _multiply(lever, ft, lever)  # T = −r·F_t
        _multiply(lever, gain, a_spin)

    def _gap(self):
        return self.radsum - self.d[0]
