"""What every output field is: its label (a one-line meaning, which tables print), symbol, SI unit
and the unit tables show it in. (The records' fields as plain dicts are the records' own
``as_dict``, in the core.)

One home for names and units, used by every output format. Every key any command prints in its
JSON has an entry here (tests/test_fields.py runs the commands and checks): a top-level key by
its name, a nested one by its name too, or as ``parent.key`` where the name alone would mean
something else. A map whose keys are data (model names, quantities) says so in ``keys``.
"""

from __future__ import annotations

from .._record import Record


class Field(Record):
    """One output quantity: ``label`` (what it is, in a line: the table's row), ``symbol``, ``unit`` (SI;
    JSON and CSV carry SI), ``shown_in`` (the unit a table shows it in; default ``unit``), for a map
    whose keys are names rather than fields (a model, a quantity) ``keys``, what those names are, and
    ``meaning`` where the label reads right only beside its neighbours in a table."""

    _fields = ("label", "symbol", "unit", "shown_in", "keys", "meaning")
    __slots__ = _fields

    def __init__(self, label, symbol="", unit="", shown_in=None, keys=None, meaning=None):
        # two hundred of these are made at every start-up: set directly, without Record's checks
        set_field = object.__setattr__
        for name, value in zip(self._fields, (label, symbol, unit, shown_in, keys, meaning), strict=True):
            set_field(self, name, value)

    @property
    def table_unit(self) -> str:
        return self.shown_in or self.unit

    @property
    def table_factor(self) -> float:
        """What a value in ``unit`` is multiplied by to be in ``table_unit``."""
        return 1.0 if self.shown_in is None else TABLE_UNITS[self.unit, self.shown_in]


# (SI unit, the unit a table shows) -> the factor from the one to the other
TABLE_UNITS = {
    ("m", "mm"): 1e3,
    ("m", "µm"): 1e6,
    ("s", "µs"): 1e6,
    ("Pa", "GPa"): 1e-9,
    ("kg/m3", "kg/m³"): 1.0,
    ("J/m2", "J/m²"): 1.0,
    ("J/m3", "J/m³"): 1.0,
}

# the unit an lj deck (judged in its own units) shows in place of the SI one
LJ_UNITS = {"s": "τ", "m/s": "σ/τ", "m": "σ", "N": "ε/σ"}

FIELDS: dict[str, Field] = {
    "model": Field("contact model"),
    "radius": Field("radius of body a", "R", "m", "mm"),
    "density": Field("density of body a", "ρ", "kg/m3", "kg/m³"),
    "youngs": Field("Young's modulus of body a", "E", "Pa", "GPa"),
    "poisson": Field("Poisson's ratio of body a", "ν"),
    "wall": Field("body b is a flat wall"),
    "fixed_b": Field("body b is held fixed"),
    "radius_b": Field("radius of body b", "R_b", "m", "mm"),
    "density_b": Field("density of body b", "ρ_b", "kg/m3", "kg/m³"),
    "youngs_b": Field("Young's modulus of body b", "E_b", "Pa", "GPa"),
    "poisson_b": Field("Poisson's ratio of body b", "ν_b"),
    "restitution": Field("coefficient of restitution", "ζ"),
    "velocity": Field("relative impact velocity", "v", "m/s"),
    "angle": Field("impact angle from the normal", "θ", "°"),
    "velocity_normal": Field("normal impact velocity v·cos θ", "v_n", "m/s"),
    "error": Field("accepted error in ζ (the target)", "α", "%"),
    "shear_modulus": Field("shear modulus of body a", "G", "Pa", "GPa"),
    "mass": Field("mass of body a", "m", "kg"),
    "effective_mass": Field("effective mass (eq 11)", "m*", "kg"),
    "effective_radius": Field("effective radius (eq 16)", "R*", "m", "mm"),
    "effective_modulus": Field("effective modulus (eq 15)", "E*", "Pa", "GPa"),
    "damping_ratio": Field("damping ratio (eq 10)", "ξ"),
    "contact_time": Field("contact time", "ΔT", "s", "µs"),
    "contact_time_equation": Field("contact time from", meaning="the equation the contact time comes from"),
    "c_dt": Field("contact time fraction Δt/ΔT", "C_ΔT"),
    "steps_per_contact": Field("steps per contact ΔT/Δt"),
    "dt": Field("time step", "Δt", "s", "µs"),
    "equation": Field("time step from", meaning="the equation the time step comes from"),
    # verify / solve
    "integrator": Field("integrator"),
    "contact_end": Field("contact end"),
    "stiffness": Field("normal stiffness (linear, effective)", "Kⁿ", "N/m"),
    "hertz_stiffness": Field("Hertz coefficient k of Fⁿ = k·δ^{3/2}", "k", "N/m^1.5"),
    "damping": Field("normal damping coefficient", "Cⁿ", "N·s/m"),
    # the parts of a law the paper did not fit
    "law": Field("contact law (normal part)"),
    "damping_model": Field("normal damping model"),
    "damping_coefficient": Field("damping coefficient as the engine takes it", "η"),
    "damping_exponent": Field("damping grows as δ^q", "q"),
    "surface_energy": Field("surface energy (DMT, JKR)", "γ", "J/m2", "J/m²"),
    "cohesion": Field("cohesion part"),
    "cohesion_energy_density": Field("cohesion energy density (sjkr)", "k_c", "J/m3", "J/m³"),
    "restitution_converged": Field("restitution of the converged collision", "e_ref"),
    "restitution_agreement": Field(
        "its change from twice the reference step",
        meaning="change of the converged restitution from a run at twice its step",
    ),
    "onset_phases": Field("onset phases simulated", "N_φ"),
    "onset_phase": Field("onset phase", "φ"),
    "restitution_sim": Field("simulated restitution (eq 19)", "ζ_sim"),
    "alpha_sim": Field("simulated error (eq 20), worst phase", "α_sim", "%"),
    "alpha_sim_mean": Field("simulated error, mean over phases", "", "%"),
    "alpha_predicted": Field("error the paper predicts at this step", "", "%"),
    "steps_in_contact": Field("steps in contact"),
    "contact_duration": Field("simulated contact duration", "", "s", "µs"),
    "peak_overlap": Field(
        "peak overlap, largest over phases", "δ_max", "m", "µm",
        meaning="peak overlap of the collision simulated at the step, the largest over the onset phases (oblique: "
        "and over the angles); null where the step is unstable",
    ),
    "peak_overlap_fraction": Field("peak overlap over the effective radius", "δ/R*",
                                   meaning="peak_overlap as a fraction of the effective radius R*"),
    "peak_normal_force": Field(
        "peak normal force, largest over phases", "F_max", "N",
        meaning="largest normal force (spring and dashpot) of the collision simulated at the step, over the onset "
        "phases (oblique: and over the angles); null where the step is unstable",
    ),
    "peak_angle": Field("the impact angle of the largest peak overlap (the most nearly head-on)", "", "°"),
    "angles.peak_overlap": Field("peak overlap at this angle, largest over the onset phases", "δ_max", "m", "µm"),
    "angles.peak_normal_force": Field("peak normal force at this angle, largest over the onset phases", "F_max", "N"),
    "pairs.peak_overlap": Field(
        "peak overlap of the pair's head-on collision at the impact speed and the deck's step, largest over the "
        "onsets (an lj deck: σ); null where it sticks or the step is unstable", "δ_max", "m", "µm",
    ),
    "pairs.peak_normal_force": Field(
        "peak normal force of that collision, spring and dashpot (an lj deck: ε/σ)", "F_max", "N"
    ),
    "governing.peak_overlap": Field("as pairs.peak_overlap, for the governing pair", "δ_max", "m", "µm"),
    "governing.peak_normal_force": Field("as pairs.peak_normal_force, for the governing pair", "F_max", "N"),
    "tolerance": Field("tolerance on the prediction", "T", "%"),
    "passed": Field("α_sim within the target"),
    "confirmed": Field("prediction confirmed |α_sim − predicted| ≤ T"),
    "dt_exceeds": Field("nearest larger step that exceeds the target", "", "s", "µs"),
    "dt_paper": Field("the paper's step (eq 22/23)", "", "s", "µs"),
    "ratio_to_paper": Field("Δt / paper's step"),
    "alpha_paper_step": Field("simulated error at the paper's step", "", "%"),
    "stability_limit": Field("stability limit of the contact", "Δt_crit", "s", "µs"),
    "stable": Field("step below the stability limit"),
    "stability_fraction": Field("Δt / stability limit"),
    "rayleigh_time": Field("Rayleigh time (eq 12)", "T_R", "s", "µs"),
    "rayleigh_fraction": Field("Δt / Rayleigh time"),
    "alpha_sim_exceeds": Field("simulated error there", "", "%", meaning="simulated error at dt_exceeds, worst phase"),
    "time": Field("time the criterion is based on", "", "s", "µs"),
    "step": Field("step of the criterion", "", "s", "µs"),
    "alpha_sim_max": Field("deprecated name of alpha_sim (renamed in 0.2.0)", "", "%"),
    "alpha_target": Field("deprecated name of error (renamed in 0.2.0)", "", "%"),
    "paper_setting": Field("the paper's presumed collision simulated (--paper-setting)"),
    "alpha_euler": Field("simulated error at this step, explicit Euler, worst phase", "α_sim", "%"),
    "alpha_symplectic_euler": Field("simulated error at this step, symplectic Euler, worst phase", "α_sim", "%"),
    "alpha_verlet": Field("simulated error at this step, velocity Verlet, worst phase", "α_sim", "%"),
    # the step solved, and the step recommended
    "c_min": Field("smallest C_ΔT of the scan", "", ""),
    "c_max": Field("largest C_ΔT of the scan", "", ""),
    "grid_points": Field("steps of the scan grid"),
    "grid_ratio": Field("ratio of neighbouring steps of the scan grid"),
    "grid_spacing": Field("scan grid spacing in Δt", "", "%"),  # tables only: 100·(grid_ratio − 1)
    "scan_start": Field("every grid step from here up to Δt is within the target", "", "s", "µs"),
    "dt_accuracy": Field("the accuracy step: the largest within the target", "", "s", "µs"),
    "dt_recommended": Field("recommended step min(Δt, F·T_R, stability limit)", "", "s", "µs"),
    "recommended_dt": Field("recommended step (the same as dt_recommended)", "", "s", "µs"),
    "rayleigh_limit": Field("Rayleigh cap F (--rayleigh-limit)", "F"),
    "limit": Field("what governs the recommended step: accuracy, rayleigh, stability, tangential_stability or skin"),
    "limits": Field("the step each limit allows"),
    "limits.accuracy": Field("the accuracy step of the governing pair", "", "s", "µs"),
    "limits.rayleigh": Field("the Rayleigh cap F·T_R", "", "s", "µs"),
    "limits.stability": Field("the smallest stability limit", "", "s", "µs"),
    "limits.skin": Field("the neighbour skin test's step skin/(2v)", "", "s", "µs"),
    # the tangential response (friction, rotation)
    "friction": Field("friction", "μ"),
    "sliding": Field("tangential law"),
    "spin_a_before": Field("spin of body a before", "", "rad/s"),
    "spin_b_before": Field("spin of body b before", "", "rad/s"),
    "tangential_judged": Field("the tangential response judged"),
    "alpha_tangential": Field("tangential error, worst phase", "α_t", "%"),
    "alpha_tangential_mean": Field("tangential error, mean over phases", "", "%"),
    "alpha_tangential_euler": Field("tangential error at this step, explicit Euler", "α_t", "%"),
    "alpha_tangential_symplectic_euler": Field("tangential error at this step, symplectic Euler", "α_t", "%"),
    "alpha_tangential_verlet": Field("tangential error at this step, velocity Verlet", "α_t", "%"),
    "alpha_judged": Field("judged error max(α, ε)", "", "%"),
    "rebound_error": Field("rebound error |Δv′|/|v′|, worst phase", "ε", "%"),
    "rebound_error_mean": Field("rebound error, mean over phases", "", "%"),
    "tangential_criterion": Field("tangential response judged by: rebound (ε) or coulomb (α_t)"),
    "governing_measure": Field("governing error: normal (α), rebound (ε) or coulomb (α_t)"),
    "reference_rebound_agreement": Field("last two halvings' difference of v′, as a fraction of |v′|"),
    "alpha_eq20": Field("error of the normal restitution against the given ζ (eq 20)", "", "%"),
    "alpha": Field("error of the normal restitution", "α", "%"),
    "angles.alpha": Field("error of the normal restitution against the converged collision's", "α", "%"),
    "pairs.alpha": Field(
        "error of the restitution at the deck's step, worst onset (eq 20; a deck's own law: against its converged "
        "restitution)",
        "α",
        "%",
    ),
    "governing.alpha": Field("as pairs.alpha, for the governing pair", "α", "%"),
    "pairs.alpha_tangential": Field("tangential error at the deck's step, worst over 5–85° and onsets", "α_t", "%"),
    "governing.alpha_tangential": Field("as pairs.alpha_tangential, for the governing pair", "α_t", "%"),
    "pairs.rebound_error": Field("rebound error at the deck's step, worst over 5–85° and onsets", "ε", "%"),
    "governing.rebound_error": Field("as pairs.rebound_error, for the governing pair", "ε", "%"),
    "spin_error": Field("spin error |ΔJ_t|/|J_t| (not judged)", "", "%"),
    "spin_error_small_impulse": Field("the tangential impulse is under 10 % of μ·|J_n|"),
    "normal_impulse_ref": Field("normal impulse on a, converged", "J_n", "N·s"),
    "tangential_impulse": Field("tangential impulse on a along t₀", "", "N·s"),
    "tangential_impulse_ref": Field("tangential impulse on a along t₀, converged", "", "N·s"),
    "tangential_impulse_rigid": Field("tangential impulse on a along t₀, rigid-body impact", "", "N·s"),
    "reference_dt": Field("reference step of the converged collision", "", "s", "µs"),
    "reference_agreement": Field("reference agreement (last halving, of μ·|J_n|)"),
    "reference_converged": Field("the converged collision was found"),
    "references_converged": Field("the converged collision was found at every angle"),
    "unconverged_angles": Field("impact angles where the converged collision was not found", "", "°"),
    "stuck_angles": Field(
        "impact angles where the converged collision sticks (a cohesive law): an outcome, judged by whether the "
        "step sticks too", "", "°"
    ),
    "stuck_angles_deck_step": Field(
        "impact angles where the collision at the deck's step sticks at every onset (where this and stuck_angles "
        "differ the step changes the outcome: ε = 100 %)", "", "°"
    ),
    "tangential_shared_with": Field(
        "the pair whose collision α_t was simulated on, or null: its own (the same collision to a scale; with "
        "check --share-sizes, any of one law and material pair)"
    ),
    "tangential_restitution": Field("tangential restitution (contact point)", "e_t"),
    "tangential_restitution_ref": Field("tangential restitution (contact point), converged", "e_t"),
    "normal_restitution": Field("normal restitution", "e_n"),
    "normal_restitution_ref": Field("normal restitution, converged", "e_n"),
    "rebound_angle": Field("rebound angle", "", "°"),
    "rebound_angle_ref": Field("rebound angle, converged", "", "°"),
    "rebound_angle_rigid": Field("rebound angle, rigid-body impact", "", "°"),
    "a_velocity_normal": Field("velocity of a after, along n₀", "", "m/s"),
    "a_velocity_tangential": Field("velocity of a after, along t₀", "", "m/s"),
    "a_spin": Field("spin of a after", "", "rad/s"),
    "b_velocity_normal": Field("velocity of b after, along n₀", "", "m/s"),
    "b_velocity_tangential": Field("velocity of b after, along t₀", "", "m/s"),
    "b_spin": Field("spin of b after", "", "rad/s"),
    "a_velocity_normal_ref": Field("velocity of a after, along n₀, converged", "", "m/s"),
    "a_velocity_tangential_ref": Field("velocity of a after, along t₀, converged", "", "m/s"),
    "a_spin_ref": Field("spin of a after, converged", "", "rad/s"),
    "a_spin_rigid": Field("spin of a after, rigid-body impact", "", "rad/s"),
    "b_velocity_normal_ref": Field("velocity of b after, along n₀, converged", "", "m/s"),
    "b_velocity_tangential_ref": Field("velocity of b after, along t₀, converged", "", "m/s"),
    "b_spin_ref": Field("spin of b after, converged", "", "rad/s"),
    "angles": Field("impact angles judged (a list; oblique: one row per angle)", "", "°"),
    "governing_angle": Field("the angle that governs", "", "°"),
    "tangential_stability_limit": Field("stability limit of the tangential spring 2/ω_t", "", "s", "µs"),
    "limits.tangential_stability": Field("the smallest stability limit of a tangential spring", "", "s", "µs"),
    "dt_normal_only": Field("the normal-only step", "", "s", "µs"),
    "psi1": Field("normalised incidence w_c/(μ(1 + e)v_n)", "Ψ₁"),
    "psi2": Field("normalised recoil w_c,after/(μ(1 + e)v_n)", "Ψ₂"),
    "psi2_ref": Field("normalised recoil, converged", "Ψ₂"),
    "psi2_rigid": Field("normalised recoil, rigid-body impact", "Ψ₂"),
    # fit
    "slope": Field("slope a of α = a·C_ΔT + b", "a", "%"),
    "intercept": Field("intercept b of α = a·C_ΔT + b", "b", "%"),
    "r2": Field("coefficient of determination", "R²"),
    "offset": Field("offset of the fitted Δt(α), −b"),
    "divisor": Field("divisor of the fitted Δt(α), as in eq 22/23"),
    "relation": Field("the fitted Δt(α)"),
    "paper_slope": Field("the paper's slope a", "a", "%"),
    "paper_intercept": Field("the paper's intercept b", "b", "%"),
    "paper_offset": Field("the paper's offset (eq 22/23)"),
    "paper_divisor": Field("the paper's divisor (eq 22/23)"),
    "paper_relation": Field("the paper's Δt(α) (eq 22/23)"),
    "points": Field("the simulated points (c_dt, alpha_sim)"),
    "alpha_fit": Field("error of the fitted line (CSV)", "α_fit", "%"),
    "alpha_paper": Field("error of the paper's line (CSV)", "α_paper", "%"),
    # compare
    "criterion": Field("time-step criterion"),
    "formula": Field("its formula", meaning="the criterion's formula"),
    "fraction": Field("the fraction of its time it takes as the step"),
    "source": Field("where it comes from"),
    "dt_fraction_of_time": Field("--dt / the criterion's time"),
    "alpha_sim_euler": Field("simulated error at --dt, explicit Euler", "α_sim", "%"),
    "alpha_sim_symplectic_euler": Field("simulated error at --dt, symplectic Euler", "α_sim", "%"),
    "alpha_sim_verlet": Field("simulated error at --dt, velocity Verlet", "α_sim", "%"),
    # scale
    "changes": Field("the quantities changed", keys="quantity"),
    "from": Field("its value before, SI"),
    "to": Field("its value after, SI"),
    "models": Field("per contact model", keys="model"),
    "factor": Field("factor of the step"),
    "dt_from": Field("time step before", "", "s", "µs"),
    "dt_to": Field("time step after", "", "s", "µs"),
    "exponents": Field("Δt ∝ q^exponent, per quantity q", keys="quantity"),
    # check
    "deck": Field("the deck's file"),
    "engine": Field("the deck's engine: liggghts or lammps"),
    "timestep": Field("the deck's timestep", "", "s", "µs"),
    "units": Field("the deck's units: si, cgs (judged in SI) or lj (judged in its own units)"),
    "velocity_source": Field("where the impact speed comes from"),
    "friction_judged": Field("the tangential response judged for some pair"),
    "pairs": Field("one entry per pair of classes and walls"),
    "governing": Field("the pair whose accuracy step is the smallest (one of pairs)"),
    "a": Field("body a of the pair: its class"),
    "b": Field("body b of the pair: its class or wall"),
    "radius_a": Field("radius of body a", "R_a", "m", "mm"),
    "restitution_deck": Field("coefficient of restitution the deck gives"),
    "judged": Field(
        "judged error max(α, ε) at the deck's step (α_t for ε with --tangential-criterion coulomb); null where the "
        "pair sticks head-on or its verdict is undefined (more than a quarter of its angles without a converged "
        "collision)", "", "%"
    ),
    "dt_solved": Field("the pair's accuracy step (solved)", "", "s", "µs"),
    "alpha_recommended": Field("judged error at the recommended step", "", "%"),
    "accuracy_governing_angle": Field("the impact angle that sets the pair's accuracy step (0: head on)", "", "°"),
    "accuracy_governing_measure": Field(
        "the error that sets the pair's accuracy step: normal (α head on), rebound (ε) or coulomb (α_t)"
    ),
    "liggghts_rayleigh_fraction": Field("Δt / Rayleigh time, as LIGGGHTS' check/timestep/gran reports it"),
    "liggghts_hertz_fraction": Field("Δt / Hertz time, as LIGGGHTS' check/timestep/gran reports it"),
    "verify_command": Field("the verify command that simulates this pair at the deck's step (null: it sticks)"),
    "sticks": Field(
        "the pair's collision sticks at the impact speed (a cohesive law): no rebound, so α, the judged error "
        "and the accuracy step are null"
    ),
    "recheck": Field("every pair checked again at the recommended step"),
    "recheck.dt": Field("the step checked again (the recommended one)", "", "s", "µs"),
    "lowered": Field("times the recommended step was lowered by 0.5 % until every pair passed"),
    "recheck.passed": Field("every pair within the target at it"),
    "worst": Field("worst judged error of any pair at it", "", "%"),
    "notes": Field("what the reader noted about the deck"),
    "ignored": Field("commands ignored: they do not change the contact or the step"),
    "warnings": Field("warnings about the deck"),
    "not_judged": Field("commands read but not judged"),
    "pair_angles": Field(
        "check --pair: that pair's errors angle by angle (head on, then each impact angle), at the deck's step "
        "and at the recommended one (null without --pair)"
    ),
    "pair_angles.pair": Field("the pair broken down"),
    "pair_angles.angles": Field("one row per angle: 0° (head on, the normal verdict), then each impact angle"),
    "converged": Field("the converged collision was found at this angle (else not judged there)"),
    "judged_recommended": Field("judged error at the recommended step", "", "%"),
    "rebound_error_recommended": Field("rebound error at the recommended step", "ε", "%"),
    "alpha_tangential_recommended": Field("Coulomb-scaled tangential error at the recommended step", "α_t", "%"),
    # batch (one object per class)
    "line": Field("the class's line in the input file"),
    "against_wall": Field("each class also against a wall: rigid, or same (of the class's own material)"),
    "contact_time_wall": Field("contact time against the wall", "ΔT", "s", "µs"),
    "dt_paper_wall": Field("the paper's step against the wall (eq 22/23)", "", "s", "µs"),
    "dt_wall": Field("the accuracy step against the wall", "", "s", "µs"),
    "dt_recommended_wall": Field("recommended step against the wall", "", "s", "µs"),
    "limit_wall": Field("what governs the recommended step against the wall"),
    "alpha_verified": Field("simulated error of the class's own collision at Δt, worst phase (--verify)", "", "%"),
}


# Renamed JSON keys: a key, once released, stays. The old name is printed beside the new one, with the
# same value, for at least one release after the rename, and is deprecated (README: "JSON keys").
# {old key: new key}, per record; the views register them with their record class.
VERIFY_ALIASES = {"alpha_sim_max": "alpha_sim", "alpha_target": "error"}  # renamed in 0.2.0
SOLVE_ALIASES = {"alpha_target": "error"}  # renamed in 0.2.0
ALIASES: dict[str, dict[str, str]] = {"verify": VERIFY_ALIASES, "solve": SOLVE_ALIASES}  # by command


def with_aliases(aliases: dict[str, str] | None, data):
    """``data`` (a record's dict) with the deprecated old names of renamed keys added after it."""
    if not aliases or not isinstance(data, dict):
        return data
    return {**data, **{old: data[new] for old, new in aliases.items() if new in data and old not in data}}


def field(key: str, parent: str | None = None) -> Field | None:
    """The field of ``key``, nested under ``parent`` (a key of the same record) or at the top level."""
    return (parent is not None and FIELDS.get(f"{parent}.{key}")) or FIELDS.get(key)


def symbol(key: str) -> str:
    f = FIELDS.get(key)
    return f.symbol if f else ""


def label(key: str) -> str:
    f = FIELDS.get(key)
    return f.label if f else key.replace("_", " ")


def si_unit(key: str) -> str:
    f = FIELDS.get(key)
    return f.unit if f else ""


def table_unit(key: str) -> str:
    """The unit a table shows ``key`` in."""
    return FIELDS[key].table_unit


def display(key: str, value, fmt: str = ".6g") -> tuple[str, str]:
    """(text, unit) of ``value`` as a table shows it: in the field's table unit, 6 significant digits
    (or ``fmt``); None as "—" ("∞" for a wall's body b), booleans as yes/no, integers with commas."""
    info = FIELDS.get(key)
    if value is None:
        return "∞" if key.endswith("_b") else "—", ""
    if isinstance(value, bool):
        return ("yes" if value else "no"), ""
    if isinstance(value, str):
        return value, ""
    if isinstance(value, int):
        return f"{value:,}", ""
    if info is None:
        return format(value, fmt), ""
    if info.shown_in is None:
        return format(value, fmt), info.unit
    return format(value * info.table_factor, fmt), info.shown_in


def quantities(data: dict) -> list[tuple[str, str, object, str]]:
    """Every field of ``data`` as (key, what it is, value, SI unit), e.g. ("dt", "time step", 2.34e-06, "s")."""
    return [(key, label(key), value, si_unit(key)) for key, value in data.items()]
