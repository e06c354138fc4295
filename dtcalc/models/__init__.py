"""Contact laws as parts: a normal part, its damping, an optional cohesion part (and, for oblique
impacts, a tangential part, :mod:`dtcalc.models.tangential`), composed into one :class:`Law`.

The registry names the parts as the command line and the decks name them:

- normal: ``linear`` (eq 6; LAMMPS ``hooke``, ``gran/hooke*``; LIGGGHTS ``hooke``), ``hertz``
  (eq 13; LIGGGHTS ``hertz``; LAMMPS ``hertz/material``, ``hertz kn``, ``gran/hertz/history``),
  ``dmt`` and ``jkr`` (LAMMPS ``granular``);
- damping: ``restitution`` (the paper's eqs 9 and 14), ``velocity``, ``mass_velocity``,
  ``viscoelastic``, ``tsuji`` (LAMMPS ``granular``);
- cohesion: ``sjkr`` (LIGGGHTS).

>>> from dtcalc.bodies import Body, Pair
>>> law = make_law("hertz", Pair(Body(radius=0.03)), restitution=0.75)
>>> law.name, law.power_form[1], law.power_form[3]
('hertz', 1.5, 0.25)
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping

from .._record import Record
from ..contact import damping_ratio
from ..errors import InvalidInput
from ..limits import COHESION_MODEL_NAMES, DAMPING_MODEL_NAMES, NORMAL_MODEL_NAMES, check
from .base import Law, Normal, check_force_end, power_law
from .damping import DAMPING_MODELS, check_damping_model, power_form, tsuji_eta


class Registry(Mapping):
    """Part name -> its class, each imported from its own module of dtcalc.models on first lookup
    (`dtcalc verify hertz` loads hertz.py alone). Names, ``in`` and ``len`` import nothing."""

    def __init__(self, classes: dict[str, str]):
        self._where = classes  # name -> "module:Class"
        self._loaded: dict[str, type] = {}

    def __getitem__(self, name: str) -> type:
        cls = self._loaded.get(name)
        if cls is None:
            module, class_name = self._where[name].split(":")  # KeyError for an unknown name
            cls = self._loaded[name] = getattr(importlib.import_module(f"{__name__}.{module}"), class_name)
        return cls

    def __contains__(self, name) -> bool:
        return name in self._where

    def __iter__(self):
        return iter(self._where)

    def __len__(self) -> int:
        return len(self._where)

    def __repr__(self) -> str:
        return f"Registry({self._where!r})"


NORMAL_MODELS = Registry({"linear": "linear:Linear", "hertz": "hertz:Hertz", "dmt": "dmt:DMT", "jkr": "jkr:JKR"})
COHESION_MODELS = Registry({"sjkr": "sjkr:SJKR"})
MODELS = tuple(NORMAL_MODELS)
_CLASSES = {"Linear": "linear", "Hertz": "hertz", "DMT": "dmt", "JKR": "jkr", "SJKR": "sjkr"}
assert MODELS == NORMAL_MODEL_NAMES and tuple(COHESION_MODELS) == COHESION_MODEL_NAMES
assert DAMPING_MODELS == DAMPING_MODEL_NAMES


def check_model(model: str) -> str:
    if model not in NORMAL_MODELS:
        raise InvalidInput("model", model, f"it must be one of {', '.join(NORMAL_MODELS)}")
    return model


def _normal(model, pair, *, stiffness, contact_time, restitution, effective_mass, surface_energy):
    r = pair.effective_radius
    if model == "linear":
        linear = NORMAL_MODELS["linear"]
        if stiffness is not None:
            return linear(check("stiffness", stiffness), r)
        if contact_time is None or restitution is None:
            raise InvalidInput("stiffness", "missing", "the linear spring needs its stiffness kn (N/m)")
        return linear.for_contact_time(effective_mass, contact_time, restitution, r)
    hertz = NORMAL_MODELS["hertz"]
    if model == "hertz":
        if stiffness is not None:
            return hertz.from_kn(check("stiffness", stiffness), r)
        return hertz.from_modulus(pair.effective_modulus, r)
    if surface_energy is None:
        raise InvalidInput("surface_energy", "missing", f"the {model} model needs the surface energy γ (J/m²)")
    check("surface_energy", surface_energy)
    kn = 4.0 / 3.0 * pair.effective_modulus if stiffness is None else check("stiffness", stiffness)  # Pa
    if model == "dmt":
        return NORMAL_MODELS["dmt"](hertz.from_kn(kn, r).stiffness, r, surface_energy)
    return NORMAL_MODELS["jkr"](kn, r, surface_energy)


class Parts(Record):
    """The parts of a law besides its normal model, as the command line names them: ``damping``
    (one of :data:`DAMPING_MODELS`), its ``damping_coefficient`` η, the ``surface_energy`` γ of
    DMT and JKR, ``cohesion`` ("sjkr") and its ``cohesion_energy_density``."""

    _fields = ("damping", "damping_coefficient", "surface_energy", "cohesion", "cohesion_energy_density")
    __slots__ = _fields
    _defaults = dict.fromkeys(_fields)

    def law(self, model, pair, restitution, *, stiffness=None, contact_time=None) -> Law:
        return make_law(
            model, pair, restitution=restitution, stiffness=stiffness, damping=self.damping or "restitution",
            damping_coefficient=self.damping_coefficient, surface_energy=self.surface_energy,
            cohesion=self.cohesion, cohesion_energy_density=self.cohesion_energy_density, contact_time=contact_time,
        )  # fmt: skip

    def are_the_papers(self, model: str, stiffness=None) -> bool:
        """Whether these parts with ``model`` make one of the paper's two laws (eqs 22/23 apply)."""
        normal = NORMAL_MODELS[model]
        default = self.damping in (None, "restitution") and self.cohesion is None and self.surface_energy is None
        return default and normal.paper_fitted and (stiffness is None or normal.exponent == 1.0)


def make_law(
    model: str,
    pair,
    *,
    restitution=None,
    stiffness=None,
    damping: str = "restitution",
    damping_coefficient=None,
    surface_energy=None,
    cohesion: str | None = None,
    cohesion_energy_density=None,
    contact_time=None,
    effective_mass=None,
) -> Law:
    """The contact law of the parts named, for ``pair`` (fields may be per-lane arrays).

    Parameters
    ----------
    model : {"linear", "hertz", "dmt", "jkr"}
        The normal part.
    restitution : float, optional
        ζ: the damping ``restitution`` gives it exactly (the paper's eqs 9, 14); ``tsuji`` takes it
        as LAMMPS' e. Other dampings give the restitution their coefficient does (an output).
    stiffness : float, optional
        linear: the effective Kⁿ (N/m); else eq 12's contact time gives it (``contact_time``).
        hertz, dmt, jkr: LAMMPS' kn (Pa; hertz/material, dmt and jkr store (4/3)·E* there), k = kn·√R*;
        else (4/3)·E*·√R* (eq 13).
    damping : str
        One of :data:`DAMPING_MODELS`.
    damping_coefficient : float, optional
        η of ``velocity`` (N·s/m), ``mass_velocity`` (1/s), ``viscoelastic`` (1/(m·s)): LAMMPS' units.
    surface_energy : float, optional
        γ (J/m²) of ``dmt`` and ``jkr``.
    cohesion, cohesion_energy_density : optional
        ``"sjkr"`` and its k (J/m³).
    contact_time : float, optional
        The linear spring's damped contact time when no stiffness is given (s).
    effective_mass : float, optional
        m* (kg), if not the pair's (the paper's setting).
    """
    check_model(model)
    check_damping_model(damping)
    m = pair.effective_mass if effective_mass is None else effective_mass
    if restitution is not None:
        check("restitution", restitution)
    normal = _normal(
        model, pair, stiffness=stiffness, contact_time=contact_time, restitution=restitution, effective_mass=m,
        surface_energy=surface_energy,
    )  # fmt: skip
    c, q, factor, restitution = _damping_part(model, normal, m, damping, restitution, damping_coefficient)
    part = None if cohesion is None else _cohesion_part(cohesion, cohesion_energy_density, pair)
    name = model if cohesion is None else f"{model}+{cohesion}"
    return Law(name, normal, c, q, m, restitution, part, damping, factor)


def _damping_part(model: str, normal: Normal, m, damping: str, restitution, damping_coefficient):
    """The damping of the law: (its coefficient c, its exponent q in δ, the factor of a LAMMPS damping or
    None, the restitution the law keeps: ζ or e, or None when a coefficient sets the damping)."""
    if damping == "restitution":
        if restitution is None:
            raise InvalidInput("restitution", "missing", "the restitution damping needs the restitution ζ")
        if damping_coefficient is not None:
            raise InvalidInput("damping_coefficient", damping_coefficient, "the restitution damping takes ζ instead")
        power = normal.restitution_damping(m, damping_ratio(restitution))
        if power is None:
            raise InvalidInput(
                "damping", damping, f"the {model} model has no restitution damping; name one of LAMMPS' dampings"
            )
        c, q = power
        return c, q, None, restitution
    if damping == "tsuji":
        if restitution is None:
            raise InvalidInput("restitution", "missing", "tsuji damping takes the restitution e")
        if damping_coefficient is not None:
            raise InvalidInput("damping_coefficient", damping_coefficient, "tsuji damping takes e instead")
        factor = tsuji_eta(restitution)
    else:
        if damping_coefficient is None:
            raise InvalidInput("damping_coefficient", "missing", f"{damping} damping needs its coefficient")
        factor = check("damping_coefficient", damping_coefficient)
        restitution = None
    c, q = power_form(damping, normal, m, factor) if normal.has_power_form else (None, None)
    return c, q, factor, restitution


def _cohesion_part(cohesion: str, cohesion_energy_density, pair):
    """The cohesion part named (``"sjkr"``) with its energy density k (J/m³), for ``pair``."""
    if cohesion not in COHESION_MODELS:
        raise InvalidInput("cohesion", cohesion, f"it must be one of {', '.join(COHESION_MODELS)}")
    if cohesion_energy_density is None:
        raise InvalidInput("cohesion_energy_density", "missing", "sjkr cohesion needs its energy density (J/m³)")
    check("cohesion_energy_density", cohesion_energy_density)
    return COHESION_MODELS["sjkr"](cohesion_energy_density, pair.a.radius, None if pair.is_wall else pair.b.radius)


def __getattr__(name: str):
    """The part classes by their own names (``from dtcalc.models import Hertz``), imported on first use."""
    if name in _CLASSES:
        return getattr(importlib.import_module(f"{__name__}.{_CLASSES[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "COHESION_MODELS",
    "DAMPING_MODELS",
    "MODELS",
    "NORMAL_MODELS",
    "Law",
    "Normal",
    "Parts",
    "check_force_end",
    "check_model",
    "make_law",
    "power_law",
    "tsuji_eta",
]
