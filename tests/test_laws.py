"""The contact laws real decks use, each pinned to the engine that defines it.

Part 1 (runs now): for each law an independent scalar reference, written here as a plain-Python
loop — velocity Verlet exactly as ``fix nve/sphere`` (half kick, drift, force from the new positions
and the half-step velocities, half kick; spins kicked by the torques like the velocities) of two
bodies in the plane of impact, the force computed operation by operation as the engine's source
does (docs/contact-laws.md) — must give the real engine's velocities and spins after the collision
to 1e-9 (relative to the impact speed v, and to v/R for spins). Cases: equal pair, unequal pair
(radii and densities), sphere–wall; head-on and oblique (about 30°, with spins where the engine can
set them); a coarse step (about contact/20) and a fine one (about contact/200).

Part 2: the same collisions through dtcalc's models and engines, behind one adapter,
:func:`dtcalc_collision`, which builds each law from dtcalc's parts as its engine defines it; DMT with
friction, where the engine itself gives no reference, against the line LAMMPS wrote instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import pytest
from engines import (
    LammpsRun,
    LiggghtsRun,
    Sphere,
    liggghts_materials,
    needs,
    requires,
    run_lammps_batch,
    run_liggghts_batch,
)

PI = math.pi


def _dtcalc_law(case, pair):
    """(normal law, tangential law or None, contact end) of ``case`` in dtcalc's models, as each engine
    defines it (docs/contact-laws.md)."""
    from dtcalc.models import make_law
    from dtcalc.models.tangential import lammps_tangential, tangential_law

    law = case.law
    end = "force" if law.limit else "overlap"
    if law.engine == "liggghts":
        _, _, _, _, e, mu = law.coeffs
        cohesion = dict(cohesion="sjkr", cohesion_energy_density=law.cohesion) if law.cohesion else {}
        if law.normal == "hertz":
            normal = make_law("hertz", pair, restitution=e, **cohesion)
            return normal, tangential_law(normal, pair, mu), end
        # hooke: kn from the characteristic velocity (normal_model_hooke.h); k_t = kn, γ_t = γn
        sq, yeff, m = math.sqrt(pair.effective_radius), pair.effective_modulus, pair.effective_mass
        kn = 16 / 15 * sq * yeff * (15 * m * law.char_velocity**2 / (16 * sq * yeff)) ** 0.2
        normal = make_law("linear", pair, restitution=e, stiffness=kn, **cohesion)
        return normal, tangential_law(normal, pair, mu, stiffness=kn, damping=normal.damping), end
    if law.engine == "gran":  # kn kt γn γt xμ dampflag
        kn, kt, gamma_n, gamma_t, mu, dampflag = law.coeffs
        kt = 2 / 7 * kn if kt is None else kt
        gamma_t = (0.5 * gamma_n if gamma_t is None else gamma_t) if dampflag else 0.0
        hertz = law.normal == "hertz/history"
        normal = make_law(
            "hertz" if hertz else "linear", pair, stiffness=kn,
            damping="viscoelastic" if hertz else "mass_velocity", damping_coefficient=gamma_n,
        )  # fmt: skip
        model = "mindlin" if hertz else "linear_nohistory" if law.normal == "hooke" else "linear_history"
        tangential = lammps_tangential(normal, mu, model=model, kt=kt, x_gamma_t=gamma_t / gamma_n, sliding="gran")
        return normal, tangential, end
    # pair_style granular
    t_model, kt, xgt, mu = law.tangential
    damping = law.damping or "viscoelastic"  # this version's default
    coeffs = law.coeffs
    eta = {} if damping == "tsuji" else {"damping_coefficient": coeffs[1]}
    restitution = coeffs[1] if damping == "tsuji" else None
    if law.normal in ("hooke", "hertz"):
        model, kn, parts = ("linear" if law.normal == "hooke" else "hertz"), coeffs[0], {}
    else:  # E η ν (γ): LAMMPS stores (4/3)·E_mix
        youngs, nu = coeffs[0], coeffs[2]
        model, kn = {"hertz/material": "hertz"}.get(law.normal, law.normal), 4 / 3 * _mix_e(youngs, nu, case.wall)
        parts = {"surface_energy": coeffs[3]} if law.normal in ("dmt", "jkr") else {}
    normal = make_law(model, pair, restitution=restitution, stiffness=kn, damping=damping, **eta, **parts)
    if mu == 0.0 or (t_model == "linear_nohistory" and xgt == 0.0):
        return normal, None, end
    if kt is None:  # mindlin NULL: 8·G*, G* = E/(4(2 − ν)(1 + ν)); a wall's (E/4)(2 − ν)(1 + ν)
        youngs, nu = coeffs[0], coeffs[2]
        kt = youngs / 4 * (2 - nu) * (1 + nu) if case.wall else 8 * youngs / (4 * (2 - nu) * (1 + nu))
    return normal, lammps_tangential(normal, mu, model=t_model, kt=kt, x_gamma_t=xgt), end


def dtcalc_collision(case, integrator: str = "verlet"):
    """dtcalc's run of ``case`` (a :class:`Case` with its step ``dt`` set): each body's (vx, vy, ω_z)
    after the collision, in the frame of the engines' runs (as :func:`reference`), through
    dtcalc's models (:mod:`dtcalc.models`) and engines."""
    from dtcalc import Body, Pair, Wall
    from dtcalc.sim.headon import collide
    from dtcalc.sim.oblique import collide_oblique

    law = case.law
    ra, rhoa = case.a
    if law.engine == "liggghts":
        ya, yb, nua, nub, _, _ = law.coeffs
    elif law.normal in ("hertz/material", "dmt", "jkr"):
        ya = yb = law.coeffs[0]
        nua = nub = law.coeffs[2]
    else:
        ya, yb, nua, nub = 210e9, 210e9, 0.3, 0.3  # no part of these laws
    a = Body(ra, density=rhoa, youngs=ya, poisson=nua)
    b = Wall(youngs=yb, poisson=nub) if case.wall else Body(case.b[0], density=case.b[1], youngs=yb, poisson=nub)
    pair = Pair(a, b)
    normal, tangential, end = _dtcalc_law(case, pair)
    if tangential is None or (case.angle == 0.0 and case.spins == (0.0, 0.0)):
        r = collide(normal, case.speed, case.dt, integrator=integrator, onset_phase=case.phase, contact_end=end)
        w_after = (float(r.velocity_after[0]), 0.0)
        spins = (0.0, 0.0)
        if case.angle != 0.0:  # no tangential force: the tangential velocity passes unchanged
            w_after = (w_after[0] * 1.0, case.speed * math.sin(math.radians(case.angle)))
            spins = case.spins
    else:
        r = collide_oblique(
            normal, tangential, pair, case.speed, case.angle, case.dt, spin_a=case.spins[0],
            spin_b=case.spins[1], integrator=integrator, onset_phase=case.phase, contact_end=end,
        )  # fmt: skip
        w_after = (float(r.normal_after[0]), float(r.tangential_after[0]))
        spins = (float(r.spin_a[0]), float(r.spin_b[0]))
    if case.wall:
        return [(w_after[0], w_after[1], spins[0])]
    ma, mb = pair.a.mass, pair.b.mass
    fa, fb = mb / (ma + mb), ma / (ma + mb)  # the runs start with no momentum: w shared by the masses
    return [(fa * w_after[0], fa * w_after[1], spins[0]), (-fb * w_after[0], -fb * w_after[1], spins[1])]


# =====================================================================================================
# The cases: a law in engine terms, the bodies, the impact, the step
# =====================================================================================================


@dataclass(frozen=True)
class Law:
    """A contact law in the engine's own terms.

    ``engine``: "granular" (LAMMPS pair_style granular), "gran" (LAMMPS gran/hooke,
    gran/hooke/history, gran/hertz/history) or "liggghts" (pair_style gran model …).
    ``normal``: the normal model (granular: hooke, hertz, hertz/material, dmt, jkr; gran: hooke,
    hooke/history, hertz/history; liggghts: hertz, hooke) and ``coeffs`` its numbers as written in
    the deck (granular: kn η | E η ν | E η ν γ; gran: kn kt γn γt xμ dampflag with None for NULL;
    liggghts: E_a E_b ν_a ν_b e μ). ``damping``: granular's damping model. ``tangential``: granular's
    (model, kt or None for NULL, xγt, μ). ``cohesion``: the surface energy (dmt, jkr) or LIGGGHTS'
    cohesionEnergyDensity (sjkr). ``limit``: limit_damping / limitForce. ``char_velocity``:
    LIGGGHTS hooke's characteristicVelocity.
    """

    engine: str
    normal: str
    coeffs: tuple
    damping: str | None = None
    tangential: tuple = ("linear_nohistory", 0.0, 0.0, 0.0)
    cohesion: float | None = None
    limit: bool = False
    char_velocity: float | None = None

    @property
    def name(self) -> str:
        parts = [self.engine, self.normal]
        if self.damping:
            parts.append(self.damping)
        if self.engine == "granular" and self.tangential[0] != "linear_nohistory":
            parts.append(self.tangential[0])
        if self.cohesion is not None and self.engine == "liggghts":
            parts.append("sjkr")
        if self.limit:
            parts.append("limit")
        return " ".join(parts)


@dataclass(frozen=True)
class Case:
    """One two-body collision: ``law``; sphere a and, for a pair, sphere b (radius, density); the
    impact (speed, angle from the normal in degrees, spins about z); ``wall`` (b is LAMMPS' or
    LIGGGHTS' plane wall); the step as a fraction of the contact time; the gap at the start as a
    fraction of the step's travel (the onset phase); ``dt`` the step once chosen (Part 2)."""

    law: Law
    a: tuple = (0.03, 8000.0)
    b: tuple | None = (0.03, 8000.0)
    speed: float = 0.5
    angle: float = 0.0
    spins: tuple = (0.0, 0.0)
    steps_per_contact: int = 20
    phase: float = 0.0
    dt: float | None = None  # the step (s), once chosen

    @property
    def wall(self) -> bool:
        return self.b is None

    def bodies(self, dt: float) -> list[Sphere]:
        """The spheres at t = 0 in the engines' frame: the line of centres along x, a on the left,
        moving with a's share of the relative velocity (all of it against a wall)."""
        ra, rhoa = self.a
        th = math.radians(self.angle)
        wx, wy = self.speed * math.cos(th), self.speed * math.sin(th)
        gap = self.phase * wx * dt
        if self.wall:
            return [Sphere(ra, rhoa, (-ra - gap, 0.0, 0.0), (wx, wy, 0.0), (0.0, 0.0, self.spins[0]))]
        rb, rhob = self.b
        ma, mb = Sphere(ra, rhoa).mass, Sphere(rb, rhob).mass
        fa, fb = mb / (ma + mb), ma / (ma + mb)
        return [
            Sphere(ra, rhoa, (-ra - gap, 0.0, 0.0), (fa * wx, fa * wy, 0.0), (0.0, 0.0, self.spins[0])),
            Sphere(rb, rhob, (rb, 0.0, 0.0), (-fb * wx, -fb * wy, 0.0), (0.0, 0.0, self.spins[1])),
        ]


# =====================================================================================================
# Part 1 — the references: a plain-Python velocity Verlet and each engine's force, operation by operation
# =====================================================================================================


def verlet(case: Case, contact, dt: float, steps: int | None = None):
    """Velocity Verlet of ``fix nve/sphere`` for the bodies of ``case`` under ``contact``.

    ``contact(dx, dy, dvx, dvy, wa, wb, update)`` returns the force on a (x, y) and the torques
    (z) on a and b; (dx, dy) = x_a − x_b (for a wall: from the wall to a), dv = v_a − v_b.
    The engines evaluate forces once before the first step (their setup, without a history
    update). Runs ``steps`` steps, or — with None — until the bodies have met and parted (no
    force, receding): returns the final state and the number of steps run.
    """
    bodies = case.bodies(dt)
    xs = [list(s.position[:2]) for s in bodies]
    vs = [list(s.velocity[:2]) for s in bodies]
    ws = [s.omega[2] for s in bodies]
    ms = [s.mass for s in bodies]
    inertia = [0.4 * s.mass * s.radius**2 for s in bodies]
    wall = case.wall
    dtf = 0.5 * dt

    def forces(update):
        if wall:
            fx, fy, ta, _ = contact(xs[0][0], 0.0, vs[0][0], vs[0][1], ws[0], 0.0, update)
            return [(fx, fy)], [ta]
        fx, fy, ta, tb = contact(
            xs[0][0] - xs[1][0], xs[0][1] - xs[1][1], vs[0][0] - vs[1][0], vs[0][1] - vs[1][1], ws[0], ws[1], update
        )
        return [(fx, fy), (-fx, -fy)], [ta, tb]

    f, t = forces(False)
    touched = False
    n = 0
    while steps is None or n < steps:
        for k in range(len(bodies)):
            dtfm = dtf / ms[k]
            vs[k][0] += dtfm * f[k][0]
            vs[k][1] += dtfm * f[k][1]
            xs[k][0] += dt * vs[k][0]
            xs[k][1] += dt * vs[k][1]
            ws[k] += dtf / inertia[k] * t[k]
        f, t = forces(True)
        for k in range(len(bodies)):
            dtfm = dtf / ms[k]
            vs[k][0] += dtfm * f[k][0]
            vs[k][1] += dtfm * f[k][1]
            ws[k] += dtf / inertia[k] * t[k]
        n += 1
        if steps is None:
            pushing = f[0] != (0.0, 0.0)
            touched = touched or pushing
            if touched and not pushing and _receding(xs, vs, wall):
                break
            if n > 10**6:
                raise RuntimeError("the reference collision did not end")
    return [(v[0], v[1], w) for v, w in zip(vs, ws, strict=True)], n


def _receding(xs, vs, wall):
    if wall:
        return vs[0][0] < 0
    return (xs[1][0] - xs[0][0]) * (vs[1][0] - vs[0][0]) + (xs[1][1] - xs[0][1]) * (vs[1][1] - vs[0][1]) > 0


def _mix_e(youngs, nu, wall):
    """pair_style granular's E for one material: E/(2(1 − ν²)); LAMMPS 29 Sep 2021's fix wall/gran
    granular writes E/(2(1 − ν)) (its peculiarity, measured: docs/contact-laws.md)."""
    return youngs / (2 * (1 - nu)) if wall else youngs / (2 * (1 - nu * nu))


def tsuji_eta(e):
    """pair_granular.cpp, damping tsuji: η(e) from the restitution given in the normal coefficients."""
    return 1.2728 - 4.2783 * e + 11.087 * e**2 - 22.348 * e**3 + 27.467 * e**4 - 18.022 * e**5 + 4.8218 * e**6


class LammpsGranular:
    """LAMMPS pair_style granular (src/GRANULAR/pair_granular.cpp, PairGranular::compute) and
    fix wall/gran granular (src/GRANULAR/fix_wall_gran.cpp, FixWallGran::granular).

    The class switches name this version's peculiarities; test_the_peculiarities_are_measured flips
    each and sees the engine disagree."""

    jkr_persists = True  # a JKR contact lasts to the pull-off distance, past δ = 0
    jkr_shifted_limit = True  # JKR's Coulomb limit from |F_ne + 2·3πγR*|, not |F_n|
    wall_e_one_minus_nu = True  # a granular wall's E mixed as E/(2(1 − ν))
    wall_kt_null_quirk = True  # a granular wall's mindlin NULL k_t: (E/4)(2 − ν)(1 + ν), not 8·G_eff
    dmt_intended_limit = False  # DMT's Coulomb limit as its line reads, |F_ne + 2·4πγR*| (γ uninitialised here)

    def __init__(self, law: Law, ra: float, rb: float, meff: float, wall: bool, dt: float):
        c = law.coeffs
        self.model, self.eta0 = law.normal, c[1]
        if self.model in ("hooke", "hertz"):
            self.k = c[0]
        else:
            self.k = 4.0 / 3.0 * _mix_e(c[0], c[2], wall and self.wall_e_one_minus_nu)
        self.coh = c[3] if self.model in ("dmt", "jkr") else 0.0
        self.damping = law.damping or "viscoelastic"  # this version's default
        self.eta = tsuji_eta(c[1]) if self.damping == "tsuji" else c[1]
        self.tmodel, kt, self.xgt, self.mu = law.tangential
        if kt is None:  # mindlin NULL: 8·G_eff, G_eff = E/(4(2 − ν)(1 + ν)) of one material
            kt = 8 * c[0] / (4 * (2 - c[2]) * (1 + c[2]))
            if wall and self.wall_kt_null_quirk:  # fix wall/gran granular: (E/4)(2 − ν)(1 + ν)
                kt = c[0] / 4 * (2 - c[2]) * (1 + c[2])
        self.kt = kt
        self.limit = law.limit
        self.ra, self.rb, self.meff, self.wall, self.dt = ra, rb, meff, wall, dt
        self.reff = ra if wall else ra * rb / (ra + rb)
        self.h = [0.0, 0.0]
        self.touch = False

    def __call__(self, dx, dy, dvx, dvy, wa, wb, update):
        radsum, reff, meff = self.ra + self.rb, self.reff, self.meff
        rsq = dx * dx + dy * dy
        E = self.k
        if self.model == "jkr":
            E *= 0.75
            if self.touch and self.jkr_persists:
                a = (9.0 * PI * self.coh * reff * reff / (4 * E)) ** (1.0 / 3.0)
                dist = radsum - (a * a / reff - 2 * math.sqrt(PI * self.coh * a / E))
                touching = rsq < dist * dist
            else:
                touching = rsq < radsum * radsum
        else:
            touching = rsq < radsum * radsum
        if not touching:
            self.touch = False
            self.h = [0.0, 0.0]
            return 0.0, 0.0, 0.0, 0.0
        r = math.sqrt(rsq)
        nx, ny = dx / r, dy / r
        vnnr = dvx * nx + dvy * ny
        vtx, vty = dvx - nx * vnnr, dvy - ny * vnnr
        delta = radsum - r
        dR = delta * reff
        if self.model == "jkr":
            self.touch = True
            coh, R2 = self.coh, reff * reff
            dR2 = dR * dR
            t0 = coh * coh * R2 * R2 * E
            t1 = 27 * PI * PI * t0
            t2 = 8 * dR * dR2 * E * E * E
            t3 = 4 * dR2 * E
            sqrt1 = max(0.0, t0 * (t1 + 2 * t2))
            t4 = (t1 + t2 + 3 * math.sqrt(3) * PI * math.sqrt(sqrt1)) ** (1.0 / 3.0)
            t5 = t3 / t4 + t4 / E
            t6 = math.sqrt(max(0.0, 2 * dR + t5))
            sqrt3 = max(0.0, 4 * dR - t5 + 6 * math.sqrt(6) * coh * PI * R2 / (E * t6))
            a = (t6 + math.sqrt(sqrt3)) / math.sqrt(6)
            a2 = a * a
            knfac = self.k * a
            fne = knfac * a2 / reff - 2 * PI * a2 * math.sqrt(4 * coh * E / (PI * a))
        else:
            knfac = E
            fne = knfac * delta
            a = math.sqrt(dR)
            if self.model != "hooke":
                fne *= a
                knfac *= a
            if self.model == "dmt":
                fne -= 4 * PI * self.coh * reff
        damp = {"velocity": 1.0, "mass_velocity": meff, "viscoelastic": a * meff}.get(self.damping)
        if self.damping == "tsuji":
            damp = math.sqrt(meff * knfac)
        pref = self.eta * damp
        fntot = fne - pref * vnnr
        if self.limit and fntot < 0.0:
            fntot = 0.0
        # slip velocity at the contact: v_t − (R_a ω_a + R_b ω_b)(ẑ × n)·…, full radii
        W = self.ra * wa + self.rb * wb
        vtrx, vtry = vtx + W * ny, vty - W * nx
        if self.model == "jkr" and self.jkr_shifted_limit:
            fncrit = abs(fne + 2 * 3 * PI * self.coh * reff)
        elif self.model == "dmt" and self.dmt_intended_limit:
            fncrit = abs(fne + 2 * 4 * PI * self.coh * reff)
        elif self.model == "dmt":
            fncrit = abs(fne)  # meant |fne + 8πγR*|, but γ is read uninitialised (mostly 0): XFAIL
        else:
            fncrit = abs(fntot)
        fscrit = self.mu * fncrit
        kt, dampt = self.kt, self.xgt * pref
        h = self.h
        if self.tmodel in ("linear_history", "mindlin"):
            if self.tmodel == "mindlin":
                kt *= a
            if update:
                rsht = h[0] * nx + h[1] * ny
                if abs(rsht) * kt > 1e-10 * fscrit:
                    shrmag = math.hypot(h[0], h[1])
                    h[0] -= rsht * nx
                    h[1] -= rsht * ny
                    prj = math.hypot(h[0], h[1])
                    scale = shrmag / prj if prj > 0 else 0.0
                    h[0] *= scale
                    h[1] *= scale
                h[0] += vtrx * self.dt
                h[1] += vtry * self.dt
            fsx, fsy = -kt * h[0] - dampt * vtrx, -kt * h[1] - dampt * vtry
            fs = math.hypot(fsx, fsy)
            if fs > fscrit:
                if math.hypot(h[0], h[1]) != 0.0:
                    h[0] = -(fscrit * fsx / fs + dampt * vtrx) / kt
                    h[1] = -(fscrit * fsy / fs + dampt * vtry) / kt
                    fsx, fsy = fsx * fscrit / fs, fsy * fscrit / fs
                else:
                    fsx = fsy = 0.0
        else:  # linear_nohistory: a capped viscous force
            vrel = math.hypot(vtrx, vtry)
            fs = dampt * vrel
            ft = min(fscrit, fs) / vrel if vrel != 0.0 else 0.0
            fsx, fsy = -ft * vtrx, -ft * vtry
        tor = nx * fsy - ny * fsx
        arm_a = self.ra if self.wall else self.ra - 0.5 * delta  # the wall turns a with its full radius
        arm_b = self.rb - 0.5 * delta
        return nx * fntot + fsx, ny * fntot + fsy, -arm_a * tor, -arm_b * tor


class LammpsGranHistory:
    """LAMMPS pair_style gran/hooke, gran/hooke/history, gran/hertz/history (src/GRANULAR/
    pair_gran_hooke.cpp, pair_gran_hooke_history.cpp, pair_gran_hertz_history.cpp, compute) and
    fix wall/gran with the same styles (fix_wall_gran.cpp: hooke, hooke_history, hertz_history)."""

    def __init__(self, law: Law, ra: float, rb: float, meff: float, wall: bool, dt: float):
        kn, kt, gn, gt, xmu, dampflag = law.coeffs
        self.style = law.normal
        self.kn = kn
        self.kt = 2.0 / 7.0 * kn if kt is None else kt
        self.gn = gn
        self.gt = 0.5 * gn if gt is None else gt
        if dampflag == 0:
            self.gt = 0.0
        self.xmu = xmu
        self.limit = law.limit
        self.ra, self.rb, self.meff, self.wall, self.dt = ra, rb, meff, wall, dt
        self.shear = [0.0, 0.0]

    def __call__(self, dx, dy, dvx, dvy, wa, wb, update):
        radsum = self.ra + self.rb
        rsq = dx * dx + dy * dy
        if rsq >= radsum * radsum:
            self.shear = [0.0, 0.0]
            return 0.0, 0.0, 0.0, 0.0
        r = math.sqrt(rsq)
        rinv, rsqinv = 1.0 / r, 1.0 / rsq
        vnnr = dvx * dx + dvy * dy
        vtx, vty = dvx - dx * vnnr * rsqinv, dvy - dy * vnnr * rsqinv
        W = (self.ra * wa + self.rb * wb) * rinv
        meff = self.meff
        damp = meff * self.gn * vnnr * rsqinv
        ccel = self.kn * (radsum - r) * rinv - damp
        if self.limit and ccel < 0.0:
            ccel = 0.0
        poly = 1.0
        if self.style == "hertz/history":
            reff = self.ra if self.wall else self.ra * self.rb / radsum
            poly = math.sqrt((radsum - r) * reff)
            ccel *= poly
        vtrx, vtry = vtx + dy * W, vty - dx * W  # vt − (del × wr), wr = W ẑ
        vrel = math.hypot(vtrx, vtry)
        fn = self.xmu * abs(ccel * r)
        if self.style == "hooke":
            fs = meff * self.gt * vrel
            ft = min(fn, fs) / vrel if vrel != 0.0 else 0.0
            fsx, fsy = -ft * vtrx, -ft * vtry
        else:
            s = self.shear
            if update:
                s[0] += vtrx * self.dt
                s[1] += vtry * self.dt
            shrmag = math.hypot(s[0], s[1])
            rsht = (s[0] * dx + s[1] * dy) * rsqinv
            if update:
                s[0] -= rsht * dx
                s[1] -= rsht * dy
            fsx = -poly * (self.kt * s[0] + meff * self.gt * vtrx)
            fsy = -poly * (self.kt * s[1] + meff * self.gt * vtry)
            fs = math.hypot(fsx, fsy)
            if fs > fn:
                if shrmag != 0.0:
                    c = meff * self.gt / self.kt
                    s[0] = (fn / fs) * (s[0] + c * vtrx) - c * vtrx
                    s[1] = (fn / fs) * (s[1] + c * vtry) - c * vtry
                    fsx, fsy = fsx * fn / fs, fsy * fn / fs
                else:
                    fsx = fsy = 0.0
        tor = rinv * (dx * fsy - dy * fsx)
        return dx * ccel + fsx, dy * ccel + fsy, -self.ra * tor, -self.rb * tor


class Liggghts:
    """LIGGGHTS 3.8 pair_style gran model hertz|hooke tangential history [cohesion sjkr] and its
    primitive wall (src/surface_model_default.h, normal_model_hertz.h, normal_model_hooke.h,
    cohesion_model_sjkr.h, tangential_model_history.h; pair_gran.cpp, fix_wall_gran.cpp)."""

    cohesion_in_coulomb = False  # sjkr's force does not enter the Coulomb limit μ|F_n|
    hooke_kt_over_kn = 1.0  # hooke: k_t = k_n (ktToKnUser off), not 2/7

    def __init__(self, law: Law, ra: float, rb: float, meff: float, wall: bool, dt: float):
        ya, yb, nua, nub, e, mu = law.coeffs
        self.yeff = 1.0 / ((1 - nua * nua) / ya + (1 - nub * nub) / yb)
        ga, gb = ya / (2 * (1 + nua)), yb / (2 * (1 + nub))
        self.geff = 1.0 / (2 * (2 - nua) * (1 + nua) / ya + 2 * (2 - nub) * (1 + nub) / yb)
        del ga, gb
        self.log_e = math.log(e)
        self.beta = self.log_e / math.sqrt(self.log_e**2 + PI * PI)
        self.mu, self.ced, self.limit = mu, law.cohesion, law.limit
        self.model, self.vchar = law.normal, law.char_velocity
        self.ra, self.rb, self.meff, self.wall, self.dt = ra, rb, meff, wall, dt
        self.reff = ra if wall else ra * rb / (ra + rb)
        self.shear = [0.0, 0.0]

    def __call__(self, dx, dy, dvx, dvy, wa, wb, update):
        radsum = self.ra + self.rb
        rsq = dx * dx + dy * dy
        if rsq >= radsum * radsum:
            self.shear = [0.0, 0.0]
            return 0.0, 0.0, 0.0, 0.0
        r = math.sqrt(rsq)
        enx, eny = dx / r, dy / r
        deltan = radsum - r
        cri, crj = self.ra - 0.5 * deltan, self.rb - 0.5 * deltan
        vn = dvx * enx + dvy * eny
        vtx, vty = dvx - vn * enx, dvy - vn * eny
        W = cri * wa + crj * wb
        vtrx, vtry = vtx + W * eny, vty - W * enx
        meff, reff = self.meff, self.reff
        if self.model == "hertz":
            sqrtval = math.sqrt(reff * deltan)
            sn, st = 2.0 * self.yeff * sqrtval, 8.0 * self.geff * sqrtval
            kn, kt = 4.0 / 3.0 * self.yeff * sqrtval, st
            s56 = math.sqrt(5.0 / 6.0)
            gamman = -2.0 * s56 * self.beta * math.sqrt(sn * meff)
            gammat = -2.0 * s56 * self.beta * math.sqrt(st * meff)
        else:  # hooke: stiffness from the characteristic velocity; kt = kn, γt = γn (defaults)
            sq = math.sqrt(reff)
            kn = 16.0 / 15.0 * sq * self.yeff * (15.0 * meff * self.vchar**2 / (16.0 * sq * self.yeff)) ** 0.2
            kt = self.hooke_kt_over_kn * kn
            gamman = math.sqrt(4.0 * meff * kn / (1.0 + (PI / self.log_e) ** 2))
            gammat = gamman
        fn = -gamman * vn + kn * deltan
        if self.limit and fn < 0.0:
            fn = 0.0
        fn_normal = fn
        if self.ced is not None:  # sjkr: the lens' contact area times the cohesion energy density
            if self.wall:
                area = (self.ra**2 - r * r) * PI
            else:
                ri, rj = self.ra, self.rb
                area = -PI / 4 * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj)) / (r * r)
            fn += -self.ced * area
        s = self.shear
        if update:
            s[0] += vtrx * self.dt
            s[1] += vtry * self.dt
            rsht = s[0] * enx + s[1] * eny
            s[0] -= rsht * enx
            s[1] -= rsht * eny
        shrmag = math.hypot(s[0], s[1])
        ftx, fty = -kt * s[0], -kt * s[1]
        friction = self.mu * abs(fn if self.cohesion_in_coulomb else fn_normal)
        if kt * shrmag > friction:
            if shrmag != 0.0:
                ratio = friction / (kt * shrmag)
                ftx, fty = ftx * ratio, fty * ratio
                s[0], s[1] = -ftx / kt, -fty / kt
            else:
                ftx = fty = 0.0
        else:
            ftx -= gammat * vtrx
            fty -= gammat * vtry
        tor = enx * fty - eny * ftx
        return fn * enx + ftx, fn * eny + fty, -cri * tor, -crj * tor


REFERENCES = {"granular": LammpsGranular, "gran": LammpsGranHistory, "liggghts": Liggghts}


def reference(case: Case, dt: float, steps: int | None = None):
    """The reference collision of ``case`` at step ``dt``: its final state (vx, vy, ω per body) and steps run."""
    bodies = case.bodies(dt)
    ma = bodies[0].mass
    ra = case.a[0]
    if case.wall:
        rb, meff = 0.0, ma
    else:
        rb, mb = case.b[0], bodies[1].mass
        meff = ma * mb / (ma + mb)
    contact = REFERENCES[case.law.engine](case.law, ra, rb, meff, case.wall, dt)
    return verlet(case, contact, dt, steps)


def contact_time(case: Case) -> float:
    """The contact duration of ``case`` measured on the reference at a fine step (to pick Δt)."""
    guess = 1e-6
    for _ in range(3):  # refine: a step of the right order, then 400 steps per contact
        _, n = reference(replace(case, phase=0.0), guess)
        t = n * guess
        guess = t / 400
    return t


# ----------------------------------------------------------------- engine decks of a case


def _fmt(x):
    return "NULL" if x is None else repr(x)


def granular_coeff(law: Law) -> str:
    c = law.coeffs
    words = [law.normal] + [repr(x) for x in c]
    t, kt, xgt, mu = law.tangential
    words += ["tangential", t] + ([] if t == "linear_nohistory" else [_fmt(kt)]) + [repr(xgt), repr(mu)]
    if law.damping:
        words += ["damping", law.damping]
    if law.limit:
        words.append("limit_damping")
    return " ".join(words)


def engine_spec(case: Case, dt: float, steps: int):
    """The engine run of ``case``: a :class:`engines.LammpsRun` or :class:`engines.LiggghtsRun`."""
    law = case.law
    bodies = tuple(case.bodies(dt))
    if law.engine == "granular":
        coeff = granular_coeff(law)
        wall = f"granular {coeff}" if case.wall else None
        return LammpsRun(("pair_style granular", f"pair_coeff * * {coeff}"), bodies, dt, steps, wall=wall)
    if law.engine == "gran":
        args = " ".join(_fmt(x) for x in law.coeffs) + (" limit_damping" if law.limit else "")
        wall = f"{law.normal} {args}" if case.wall else None
        return LammpsRun((f"pair_style gran/{law.normal} {args}", "pair_coeff * *"), bodies, dt, steps, wall=wall)
    ya, yb, nua, nub, e, mu = law.coeffs
    model = f"model {law.normal} tangential history"
    if law.cohesion is not None:
        model += " cohesion sjkr"
    if law.limit:
        model += " limitForce on"  # settings follow the models
    materials = tuple(liggghts_materials((ya, yb), (nua, nub), e, mu, law.cohesion, law.char_velocity))
    return LiggghtsRun(model, materials, bodies, dt, steps, wall_plane=0.0 if case.wall else None)


def engine_runs(tmp_path, specs):
    """Run engine specs (all of one engine) in one process; the final states (vx, vy, ω_z per body)."""
    batch = run_liggghts_batch if isinstance(specs[0], LiggghtsRun) else run_lammps_batch
    return [[(s.velocity[0], s.velocity[1], s.omega[2]) for s in states] for states in batch(tmp_path, specs)]


def engine_run(tmp_path, case: Case, dt: float, steps: int):
    """Run ``case`` in its engine; the final state (vx, vy, ω_z per body)."""
    return engine_runs(tmp_path, [engine_spec(case, dt, steps)])[0]


# ----------------------------------------------------------------- the laws and cases

STEEL_E, STEEL_NU = 210e9, 0.3
GLASS = (0.02, 2500.0)  # an unequal partner: radius and density
KN = 2.0e6  # a linear stiffness (N/m) of the order decks use for cm grains
GAMMA_N = 200.0  # gran/*: γn (1/s)
JKR_T = ("linear_history", 1.0e5, 0.0, 0.0)  # head-on: no tangential force, but a history to keep

LAWS = {
    # pair_style granular, normal models and damping models
    "hooke velocity": Law("granular", "hooke", (KN, 15.0), "velocity"),
    "hooke mass_velocity": Law("granular", "hooke", (KN, 40.0), "mass_velocity"),
    "hertz viscoelastic": Law("granular", "hertz", (2.0e9, 3.0e5), "viscoelastic"),
    "hertz/material default damping": Law("granular", "hertz/material", (STEEL_E, 1.0e6, STEEL_NU)),
    "hertz/material tsuji": Law("granular", "hertz/material", (STEEL_E, 0.6, STEEL_NU), "tsuji"),
    "hooke velocity limit_damping": Law("granular", "hooke", (KN, 15.0), "velocity", limit=True),
    "dmt viscoelastic": Law("granular", "dmt", (STEEL_E, 1.0e6, STEEL_NU, 500.0), "viscoelastic"),
    # JKR needs a tangential model with history in this version (see test_jkr_without_history_aborts)
    "jkr viscoelastic": Law("granular", "jkr", (STEEL_E, 1.0e6, STEEL_NU, 500.0), "viscoelastic", JKR_T),
    "jkr tsuji": Law("granular", "jkr", (STEEL_E, 0.8, STEEL_NU, 20.0), "tsuji", JKR_T),
    # gran/* pair styles (kn kt γn γt xμ dampflag)
    "gran/hooke": Law("gran", "hooke", (KN, None, GAMMA_N, None, 0.5, 1)),
    "gran/hooke/history": Law("gran", "hooke/history", (KN, None, GAMMA_N, None, 0.5, 1)),
    "gran/hooke/history dampflag 0": Law("gran", "hooke/history", (KN, 3.0e5, GAMMA_N, 10.0, 0.3, 0)),
    "gran/hertz/history": Law("gran", "hertz/history", (2.0e9, None, 1.0e5, None, 0.5, 1)),
    "gran/hooke/history limit_damping": Law("gran", "hooke/history", (KN, None, 600.0, None, 0.5, 1), limit=True),
    "gran/hertz/history limit_damping": Law("gran", "hertz/history", (2.0e9, None, 3.0e5, None, 0.5, 1), limit=True),
    # LIGGGHTS (E_a, E_b, ν_a, ν_b, e, μ)
    "liggghts hertz": Law("liggghts", "hertz", (STEEL_E, 70e9, STEEL_NU, 0.22, 0.7, 0.3)),
    "liggghts hooke": Law("liggghts", "hooke", (STEEL_E, 70e9, STEEL_NU, 0.22, 0.7, 0.3), char_velocity=0.5),
    "liggghts hertz sjkr": Law("liggghts", "hertz", (STEEL_E, 70e9, STEEL_NU, 0.22, 0.7, 0.3), cohesion=3.0e8),
    "liggghts hooke sjkr": Law(
        "liggghts", "hooke", (STEEL_E, 70e9, STEEL_NU, 0.22, 0.7, 0.3), cohesion=3.0e8, char_velocity=0.5
    ),
    "liggghts hertz limitForce sjkr": Law(
        "liggghts", "hertz", (STEEL_E, 70e9, STEEL_NU, 0.22, 0.5, 0.3), cohesion=3.0e8, limit=True
    ),
}

# oblique laws: friction and a tangential spring with history
OBLIQUE_LAWS = {
    "linear_history": replace(LAWS["hooke velocity"], tangential=("linear_history", 2.0 / 7.0 * KN, 0.5, 0.3)),
    "mindlin NULL tsuji": replace(LAWS["hertz/material tsuji"], tangential=("mindlin", None, 0.5, 0.3)),
    "mindlin kt viscoelastic": replace(
        LAWS["hertz/material default damping"], tangential=("mindlin", 1.2e11, 0.4, 0.2)
    ),
    "linear_nohistory xgt": replace(LAWS["hooke velocity"], tangential=("linear_nohistory", 0.0, 1.0, 0.3)),
    "dmt mindlin": replace(LAWS["dmt viscoelastic"], tangential=("mindlin", 1.2e11, 0.5, 0.3)),
    "jkr mindlin": replace(LAWS["jkr viscoelastic"], tangential=("mindlin", 1.2e11, 0.5, 0.3)),
    "gran/hooke/history": LAWS["gran/hooke/history"],
    "gran/hertz/history": LAWS["gran/hertz/history"],
    "gran/hooke": LAWS["gran/hooke"],
    "liggghts hertz": LAWS["liggghts hertz"],
    "liggghts hooke": LAWS["liggghts hooke"],
    "liggghts hertz sjkr": LAWS["liggghts hertz sjkr"],
}

# LIGGGHTS 3.8's fix wall/gran takes no limitForce after its models ("wrong keyword order: primitive")
NO_WALL = {"liggghts hertz limitForce sjkr"}
# An engine bug: LAMMPS 29 Sep 2021's DMT Coulomb limit, |F_ne + 2·4πγR*|, reads the variable γ
# (coh) that only the JKR branch assigns: uninitialised memory. Mostly it holds 0 (the limit is
# |F_ne|, what the reference does: pairs agree to 3e-16), but the same deck gives another answer
# with screen output on (v_t 0.08711 against 0.08636) and a wall 1.5e-8 off. Not reproducible, so
# not a pin: these run, and may fail.
XFAIL = {
    f"dmt mindlin-{g}-{s}": "LAMMPS bug: DMT's Coulomb limit reads an uninitialised coh"
    for g in ("equal", "unequal", "wall")
    for s in ("coarse", "fine")
}

GEOMETRIES = {"equal": (0.03, 8000.0), "unequal": GLASS, "wall": None}
STEPS = {"coarse": 20, "fine": 200}


GROUPS: dict[str, list] = {}  # "kind:law" → [(case id, case)]: one engine process per law and kind


def _cases(laws, angle, spins, kind):
    out = []
    for lname, law in laws.items():
        for gname, b in GEOMETRIES.items():
            if gname == "wall":
                if lname in NO_WALL:
                    continue
            for sname, n in STEPS.items():
                # LIGGGHTS cannot set a spin; a wall has none
                s = (0.0, 0.0) if law.engine == "liggghts" else (spins if b is not None else (spins[0], 0.0))
                case = Case(law, b=b, angle=angle, spins=s, steps_per_contact=n, phase=0.3)
                name = f"{lname}-{gname}-{sname}"
                marks = needs(_engine(law))
                if name in XFAIL:
                    marks.append(pytest.mark.xfail(reason=XFAIL[name], strict=False))
                out.append(pytest.param(case, id=name, marks=marks))
                GROUPS.setdefault(f"{kind}:{lname}", []).append((name, case))
    return out


def _engine(law):
    return "liggghts" if law.engine == "liggghts" else "lammps"


HEAD_ON = _cases(LAWS, 0.0, (0.0, 0.0), "head-on")
OBLIQUE = _cases(OBLIQUE_LAWS, 30.0, (4.0, -6.0), "oblique")

RESULTS: dict[str, float] = {}  # case id → max relative difference (printed with -s)


def compare(case: Case, ours, theirs, label: str):
    """Each body's vx, vy (to v) and ω (to v/R) must agree to 1e-9; the worst relative difference."""
    worst = 0.0
    radii = [case.a[0]] + ([] if case.wall else [case.b[0]])
    for (ux, uy, uw), (lx, ly, lw), radius in zip(ours, theirs, radii, strict=True):
        for u, engine_value, scale in ((ux, lx, case.speed), (uy, ly, case.speed), (uw, lw, case.speed / radius)):
            worst = max(worst, abs(u - engine_value) / scale)
    RESULTS[label] = worst
    print(f"MAXDIFF {label}: {worst:.3e}")
    assert worst < 1e-9, f"{label}: reference {ours} vs engine {theirs}"
    return worst


_DONE: dict[str, tuple] = {}  # "kind:case id" → (reference, engine) final states, the step


def _run_both(tmp_path_factory, kind: str, name: str):
    """The reference and the engine for case ``name`` of ``kind``; the engine runs all cases of the
    same law and kind at once (one process) the first time one of them is asked for."""
    key = f"{kind}:{name}"
    if key not in _DONE:
        group = GROUPS[f"{kind}:{name.rsplit('-', 2)[0]}"]
        ours, specs, steps_of = [], [], []
        for _, case in group:
            dt = contact_time(case) / case.steps_per_contact
            steps_of.append(dt)
            _, n = reference(case, dt)
            steps = n + 5  # the whole contact and a few steps of free flight
            ours.append(reference(case, dt, steps)[0])
            specs.append(engine_spec(case, dt, steps))
        theirs = engine_runs(tmp_path_factory.mktemp("engine"), specs)
        for (cid, _), o, t, dt in zip(group, ours, theirs, steps_of, strict=True):
            _DONE[f"{kind}:{cid}"] = (o, t, dt)
    return _DONE[key]


@pytest.mark.parametrize("case", HEAD_ON)
def test_head_on_reference_is_the_engine(tmp_path_factory, request, case):
    name = request.node.callspec.id
    ours, theirs, _ = _run_both(tmp_path_factory, "head-on", name)
    compare(case, ours, theirs, name)
    assert ours[0][0] < case.speed  # the collision happened


@pytest.mark.parametrize("case", OBLIQUE)
def test_oblique_reference_is_the_engine(tmp_path_factory, request, case):
    name = request.node.callspec.id
    ours, theirs, _ = _run_both(tmp_path_factory, "oblique", name)
    compare(case, ours, theirs, name)
    assert abs(ours[0][2] - case.spins[0]) > 1e-3  # friction turned sphere a


@requires("lammps")
def test_jkr_without_history_aborts(tmp_path):
    # LAMMPS 29 Sep 2021: jkr keeps a touch flag (use_history) but with tangential linear_nohistory
    # stores no history values; the run aborts when the contact ends ("Neighbor history overflow")
    law = Law("granular", "jkr", (STEEL_E, 0.8, STEEL_NU, 20.0), "tsuji")
    case = Case(law, steps_per_contact=20, phase=0.3)
    with pytest.raises(AssertionError, match="Neighbor history overflow"):
        engine_run(tmp_path, case, 2e-6, 400)


# =====================================================================================================
# Part 2 — dtcalc against the engines, through dtcalc_collision
# =====================================================================================================


@pytest.mark.parametrize("case", HEAD_ON)
def test_dtcalc_head_on_is_the_engine(tmp_path_factory, request, case):
    name = request.node.callspec.id
    _, theirs, dt = _run_both(tmp_path_factory, "head-on", name)
    compare(case, dtcalc_collision(replace(case, dt=dt)), theirs, f"dtcalc {name}")


# LAMMPS 29 Sep 2021 reads an uninitialised variable in DMT's Coulomb limit: no engine reference for DMT with
# friction (test_dtcalc_dmt_with_friction_is_the_line_lammps_wrote takes the line as written instead)
DMT_OBLIQUE = [pytest.param(c.values[0], id=c.id) for c in OBLIQUE if c.values[0].law.normal == "dmt"]
OBLIQUE_WITH_AN_ENGINE = [c for c in OBLIQUE if c.values[0].law.normal != "dmt"]


@pytest.mark.parametrize("case", OBLIQUE_WITH_AN_ENGINE)
def test_dtcalc_oblique_is_the_engine(tmp_path_factory, request, case):
    name = request.node.callspec.id
    _, theirs, dt = _run_both(tmp_path_factory, "oblique", name)
    compare(case, dtcalc_collision(replace(case, dt=dt)), theirs, f"dtcalc {name}")


@pytest.mark.parametrize("case", DMT_OBLIQUE)
def test_dtcalc_dmt_with_friction_is_the_line_lammps_wrote(monkeypatch, case):
    # LAMMPS 29 Sep 2021 cannot be the reference for DMT with friction (its Coulomb limit reads an uninitialised γ,
    # and the same deck gives two answers): the scalar reference, with that line as it reads,
    # F_crit = |F_ne + 2·4πγR*| (pair_granular.cpp; what later LAMMPS versions compute), stands in for the engine
    monkeypatch.setattr(LammpsGranular, "dmt_intended_limit", True)
    dt = contact_time(case) / case.steps_per_contact
    _, n = reference(case, dt)
    theirs, _ = reference(case, dt, n + 5)
    compare(case, dtcalc_collision(replace(case, dt=dt)), theirs, "dtcalc dmt, the line as written")
    monkeypatch.setattr(LammpsGranular, "dmt_intended_limit", False)
    uninitialised_zero, _ = reference(case, dt, n + 5)
    assert uninitialised_zero != theirs  # the offset matters in these cases


# ----------------------------------------------------------------- each peculiarity, flipped, misses the engine

PECULIARITIES = [
    # (class, switch, its other value, case id, kind)
    (LammpsGranular, "jkr_persists", False, "jkr viscoelastic-equal-fine", "head-on"),
    (LammpsGranular, "jkr_persists", False, "jkr viscoelastic-unequal-fine", "head-on"),
    (LammpsGranular, "jkr_shifted_limit", False, "jkr mindlin-unequal-fine", "oblique"),
    (LammpsGranular, "wall_e_one_minus_nu", False, "hertz/material tsuji-wall-fine", "head-on"),
    (LammpsGranular, "wall_kt_null_quirk", False, "mindlin NULL tsuji-wall-fine", "oblique"),
    (Liggghts, "cohesion_in_coulomb", True, "liggghts hertz sjkr-equal-fine", "oblique"),
    (Liggghts, "cohesion_in_coulomb", True, "liggghts hertz sjkr-wall-fine", "oblique"),
    (Liggghts, "hooke_kt_over_kn", 2.0 / 7.0, "liggghts hooke-unequal-fine", "oblique"),
]


@pytest.mark.parametrize(
    ("cls", "switch", "other", "name", "kind"), PECULIARITIES, ids=[f"{p[1]}-{p[3]}" for p in PECULIARITIES]
)
def test_the_peculiarities_are_measured(tmp_path_factory, monkeypatch, cls, switch, other, name, kind):
    # the engine agrees with the reference as written (Part 1) and not with the other reading
    case = next(c for cid, c in GROUPS[f"{kind}:{name.rsplit('-', 2)[0]}"] if cid == name)
    for mark in needs(_engine(case.law)):
        if mark.name == "skipif" and mark.args[0]:
            pytest.skip(mark.kwargs["reason"])
    ours, theirs, dt = _run_both(tmp_path_factory, kind, name)
    _, n = reference(case, dt)
    monkeypatch.setattr(cls, switch, other)
    other_state, _ = reference(case, dt, n + 5)
    worst = max(
        abs(u - t) / case.speed
        for ub, tb in zip(other_state, theirs, strict=True)
        for u, t in zip(ub[:2], tb[:2], strict=True)
    )
    print(f"PECULIARITY {switch}={other} {name}: {worst:.3e}")
    assert ours != other_state
    assert worst > 1e-6, f"{switch} = {other} is not told apart by the engine in {name}"


@requires("lammps")
def test_the_runner_stops_when_the_bodies_have_parted(tmp_path):
    # engines.run_lammps(until_separated=True) halts (fix halt) once the bodies are apart and
    # receding; the velocities are those of a run of a fixed number of steps past the contact
    case = Case(LAWS["hooke velocity"], b=GLASS, angle=30.0, spins=(4.0, -6.0), phase=0.3)
    dt = contact_time(case) / 50
    _, n = reference(case, dt)
    run = engine_spec(case, dt, 10 * n)
    halted = run_lammps_batch(tmp_path, [replace(run, until_separated=True)])[0]
    fixed = engine_run(tmp_path, case, dt, n + 5)
    for state, (vx, vy, w) in zip(halted, fixed, strict=True):
        assert state.velocity[:2] == pytest.approx((vx, vy), rel=1e-15, abs=1e-15)
        assert state.omega[2] == pytest.approx(w, rel=1e-15)
    assert n - 5 <= halted[0].step <= n + 5  # stopped within a few steps of the reference's end
