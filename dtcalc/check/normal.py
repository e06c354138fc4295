"""The second stage of ``check``: the normal verdict, head on. α (eq 20) of every pair at a step, worst
over the onset phases, and each pair's accuracy step from ``solve``'s head-on scan, one scan per kind of
collision."""

from __future__ import annotations

import numpy as np

from .pairs import DeckPair


def paper_models() -> list[str]:
    """The normal models the paper fitted its steps to (its two laws), whose pairs share one engine call."""
    from ..models import NORMAL_MODELS

    return sorted(name for name in NORMAL_MODELS if NORMAL_MODELS[name].paper_fitted)


def normal_alpha(
    pairs: list[DeckPair], velocity: float, step_dt: float, phases, max_steps=None, meter=None, peaks=None
) -> np.ndarray:
    """α (eq 20) of every pair at ``step_dt``, worst onset (NaN where it sticks): a deck law on its own
    collision, against its converged restitution; the paper's pairs × onsets one engine call per model (each
    call's work told to ``meter``, a :class:`~dtcalc.sim.steps.Meter`). A dict ``peaks`` is given the same
    collisions' peak overlap and peak normal force, largest over the onsets (arrays by pair, NaN where it
    sticks), as ``overlap`` and ``force``."""
    from ..models import power_law
    from ..sim.headon import collide

    budget = {} if max_steps is None else {"max_steps": max_steps}  # (check --max-steps)
    out = np.zeros(len(pairs))
    out[[i for i, p in enumerate(pairs) if p.sticks]] = np.nan
    overlap, force = np.full(len(pairs), np.nan), np.full(len(pairs), np.nan)
    for i, p in enumerate(pairs):
        if p.reference is not None:  # a deck law: its own collision, against its converged restitution
            result = collide(
                p.law, velocity, step_dt, integrator="verlet", onset_phase=phases, contact_end=p.check.contact_end,
                target_restitution=p.reference, progress=None if meter is None else meter.part(), **budget,
                peaks=peaks is not None,
            )  # fmt: skip
            out[i] = float(np.max(result.alpha))
            overlap[i], force[i] = np.max(result.peak_overlap), np.max(result.peak_normal_force)
    for model in paper_models():
        idx = [i for i, p in enumerate(pairs) if p.check.model == model and p.reference is None]
        if not idx:
            continue
        fields = {name: np.repeat([float(getattr(pairs[i].law, name)) for i in idx], phases.size) for name in
                  ("stiffness", "damping", "effective_mass", "restitution")}  # fmt: skip
        law = power_law(model, fields["stiffness"], fields["damping"], fields["effective_mass"], fields["restitution"])
        result = collide(law, velocity, step_dt, integrator="verlet", onset_phase=np.tile(phases, len(idx)),
                         progress=None if meter is None else meter.part(), peaks=peaks is not None,
                         **budget)  # fmt: skip
        out[idx] = result.alpha.reshape(len(idx), phases.size).max(axis=1)
        overlap[idx] = result.peak_overlap.reshape(len(idx), phases.size).max(axis=1)
        force[idx] = result.peak_normal_force.reshape(len(idx), phases.size).max(axis=1)
    if peaks is not None:
        peaks.update(overlap=overlap, force=force)
    return out


def normal_kind(i: int, pair: DeckPair) -> tuple:
    """What the pair's normal half head-on depends on: for the paper's two laws only the law's form and its
    restitution, so one scan per kind; a deck law its own, against its converged restitution."""
    c = pair.check
    return ("own", i) if pair.is_deck_law else (c.model, round(c.restitution, 12), c.stiffness is None)


def first_of_each_kind(pairs: list[DeckPair]) -> dict:
    """kind -> the index of its first pair, for every normal kind among the pairs that do not stick."""
    firsts = {}
    for i, p in enumerate(pairs):
        if not p.sticks:
            firsts.setdefault(normal_kind(i, p), i)
    return firsts


def normal_simulation(pair: DeckPair, velocity: float, error: float, phases, max_steps=None):
    """The head-on collision of the pair's normal half, as ``solve`` takes it."""
    from ..studies import Simulation
    from ..studies.settings import SOLVE_INTEGRATOR

    c = pair.check
    own = (dict(given_law=c.law, contact_end=c.contact_end) if c.law is not None
           else dict(restitution=c.restitution, stiffness=c.stiffness))  # fmt: skip
    return Simulation(model=c.model, pair=c.pair, integrator=SOLVE_INTEGRATOR, velocity=velocity, error=error,
                      phases=phases, **own, **({} if max_steps is None else {"max_steps": max_steps}))  # fmt: skip


def head_on_c_dts(simulations, meter=None) -> list:
    """C_ΔT of each simulation's head-on solve (None: no step meets the target), all of them in lockstep
    (their lanes pooled, their work told to ``meter``); a module's function, so that a worker process can be
    handed it."""
    from ..sim.steps import run_together
    from ..studies.solve import head_on_solve_steps

    return [found.c_dt for found in run_together((head_on_solve_steps(s) for s in simulations), meter)]
