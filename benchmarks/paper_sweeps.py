"""Which sweeps and which readings of eqs 8/9 give the paper's fitted lines (eqs 22 and 23)?

    python benchmarks/paper_sweeps.py

The paper fits α = a·C_ΔT + b to simulated collisions but does not say over which C_ΔT range,
with how many points, or from which contact onset. This study refits its lines with explicit
Euler (its scheme) for every combination of: the collision (the free pair; the paper's
presumed setting; for the linear model other readings of how its stiffness and damping were
chosen), the sweep's upper end (0.02, 0.03, 0.05; from 0.001), the number of points (10, 15,
20, 25, 30) and the onset (the touching start, or the mean over 8 onset phases). It prints
each line and its distance from the paper's, and which sweeps come within 3 % in slope and
0.1 point in intercept. The README's section "For which collision do eqs 22 and 23 hold?"
quotes its findings.
"""

from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np
from scipy.stats import linregress

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dtcalc import Body, Pair
from dtcalc.contact import hertz_coefficients, linear_damping, linear_stiffness_for_contact_time
from dtcalc.models import power_law
from dtcalc.relations import HERTZ_FIT, HERTZ_TIME_FACTOR, LINEAR_FIT, hertz_step, linear_step
from dtcalc.sim.headon import collide
from dtcalc.studies import onset_phase_values

ZETA = 0.75
PAIR = Pair(Body(radius=0.03))
PAPER = {
    "linear": (LINEAR_FIT[0], -LINEAR_FIT[1]),
    "hertz": (HERTZ_FIT[0] * HERTZ_TIME_FACTOR, -HERTZ_FIT[1]),
}


def laws():
    """(model, name, law, contact time the sweep's C_ΔT is relative to, impact speed)."""
    m, m_star = PAIR.a.mass, PAIR.effective_mass
    t_r = linear_step(PAIR).contact_time
    t_h = hertz_step(PAIR, velocity=0.5).contact_time
    e, r = PAIR.effective_modulus, PAIR.effective_radius

    def linear(k, c, mass):
        return power_law("linear", k, c, mass, ZETA)

    k_free = linear_stiffness_for_contact_time(m_star, t_r, ZETA)
    k_full = linear_stiffness_for_contact_time(m, t_r, ZETA)
    k_070 = linear_stiffness_for_contact_time(m_star, 0.70 * t_r, ZETA)
    yield (
        "linear",
        "free pair: Kⁿ from T_R with m*",
        linear(k_free, linear_damping(k_free, m_star, ZETA), m_star),
        t_r,
        1.0,
    )
    yield (
        "linear",
        "paper's setting: Kⁿ from T_R with m",
        linear(k_full, linear_damping(k_full, m_star, ZETA), m_star),
        t_r,
        1.0,
    )
    yield "linear", "a contact of 0.70·T_R", linear(k_070, linear_damping(k_070, m_star, ZETA), m_star), t_r, 1.0
    yield "linear", "eq 9 with m: Cⁿ = 2ξ√(m·Kⁿ)", linear(k_free, linear_damping(k_free, m, ZETA), m_star), t_r, 1.0
    k, c = hertz_coefficients(e, r, m_star, ZETA)
    yield "hertz", "free pair (m*)", power_law("hertz", k, c, m_star, ZETA), t_h, 0.5
    k, c = hertz_coefficients(e, r, m, ZETA)
    yield "hertz", "paper's setting: a fixed ball (m* = m)", power_law("hertz", k, c, m, ZETA), t_h, 0.5


def line(law, contact_time, velocity, c_max, points, phases):
    c = np.linspace(0.001, c_max, points)
    phi = np.zeros(1) if phases == 1 else onset_phase_values(phases)
    result = collide(
        law, velocity, np.repeat(c * contact_time, phi.size), integrator="euler", onset_phase=np.tile(phi, c.size)
    )
    fitted = linregress(c, result.alpha.reshape(c.size, phi.size).mean(axis=1))
    return fitted.slope, fitted.intercept, fitted.rvalue**2


def main() -> None:
    sweeps = list(itertools.product((0.02, 0.03, 0.05), (10, 15, 20, 25, 30), (1, 8)))
    print(
        f"{'model':7} {'collision':40} {'C_ΔT':>11} {'pts':>4} {'onset':>6} {'slope':>8} {'interc.':>8} {'Δslope':>7}"
    )
    close = []
    for model, name, law, contact_time, velocity in laws():
        paper_slope, paper_intercept = PAPER[model]
        slopes = []
        for c_max, points, phases in sweeps:
            slope, intercept, _r2 = line(law, contact_time, velocity, c_max, points, phases)
            slopes.append(slope)
            off = slope / paper_slope - 1
            onset = "touch" if phases == 1 else f"mean{phases}"
            mark = ""
            if abs(off) <= 0.03 and abs(intercept - paper_intercept) <= 0.1:
                mark = "  <- within 3 % and 0.1 point"
                close.append((model, name, c_max, points, onset, slope, intercept))
            print(
                f"{model:7} {name:40} {f'0.001–{c_max:g}':>11} {points:4d} {onset:>6} {slope:8.1f} "
                f"{intercept:8.3f} {off:+7.1%}{mark}"
            )
        print(
            f"{'':7} {'':40} slope over all sweeps {min(slopes):.1f}–{max(slopes):.1f} "
            f"(paper {paper_slope:.1f}, {paper_intercept:+.4f})"
        )
    print()
    print("sweeps within 3 % in slope and 0.1 point in intercept of the paper's line:")
    for model, name, c_max, points, onset, slope, intercept in close:
        print(f"  {model:7} {name:40} 0.001–{c_max:g}, {points} points, {onset}: {slope:.1f}·C {intercept:+.3f}")
    if not close:
        print("  none")


if __name__ == "__main__":
    main()
