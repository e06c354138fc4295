"""The general oblique lanes, :class:`ObliqueLanes` (every normal law and tangential rule, the normal free
to turn), and what every kind of oblique lanes shares: the bodies' inertias, a per-lane value's
concatenation over a call's members, a coefficient kept a float where every lane has the same.

The formulas, frames and signs are those of :mod:`dtcalc.sim.oblique`, which runs these lanes.
"""

from __future__ import annotations

import numpy as np

from ..bodies import Pair
from ..errors import NonFiniteState
from .integrators import KICK_FRACTION

LAMMPS_EPSILON = 1e-10  # pair_granular.cpp: the threshold of its frame update
COMPACT_FROM = 8  # the in-place lanes drop their ended lanes once they are 1/8 of those they hold
MAX_LANES = 1 << 14  # lanes of one engine call of collide_oblique_many (more run slower a lane: out of the caches)


def _inertias(pair: Pair):
    """1/I of each body, I = (2/5)·m·R² (0 for a wall or a fixed body)."""
    inv_a = 1.0 / (0.4 * pair.a.mass * pair.a.radius**2)
    if pair.b_is_fixed:
        return inv_a, 0.0
    return inv_a, 1.0 / (0.4 * pair.b.mass * pair.b.radius**2)


# the results a call of lanes gives, as the rows of one array
RESULT_ROWS = ("normal_after", "tangential_after", "spin_a", "spin_b", "contact_duration", "separation_x",
               "separation_y", "stuck", "peak_overlap", "peak_normal_force")  # fmt: skip
_SEPARATION = slice(RESULT_ROWS.index("separation_x"), RESULT_ROWS.index("separation_y") + 1)


def _result_rows(n):
    """The results of ``n`` lanes to fill: the rows of :data:`RESULT_ROWS` as one array (a call's results are
    sent back and scattered into its jobs' as one block), and all of them by name, those rows as views."""
    block = np.empty((len(RESULT_ROWS), n))
    results = dict(zip(RESULT_ROWS, block, strict=True))
    results["stuck"][:] = 0.0  # (1 where a cohesive lane stuck: only ObliqueLanes.finish writes it)
    results["steps_in_contact"] = np.zeros(n, dtype=np.int64)
    return block, results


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
              "phase", "mu", "kt0", "ct0", "ax", "ay", "aa", "ab", "peak_delta", "peak_fn")  # fmt: skip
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
            first.law,
            first.tangential,
            first.pair,
            first.integrator,
            first.contact_end,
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
        self.peak_delta, self.peak_fn = np.zeros(n), np.zeros(n)  # the running largest δ and Fⁿ (m, N)
        self.touched = False
        self.separated = None  # ~touching at the last force, while the positions have not moved since
        self.attractive = None
        self.block, self.results = _result_rows(n)
        self._index = np.arange(n)  # each running lane's row in the results
        self._stuck = None  # the running lanes that stuck (lanes.drive's ``stick``), until finish records them
        # a cohesive law: a lane whose bodies moved apart and turn back together while still in contact has stuck,
        # as the head-on engine's (HeadOnLanes); what is left of the lanes stuck, the driver's patience finds
        self.receded = np.zeros(n, dtype=bool) if law.cohesive else None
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
        self._peaks(delta, fn)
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

    def _peaks(self, delta, fn):
        """The running largest overlap δ and normal force Fⁿ (after the end of contact has zeroed it)."""
        np.maximum(self.peak_delta, delta, out=self.peak_delta)
        np.maximum(self.peak_fn, fn, out=self.peak_fn)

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
        self._peaks(delta, fn)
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
        if self.receded is not None:
            ended = ended | self._turned_back(ended)
        return ended if ended.any() else None

    def _turned_back(self, ended):
        """The cohesive lanes still in contact whose bodies moved apart and now close again: stuck (they are
        marked so for :meth:`finish`)."""
        rate = self.dx * self.wx if self.wall else self.dx * self.wx + self.dy * self.wy  # ∝ dδ/dt
        np.logical_or(self.receded, rate < 0.0, out=self.receded)
        turned = self.receded & (rate > 0.0) & ~ended
        if turned.any():
            self.stick(turned)
        return turned

    def stick(self, mask):
        """The lanes of ``mask`` have stuck (a cohesive contact on long after its estimate): the next
        :meth:`finish` records them so, with the relative velocity of bodies that move together, 0."""
        self._stuck = mask if self._stuck is None else self._stuck | mask

    def finish(self, done, step):
        rows = self._index[done]
        res = self.results
        res["normal_after"][rows] = self.wx[done]
        res["tangential_after"][rows] = self.wy[done]
        if self._stuck is not None:
            stuck = self._stuck[done]
            res["stuck"][rows] = stuck
            res["normal_after"][rows[stuck]] = 0.0
            res["tangential_after"][rows[stuck]] = 0.0
            self._stuck = None
        res["spin_a"][rows] = self.oa[done]
        res["spin_b"][rows] = self.ob[done]
        # the steps whose end state was in contact (a force end may stop a lane with δ > 0)
        still_overlapping = ~self._apart()[done] if self.force_end else False
        res["steps_in_contact"][rows] = step - 1 + still_overlapping
        res["contact_duration"][rows] = (step - self.phase[done]) * self.dt[done]
        res["separation_x"][rows] = self.dx[done]
        res["separation_y"][rows] = self.dy[done]
        res["peak_overlap"][rows] = self.peak_delta[done]
        res["peak_normal_force"][rows] = self.peak_fn[done]
        keep = ~done
        self._index = self._index[keep]
        for name in (*self.FIELDS, *self.per_lane):
            setattr(self, name, getattr(self, name)[keep])
        if self.separated is not None:
            self.separated = self.separated[keep]
        if self.attractive is not None:
            self.attractive = self.attractive[keep]
        if self.receded is not None:
            self.receded = self.receded[keep]

    def check_finite(self, step):
        bad = ~(np.isfinite(self.wx) & np.isfinite(self.dx))
        if bad.any():
            raise NonFiniteState(float(self.dt[bad][0]), step)


# The in-place lanes' ufuncs, bound once and given their output by position: a step makes some fifty calls,
# and the lookup of ``np.name`` and the keyword ``out=`` cost as much as a small operation's work.
_add, _subtract, _multiply, _divide, _sqrt, _abs = np.add, np.subtract, np.multiply, np.divide, np.sqrt, np.abs
_less_equal, _negative, _fmin = np.less_equal, np.negative, np.fmin
_minimum, _any, _fmax = np.minimum.reduce, np.logical_or.reduce, np.fmax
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
