"""The view of ``dtcalc verify``: the collision simulated at a step (``dtcalc solve``'s is
:mod:`~dtcalc.output.solve`, which a verify does not load)."""

from __future__ import annotations

import math

from ..studies import Verification
from .fields import VERIFY_ALIASES, display, label, symbol
from .registry import view
from .tables import PAIR_INPUTS, SETTING_TEXT, View, input_rows, quantity


def verify_value(result):
    """α_sim (max(α, ε) when the tangential response is judged; max(α, α_t) by the Coulomb criterion), %; inf
    when the step is unstable."""
    return result.alpha_judged if result.stable else math.inf


@view(Verification, value=verify_value, aliases=VERIFY_ALIASES)
def verify_view(result) -> View:
    data = result.as_dict()
    integrator = result.integrator
    tag = f" [{integrator}]"
    paper = result.paper
    if result.stable:
        simulation = [(f"{label(k)}{tag}", symbol(k), *display(k, data[k])) for k in SIMULATION_KEYS]
    else:
        simulation = [
            (f"simulated collision{tag}", "", "unstable", ""),
            quantity("stability_fraction", result.dt / result.stability_limit, fmt=".4g"),
        ]
    oblique = oblique_rows(result, data, tag)
    sections = [
        ("Inputs", _input_rows(result, data)),
        ("Contact law", [*CONTACT_LAW_KEYS, ("simulated collision", "", SETTING_TEXT[result.paper_setting], "")]),
        (f"Simulation, {integrator}", simulation),
        *oblique,
        ("All integrators at this step (worst phase)", _integrator_rows(result)),
        ("Verdict", _verdict_rows(result, tag)),
    ]
    title = f"verify {paper.model}: is the error of this step within {result.error:g} %?"
    return View(title, sections, data, _verify_notes(result, data))


CONTACT_LAW_KEYS = (
    "law",
    "stiffness",
    "hertz_stiffness",
    "damping_model",
    "damping_coefficient",
    "damping_exponent",
    "surface_energy",
    "cohesion",
    "cohesion_energy_density",
    "damping",
    "restitution_converged",
    "restitution_agreement",
    "contact_time",
    "contact_time_equation",
    "c_dt",
    "steps_per_contact",
    "stability_limit",
    "contact_end",
    "onset_phases",
)


def _input_rows(result, data) -> list:
    paper = result.paper
    source = "given (--dt)" if result.dt_given else f"the paper's {paper.equation} for α = {result.error:g} %"
    return [
        *input_rows(PAIR_INPUTS, paper.pair),
        *(["angle", "velocity_normal"] if data.get("angle") else []),
        quantity("dt", result.dt),
        ("time step from", "", source, ""),
    ]


def _integrator_rows(result) -> list:
    """The error of every integrator at the step (the tangential ones too), or one row: unstable."""
    if not result.stable:
        return [("unstable: Δt above the stability limit", "", "—", "")]
    return [
        quantity(f"alpha_{_key(name)}", a, f"simulated error [{name}]", missing="unstable")
        for name, a in result.alpha_by_integrator.items()
    ] + [
        quantity(f"alpha_tangential_{_key(name)}", a, f"tangential error [{name}]")
        for name, a in (result.alpha_tangential_by_integrator or {}).items()
        if a is not None
    ]


def _verdict_rows(result, tag: str) -> list:
    predicted = quantity(
        "alpha_predicted",
        result.alpha_predicted,
        missing="does not apply (the line is negative here)"
        if result.paper.dt is not None
        else "none (the paper fitted no step to this law)",
    )
    confirmed = {None: "—", True: "yes", False: "NO"}[result.confirmed]
    return [
        quantity("error", result.error, "error target", fmt="g"),
        *([judged_row(result, tag)] if result.tangential_judged else []),
        predicted,
        (f"α_sim within the target{tag}", "", "yes" if result.passed else "NO", ""),
        (f"prediction confirmed |α_sim − predicted| ≤ {result.tolerance:g}{tag}", "", confirmed, ""),
    ]


def _verify_notes(result, data) -> list[str]:
    notes = []
    if not result.tangential_judged:
        notes.append(NOT_JUDGED)
    elif not result.reference_converged and data["tangential_criterion"] == "rebound":
        notes.append(REBOUND_NOT_CONVERGED.format(data["reference_rebound_agreement"] * 100))
    elif not result.reference_converged:
        notes.append(REFERENCE_NOT_CONVERGED.format(data["reference_agreement"] * 100))
    elif data.get("spin_error_small_impulse"):
        notes.append(SMALL_IMPULSE_NOTE)
    if result.integrator == "euler" and result.stable:
        notes.append(
            "The paper's steps were fitted with explicit Euler. Codes that use velocity Verlet "
            "(LAMMPS, LIGGGHTS, MercuryDPM) have errors "
            f"{result.alpha_by_integrator['verlet']:.3g} % here; `dtcalc solve` finds the largest "
            "step for the integrator you run."
        )
    return notes


def judged_row(result, tag: str):
    """The verdict's number, named by the tangential criterion."""
    criterion = "rebound" if result.oblique is None else result.oblique.criterion
    return quantity("alpha_judged", result.alpha_judged, JUDGED_LABELS[criterion], tag=tag)


JUDGED_LABELS = {"rebound": "judged error max(α, ε)", "coulomb": "judged error max(α, α_t)"}
REBOUND_NOT_CONVERGED = (
    "The converged collision was not found: its last two halvings (or its onset phases) differ by {:.3g} % of "
    "|v′| (over 1 %), so ε is undefined (null) and the verdict could not be given (exit 3)."
)
REFERENCE_NOT_CONVERGED = (
    "The converged collision was not found: its last two halvings differ by {:.3g} % of μ·|J_n| (over 1 %), so "
    "α_t is undefined (null) and the verdict could not be given (exit 3)."
)
SMALL_IMPULSE_NOTE = (
    "The tangential impulse is under 10 % of μ·|J_n| here: the spin error is the relative error of a small "
    "quantity; α_t measures it on the Coulomb scale μ·|J_n|."
)
NOT_JUDGED = (
    "The tangential response (friction, the spin a collision gives) was not judged: give --friction μ and an "
    "oblique impact (--angle θ) to judge it too."
)


def oblique_rows(result, data: dict, tag: str) -> list:
    """The sections of an oblique, frictional verify: α_t and the motion after beside its reference."""
    if not result.tangential_judged:
        return []
    converged = "converged" if data["reference_converged"] else "NOT converged"
    motion = [
        quantity("reference_dt", data["reference_dt"], f"reference step ({converged})"),
        quantity("reference_agreement", data["reference_agreement"], fmt=".2g"),
    ]
    for key in MOTION_KEYS:
        motion.append(quantity(key, data[key], tag=tag))
        motion.append(quantity(f"{key}_ref", data[f"{key}_ref"]))
    e_t = data["tangential_restitution"]
    return [
        (
            f"Tangential, {result.integrator}",
            [
                quantity("angle", data["angle"], fmt="g"),
                quantity("friction", data["friction"], fmt="g"),
                quantity("sliding", data["sliding"]),
                *(quantity(key, data[key], tag=tag) for key in TANGENTIAL_KEYS),
                quantity("tangential_criterion", data["tangential_criterion"]),
                quantity("governing_measure", data["governing_measure"]),
                quantity("normal_impulse_ref", data["normal_impulse_ref"]),
                quantity("tangential_restitution", e_t, tag=tag),
                quantity("rebound_angle", data["rebound_angle"], tag=tag),
            ],
        ),
        ("After the collision, beside the converged one", motion),
    ]


# the errors of an oblique collision's tangential response, the judged one first
TANGENTIAL_KEYS = ("rebound_error", "rebound_error_mean", "alpha_tangential", "alpha_tangential_mean", "spin_error")
# the motion after an oblique collision, each beside its converged value (key_ref)
MOTION_KEYS = (
    "tangential_impulse",
    "a_velocity_normal",
    "a_velocity_tangential",
    "a_spin",
    "b_velocity_normal",
    "b_velocity_tangential",
    "b_spin",
)
SIMULATION_KEYS = ("restitution_sim", "alpha_sim", "alpha_sim_mean", "steps_in_contact", "contact_duration",
                   "peak_overlap", "peak_overlap_fraction", "peak_normal_force")  # fmt: skip


def _key(integrator: str) -> str:
    """An integrator's name as it appears in JSON keys (symplectic-euler → symplectic_euler)."""
    return integrator.replace("-", "_")
