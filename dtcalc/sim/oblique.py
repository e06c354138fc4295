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
and at its cost.
"""

from __future__ import annotations

import numpy as np

from .._record import Record
from ..bodies import Pair
from ..errors import NonFiniteState, StepBudgetExceeded
from ..limits import check, check_count
from ..models import Law, check_force_end
from ..models.tangential import TangentialLaw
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
    check_integrator(integrator)
    check_contact_end(contact_end)
    check_count("max_steps", max_steps)
    v, theta, dt, phase, mu, wa0, wb0 = (
        np.array(x, dtype=float).reshape(-1)
        for x in np.broadcast_arrays(
            np.asarray(velocity, dtype=float),
            np.asarray(angle, dtype=float),
            np.asarray(dt, dtype=float),
            np.asarray(onset_phase, dtype=float),
            np.asarray(tangential.friction, dtype=float),
            np.asarray(spin_a, dtype=float),
            np.asarray(spin_b, dtype=float),
        )
    )
    check("velocity", v)
    check("dt", dt)
    check("onset_phase", phase)
    check("angle", theta)
    check("friction", mu)
    check("spin_a", wa0, "spin")
    check("spin_b", wb0, "spin")
    n = v.size
    rad = np.radians(theta)
    vn0, vt0 = v * np.cos(rad), v * np.sin(rad)
    if pair.b_is_fixed:
        wb0 = np.zeros(n)
    out = {name: np.empty(n) for name in ObliqueCollisions._fields}
    out["steps_in_contact"] = np.zeros(n, dtype=np.int64)

    head_on = (mu == 0.0) | ((theta == 0.0) & (wa0 == 0.0) & (wb0 == 0.0))
    lanes = np.flatnonzero(head_on)
    if lanes.size:  # no tangential force: the head-on engine, to the last digit
        result = collide(
            law,
            vn0[lanes],
            dt[lanes],
            integrator=integrator,
            onset_phase=phase[lanes],
            contact_end=contact_end,
            max_steps=max_steps,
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
    lanes = np.flatnonzero(~head_on)
    if lanes.size:
        _oblique(
            law, tangential, pair, lanes, vn0, vt0, dt, phase, mu, wa0, wb0, integrator, contact_end, max_steps, out,
            progress,
        )  # fmt: skip
    return ObliqueCollisions(**out)


def _oblique(
    law, tangential, pair, lanes, vn0, vt0, dt, phase, mu, wa0, wb0, integrator, contact_end, max_steps, out, progress
):  # fmt: skip
    """The lanes with a tangential force, integrated in the plane (see the module's notes)."""
    check_force_end(law, contact_end)
    with np.errstate(all="ignore"):
        steps_needed = law.duration(vn0[lanes]) / dt[lanes] + 2
    worst = float(np.max(steps_needed))
    if worst > max_steps:
        raise StepBudgetExceeded(worst, max_steps)
    with np.errstate(all="ignore"):
        state = ObliqueLanes(law, tangential, pair, integrator, contact_end, lanes, vn0, vt0, dt, phase, mu, wa0, wb0)
        drive(state, integrator, max_steps=max_steps, steps_needed=steps_needed, progress=progress,
              stick=law.name if law.cohesive else None)
    for name in ("normal_after", "tangential_after", "spin_a", "spin_b", "steps_in_contact", "contact_duration",
                 "separation_x", "separation_y"):  # fmt: skip
        out[name][lanes] = state.results[name]
    zeta = np.asarray(np.nan if law.restitution is None else law.restitution, dtype=float)
    rest = -out["normal_after"][lanes] / vn0[lanes]
    out["restitution_sim"][lanes] = rest
    out["alpha"][lanes] = np.abs(zeta - rest) / zeta * 100.0  # eq 20
    out["tangential_impulse"][lanes] = float(law.effective_mass) * (out["tangential_after"][lanes] - vt0[lanes])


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
    RESULTS = ("normal_after", "tangential_after", "spin_a", "spin_b", "contact_duration", "separation_x",
               "separation_y")  # fmt: skip

    def __init__(self, law, tangential, pair, integrator, contact_end, lanes, vn0, vt0, dt, phase, mu, wa0, wb0):
        self.law = law
        self.power = law.power_form
        if self.power is not None:
            self.k, self.p, self.c, self.q = (float(x) for x in self.power)
        self.pt, self.qt = float(tangential.stiffness_exponent), float(tangential.damping_exponent)
        self.end = law.end_overlap
        self.coulomb_offset = law.coulomb_offset
        self.wall = pair.is_wall
        self.ra, self.rb = pair.a.radius, (0.0 if self.wall else pair.b.radius)
        self.radsum = self.ra + self.rb
        self.m = float(law.effective_mass)
        self.inv_ia, self.inv_ib = _inertias(pair)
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
        n = lanes.size
        self.lanes = lanes
        self.dt = dt[lanes].copy()
        self.h = self.dt * KICK_FRACTION[integrator]
        self.phase = phase[lanes].copy()
        self.dx = self.radsum + phase[lanes] * vn0[lanes] * self.dt  # the gap φ·v_n·Δt before first touch
        self.dy = np.zeros(n)
        self.wx = vn0[lanes].copy()
        self.wy = vt0[lanes].copy()
        self.oa = wa0[lanes].copy()
        self.ob = wb0[lanes].copy()
        self.sx = np.zeros(n)
        self.sy = np.zeros(n)
        self.st = np.zeros(n)  # the LIGGGHTS spring along the tangent t = ẑ × en (it lies in the plane)
        self.enx_last = np.full(n, -1.0)  # the normal of the last force (from b to a; at first touch −x)
        self.eny_last = np.zeros(n)
        self.mu = mu[lanes].copy()
        self.kt0 = np.array(np.broadcast_to(np.asarray(tangential.stiffness, dtype=float), vn0.shape)[lanes])
        self.ct0 = np.array(np.broadcast_to(np.asarray(tangential.damping, dtype=float), vn0.shape)[lanes])
        self.ax, self.ay, self.aa, self.ab = (np.zeros(n) for _ in range(4))
        self.touched = False
        self.separated = None  # ~touching at the last force, while the positions have not moved since
        self.attractive = None
        self.results = {name: np.empty(n) for name in self.RESULTS}
        self.results["steps_in_contact"] = np.zeros(n, dtype=np.int64)
        self._index = np.arange(n)  # each running lane's row in the results
        if not self.lammps:
            self.force = self._force_in_the_plane
        self.scaled = (  # the default law of the paper's Hertz–Mindlin on a pair: in place, accelerations times h
            not self.lammps and not self.wall and self.power is not None and (self.p, self.q) == (1.5, 0.25)
            and (self.pt, self.qt) == (0.5, 0.25) and self.coulomb_offset is None and self.cohesion is None
            and not self.force_end and not self.clamp
        )  # fmt: skip
        if self.scaled:
            self.hm = self.h / self.m  # the kick factor over the mass, and over each inertia (with T's sign)
            self.ha = -self.inv_ia * self.h
            self.hb = -self.inv_ib * self.h * np.ones(n)
            self.FIELDS = (*self.FIELDS, "hm", "ha", "hb")
            self._buffers(n)
            self.force = self._force_hertz_in_place
            self.kick = self._kick_scaled

    @property
    def count(self) -> int:
        return self.lanes.size

    def _buffers(self, n):
        self._buf = {name: np.empty(n) for name in ("r", "t", "u", "inv", "enx", "eny", "vn", "wt", "turn", "delta",
                                                     "pos", "root", "quarter", "fn", "kt", "gt", "fcrit", "cra",
                                                     "crb", "wct", "spring", "ft")}  # fmt: skip
        self._buf["slide"] = np.empty(n, dtype=bool)
        self._buf["apart"] = np.zeros(n, dtype=bool)

    def _kick_scaled(self):
        """The velocities and spins kicked by accelerations that :meth:`_force_hertz_in_place` has
        already multiplied by the kick factor h."""
        np.add(self.wx, self.ax, out=self.wx)
        np.add(self.wy, self.ay, out=self.wy)
        np.add(self.oa, self.aa, out=self.oa)
        np.add(self.ob, self.ab, out=self.ob)

    def _force_hertz_in_place(self):
        """:meth:`_force_in_the_plane` for the paper's Hertz–Mindlin on a pair (eqs 13, 14; LIGGGHTS'
        history with k_t ∝ √δ, γ_t ∝ δ^{1/4}), in place on the lanes' buffers: the same operations,
        the accelerations left multiplied by h (h/m*, −h/I) for the kick."""
        b = self._buf
        t, u = b["t"], b["u"]
        dx, dy, wx, wy = self.dx, self.dy, self.wx, self.wy
        r = b["r"]
        np.multiply(dx, dx, out=r)
        np.multiply(dy, dy, out=t)
        np.add(r, t, out=r)
        np.sqrt(r, out=r)
        inverse = b["inv"]
        np.divide(-1.0, r, out=inverse)
        enx, eny = b["enx"], b["eny"]
        np.multiply(dx, inverse, out=enx)  # from b to a
        np.multiply(dy, inverse, out=eny)
        vn = b["vn"]
        np.multiply(wx, enx, out=vn)
        np.multiply(wy, eny, out=t)
        np.add(vn, t, out=vn)
        wt = b["wt"]  # w·t, t = (−en_y, en_x)
        np.multiply(wy, enx, out=wt)
        np.multiply(wx, eny, out=t)
        np.subtract(wt, t, out=wt)
        turn = b["turn"]  # t_old·t = en_old·en
        np.multiply(enx, self.enx_last, out=turn)
        np.multiply(eny, self.eny_last, out=t)
        np.add(turn, t, out=turn)
        b["enx"], b["eny"], self.enx_last, self.eny_last = self.enx_last, self.eny_last, enx, eny
        delta, pos, root, quarter = b["delta"], b["pos"], b["root"], b["quarter"]
        np.subtract(self.radsum, r, out=delta)
        np.maximum(delta, 0.0, out=pos)
        np.sqrt(pos, out=root)
        np.sqrt(root, out=quarter)
        fn = b["fn"]  # k·δ^{3/2} + c·δ^{1/4}·δ̇, δ̇ = −vn
        np.multiply(pos, root, out=fn)
        np.multiply(fn, self.k, out=fn)
        np.multiply(quarter, vn, out=t)
        np.multiply(t, self.c, out=t)
        np.subtract(fn, t, out=fn)
        kt, gt, fcrit = b["kt"], b["gt"], b["fcrit"]
        np.multiply(self.kt0, root, out=kt)
        np.multiply(self.ct0, quarter, out=gt)
        np.abs(fn, out=fcrit)
        np.multiply(fcrit, self.mu, out=fcrit)
        cra, crb, wct = b["cra"], b["crb"], b["wct"]
        np.multiply(delta, 0.5, out=t)
        np.subtract(self.ra, t, out=cra)
        np.subtract(self.rb, t, out=crb)
        np.multiply(cra, self.oa, out=wct)  # w_c·t = w·t − (r_a·ω_a + r_b·ω_b)
        np.multiply(crb, self.ob, out=t)
        np.add(wct, t, out=wct)
        np.subtract(wt, wct, out=wct)
        st = self.st  # s_t ← s_t·(t_old·t) + (w_c·t)·Δt
        np.multiply(st, turn, out=st)
        np.multiply(wct, self.dt, out=t)
        np.add(st, t, out=st)
        spring, slide, ft = b["spring"], b["slide"], b["ft"]
        np.abs(st, out=spring)
        np.multiply(spring, kt, out=spring)
        np.greater(spring, fcrit, out=slide)  # Coulomb: the spring force alone against μ|Fⁿ|
        np.multiply(gt, wct, out=t)
        if slide.any():
            ratio = np.where(slide, fcrit / np.where(slide, spring, 1.0), 1.0)
            np.multiply(st, ratio, out=st)  # cut back to μ|Fⁿ|/k_t while sliding
            t[slide] = 0.0  # no damping while sliding
        np.multiply(kt, st, out=ft)
        np.add(ft, t, out=ft)
        np.negative(ft, out=ft)  # F_t = −k_t·s_t − γ_t·w_c,t
        self._lowest = lowest = delta.min()
        if not lowest > 0.0:  # no force, and a fresh spring, out of contact (or a NaN: see ended)
            apart = delta <= 0.0
            fn[apart] = 0.0
            ft[apart] = 0.0
            st[apart] = 0.0
            self.separated = apart
        else:
            self.separated = b["apart"]
        np.multiply(fn, self.hm, out=fn)  # Fⁿ·h/m*
        np.multiply(ft, self.hm, out=u)  # F_t·h/m*
        np.multiply(fn, enx, out=self.ax)  # Fⁿ·en + F_t·t, on body a
        np.multiply(u, eny, out=t)
        np.subtract(self.ax, t, out=self.ax)
        np.multiply(fn, eny, out=self.ay)
        np.multiply(u, enx, out=t)
        np.add(self.ay, t, out=self.ay)
        np.multiply(cra, ft, out=self.aa)  # T = −r·F_t
        np.multiply(self.aa, self.ha, out=self.aa)
        np.multiply(crb, ft, out=self.ab)
        np.multiply(self.ab, self.hb, out=self.ab)
        self.attractive = None

    def kick(self):
        h = self.h
        self.wx += self.ax * h
        self.wy += self.ay * h
        self.oa += self.aa * h
        self.ob += self.ab * h

    def drift(self):
        if self.scaled:
            t = self._buf["t"]
            np.multiply(self.wx, self.dt, out=t)
            np.subtract(self.dx, t, out=self.dx)
            np.multiply(self.wy, self.dt, out=t)
            np.subtract(self.dy, t, out=self.dy)
        else:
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
        if self.scaled:  # its force saw every overlap: a NaN one is a state that overflowed
            lowest = self._lowest
            if lowest != lowest:
                self.check_finite(step)
        elif not np.all(np.isfinite(self.wx)):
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
        for name in self.FIELDS:
            setattr(self, name, getattr(self, name)[keep])
        if self.separated is not None:
            self.separated = self.separated[keep]
        if self.attractive is not None:
            self.attractive = self.attractive[keep]
        if self.scaled:
            self._buffers(self.lanes.size)

    def check_finite(self, step):
        bad = ~(np.isfinite(self.wx) & np.isfinite(self.dx))
        if bad.any():
            raise NonFiniteState(float(self.dt[bad][0]), step)


__all__ = ["ObliqueCollisions", "ObliqueLanes", "collide_oblique"]
