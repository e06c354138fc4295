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
reset when contact ends. Integrators as in the head-on engine; ``verlet`` is LAMMPS/LIGGGHTS
``fix nve/sphere``, which kicks the spins with the torques exactly as the velocities with the
forces. Lanes without friction, or head-on without spin, need no tangential part: they are
run by the head-on engine, to the last digit and at its cost.
"""

from __future__ import annotations

import numpy as np

from . import engine
from ._record import Record
from .bodies import Pair
from .errors import NonFiniteState, StepBudgetExceeded
from .limits import check, check_count
from .models import check_force_end
from .models.tangential import SLIDING_RULES, TangentialLaw, effective_shear_modulus, tangential_law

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
    law: engine.ContactLaw,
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
    max_steps: int = engine.DEFAULT_MAX_STEPS,
) -> ObliqueCollisions:
    """Run one oblique collision per lane.

    Parameters
    ----------
    law : ContactLaw
        The normal law (:func:`dtcalc.engine.contact_law`); a float per field.
    tangential : TangentialLaw
        The tangential law (:func:`tangential_law`); its ``friction`` may be per lane.
    pair : Pair
        The bodies (radii, masses and inertias; b may be a wall or a fixed body).
    velocity, angle, dt, onset_phase, spin_a, spin_b : float or array
        Impact speed v (m/s), angle θ from the normal (degrees, [0, 90)), step (s), onset phase
        φ ∈ [0, 1) (the bodies start φ·v·cos θ·Δt apart), initial spins (rad/s); broadcast to lanes.
    integrator, contact_end, max_steps
        As :func:`dtcalc.engine.collide`.

    Returns
    -------
    ObliqueCollisions

    References
    ----------
    LIGGGHTS src/tangential_model_history.h and src/surface_model_default.h; LAMMPS
    src/GRANULAR/pair_granular.cpp (tangential mindlin) and src/fix_nve_sphere.cpp.
    """
    engine.check_integrator(integrator)
    engine.check_contact_end(contact_end)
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
        result = engine.collide(
            law,
            vn0[lanes],
            dt[lanes],
            integrator=integrator,
            onset_phase=phase[lanes],
            contact_end=contact_end,
            max_steps=max_steps,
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
            law, tangential, pair, lanes, vn0, vt0, dt, phase, mu, wa0, wb0, integrator, contact_end, max_steps, out
        )
    return ObliqueCollisions(**out)


def _oblique(law, tangential, pair, lanes, vn0, vt0, dt, phase, mu, wa0, wb0, integrator, contact_end, max_steps, out):
    """The lanes with a tangential force, integrated in the plane (see the module's notes)."""
    with np.errstate(all="ignore"):
        steps_needed = engine.estimated_duration(law, vn0[lanes]) / dt[lanes] + 2
    worst = float(np.max(steps_needed))
    if worst > max_steps:
        raise StepBudgetExceeded(worst, max_steps)
    check_force_end(law, contact_end)
    power = law.power_form
    wall = pair.is_wall
    ra, rb = pair.a.radius, (0.0 if wall else pair.b.radius)
    radsum = ra + rb
    m = float(law.effective_mass)
    inv_ia, inv_ib = _inertias(pair)
    if power is not None:
        k, p, c, q = (float(x) for x in power)
    pt, qt = float(tangential.stiffness_exponent), float(tangential.damping_exponent)
    end = law.end_overlap
    kt0 = np.broadcast_to(np.asarray(tangential.stiffness, dtype=float), vn0.shape)[lanes]
    ct0 = np.broadcast_to(np.asarray(tangential.damping, dtype=float), vn0.shape)[lanes]
    lammps = tangential.sliding == "lammps"
    lammps_wall = lammps and wall
    force_end = contact_end == "force"

    s = _State(lanes, vn0, vt0, dt, phase, mu, wa0, wb0, kt0, ct0, radsum)
    kick = 0.5 if integrator == "verlet" else 1.0

    def forces():
        """Force on a (relative acceleration ×m*) and torques, at the state's d, w, ω; updates the springs."""
        if wall:
            r = s.dx
            enx, eny = -1.0, 0.0  # from the wall to a
            vn = -s.wx
            vtx, vty = 0.0, s.wy
        else:
            r = np.hypot(s.dx, s.dy)
            enx, eny = -s.dx / r, -s.dy / r  # from b to a
            vn = s.wx * enx + s.wy * eny
            vtx, vty = s.wx - vn * enx, s.wy - vn * eny
        delta = radsum - r
        touching = delta > end  # (JKR's neck holds below δ = 0; every lane has touched by now)
        pos = np.maximum(delta, 0.0)
        if power is None:
            fn = law.force(delta, -vn)
            root = np.sqrt(pos)
        elif p == 1.5 and q == 0.25:  # eqs 13, 14: k·δ^{3/2} + c·δ^{1/4}·δ̇, δ̇ = −vn
            root = np.sqrt(pos)
            fn = k * pos * root - c * np.sqrt(root) * vn
        elif p == 1.0 and q == 0.0:
            root = None
            fn = (k * pos - c * vn) * touching  # eqs 6, 8, 9 (the dashpot only in contact)
        else:
            root = np.sqrt(pos)
            fn = (k * pos**p - c * (pos**q if q else touching) * vn) * touching
        kt = s.kt0 * _power(pos, pt, root, touching)
        gt = s.ct0 * _power(pos, qt, root, touching)
        if law.coulomb_offset is not None:  # LAMMPS' DMT and JKR: |Fⁿₑ + 2·F_pull-off|
            fn_coulomb = law.normal.elastic_force(delta) + law.coulomb_offset
        else:
            fn_coulomb = fn
        ended = ~touching | (fn < 0.0) if force_end else ~touching
        cra = ra - 0.5 * delta
        crb = rb - 0.5 * delta
        lever = ra * s.oa + rb * s.ob if lammps else cra * s.oa + crb * s.ob  # LAMMPS: the full radii
        wcx = vtx + lever * eny  # w_c = v_t − lever·(ẑ × en), ẑ × en = (−en_y, en_x)
        wcy = vty - lever * enx
        fcrit = s.mu * np.abs(fn_coulomb)
        sx, sy = s.sx, s.sy
        if lammps:
            rsht = sx * enx + sy * eny
            rotate = np.abs(rsht) * kt > LAMMPS_EPSILON * fcrit
            if rotate.any():  # into the tangent plane, keeping the spring's length
                mag = np.hypot(sx, sy)
                px, py = sx - rsht * enx, sy - rsht * eny
                prj = np.hypot(px, py)
                scale = np.where(prj > 0, mag / np.where(prj > 0, prj, 1.0), 0.0)
                sx = np.where(rotate, px * scale, sx)
                sy = np.where(rotate, py * scale, sy)
            sx = sx + wcx * s.dt
            sy = sy + wcy * s.dt
            ftx, fty = -kt * sx - gt * wcx, -kt * sy - gt * wcy
            ft = np.hypot(ftx, fty)
            slide = ft > fcrit
            if slide.any():  # the spring rescaled so that the damped force is μ|Fⁿ|
                held = slide & (np.hypot(sx, sy) != 0.0)
                ratio = np.where(slide, fcrit / np.where(slide, ft, 1.0), 1.0)
                ktsafe = np.where(kt > 0, kt, 1.0)
                sx = np.where(held, -(ratio * ftx + gt * wcx) / ktsafe, sx)
                sy = np.where(held, -(ratio * fty + gt * wcy) / ktsafe, sy)
                ftx = np.where(slide, ftx * ratio * held, ftx)
                fty = np.where(slide, fty * ratio * held, fty)
        else:
            sx = sx + wcx * s.dt
            sy = sy + wcy * s.dt
            rsht = sx * enx + sy * eny  # rotate shear displacements (onto the tangent plane)
            sx = sx - rsht * enx
            sy = sy - rsht * eny
            spring = kt * np.hypot(sx, sy)
            slide = spring > fcrit  # Coulomb: the spring force alone against μ|Fⁿ|
            ratio = np.where(slide, fcrit / np.where(slide, spring, 1.0), 1.0)
            sticking = ~slide
            sx = sx * ratio  # cut back to μ|Fⁿ|/k_t while sliding (s = −F_t/k_t)
            sy = sy * ratio
            ftx = -kt * sx - gt * wcx * sticking  # no damping while sliding
            fty = -kt * sy - gt * wcy * sticking
        # no force, and a fresh spring, out of contact (and after the force end)
        on = ~ended
        fn = fn * on
        ftx, fty = ftx * on, fty * on
        s.sx, s.sy = sx * on, sy * on
        fx, fy = fn * enx + ftx, fn * eny + fty  # on body a
        tor = enx * fty - eny * ftx  # (en × F_t)·z
        arm = ra if lammps_wall else cra  # LAMMPS' fix wall/gran turns the sphere with its full radius
        return fx / m, fy / m, -arm * tor * inv_ia, -crb * tor * inv_ib, ended

    def kicked(accelerations, h):
        """The velocities and spins kicked by the accelerations over h."""
        ax, ay, aa, ab = accelerations
        s.wx += ax * h
        s.wy += ay * h
        s.oa += aa * h
        s.ob += ab * h

    def drift():
        s.dx -= s.wx * s.dt
        s.dy -= s.wy * s.dt

    step = 0
    last = None  # the accelerations of the last force evaluation (verlet's first half kick)
    while s.n:
        step += 1
        if step > max_steps:
            raise StepBudgetExceeded(step, max_steps, during_run=True)
        h = s.dt * kick
        if integrator == "verlet":
            if last is not None:
                kicked(last, h)
            drift()
            *last, ended = forces()
            kicked(last, h)
        else:
            *last, ended_before = forces()
            if integrator == "symplectic-euler":  # the velocities first, then the positions with them
                kicked(last, h)
                drift()
            else:  # explicit Euler: every update from the old state
                drift()
                kicked(last, h)
            ended = _separated(s, radsum, wall, end)
            if force_end:
                ended = ended | (ended_before & (step > 1))
        if not np.all(np.isfinite(s.wx)):
            raise NonFiniteState(float(s.dt[~np.isfinite(s.wx)][0]), step)
        if step == 1:
            continue  # every lane is in contact after the first step
        done = ended
        if done.any():
            idx = s.lanes[done]
            out["normal_after"][idx] = s.wx[done]
            out["tangential_after"][idx] = s.wy[done]
            out["spin_a"][idx] = s.oa[done]
            out["spin_b"][idx] = s.ob[done]
            # the steps whose end state was in contact (a force end may stop a lane with δ > 0)
            still_overlapping = ~_separated(s, radsum, wall, end)[done] if force_end else False
            out["steps_in_contact"][idx] = step - 1 + still_overlapping
            out["contact_duration"][idx] = (step - s.phase[done]) * s.dt[done]
            out["separation_x"][idx] = s.dx[done]
            out["separation_y"][idx] = s.dy[done]
            keep = ~done
            s.keep(keep)
            last = [x[keep] for x in last]
    zeta = np.asarray(np.nan if law.restitution is None else law.restitution, dtype=float)
    rest = -out["normal_after"][lanes] / vn0[lanes]
    out["restitution_sim"][lanes] = rest
    out["alpha"][lanes] = np.abs(zeta - rest) / zeta * 100.0  # eq 20
    out["tangential_impulse"][lanes] = m * (out["tangential_after"][lanes] - vt0[lanes])


def _power(pos, exponent, root, touching):
    """δ^exponent (0 out of contact), with the square roots already at hand."""
    if exponent == 0.0:
        return touching
    if exponent == 0.5 and root is not None:
        return root
    if exponent == 0.25 and root is not None:
        return np.sqrt(root)
    return pos**exponent


def _separated(s, radsum, wall, end=0.0):
    r = s.dx if wall else np.hypot(s.dx, s.dy)
    return radsum - r <= end


class _State:
    """The lanes' relative position d, velocity w, spins and springs, dropped as lanes end."""

    FIELDS = ("lanes", "dx", "dy", "wx", "wy", "oa", "ob", "sx", "sy", "dt", "phase", "mu", "kt0", "ct0")

    def __init__(self, lanes, vn0, vt0, dt, phase, mu, wa0, wb0, kt0, ct0, radsum):
        self.lanes = lanes
        self.dt = dt[lanes].copy()
        self.phase = phase[lanes].copy()
        self.dx = radsum + phase[lanes] * vn0[lanes] * self.dt  # the gap φ·v_n·Δt before first touch
        self.dy = np.zeros(lanes.size)
        self.wx = vn0[lanes].copy()
        self.wy = vt0[lanes].copy()
        self.oa = wa0[lanes].copy()
        self.ob = wb0[lanes].copy()
        self.sx = np.zeros(lanes.size)
        self.sy = np.zeros(lanes.size)
        self.mu = mu[lanes].copy()
        self.kt0 = np.array(kt0, dtype=float)
        self.ct0 = np.array(ct0, dtype=float)

    @property
    def n(self) -> int:
        return self.lanes.size

    def keep(self, keep):
        for name in self.FIELDS:
            setattr(self, name, getattr(self, name)[keep])


__all__ = [
    "SLIDING_RULES",
    "ObliqueCollisions",
    "TangentialLaw",
    "collide_oblique",
    "effective_shear_modulus",
    "tangential_law",
]
