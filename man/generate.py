"""Generate man/dtcalc.1 from the click command tree plus the written sections below.

    python man/generate.py > man/dtcalc.1

tests/test_docs.py regenerates the page and compares it byte for byte, so the
committed page cannot drift from the commands.
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from dtcalc import __version__
from dtcalc.cli import all_commands, cli
from dtcalc.errors import ExitStatus
from dtcalc.paper import AUTHORS, CITATION, EQUATIONS, READING_NOTES, TITLE

# Non-ASCII characters used in help texts, as groff escapes; any other one is an error.
ROFF_CHARS = {
    "α": r"\(*a",
    "β": r"\(*b",
    "γ": r"\(*g",
    "δ": r"\(*d",
    "ε": r"\(*e",
    "σ": r"\(*s",
    "τ": r"\(*t",
    "Δ": r"\(*D",
    "ζ": r"\(*z",
    "ξ": r"\(*c",
    "ν": r"\(*n",
    "ρ": r"\(*r",
    "φ": r"\(*f",
    "π": r"\(*p",
    "ω": r"\(*w",
    "η": r"\(*y",
    "µ": r"\(mc",
    "μ": r"\(*m",
    "θ": r"\(*h",
    "ψ": r"\(*q",
    "Ψ": r"\(*Q",
    "₀": r"\d0\u",
    "₁": r"\d1\u",
    "₂": r"\d2\u",
    "°": r"\(de",
    "√": r"\(sr",
    "·": r"\(md",
    "−": r"\-",
    "′": r"\(fm",
    "×": r"\(mu",
    "≤": r"\(<=",
    "≥": r"\(>=",
    "²": r"\(S2",
    "³": r"\(S3",
    "ⁿ": r"\un\d",
    "∞": r"\(if",
    "…": r"\&...",
    "–": r"\(en",
    "—": r"\(em",
    "≈": r"\(~~",
    "‘": r"\(oq",
    "’": r"\(cq",
    "→": r"\(->",
    "±": r"\(+-",
    "∝": r"\(pt",
    "\u0307": "'",  # the combining dot of δ̇ (a time derivative), written as a prime
    "“": r"\(lq",
    "”": r"\(rq",
}


def description() -> str:
    """DESCRIPTION: what dtcalc does, the paper's citation and its equations, from dtcalc.paper."""
    lines = [
        esc(
            "dtcalc tells a DEM engineer which time step to run for an accepted error α (percent) in the "
            "coefficient of restitution, and proves it by simulating the two-particle collision the formulas "
            "were fitted to. It implements"
        ),
        rf"{esc(AUTHORS)}, \fI{esc(TITLE)}\fR (in Persian).",
        ".PP",
        "Equations (numbers as in the paper; SI units):",
    ]
    first = True
    for number, relation, what in EQUATIONS:
        lines.append(f'.IP "eq {number}"' + (" 8" if first else ""))
        lines.append(esc(relation + (f": {what}." if what else ".")))
        first = False
    lines += [
        ".PP",
        esc(
            "How the paper is read where it is ambiguous (the fifth root of eq 17, the Hertz base B for unequal "
            "pairs and walls, the paper's Hertz time against the textbook one, eq 12 for an unequal pair, the "
            "stiffness of the simulated linear contact, walls) is written down, with the reasons, in the "
            f"reading notes, {READING_NOTES} in the source distribution."
        ),
    ]
    return "\n".join(lines)


SIMULATION = r"""
Two bodies approach head-on at relative speed v: no rotation, no tangential force, no gravity. The overlap
\(*d of the relative motion is integrated, m*\(*d'' = \-F(\(*d, \(*d'), with a fixed step.
\fBeuler\fR updates \(*d and \(*d' from the old state (the paper's scheme); \fBsymplectic\-euler\fR updates
\(*d' first; \fBverlet\fR is velocity Verlet as LAMMPS/LIGGGHTS fix nve/sphere (the force uses the
half-step velocity). The bodies start touching, or with \-\-onset\-phase \(*f a gap \(*f\(mdv\(md\(*Dt apart.
Contact ends at the first step with \(*d \(<= 0 (\-\-contact\-end overlap) or as soon as the force would be
attractive (\-\-contact\-end force). \(*z\dsim\u = \-\(*d'\dend\u/v (eq 19); \(*a = |\(*z \- \(*z\dsim\u|/\(*z\(mu100 (eq 20).
"""


def units_section() -> str:
    """UNITS, from the table of dtcalc.units."""
    from dtcalc.units import UNITS

    names = {
        "length": "lengths",
        "pressure": "moduli",
        "density": "densities",
        "velocity": "velocities",
        "time": "times",
        "stiffness": "stiffness",
    }
    kinds = "; ".join(f"{names[k]} {', '.join(UNITS[k])}" for k in names)
    return esc(
        f"Numbers are SI. A unit suffix is accepted: {kinds}; the error 5 or 5% (percent always). "
        "A plain modulus below 100 kPa or an error below 0.1 % is accepted with a warning: a unit "
        "is probably missing."
    )


ENVIRONMENT = [
    ("DTCALC_QUIET", "Set to 1 to silence warnings, as --quiet does (for scripts)."),
    (
        "DTCALC_WORKERS",
        "Worker processes that share out a large round of collisions (check with friction); default one per "
        "core, at most 8; 1 runs everything in the one process. The numbers do not depend on it.",
    ),
    ("COLUMNS", "The width tables are drawn at; default: the terminal's, or 80 columns when stdout is not a terminal."),
    ("NO_COLOR", "When set, tables are drawn without colour even on a terminal."),
    (
        "OPENBLAS_NUM_THREADS",
        "Threads of numpy's BLAS; dtcalc sets 1 (and OMP_NUM_THREADS, MKL_NUM_THREADS) unless given: its arrays "
        "are elementwise, and numpy then starts faster.",
    ),
    (
        "_DTCALC_COMPLETE",
        'Shell completion through click: add eval "$(_DTCALC_COMPLETE=bash_source dtcalc)" to ~/.bashrc '
        "(zsh_source, fish_source for the other shells).",
    ),
]

FORMATS = r"""
.TP
.B table
(default) a table of inputs, derived quantities (G, m*, R*, E*, \(*c), the contact time, C\d\(*DT\u,
steps per contact and \(*Dt in \(mcs, with the equation used. No colour codes when stdout is not a terminal.
.TP
.B json
every field in SI units under snake_case keys (dt, contact_time, c_dt, ...). A key, once released, stays;
a renamed key is printed under its old name too, with the same value, for at least one release
(deprecated: verify's alpha_sim_max and alpha_target, solve's alpha_target; use alpha_sim and error).
.TP
.B csv
a header line and one row of the same fields (compare, fit, oblique, check and scale: one row per
criterion, point, angle, pair or model, one value per cell).
.TP
.B value
the step in seconds alone, every digit, for DT=$(dtcalc ... \-\-format value); verify prints \(*a\dsim\u (%),
oblique the worst judged error max(\(*a, \(*a_t) over its angles (%), check the recommended step (s).
.TP
.B lammps
a "timestep" line for a LAMMPS or LIGGGHTS input deck; for linear and hertz its comment says that the
paper's step is explicit Euler's and names dtcalc solve for velocity Verlet.
"""

# (what it shows, the command, its exit status, a number the caption claims that the output must show);
# tests/test_docs.py runs every one of them and checks both.
EXAMPLES = [
    (
        "LAMMPS' damping tsuji runs a deck's e = 0.6 as 0.699: a step judged against the restitution it gives:",
        "dtcalc verify hertz -r 3cm -v 0.5 --damping tsuji --restitution 0.6 --dt 20us --integrator verlet "
        "--format json",
        0,
        '"restitution_converged": 0.698',
    ),
    (
        "The step to write for a LAMMPS gran/hertz/history law (kn 2e9 Pa, \u03b3n 1e5 1/(m\u00b7s)): the recommended "
        "one, 0.4 \u00d7 the Rayleigh time here (--step accuracy: the largest within 5 %, 0.36 ms):",
        "dtcalc solve hertz -r 3cm -v 0.5 --stiffness 2e9 --damping viscoelastic --damping-coefficient 1e5 "
        "--format lammps",
        0,
        "timestep 1.28",
    ),
    (
        "The Hertz\u2013Mindlin step for 3 cm steel balls at 0.5 m/s and 5 % error (the paper's 2.3426 \u00b5s):",
        "dtcalc hertz --radius 3cm --velocity 0.5 --error 5",
        0,
        "2.34259",
    ),
    (
        "The same step in seconds alone, for a shell variable:",
        "dtcalc hertz -r 0.03 -v 0.5 --format value",
        0,
        "2.34258",
    ),
    (
        "The linear spring\u2013dashpot step (the paper's 0.20486 \u00b5s) as a LAMMPS input line:",
        "dtcalc linear --radius 0.03 --error 5 --format lammps",
        0,
        "timestep 2.0486",
    ),
    (
        "A 3 cm ball against a rigid wall (R* = R = 0.03 m):",
        "dtcalc hertz -r 3cm -v 2 --wall --format json",
        0,
        '"effective_radius": 0.03,',
    ),
    (
        "Check the paper's step by simulating the collision (explicit Euler: 6.39 %, exit status 1):",
        "dtcalc verify hertz -r 3cm -v 0.5 --error 5 --format value",
        1,
        "6.387",
    ),
    (
        "The same step for velocity Verlet over 64 contact onsets (within 5 %):",
        "dtcalc verify hertz -r 3cm -v 0.5 --integrator verlet --onset-phases 64 --format json",
        0,
        '"passed": true',
    ),
    (
        "The largest step that keeps velocity Verlet within 5 % (34.4 \u00b5s, 1.07 \u00d7 the Rayleigh time: it warns "
        "and recommends 0.4 T_R beside it):",
        "dtcalc solve hertz -r 3cm -v 0.5 --error 5 --format value --step accuracy",
        0,
        "3.43",
    ),
    (
        "Redo the paper's fit with velocity Verlet (it warns: not a straight line):",
        "dtcalc fit hertz -r 3cm -v 0.5 --integrator verlet --format json",
        0,
        '"r2": 0.5',
    ),
    (
        "The data of the paper's figure 7 as CSV (the ratio falls from 11.43 to 6.28):",
        "dtcalc figure 7",
        0,
        "0.5,11.434",
    ),
    (
        "Every peer's criterion for the same balls, and how a 2 \u00b5s step fares in each:",
        "dtcalc compare -r 3cm -v 0.5 --dt 2us --format csv",
        0,
        "Yade PWaveTimeStep",
    ),
    ("The paper's scale-up from 5 cm to 1 m (\u00d720):", "dtcalc scale -r 5cm --to-radius 1m", 0, "\u00d720"),
    (
        "An oblique, frictional impact at the paper's step: the spin is 2.7 % off (the tangential impulse 0.17 % of "
        "μJ_n) while the normal error is 0.15 %:",
        "dtcalc verify hertz -r 3cm -v 0.5 --angle 10 --friction 0.3 --integrator verlet --format json",
        0,
        '"spin_error": 2.70',
    ),
    (
        "Judge the step of a LIGGGHTS deck for every pair of classes and walls (with the deck's friction, judged by "
        "the rebound of each collision, its 2 µs step is within 5 %):",
        "dtcalc check tests/decks/mill.liggghts --format json",
        0,
        '"passed": true',
    ),
    (
        "Steps for a table of particle classes: the paper's, the accuracy step for velocity Verlet (solved) and the "
        "recommended one, capped at 0.4 × the Rayleigh time (the smallest recommended step governs):",
        "dtcalc batch man/example-classes.csv",
        0,
        "contact_time,dt,c_dt",
    ),
]

SEE_ALSO = (
    "{citation}"
    + r"""
.PP
.BR lmp (1)
(LAMMPS: pair_style granular, fix nve/sphere); LIGGGHTS, fix check/timestep/gran; EDEM, the Rayleigh time
step; MercuryDPM, Yade PWaveTimeStep.
.PP
The README of dtcalc and, in its source distribution, docs/: one page a command (docs/commands/), the reading
notes (docs/reading\-notes.md), the validation and the Python API.
"""
)


def accuracy_section() -> str:
    """HOW GOOD IS THE PAPER'S STEP?, with numbers computed by verify and solve (never typed in)."""
    from dtcalc import Body, Pair
    from dtcalc.studies import solve, verify

    pair = Pair(Body(radius=0.03))
    lines = [
        "For the paper's case (Table 1, R = 3 cm, v = 0.5 m/s, touching start, overlap end), the simulated "
        "error at the paper's 5 % steps is:"
    ]
    for model, label in (("hertz", "Hertz–Mindlin, eq 23"), ("linear", "linear, eq 22")):
        check = verify(model, pair, velocity=0.5, error=5)
        a = check.alpha_by_integrator
        lines.append(
            f".IP \\(bu 2\n{esc(label)}, \\(*Dt = {check.dt * 1e6:.5g} \\(mcs: euler "
            f"{a['euler']:.3f} %, symplectic\\-euler {a['symplectic-euler']:.4f} %, verlet {a['verlet']:.4f} %."
        )
    lines.append(".PP")
    checks = {model: verify(model, pair, velocity=0.5, error=5).alpha_by_integrator for model in ("hertz", "linear")}
    ratios = {model: a["euler"] / a["verlet"] for model, a in checks.items()}
    lines.append(
        esc(
            "So the paper's errors are those of explicit Euler, and even there its fit is off. Velocity Verlet, "
            f"the integrator of LAMMPS, LIGGGHTS and MercuryDPM, has errors {ratios['hertz']:.0f} times smaller "
            f"(Hertz–Mindlin) and {ratios['linear']:.0f} times smaller (linear) at the same step, so it allows a much "
            "larger step for the same error; solve finds it (worst of 64 contact onsets):"
        )
    )
    for model, label in (("hertz", "Hertz–Mindlin"), ("linear", "linear")):
        found = solve(model, pair, velocity=0.5, error=5)
        lines.append(
            f".IP \\(bu 2\n{esc(label)}: \\(*Dt = {found.dt * 1e6:.4g} \\(mcs within 5 % for verlet, "
            f"{found.ratio_to_paper:.1f} \\(mu the paper's step (C\\d\\(*DT\\u = {found.c_dt:.4f})."
        )
    lines.append(".PP")
    lines.append(
        esc(
            "The integrators: euler updates position and velocity from the old state (the paper's eqs 1-4); "
            "symplectic-euler updates the velocity first; verlet is velocity Verlet with the force taken at the "
            "half-step velocity, as fix nve/sphere. The contact ends: overlap (default) ends the contact when the "
            "overlap returns to 0, and the dashpot pulls slightly before that; force ends it as soon as the force "
            "would be attractive (LIGGGHTS limitForce), which raises the rebound."
        )
    )
    return "\n".join(lines)


def laws_section() -> str:
    """CONTACT LAWS, with numbers computed at generation (never typed in)."""
    from dtcalc import Body, Pair
    from dtcalc.models import Parts
    from dtcalc.studies import verify

    pair = Pair(Body(radius=0.03))
    given = {e: verify("hertz", pair, velocity=0.5, restitution=e, dt=2e-7, integrator="verlet",
                       parts=Parts(damping="tsuji")).paper.restitution for e in (0.6, 0.75)}  # fmt: skip
    lines = [
        esc(
            "verify and solve run every law LAMMPS and LIGGGHTS decks use, built from parts as the engines compose "
            "them: the model argument names the normal part (linear, hertz, dmt, jkr), --damping its dashpot "
            "(restitution: the paper's eqs 9 and 14; LAMMPS granular's velocity, mass_velocity, viscoelastic, "
            "tsuji) with --damping-coefficient, --surface-energy the \u03b3 of dmt and jkr, --cohesion sjkr with "
            "--cohesion-energy-density. LAMMPS gran/hooke/history is linear --stiffness kn --damping mass_velocity "
            "--damping-coefficient \u03b3n; gran/hertz/history is hertz --stiffness kn --damping viscoelastic."
        ).replace("\\u03b3", "\\(*g"),
        ".PP",
        esc(
            "Where the paper fitted no step, verify needs --dt and solve scans against the law's undamped contact "
            "duration; the restitution is an output of the coefficients, so \u03b1 is judged against the "
            "restitution of the same collision converged in the step (restitution_converged). LAMMPS' tsuji "
            f"damping, for example, runs e = 0.6 as {given[0.6]:.3f} and e = 0.75 as {given[0.75]:.3f} "
            "(steel balls, 0.5 m/s). A cohesive contact that does not end has stuck and is said to (exit status 3). "
            "Each law is pinned to a two-particle run of its engine in the test suite."
        ).replace("\\u03b1", "\\(*a"),
    ]
    return "\n".join(lines)


def oblique_section() -> str:
    """OBLIQUE IMPACTS, with numbers computed by verify at generation."""
    from dtcalc import Body, Pair
    from dtcalc.studies import Obliquity, solve, verify

    pair = Pair(Body(radius=0.03))
    normal_only = solve("hertz", pair, velocity=0.5, error=5)
    lines = [
        esc(
            "With --friction the whole Hertz–Mindlin contact is simulated (friction, rotation, spin) and a step is "
            "judged also by the tangential error α_t = |J_t − J_t,ref|/(μ|J_n,ref|): the error of the tangential "
            "impulse on the scale of what friction can do in that collision (in gross sliding |J_t| = μ|J_n|), "
            "against the same collision converged in the step. It stays bounded head-on, where the impulse vanishes, "
            "and equals (2/7)·100·|ΔΨ₂| of the normalised recoil of the oblique-impact benchmarks. The relative error "
            "of the impulse, the error of the spin each ball leaves with, is reported as spin_error and not judged. "
            "The verdict is max(α, α_t). For the paper's steel balls, μ = 0.3, velocity Verlet, touching start:"
        )
    ]
    for dt, what in ((None, "the paper's step"), (normal_only.dt, "the normal-only step of solve")):
        for angle in (10.0, 20.0):
            check = verify(
                "hertz", pair, velocity=0.5, dt=dt, integrator="verlet", obliquity=Obliquity(angle=angle, friction=0.3)
            )
            lines.append(
                f".IP \\(bu 2\n{esc(what)}, \\(*Dt = {check.dt * 1e6:.3g} \\(mcs, "
                f"\\(*h = {angle:g}\\(de: \\(*a = {check.alpha_sim:.2f} %, "
                f"\\(*a\\dt\\u = {check.alpha_tangential:.2f} %, spin error {check.oblique.spin_error:.1f} %."
            )
    lines.append(".PP")
    lines.append(
        esc(
            "The default tangential law is LIGGGHTS' tangential history (EDEM's no-slip); --sliding lammps is LAMMPS' "
            "pair granular tangential mindlin. The normal runs from a to b and follows the line of centres; spins are "
            "about z = n × t; velocities after are in the centre-of-mass frame. solve --friction judges the worst over "
            "the onset phases and the impact angles (--angles) and names the angle that governs; dtcalc oblique tabulates "
            "one step over the angles beside the converged collision and the rigid-body Coulomb limit. When the "
            "converged collision is not found (its last halvings differ by over 1 % of μJ_n, as LAMMPS' mindlin rule "
            "does at some steps), verify says so, reports α_t as null and exits 3."
        )
    )
    return "\n".join(lines)


CHECK = r"""
dtcalc check reads a LIGGGHTS or LAMMPS input deck and judges its timestep for every pair of particle
classes (a type with one radius; a continuous distribution at its smallest radius, or \(*m \- 3\(*s) and every
class\-wall pair, with the pair law exactly as that engine defines it for the deck.
.PP
Units: si; cgs, converted completely on reading; lj, judged in the deck's own units (a collision is the same in
any consistent units): times are printed in \(*t, lengths in \(*s. A deck without a units command is an lj deck,
the engines' default, and check says so. Other unit styles are refused.
.PP
Read: lines, & continuation, # comments and quotes ("...", '...' and triple quotes) as the engines read them; include;
variable equal|index|string|loop|world|universe (the first value), ${NAME}, $x and $(...) (a grammar of its own,
never eval); \-\-var NAME VALUE defines a variable as lmp \-var does; atom and python variables are skipped
unless a read command uses one; timestep; LIGGGHTS fix property/global, pair_style gran model hertz|hooke (with
cohesion sjkr and rolling_friction read), particletemplate/sphere, particledistribution/discrete, insertion
velocities, wall/gran primitive and mesh walls, move/mesh, freeze, gravity, check/timestep/gran; LAMMPS pair_style
granular (every normal, damping, tangential, rolling and twisting model), gran/hooke, gran/hooke/history,
gran/hertz/history, hybrid with one granular sub-style, fix wall/gran and wall/gran/region, create_atoms with set,
fix pour, read_data (atom styles sphere and granular, with velocities) and read_restart (its binary particles not
read). Each law is run as its engine defines it (CONTACT LAWS).
.PP
Friction is judged wherever the deck gives a friction coefficient (\-\-no\-friction: the normal half alone;
\-\-friction\-from\-deck is accepted and ignored): \(*a\dt\u over impact angles 5\-85\(de, pairs that share their
dimensionless collision sharing one simulation. The recommended step is the smallest of the pairs' accuracy steps,
capped at F \(mu the Rayleigh time (\-\-rayleigh\-limit; default the deck's own check/timestep/gran fraction,
else 0.4; none: no cap), the pairs' stability limit and the neighbour skin test (2vDt below the skin); it is
checked again, and lowered 0.5 % at a time until every pair passes at it. JSON: dt_accuracy, dt_recommended
(= recommended_dt), rayleigh_limit, limit (accuracy, rayleigh, stability or skin) and recheck.
.PP
Ignored and listed in one summary line: material properties of other models (heat, wear, unused cohesion),
output, computes, regions, neighbour lists, runs, integration fixes, heat transfer, CFD hooks. Warned about: a
command in neither list (\-\-strict refuses it), a Young's modulus above 1e9 Pa without hard_particles yes,
and a neighbour skin below 2\(mu v \(mu \(*Dt (LIGGGHTS check/timestep/gran).
.PP
Refused, in one line naming the file, the line and the construct (exit status 2): a short or malformed line;
non-spherical particles, rigid molecules, multisphere clumps, surface multicontact, hooke/hysteresis, sizes
that change during the run; an include that is not a deck on its own or is missing, a malformed matrix, a
variable defined through itself, an overlong line, a binary file.
"""


def paper_setting_section() -> str:
    """FOR WHICH COLLISION DO EQS 22 AND 23 HOLD?, with numbers computed by verify and fit."""
    from dtcalc import Body, Pair
    from dtcalc.studies import fit, verify

    pair = Pair(Body(radius=0.03))
    lines = [
        esc(
            "The paper's lines do not come out for two free equal balls, but they do when its masses are mixed as "
            "its printed formulas suggest (eq 17 is written with the particle mass m). --paper-setting simulates "
            "that presumed collision at the free pair's step: for Hertz-Mindlin one ball against a fixed equal "
            "ball (m* = m); for the linear model the stiffness from the eq 12 time with the full mass. With "
            "explicit Euler, at the paper's 5 % steps, and the lines fitted over its default sweep:"
        )
    ]
    for model, label in (("hertz", "Hertz–Mindlin"), ("linear", "linear")):
        free, setting = (verify(model, pair, velocity=0.5, paper_setting=s).alpha_sim for s in (False, True))
        free_fit, setting_fit = (fit(model, pair, velocity=0.5, paper_setting=s) for s in (False, True))
        lines.append(
            f".IP \\(bu 2\n{esc(label)}: free pair {free:.2f} %, the paper's setting {setting:.2f} %; lines "
            f"{esc(_line_text(free_fit))} and {esc(_line_text(setting_fit))} against the paper's "
            f"{esc(_line_text(free_fit, paper=True))}."
        )
    lines.append(".PP")
    lines.append(
        esc(
            "--fixed-b holds body b fixed (its own radius and material, infinite mass) in every relation. "
            "benchmarks/paper_sweeps.py in the source studies which sweeps the paper's constants are consistent "
            "with; the reading notes give its findings (docs/reading-notes.md, For which collision do eqs 22 and 23 hold?)."
        )
    )
    return "\n".join(lines)


def _line_text(result, paper: bool = False) -> str:
    slope, intercept = (result.paper_slope, result.paper_intercept) if paper else (result.slope, result.intercept)
    return f"α = {slope:.1f}·C − {abs(intercept):.3f}" if intercept < 0 else f"α = {slope:.1f}·C + {intercept:.3f}"


def esc(text: str) -> str:
    r"""Escape plain text for roff: backslashes, hyphens, leading dots, and the non-ASCII characters above."""
    out = []
    for ch in text.replace("\\", r"\e"):
        if ch == "-":
            out.append(r"\-")
        elif ord(ch) < 128:
            out.append(ch)
        elif ch in ROFF_CHARS:
            out.append(ROFF_CHARS[ch])
        else:
            raise ValueError(f"no roff escape for {ch!r} (U+{ord(ch):04X}); add it to ROFF_CHARS")
    line = "".join(out)
    return "\n".join((r"\&" + part if part[:1] in (".", "'") else part) for part in line.split("\n"))


def paragraphs(text: str) -> list[str]:
    return [" ".join(p.split()) for p in text.strip().split("\n\n") if p.strip()]


def option_lines(command: click.Command, ctx: click.Context) -> list[str]:
    lines = []
    for param in command.params:  # not get_params(): click caches the help option per context
        if getattr(param, "hidden", False) or isinstance(param, click.Argument):
            continue
        names = ", ".join(rf"\fB{esc(n)}\fR" for n in param.opts + param.secondary_opts)
        metavar = ""
        if not getattr(param, "is_flag", False):
            if isinstance(param.type, click.Choice):
                metavar = "[" + "|".join(param.type.choices) + "]"
            else:
                metavar = param.make_metavar(ctx) if _takes_ctx(param) else param.make_metavar()
            metavar = rf" \fI{esc(metavar)}\fR"
        lines.append(".TP")
        lines.append(names + metavar)
        text = getattr(param, "help", "") or ""
        if getattr(param, "show_default", False) and param.default is not None and not getattr(param, "is_flag", False):
            shown = getattr(param, "_shown_default", "")  # a quantity's default with its unit, as help shows it
            text += (
                f" Default: {shown}."
                if shown
                else f" Default: {param.default:g}."
                if isinstance(param.default, float)
                else f" Default: {param.default}."
            )
        if getattr(param, "required", False):
            text += " Required."
        lines.append(esc(text))
    lines += [".TP", r"\fB\-h\fR, \fB\-\-help\fR", "Show this message and exit."]
    return lines


def _takes_ctx(param) -> bool:
    import inspect

    return "ctx" in inspect.signature(param.make_metavar).parameters


def command_section(name: str, command: click.Command, parent: click.Context) -> list[str]:
    ctx = click.Context(command, info_name=name, parent=parent)
    usage = " ".join(command.collect_usage_pieces(ctx))
    lines = [f".SS dtcalc {esc(name)} {esc(usage)}"]
    for i, para in enumerate(paragraphs(command.help or "")):
        if i:
            lines.append(".PP")
        lines.append(esc(para))
    lines.extend(option_lines(command, ctx))
    return lines


def manpage() -> str:
    root = click.Context(cli, info_name="dtcalc", **cli.context_settings)
    commands = all_commands()
    names = list(commands)
    lines = [
        r".\" Generated by man/generate.py from the dtcalc command tree; do not edit by hand.",
        rf'.TH DTCALC 1 "" "dtcalc {__version__}" "User Commands"',
        ".SH NAME",
        r"dtcalc \- DEM time steps from the accepted error in the coefficient of restitution",
        ".SH SYNOPSIS",
    ]
    for name in names:
        ctx = click.Context(commands[name], info_name=name, parent=root)
        lines.append(rf"\fBdtcalc {esc(name)}\fR {esc(' '.join(commands[name].collect_usage_pieces(ctx)))}")
        lines.append(".br")
    lines.append(r"\fBdtcalc\fR [\fB\-\-version\fR] [\fB\-\-help\fR]")
    lines += [".SH DESCRIPTION", description()]
    lines += [".SH COMMANDS"]
    for name in names:
        lines += command_section(name, commands[name], root)
    lines += [".SH THE COLLISION SIMULATION", SIMULATION.strip()]
    lines += [".SH HOW GOOD IS THE PAPER'S STEP?", accuracy_section()]
    lines += [".SH FOR WHICH COLLISION DO EQS 22 AND 23 HOLD?", paper_setting_section()]
    lines += [".SH OBLIQUE IMPACTS", oblique_section()]
    lines += [".SH CONTACT LAWS", laws_section()]
    lines += [".SH CHECKING AN INPUT DECK", CHECK.strip()]
    lines += [".SH UNITS", units_section()]
    lines += [".SH OUTPUT FORMATS", FORMATS.strip()]
    lines += [".SH EXIT STATUS"]
    for status in ExitStatus:
        lines += [".TP", f".B {int(status)}", esc(status.description)]
    lines += [".SH ENVIRONMENT"]
    for name, text in ENVIRONMENT:
        lines += [".TP", f".B {esc(name)}", esc(text)]
    lines += [".SH EXAMPLES"]
    for text, command, _status, _claim in EXAMPLES:
        lines += [".PP", esc(text), ".RS", ".nf", rf"\fB{esc(command)}\fR", ".fi", ".RE"]
    lines += [".SH SEE ALSO", SEE_ALSO.strip().replace("{citation}", esc(CITATION))]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(manpage())
