"""The paper dtcalc implements: its citation and the map of its equations.

The single source that the command line's help, the man page and the README read, so
the paper is cited one way and its equations are written once.
"""

from __future__ import annotations

AUTHORS = "A. Ghasemi, S. O. Mousavi, S. Banisi"
AUTHORS_SHORT = "Ghasemi, Mousavi and Banisi"
TITLE = (
    "Effect of the time step on the accuracy of the results in simulating particle motion "
    "by the discrete element method"
)
TITLE_PERSIAN = "تأثیر گام زمانی بر دقت نتایج در شبیه‌سازی حرکت ذرات به روش اجزای گسسته"
INSTITUTION = "Shahid Bahonar University of Kerman"
YEAR = "received 2013, accepted 2014"
CITATION = f"{AUTHORS}, {TITLE} (in Persian), {INSTITUTION}, {YEAR}."

# The reading decisions dtcalc takes where the paper is ambiguous (shipped with the sdist).
READING_NOTES = "docs/reading-notes.md"

# (equation numbers, relation, what it is): every relation dtcalc implements, in the paper's numbering.
EQUATIONS: tuple[tuple[str, str, str], ...] = (
    ("6", "Fⁿ = Kⁿ·δ + Cⁿ·δ̇", "the normal spring–dashpot force, δ the overlap"),
    ("8", "Kⁿ = K^{a,n}K^{b,n}/(K^{a,n} + K^{b,n})", "the linear stiffness of a pair"),
    ("9", "Cⁿ = 2ξ·√(m*·Kⁿ)", "the linear damping"),
    ("10", "ξ = −ln ζ / √(π² + ln² ζ)", "the damping ratio from the restitution ζ"),
    ("11", "m* = m_a·m_b/(m_a + m_b)", "the effective mass"),
    ("12", "ΔT = πR·√(ρ/G)/(0.1631ν + 0.8766), G = E/(2(1 + ν))", "the linear contact time (the Rayleigh time)"),
    ("13", "Kⁿ = (4/3)·E*·√(R*·δ)", "the Hertz–Mindlin secant stiffness"),
    ("14", "Cⁿ = ξ·√(5·m*·Kⁿ)", "the Hertz–Mindlin damping"),
    ("15", "E* = K_a·K_b/(K_a + K_b), K = E/(1 − ν²)", "the effective modulus"),
    ("16", "R* = R_a·R_b/(R_a + R_b)", "the effective radius"),
    ("17", "ΔT = 2.9432·B, B = (25γm²/(64·V_rel))^{1/5}", "the Hertz contact time (a fifth root)"),
    ("18", "γ = 9/(16R)·((1 − ν)/G)²", ""),
    ("19", "ζ = V_rel,after / V_rel,before", "the restitution of a simulated collision"),
    ("20", "α = |ζ − ζ_sim| / ζ × 100", "the error in the restitution, %"),
    ("21", "Δt = C_ΔT·ΔT", "the step as a fraction of the contact time"),
    ("22", "Δt = πR√(ρ/G)·(0.3776 + α)/((0.1631ν + 0.8766)·841.25)", "the linear step for an error α"),
    ("23", "Δt = B·(0.3854 + α)/142.049", "the Hertz–Mindlin step for an error α"),
)


def equation(number: str) -> str:
    """The relation of equation ``number`` as written in :data:`EQUATIONS`.

    >>> equation("23")
    'Δt = B·(0.3854 + α)/142.049'
    """
    for numbers, relation, _what in EQUATIONS:
        if numbers == number:
            return relation
    raise KeyError(number)
