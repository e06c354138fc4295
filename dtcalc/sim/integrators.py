"""The three integrators, each written once as a sequence of kicks, drifts and force evaluations.

A state of lanes provides ``kick()`` (velocities += accelerations·h, h = the kick fraction of Δt),
``drift()`` (positions += velocities·Δt) and ``force()`` (accelerations from the current positions and
velocities):

- ``euler``: explicit Euler, the paper's eqs 1–4 — force, drift, kick (both updates from the old
  state);
- ``symplectic-euler``: force, kick, drift (the positions with the new velocities);
- ``verlet``: velocity Verlet as LAMMPS/LIGGGHTS ``fix nve/sphere`` (src/fix_nve_sphere.cpp:
  initial_integrate, then the forces, then final_integrate) — half kick with the last force, drift,
  force from the new positions and the half-step velocities, half kick.
"""

from __future__ import annotations

from ..errors import InvalidInput

SCHEMES = {
    "euler": ("force", "drift", "kick"),
    "symplectic-euler": ("force", "kick", "drift"),
    "verlet": ("kick", "drift", "force", "kick"),
}
INTEGRATORS = tuple(SCHEMES)
KICK_FRACTION = {"euler": 1.0, "symplectic-euler": 1.0, "verlet": 0.5}


def check_integrator(integrator: str) -> str:
    if integrator not in SCHEMES:
        raise InvalidInput("integrator", integrator, f"it must be one of {', '.join(INTEGRATORS)}")
    return integrator


def stepper(integrator: str, lanes):
    """One step of ``integrator`` for ``lanes``: a function of no arguments."""
    operations = [getattr(lanes, name) for name in SCHEMES[integrator]]

    def step():
        for operation in operations:
            operation()

    return step
