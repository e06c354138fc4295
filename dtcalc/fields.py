"""What every output field is: its label, symbol, SI unit and the unit a table shows it in;
and the records' fields as plain dicts (the serialisation every format starts from).

One home for names and units, used by every output format.
"""

from __future__ import annotations

import math

# key: (label, symbol, SI unit, (display unit, factor from SI) or None)
FIELDS: dict[str, tuple[str, str, str, tuple[str, float] | None]] = {
    "model": ("contact model", "", "", None),
    "radius": ("radius of body a", "R", "m", ("mm", 1e3)),
    "density": ("density of body a", "ρ", "kg/m3", ("kg/m³", 1.0)),
    "youngs": ("Young's modulus of body a", "E", "Pa", ("GPa", 1e-9)),
    "poisson": ("Poisson's ratio of body a", "ν", "", None),
    "wall": ("body b is a flat wall", "", "", None),
    "fixed_b": ("body b is held fixed", "", "", None),
    "radius_b": ("radius of body b", "R_b", "m", ("mm", 1e3)),
    "density_b": ("density of body b", "ρ_b", "kg/m3", ("kg/m³", 1.0)),
    "youngs_b": ("Young's modulus of body b", "E_b", "Pa", ("GPa", 1e-9)),
    "poisson_b": ("Poisson's ratio of body b", "ν_b", "", None),
    "restitution": ("coefficient of restitution", "ζ", "", None),
    "velocity": ("relative impact velocity", "v", "m/s", ("m/s", 1.0)),
    "angle": ("impact angle from the normal", "θ", "°", ("°", 1.0)),
    "velocity_normal": ("normal impact velocity v·cos θ", "v_n", "m/s", ("m/s", 1.0)),
    "error": ("accepted error in ζ (the target)", "α", "%", ("%", 1.0)),
    "shear_modulus": ("shear modulus of body a", "G", "Pa", ("GPa", 1e-9)),
    "mass": ("mass of body a", "m", "kg", ("kg", 1.0)),
    "effective_mass": ("effective mass (eq 11)", "m*", "kg", ("kg", 1.0)),
    "effective_radius": ("effective radius (eq 16)", "R*", "m", ("mm", 1e3)),
    "effective_modulus": ("effective modulus (eq 15)", "E*", "Pa", ("GPa", 1e-9)),
    "damping_ratio": ("damping ratio (eq 10)", "ξ", "", None),
    "contact_time": ("contact time", "ΔT", "s", ("µs", 1e6)),
    "contact_time_equation": ("contact time from", "", "", None),
    "c_dt": ("contact time fraction Δt/ΔT", "C_ΔT", "", None),
    "steps_per_contact": ("steps per contact ΔT/Δt", "", "", None),
    "dt": ("time step", "Δt", "s", ("µs", 1e6)),
    "equation": ("time step from", "", "", None),
    # verify / solve
    "integrator": ("integrator", "", "", None),
    "contact_end": ("contact end", "", "", None),
    "stiffness": ("normal stiffness (linear, effective)", "Kⁿ", "N/m", ("N/m", 1.0)),
    "hertz_stiffness": ("Hertz coefficient k of Fⁿ = k·δ^{3/2}", "k", "N/m^1.5", ("N/m^1.5", 1.0)),
    "damping": ("normal damping coefficient", "Cⁿ", "N·s/m", ("N·s/m", 1.0)),
    # the parts of a law the paper did not fit
    "law": ("contact law (normal part)", "", "", None),
    "damping_model": ("normal damping model", "", "", None),
    "damping_coefficient": ("damping coefficient as the engine takes it", "η", "", None),
    "damping_exponent": ("damping grows as δ^q", "q", "", None),
    "surface_energy": ("surface energy (DMT, JKR)", "γ", "J/m2", ("J/m²", 1.0)),
    "cohesion": ("cohesion part", "", "", None),
    "cohesion_energy_density": ("cohesion energy density (sjkr)", "k_c", "J/m3", ("J/m³", 1.0)),
    "restitution_converged": ("restitution of the converged collision", "e_ref", "", None),
    "restitution_agreement": ("its change from twice the reference step", "", "", None),
    "onset_phases": ("onset phases simulated", "N_φ", "", None),
    "onset_phase": ("onset phase", "φ", "", None),
    "restitution_sim": ("simulated restitution (eq 19)", "ζ_sim", "", None),
    "alpha_sim": ("simulated error (eq 20), worst phase", "α_sim", "%", ("%", 1.0)),
    "alpha_sim_mean": ("simulated error, mean over phases", "", "%", ("%", 1.0)),
    "alpha_predicted": ("error the paper predicts at this step", "", "%", ("%", 1.0)),
    "steps_in_contact": ("steps in contact", "", "", None),
    "contact_duration": ("simulated contact duration", "", "s", ("µs", 1e6)),
    "tolerance": ("tolerance on the prediction", "T", "%", ("%", 1.0)),
    "passed": ("α_sim within the target", "", "", None),
    "confirmed": ("prediction confirmed |α_sim − predicted| ≤ T", "", "", None),
    "dt_exceeds": ("nearest larger step that exceeds the target", "", "s", ("µs", 1e6)),
    "dt_paper": ("the paper's step (eq 22/23)", "", "s", ("µs", 1e6)),
    "ratio_to_paper": ("Δt / paper's step", "", "", None),
    "alpha_paper_step": ("simulated error at the paper's step", "", "%", ("%", 1.0)),
    "stability_limit": ("stability limit of the contact", "Δt_crit", "s", ("µs", 1e6)),
    "stable": ("step below the stability limit", "", "", None),
    "stability_fraction": ("Δt / stability limit", "", "", None),
    "rayleigh_time": ("Rayleigh time (eq 12)", "T_R", "s", ("µs", 1e6)),
    "rayleigh_fraction": ("Δt / Rayleigh time", "", "", None),
    "alpha_sim_exceeds": ("simulated error there", "", "%", ("%", 1.0)),
    "time": ("time the criterion is based on", "", "s", ("µs", 1e6)),
    "step": ("step of the criterion", "", "s", ("µs", 1e6)),
}


# Renamed JSON keys: a key, once released, stays. The old name is printed beside the new one, with the
# same value, for at least one release after the rename, and is deprecated (README: "JSON keys").
# record class -> {old key: new key}
ALIASES: dict[str, dict[str, str]] = {
    "Verification": {"alpha_sim_max": "alpha_sim", "alpha_target": "error"},  # renamed in 0.2.0
    "Solution": {"alpha_target": "error"},  # renamed in 0.2.0
}


def with_aliases(kind: str, data):
    """``data`` (a record's dict) with the deprecated old names of renamed keys added after it."""
    aliases = ALIASES.get(kind)
    if not aliases or not isinstance(data, dict):
        return data
    return {**data, **{old: data[new] for old, new in aliases.items() if new in data and old not in data}}


def symbol(key: str) -> str:
    return FIELDS.get(key, ("", "", "", None))[1]


def label(key: str) -> str:
    return FIELDS.get(key, (key.replace("_", " "), "", "", None))[0]


def si_unit(key: str) -> str:
    return FIELDS.get(key, ("", "", "", None))[2]


def display(key: str, value) -> tuple[str, str]:
    """(text, unit) of ``value`` as a table shows it: a human unit, 6 significant digits."""
    info = FIELDS.get(key)
    if value is None:
        return "∞" if key.endswith("_b") else "—", ""
    if isinstance(value, bool):
        return ("yes" if value else "no"), ""
    if isinstance(value, str):
        return value, ""
    if isinstance(value, int):
        return f"{value:,}", ""
    if info is None or info[3] is None:
        unit = info[2] if info else ""
        return f"{value:.6g}", unit
    unit, factor = info[3]
    return f"{value * factor:.6g}", unit


def _finite_or_none(x):
    return None if isinstance(x, float) and math.isinf(x) else x


def pair_fields(pair) -> dict:
    """The input quantities of a pair, keyed as the options are (``None`` for a rigid wall's modulus)."""
    a, b = pair.a, pair.b
    fields = {"radius": a.radius, "density": a.density, "youngs": a.youngs, "poisson": a.poisson}
    if pair.is_wall:
        fields.update(wall=True, youngs_b=_finite_or_none(b.youngs), poisson_b=b.poisson)
    else:
        fields.update(wall=False, radius_b=b.radius, density_b=b.density, youngs_b=b.youngs, poisson_b=b.poisson)
        fields["fixed_b"] = pair.b_is_fixed
    return fields


def step_fields(result) -> dict:
    """Every field of a :class:`~dtcalc.relations.StepResult`, SI units."""
    pair = result.pair
    fields = {
        "model": result.model,
        **pair_fields(pair),
        "restitution": result.restitution,
        "velocity": result.velocity,
        "error": result.error,
        "shear_modulus": pair.a.shear_modulus,
        "mass": pair.a.mass,
        "effective_mass": pair.effective_mass,
        "effective_radius": pair.effective_radius,
        "effective_modulus": pair.effective_modulus,
        "damping_ratio": result.damping_ratio,
    }
    if result.stiffness is not None:
        fields["stiffness"] = result.stiffness
    fields.update(
        contact_time=result.contact_time,
        contact_time_equation=result.contact_time_equation,
        c_dt=result.c_dt,
        steps_per_contact=result.steps_per_contact,
        dt=result.dt,
        equation=result.equation,
    )
    return fields


def quantities(data: dict) -> list[tuple[str, str, object, str]]:
    """Every field of ``data`` as (key, what it is, value, SI unit), e.g. ("dt", "time step", 2.34e-06, "s")."""
    return [(key, label(key), value, si_unit(key)) for key, value in data.items()]
