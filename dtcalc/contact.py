"""The normal force laws: stiffness and damping of the two contact models.

Fⁿ = Kⁿ·δ + Cⁿ·δ̇ (eq 6), δ the overlap (m), δ̇ its rate (m/s); a positive
force pushes the bodies apart.
"""

from __future__ import annotations

import math


def _log(x):
    """ln x for a float, or elementwise for a numpy array (numpy only imported then)."""
    try:
        return math.log(x)
    except TypeError:
        import numpy

        return numpy.log(x)


def _sqrt(x):
    return x**0.5


def damping_ratio(restitution):
    """ξ = −ln ζ / √(π² + ln² ζ) (eq 10); ζ ∈ (0, 1]."""
    log = _log(restitution)
    return -log / _sqrt(math.pi**2 + log * log)


def linear_pair_stiffness(stiffness_a, stiffness_b):
    """Kⁿ = K^{a,n}K^{b,n}/(K^{a,n} + K^{b,n}), N/m (eq 8)."""
    return stiffness_a * stiffness_b / (stiffness_a + stiffness_b)


def linear_damping(stiffness, effective_mass, restitution):
    """Cⁿ = 2ξ√(m*·Kⁿ), N·s/m (eq 9)."""
    return 2.0 * damping_ratio(restitution) * _sqrt(effective_mass * stiffness)


def linear_stiffness_for_contact_time(effective_mass, contact_time, restitution):
    """The Kⁿ (N/m) whose damped linear contact lasts ``contact_time`` (s).

    Kⁿ = m*·(π² + ln²ζ)/ΔT², MercuryDPM's relation; the paper does not say how
    its linear stiffness was chosen (reading notes).
    """
    log = _log(restitution)
    return effective_mass * (math.pi**2 + log * log) / contact_time**2


def linear_contact_duration(stiffness, effective_mass, restitution):
    """t_c = π/√(K/m* − (C/2m*)²), s: the duration of a damped linear contact."""
    damping = linear_damping(stiffness, effective_mass, restitution)
    return math.pi / _sqrt(stiffness / effective_mass - (damping / (2 * effective_mass)) ** 2)


def hertz_stiffness(effective_modulus, effective_radius, overlap):
    """Kⁿ = (4/3)·K*·√(R*·δ), N/m (eq 13): the secant stiffness, so Fⁿ_spring = Kⁿ·δ."""
    return 4.0 / 3.0 * effective_modulus * (effective_radius * overlap) ** 0.5


def hertz_damping(stiffness, effective_mass, restitution):
    """Cⁿ = ξ·√(5·m*·Kⁿ), N·s/m (eq 14), with Kⁿ of eq 13."""
    return damping_ratio(restitution) * _sqrt(5.0 * effective_mass * stiffness)


def hertz_coefficients(effective_modulus, effective_radius, effective_mass, restitution):
    """(k, c) with Fⁿ = k·δ^{3/2} + c·δ^{1/4}·δ̇ for Hertz–Mindlin (eqs 13, 14).

    k = (4/3)K*√R* (N/m^{3/2}); c = ξ√(5 m* k) (N·s/m^{5/4}).
    """
    k = 4.0 / 3.0 * effective_modulus * _sqrt(effective_radius)
    return k, damping_ratio(restitution) * _sqrt(5.0 * effective_mass * k)


def critical_step(natural_frequency, damping_ratio):
    """Δt_crit = (2/ω₀)(√(1 + ξ²) − ξ), s: the stability limit of central differences / velocity
    Verlet for a damped linear spring of natural frequency ω₀ (rad/s) and damping ratio ξ."""
    return 2.0 / natural_frequency * (_sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio)


def damped_spring_critical_step(stiffness, effective_mass, restitution):
    """:func:`critical_step` of the linear spring Kⁿ (N/m) on m* (kg) damped for the restitution ζ."""
    return critical_step(_sqrt(stiffness / effective_mass), damping_ratio(restitution))
