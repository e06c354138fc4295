"""Reading a LIGGGHTS or LAMMPS input deck: what the time step of a DEM run depends on.

:func:`read_deck` returns a :class:`Deck` of plain records — the particle classes, the walls, the
pair law, the step, the gravity and insertion speeds — each value with the file and line it came
from. A command that changes materials, sizes, the contact model or the step and is not
understood is refused (:class:`~dtcalc.errors.BadInputFile`, naming file, line and construct);
commands that do not matter to the step are skipped. Expressions are evaluated by a small
parser of their own grammar (numbers, + − * / ^, parentheses, PI, v_name), never by ``eval``.

What is read (docs/reading-notes.md §16 lists it with what is refused):

- ``units si`` (both engines) and ``units cgs`` (LAMMPS); ``variable NAME equal|index|string``,
  ``${NAME}``, ``$x``, ``$(…)``; ``&`` continuation; ``#`` comments; ``include FILE``; ``timestep``;
- LIGGGHTS: ``fix … property/global`` (youngsModulus, poissonsRatio peratomtype; coefficient-
  Restitution, coefficientFriction peratomtypepair; characteristicVelocity scalar); ``pair_style
  gran model hertz|hooke tangential …``; ``fix … particletemplate/sphere`` (radius constant,
  gaussian, lognormal, uniform), ``particledistribution/discrete``; insertion ``vel constant``;
  ``fix … wall/gran model … primitive type T …`` and ``… mesh n_meshes N meshes …`` with
  ``fix … mesh/surface … type T``; ``fix … gravity``;
- LAMMPS: ``pair_style granular`` with ``pair_coeff I J hertz/material E e ν … damping tsuji`` or
  ``hooke kn γn … damping velocity``; ``pair_style gran/hooke(/history) kn kt γn γt μ flag``;
  ``fix … wall/gran …`` planes; sizes from ``create_atoms`` with ``set type|atom … diameter|density``
  and ``fix pour … diam one|range|poly … dens …``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import ClassVar

from ._record import Record
from .errors import BadInputFile

MAX_LINE = 100_000  # characters in one (continued) line
MAX_INCLUDE_DEPTH = 16
MAX_SUBSTITUTIONS = 1000  # per line: deeper means a variable defined through itself

# Commands that do not change materials, sizes, the contact model or the step.
IGNORED = {
    "atom_style", "atom_modify", "boundary", "newton", "communicate", "comm_modify", "comm_style", "neighbor",
    "neigh_modify", "thermo", "thermo_style", "thermo_modify", "dump", "dump_modify", "undump", "compute",
    "compute_modify", "run", "region", "processors", "restart", "write_restart",
    "write_data", "write_dump", "unfix", "change_box", "balance", "echo", "log", "print", "delete_atoms",
    "velocity", "hard_particles", "soft_particles", "dimension", "lattice", "uncompute", "shell", "clear",
    "reset_timestep", "modify_timestep", "orient", "label", "info", "partition", "suffix", "package", "special_bonds",
    "displace_atoms", "run_style", "min_style", "minimize",
}  # fmt: skip
# Fix styles that do not either (integration, output, forcing other than gravity, checks).
IGNORED_FIXES = {
    "nve/sphere", "nve", "ave/time", "ave/atom", "ave/spatial", "ave/chunk", "ave/histo", "print", "balance",
    "check/timestep/gran", "move/mesh", "viscous", "enforce2d", "store/state", "momentum", "deform",
    "setforce", "addforce", "aveforce", "spring", "nve/limit", "nvt", "langevin", "heat/gran", "efield",
}  # fmt: skip
IGNORED_PROPERTIES = {"coefficientRollingFriction", "coefficientRollingViscousDamping", "coefficientRollingStiffness"}
# cgs (LAMMPS) to SI factors
CGS = {"length": 1e-2, "density": 1e3, "pressure": 0.1, "velocity": 1e-2, "acceleration": 1e-2, "stiffness": 1e-3}


class Where(Record):
    """Where a value came from: ``file`` and ``line`` (1-based)."""

    _fields = ("file", "line")
    __slots__ = _fields

    def __str__(self) -> str:
        return f"{self.file}:{self.line}"


class ParticleClass(Record):
    """Particles of one atom type and one radius (a distribution is judged at its smallest radius)."""

    _fields = ("label", "atom_type", "radius", "density", "where", "note")
    __slots__ = _fields


class DeckWall(Record):
    """A wall of the deck: ``atom_type`` its material's type (LIGGGHTS) or None (LAMMPS: the particle's
    own material and the wall fix's law, ``law``), ``where`` its fix."""

    _fields = ("label", "atom_type", "law", "where")
    __slots__ = _fields


class PairLaw(Record):
    """The contact law of the deck: ``engine`` "liggghts" or "lammps", ``model`` "hertz" or "hooke",
    ``coefficients`` the style's numbers (by name), ``where`` its line."""

    _fields = ("engine", "model", "coefficients", "where")
    __slots__ = _fields


class Deck(Record):
    """What the time step of the deck depends on; every value SI."""

    _fields = (
        "path",
        "engine",
        "units",
        "timestep",
        "timestep_where",
        "classes",
        "walls",
        "law",
        "type_laws",
        "youngs",
        "poisson",
        "restitution",
        "friction",
        "characteristic_velocity",
        "gravity",
        "insertion_speed",
        "height",
        "notes",
        "fixed_types",
        "timestep_check",
        "skin",
    )
    __slots__ = _fields
    # timestep_check: LIGGGHTS ``fix check/timestep/gran`` (Rayleigh fraction, Hertz fraction, where);
    # skin: the ``neighbor`` skin (m, where). None where the deck has none.
    _defaults: ClassVar[dict] = {"timestep_check": None, "skin": None}


# ---------------------------------------------------------------- expressions (own grammar)


class _Expression:
    """numbers, + − * / ^, unary ±, parentheses, PI, v_name and the functions of :data:`FUNCTIONS`:
    a recursive-descent parser."""

    TOKEN = re.compile(
        r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|(v_\w+|PI|pi|[a-z]+(?=\s*\())|(\*\*|[-+*/^()]))"
    )
    FUNCTIONS: ClassVar[dict] = {"sqrt": math.sqrt, "exp": math.exp, "ln": math.log, "log": math.log,
                                 "sin": math.sin, "cos": math.cos, "tan": math.tan, "abs": abs}  # fmt: skip

    def __init__(self, text, lookup):
        self.text = text
        self.lookup = lookup
        self.tokens = []
        pos = 0
        text = text.strip()
        while pos < len(text):
            match = self.TOKEN.match(text, pos)
            if not match or match.end() == pos:
                raise ValueError(f"cannot read the expression {text!r} at {text[pos : pos + 20]!r}")
            number, name, op = match.groups()
            self.tokens.append(("n", float(number)) if number else ("v", name) if name else ("o", op))
            pos = match.end()
            while pos < len(text) and text[pos].isspace():
                pos += 1
        self.i = 0

    def value(self) -> float:
        result = self._sum()
        if self.i != len(self.tokens):
            raise ValueError(f"cannot read the expression {self.text!r}")
        return result

    def _peek(self):
        return self.tokens[self.i] if self.i < len(self.tokens) else (None, None)

    def _sum(self):
        value = self._product()
        while self._peek() in (("o", "+"), ("o", "-")):
            op = self.tokens[self.i][1]
            self.i += 1
            value = value + self._product() if op == "+" else value - self._product()
        return value

    def _product(self):
        value = self._unary()
        while self._peek() in (("o", "*"), ("o", "/")):
            op = self.tokens[self.i][1]
            self.i += 1
            right = self._unary()
            if op == "/" and right == 0:
                raise ValueError(f"division by zero in {self.text!r}")
            value = value * right if op == "*" else value / right
        return value

    def _unary(self):
        if self._peek() in (("o", "-"), ("o", "+")):
            op = self.tokens[self.i][1]
            self.i += 1
            value = self._unary()
            return -value if op == "-" else value
        return self._power()

    def _power(self):
        base = self._atom()
        if self._peek() in (("o", "^"), ("o", "**")):
            self.i += 1
            return base ** self._unary()  # right-associative
        return base

    def _atom(self):
        kind, value = self._peek()
        self.i += 1
        if kind == "n":
            return value
        if kind == "v":
            if value in self.FUNCTIONS:
                if self._peek() != ("o", "("):
                    raise ValueError(f"{value} needs an argument in {self.text!r}")
                argument = self._atom()
                try:
                    return float(self.FUNCTIONS[value](argument))
                except (ValueError, OverflowError):
                    raise ValueError(f"{value}({argument:g}) is not defined, in {self.text!r}") from None
            if value.startswith("v_"):
                return self.lookup(value[2:])
            if value in ("PI", "pi"):
                return math.pi
            raise ValueError(f"{value} is not a function dtcalc evaluates, in {self.text!r}")
        if (kind, value) == ("o", "("):
            inner = self._sum()
            if self._peek() != ("o", ")"):
                raise ValueError(f"a parenthesis is not closed in {self.text!r}")
            self.i += 1
            return inner
        raise ValueError(f"cannot read the expression {self.text!r}")


# ---------------------------------------------------------------- the reader


class _Reader:
    def __init__(self, name: str):
        self.name = name
        self.variables: dict[str, tuple[str, str]] = {}  # name -> (style, text)
        self.units = None
        self.engine = None
        self.timestep = self.timestep_where = None
        self.props: dict[str, tuple[str, list[float], Where]] = {}
        self.pair_style = None
        self.granular_coeffs: dict[tuple[int, int], tuple[str, dict, Where]] = {}
        self.templates: dict[str, tuple[int, float, float, str, Where]] = {}
        self.classes: list[ParticleClass] = []
        self.walls: list[DeckWall] = []
        self.meshes: dict[str, int] = {}
        self.diameters: dict[int, tuple[float, Where]] = {}
        self.densities: dict[int, tuple[float, Where]] = {}
        self.created_types: set[int] = set()
        self.gravity = None
        self.insertion_speed = None
        self.box = None
        self.notes: list[str] = []
        self.groups: dict[str, set[int] | None] = {"all": None}  # group -> its atom types (None: not by type)
        self.fixed_types: set[int] = set()
        self.timestep_check = None  # fix check/timestep/gran: (Rayleigh fraction, Hertz fraction, where)
        self.skin = None  # neighbor skin: (m, where)
        self.ntypes = 999  # until create_box says how many atom types there are

    # -- errors and values

    def fail(self, where: Where, message: str):
        raise BadInputFile(where.file, where.line, message)

    def number(self, text: str, where: Where, what: str) -> float:
        try:
            value = float(text)
        except ValueError:
            self.fail(where, f"{what}: {text!r} is not a number")
        if not math.isfinite(value):
            self.fail(where, f"{what}: {text!r} is not a finite number")
        return value

    def si(self, value: float, kind: str) -> float:
        return value * CGS[kind] if self.units == "cgs" else value

    def variable(self, name: str, where: Where, depth: int = 0) -> float:
        if depth > 50:
            self.fail(where, f"variable {name} is defined through itself")
        if name not in self.variables:
            self.fail(where, f"variable {name} is not defined")
        style, text = self.variables[name]
        try:
            return (
                float(text)
                if style != "equal"
                else _Expression(text, lambda n: self.variable(n, where, depth + 1)).value()
            )
        except ValueError as exc:
            self.fail(where, f"variable {name}: {exc}")

    def substitute(self, line: str, where: Where) -> str:
        """``${name}``, ``$x`` and ``$(expr)``, as LAMMPS does before it splits a line into words."""
        count = 0
        out = line
        while "$" in out:
            count += 1
            if count > MAX_SUBSTITUTIONS:
                self.fail(where, "too many substitutions: a variable is defined through itself")
            i = out.index("$")
            if out[i + 1 : i + 2] == "{":
                j = out.find("}", i)
                if j < 0:
                    self.fail(where, "a ${ is not closed")
                name, end = out[i + 2 : j], j + 1
                replacement = self.text_of(name, where)
            elif out[i + 1 : i + 2] == "(":
                depth, j = 0, i + 1
                while j < len(out):
                    depth += {"(": 1, ")": -1}.get(out[j], 0)
                    if depth == 0:
                        break
                    j += 1
                if depth:
                    self.fail(where, "a $( is not closed")
                expr, end = out[i + 2 : j], j + 1
                try:
                    value = _Expression(expr, lambda n: self.variable(n, where)).value()
                except ValueError as exc:
                    self.fail(where, str(exc))
                replacement = repr(value)
            elif out[i + 1 : i + 2].isalnum() or out[i + 1 : i + 2] == "_":
                name, end = out[i + 1], i + 2
                replacement = self.text_of(name, where)
            else:
                self.fail(where, f"cannot read the substitution at {out[i : i + 10]!r}")
            out = out[:i] + replacement + out[end:]
            if len(out) > MAX_LINE:
                self.fail(where, "the line grows past 100,000 characters: a variable is defined through itself")
        return out

    def text_of(self, name: str, where: Where) -> str:
        if name not in self.variables:
            self.fail(where, f"variable {name} is not defined")
        style, text = self.variables[name]
        if style == "equal":
            return repr(self.variable(name, where))
        return text

    # -- lines

    def lines(self, path: Path | None, text: str, depth: int = 0):
        """(Where, words) of each command, continuation and comments handled, variables substituted."""
        name = "<stdin>" if path is None else str(path)
        if "\x00" in text:
            raise BadInputFile(name, 1, "the file is binary, not a text input deck")
        pending, start = "", None
        for number, raw in enumerate(text.splitlines(), 1):
            if len(raw) > MAX_LINE:
                raise BadInputFile(name, number, "the line is longer than 100,000 characters")
            line = _strip_comment(raw)
            if start is None:
                start = number
            if line.rstrip().endswith("&"):
                pending += line.rstrip()[:-1] + " "
                if len(pending) > MAX_LINE:
                    raise BadInputFile(name, start, "the continued line is longer than 100,000 characters")
                continue
            full, pending = pending + line, ""
            where, start = Where(name, start), None
            if not full.strip():
                continue
            full = self.substitute(full, where)
            words = full.split()
            if words[0] == "include":
                if len(words) < 2:
                    self.fail(where, "include: which file?")
                if depth >= MAX_INCLUDE_DEPTH:
                    self.fail(where, "include: files include each other too deeply")
                base = Path(".") if path is None else path.parent
                target = base / words[1]
                try:
                    included = target.read_text(encoding="utf-8")
                except (OSError, UnicodeDecodeError) as exc:
                    self.fail(where, f"include: cannot read {words[1]}: {getattr(exc, 'strerror', None) or exc}")
                yield from self.lines(target, included, depth + 1)
                continue
            yield where, words

    # -- commands

    def command(self, where: Where, words: list[str]):
        name, args = words[0], words[1:]
        handler = getattr(self, "c_" + name.replace("/", "_"), None)
        if handler is not None:
            return handler(where, args)
        if name in IGNORED:
            if name == "region":
                self.region(where, args)
            return None
        self.fail(where, f"{name}: a command dtcalc does not read, and it may change the particles or the contact")

    def c_units(self, where, args):
        style = args[0] if args else ""
        if style == "si":
            self.units = "si"
        elif style == "cgs":
            self.units = "cgs"
        else:
            self.fail(where, f"units {style}: only si (and cgs in LAMMPS) have an SI scale; {style} units do not")

    def c_variable(self, where, args):
        if len(args) < 3:
            self.fail(where, "variable: NAME STYLE VALUE expected")
        name, style, rest = args[0], args[1], args[2:]
        if style not in ("equal", "index", "string"):
            self.fail(where, f"variable {name} {style}: only equal, index and string variables are read")
        self.variables[name] = (style, " ".join(rest) if style != "index" else rest[0])

    def c_timestep(self, where, args):
        if not args:
            self.fail(where, "timestep: which step?")
        value = self.number(args[0], where, "timestep")
        if value <= 0:
            self.fail(where, f"timestep {args[0]}: it must be > 0")
        self.timestep, self.timestep_where = value, where

    def c_pair_style(self, where, args):
        style = args[0] if args else ""
        if style == "gran":
            self.engine = "liggghts"
            keys = dict(zip(args[1::2], args[2::2], strict=False))
            model = keys.get("model")
            if model not in ("hertz", "hooke"):
                self.fail(where, f"pair_style gran model {model}: only the hertz and hooke models are read")
            if "cohesion" in keys:
                self.fail(where, f"pair_style gran cohesion {keys['cohesion']}: cohesion changes the contact; not read")
            if keys.get("tangential", "history") not in ("history", "no_history"):
                self.fail(where, f"pair_style gran tangential {keys['tangential']}: only history and no_history")
            self.pair_style = PairLaw("liggghts", model, keys, where)
        elif style == "granular":
            self.engine = "lammps"
            self.pair_style = PairLaw("lammps", "granular", {}, where)
        elif style in ("gran/hooke", "gran/hooke/history"):
            self.engine = "lammps"
            if len(args) < 7:
                self.fail(where, f"pair_style {style}: kn kt gamman gammat xmu dampflag expected")
            kn = self.number(args[1], where, "kn")
            gamman = self.number(args[3], where, "gamman")
            mu = self.number(args[5], where, "xmu")
            coeffs = {"kn": self.si(kn, "stiffness"), "gamman": gamman, "friction": mu}
            self.pair_style = PairLaw("lammps", "hooke", coeffs, where)
        elif style == "gran/hertz/history":
            self.fail(
                where, "pair_style gran/hertz/history: its damping grows as √δ, a law dtcalc's engine does not run"
            )
        else:
            self.fail(where, f"pair_style {style}: not a granular style dtcalc reads (gran, granular, gran/hooke)")

    def c_pair_coeff(self, where, args):
        if self.pair_style is None:
            self.fail(where, "pair_coeff before pair_style")
        if self.pair_style.model != "granular":
            return None  # LIGGGHTS' `pair_coeff * *` and gran/hooke's carry no coefficients
        if len(args) < 3:
            self.fail(where, "pair_coeff: I J model … expected")
        types = [self.type_range(t, where) for t in args[:2]]
        law = self.granular_law(where, args[2:])
        for i in types[0]:
            for j in types[1]:
                self.granular_coeffs[(min(i, j), max(i, j))] = (*law, where)

    def granular_law(self, where, words):
        """(model, coefficients) of a LAMMPS granular law: hertz/material + damping tsuji, hooke + velocity."""
        model = words[0]
        damping = words[words.index("damping") + 1] if "damping" in words else "viscoelastic"
        if model == "hertz/material":
            if damping != "tsuji":
                self.fail(
                    where, f"hertz/material with damping {damping}: only damping tsuji (the form of eq 14) is read"
                )
            e, damp, nu = (
                self.number(w, where, n) for w, n in zip(words[1:4], ("E", "damping", "poisson"), strict=True)
            )
            coeffs = {"youngs": self.si(e, "pressure"), "restitution": damp, "poisson": nu}
        elif model == "hooke":
            if damping != "velocity":
                self.fail(where, f"hooke with damping {damping}: only damping velocity (eqs 6, 9) is read")
            kn, eta = (self.number(w, where, n) for w, n in zip(words[1:3], ("kn", "damping"), strict=True))
            coeffs = {"kn": self.si(kn, "stiffness"), "damping": eta * (1e-3 if self.units == "cgs" else 1.0)}
        else:
            self.fail(where, f"pair_coeff … {model}: only hertz/material and hooke are read")
        if "tangential" in words:
            t = words[words.index("tangential") + 1 :]
            if t[0] in ("mindlin", "linear_history") and len(t) >= 4:
                coeffs["friction"] = self.number(t[3], where, "tangential xmu")
        for word in ("rolling", "twisting"):
            if word in words:
                self.notes.append(f"{where}: {word} resistance is not judged (it does not set the step here)")
        return model, coeffs

    def type_range(self, text: str, where: Where) -> range:
        if text == "*":
            return range(1, self.ntypes + 1)
        match = re.fullmatch(r"(\d*)\*(\d*)", text)
        if match:
            lo, hi = match.groups()
            return range(int(lo or 1), int(hi or self.ntypes) + 1)
        try:
            return range(int(text), int(text) + 1)
        except ValueError:
            self.fail(where, f"{text!r} is not an atom type")

    def c_fix(self, where, args):
        if len(args) < 3:
            self.fail(where, "fix: ID group style expected")
        fid, style, rest = args[0], args[2], args[3:]
        self.group_of_fix = args[1]
        handler = getattr(self, "f_" + style.replace("/", "_"), None)
        if handler is not None:
            return handler(where, fid, rest)
        if style in IGNORED_FIXES or style.startswith("ave/"):
            return None
        if style.startswith("insert/"):
            return self.insertion(where, rest)
        self.fail(where, f"fix {style}: a fix dtcalc does not read, and it may change the particles or the contact")

    def f_check_timestep_gran(self, where, fid, rest):
        """fix ID group check/timestep/gran nevery fraction_rayleigh fraction_hertz: the deck's own limits."""
        if len(rest) >= 3:
            rayleigh = self.number(rest[1], where, "check/timestep/gran Rayleigh fraction")
            hertz = self.number(rest[2], where, "check/timestep/gran Hertz fraction")
            self.timestep_check = (rayleigh, hertz, where)

    def c_neighbor(self, where, args):
        """neighbor skin style: the skin of the neighbour lists (LIGGGHTS' check/timestep/gran skin test)."""
        if args:
            self.skin = (self.si(self.number(args[0], where, "neighbor skin"), "length"), where)

    def c_create_box(self, where, args):
        if args:
            self.ntypes = int(self.number(args[0], where, "create_box types"))

    def c_group(self, where, args):
        if len(args) >= 3 and args[1] == "type":
            types = set()
            for word in args[2:]:
                types.update(self.type_range(word, where) if "*" in word else [int(self.number(word, where, "type"))])
            self.groups[args[0]] = types
        elif args:
            self.groups[args[0]] = None  # by region, id, …: which types it holds is not known here

    def f_freeze(self, where, fid, rest):
        group = self.group_of_fix
        types = self.groups.get(group)
        if types is None:
            self.fail(where, f"fix freeze on group {group}: fixed particles are read from a group of atom types only")
        self.fixed_types.update(types)

    def f_property_global(self, where, fid, rest):
        if len(rest) < 2:
            self.fail(where, "fix property/global: name style values expected")
        name, style, values = rest[0], rest[1], rest[2:]
        if name in IGNORED_PROPERTIES:
            self.notes.append(f"{where}: {name} is not judged (rolling resistance does not set the step here)")
            return None
        known = {
            "youngsModulus",
            "poissonsRatio",
            "coefficientRestitution",
            "coefficientFriction",
            "characteristicVelocity",
        }
        if name not in known:
            self.fail(where, f"fix property/global {name}: a material property dtcalc does not read")
        if style == "peratomtypepair":
            if not values:
                self.fail(where, f"{name}: the number of types is missing")
            n = int(self.number(values[0], where, f"{name} size"))
            numbers = [self.number(v, where, name) for v in values[1:]]
            if len(numbers) != n * n:
                self.fail(
                    where,
                    f"{name} peratomtypepair {n}: {n * n} values expected (an {n}×{n} matrix), found {len(numbers)}",
                )
        else:
            numbers = [self.number(v, where, name) for v in values]
        if name == "youngsModulus":
            numbers = [self.si(v, "pressure") for v in numbers]
        self.props[name] = (style, numbers, where)

    def f_gravity(self, where, fid, rest):
        if not rest:
            self.fail(where, "fix gravity: magnitude expected")
        self.gravity = (abs(self.si(self.number(rest[0], where, "gravity"), "acceleration")), where)

    def f_particletemplate_sphere(self, where, fid, rest):
        keys = _keywords(rest)
        if "atom_type" not in keys:
            self.fail(where, "particletemplate/sphere: atom_type missing")
        atom_type = int(self.number(keys["atom_type"][0], where, "atom_type"))
        density = keys.get("density", [])
        if density[:1] != ["constant"]:
            self.fail(where, "particletemplate/sphere: only density constant is read")
        rho = self.number(density[1], where, "density")
        radius_words = keys.get("radius", [])
        kind = radius_words[0] if radius_words else ""
        if kind == "constant":
            radius, note = self.number(radius_words[1], where, "radius"), ""
        elif kind == "uniform":
            radius, note = self.number(radius_words[1], where, "radius"), "uniform: judged at its smallest radius"
        elif kind in ("gaussian", "lognormal"):
            mu, sigma = (self.number(w, where, "radius") for w in radius_words[1:3])
            if kind == "lognormal":  # LIGGGHTS: mu and sigma of log(r)
                mu, sigma = math.exp(mu), math.exp(mu) * sigma
            radius, note = mu - 3 * sigma, f"{kind}: judged at μ − 3σ"
            if radius <= 0:
                self.fail(where, f"radius {kind}: μ − 3σ = {radius:g} m is not a radius")
        else:
            self.fail(where, f"particletemplate/sphere radius {kind}: constant, uniform, gaussian or lognormal")
        self.templates[fid] = (atom_type, radius, rho, note, where)

    def f_particledistribution_discrete(self, where, fid, rest):
        pairs = rest[2:]
        for name in pairs[0::2]:
            if name not in self.templates:
                self.fail(where, f"particledistribution/discrete: template {name} is not defined")
            atom_type, radius, rho, note, twhere = self.templates[name]
            self.add_class(atom_type, radius, rho, twhere, note)

    def insertion(self, where, rest):
        keys = _keywords(rest)
        if "vel" in keys:
            words = keys["vel"]
            if words[0] != "constant":
                self.fail(where, f"insertion vel {words[0]}: only vel constant is read")
            v = [self.number(w, where, "vel") for w in words[1:4]]
            self.insertion_speed = (math.sqrt(sum(x * x for x in v)), where)

    def f_mesh_surface(self, where, fid, rest):
        keys = _keywords(rest)
        if "type" in keys:
            self.meshes[fid] = int(self.number(keys["type"][0], where, "type"))

    f_mesh_surface_stress = f_mesh_surface

    def f_wall_gran(self, where, fid, rest):
        if self.engine == "lammps" or (rest and rest[0] in ("granular", "hooke", "hooke/history", "hertz/history")):
            self.lammps_wall(where, fid, rest)
            return
        keys = _keywords(rest)
        if "primitive" in keys:
            words = keys["primitive"]
            if words[:1] != ["type"]:
                self.fail(where, "wall/gran primitive: type T expected")
            atom_type = int(self.number(words[1], where, "type"))
            shape = words[2] if len(words) > 2 else "wall"
            self.walls.append(DeckWall(f"{fid}({shape})", atom_type, None, where))
        elif "mesh" in keys:
            names = keys.get("meshes", [])
            if not names:
                self.fail(where, "wall/gran mesh: meshes missing")
            for name in names:
                if name not in self.meshes:
                    self.fail(where, f"wall/gran: mesh {name} is not defined (fix … mesh/surface … type T)")
                self.walls.append(DeckWall(f"{name}(mesh)", self.meshes[name], None, where))
        else:
            self.fail(where, "wall/gran: primitive or mesh expected")

    def lammps_wall(self, where, fid, rest):
        style = rest[0]
        if style == "granular":
            model, coeffs = self.granular_law(where, rest[1:])
            law = (model, coeffs)
        elif style == "hooke/history" or style == "hooke":
            kn = self.si(self.number(rest[1], where, "kn"), "stiffness")
            law = ("gran/hooke", {"kn": kn, "gamman": self.number(rest[3], where, "gamman")})
        else:
            self.fail(where, f"fix wall/gran {style}: only granular and hooke(/history) walls are read")
        self.walls.append(DeckWall(f"{fid}(wall)", None, law, where))

    f_wall_gran_region = f_wall_gran

    def f_pour(self, where, fid, rest):
        if len(rest) < 2:
            self.fail(where, "fix pour: N type seed expected")
        atom_type = int(self.number(rest[1], where, "type"))
        keys = _keywords(rest)
        diam = keys.get("diam", ["one", "1.0"])
        kind = diam[0]
        if kind == "one":
            radius, note = self.number(diam[1], where, "diam") / 2, ""
        elif kind == "range":
            radius, note = self.number(diam[1], where, "diam") / 2, "range: judged at its smallest diameter"
        elif kind == "poly":
            n = int(self.number(diam[1], where, "poly"))
            sizes = [self.number(d, where, "diam") for d in diam[2 : 2 + 2 * n : 2]]
            radius, note = min(sizes) / 2, "poly: judged at its smallest diameter"
        else:
            self.fail(where, f"fix pour diam {kind}: one, range or poly")
        dens = keys.get("dens", ["1.0", "1.0"])
        rho = min(self.number(d, where, "dens") for d in dens[:2])
        self.add_class(atom_type, self.si(radius, "length"), self.si(rho, "density"), where, note)
        if "vel" in keys:
            words = keys["vel"]
            numbers = [self.number(w, where, "vel") for w in words if _is_number(w)]
            if numbers:
                self.insertion_speed = (self.si(max(abs(x) for x in numbers), "velocity"), where)

    def c_create_atoms(self, where, args):
        if not args:
            self.fail(where, "create_atoms: type expected")
        self.created_types.add(int(self.number(args[0], where, "type")))

    def c_set(self, where, args):
        if len(args) < 3:
            return None
        target, ident, rest = args[0], args[1], args[2:]
        keys = dict(zip(rest[0::2], rest[1::2], strict=False))
        types = self.type_range(ident, where) if target == "type" else None
        if target not in ("type", "atom", "group"):
            self.fail(where, f"set {target}: only set type|atom|group is read")
        for key, store, kind in (("diameter", self.diameters, "length"), ("density", self.densities, "density")):
            if key in keys:
                value = self.si(self.number(keys[key], where, key), kind)
                if key == "diameter":
                    value /= 2
                for t in types if types is not None else [0]:
                    store[t] = (value, where)

    def region(self, where, args):
        if len(args) >= 8 and args[1] == "block" and self.box is None:
            try:
                z = [float(args[6]), float(args[7])]
                self.box = (self.si(abs(z[1] - z[0]), "length"), where)
            except ValueError:
                pass

    def add_class(self, atom_type, radius, density, where, note=""):
        label = f"{atom_type}:{radius * 1e3:.4g}mm"  # type and radius
        if any(c.label == label for c in self.classes):
            return
        self.classes.append(ParticleClass(label, atom_type, radius, density, where, note))

    # -- the deck

    def finish(self) -> Deck:
        where = Where(self.name, 1)
        if self.units is None:
            self.fail(where, "no units command: LIGGGHTS and LAMMPS then use lj units, which carry no SI scale")
        if self.timestep is None:
            self.fail(where, "no timestep command: the deck's step is not set")
        if self.pair_style is None:
            self.fail(where, "no pair_style: the contact model is not set")
        for t in sorted(self.created_types):  # LAMMPS sizes from create_atoms and set
            d = self.diameters.get(t) or self.diameters.get(0)
            rho = self.densities.get(t) or self.densities.get(0)
            if d is None or rho is None:
                self.fail(where, f"type {t}: create_atoms without a set … diameter and density")
            self.add_class(t, d[0], rho[0], d[1])
        if not self.classes:
            self.fail(where, "no particles: no particletemplate/sphere, fix pour or create_atoms with set")
        engine = self.pair_style.engine
        if engine == "liggghts":
            self.check_liggghts()
        return Deck(
            self.name, engine, self.units, self.timestep, self.timestep_where, tuple(self.classes), tuple(self.walls),
            self.pair_style, dict(self.granular_coeffs), self._per_type("youngsModulus"),
            self._per_type("poissonsRatio"), self._matrix("coefficientRestitution"),
            self._matrix("coefficientFriction"), self._scalar("characteristicVelocity"), self.gravity,
            self.insertion_speed, self.box, tuple(self.notes), frozenset(self.fixed_types), self.timestep_check,
            self.skin,
        )  # fmt: skip

    def check_liggghts(self):
        for name in ("youngsModulus", "poissonsRatio", "coefficientRestitution"):
            if name not in self.props:
                self.fail(self.pair_style.where, f"pair_style gran needs fix … property/global {name}")
        if self.pair_style.model == "hooke" and "characteristicVelocity" not in self.props:
            self.fail(self.pair_style.where, "model hooke needs fix … property/global characteristicVelocity scalar V")
        n = len(self.props["youngsModulus"][1])
        types = {c.atom_type for c in self.classes} | {w.atom_type for w in self.walls}
        for t in types:
            if not 1 <= t <= n:
                self.fail(self.props["youngsModulus"][2], f"type {t} has no youngsModulus (the list has {n})")

    def _per_type(self, name):
        if name not in self.props:
            return None
        return {i + 1: v for i, v in enumerate(self.props[name][1])}

    def _matrix(self, name):
        if name not in self.props:
            return None
        values = self.props[name][1]
        n = math.isqrt(len(values))
        return {(i + 1, j + 1): values[i * n + j] for i in range(n) for j in range(n)}

    def _scalar(self, name):
        return self.props[name][1][0] if name in self.props else None


def _strip_comment(line: str) -> str:
    quoted = False
    for i, ch in enumerate(line):
        if ch == '"':
            quoted = not quoted
        elif ch == "#" and not quoted:
            return line[:i]
    return line


def _keywords(words: list[str]) -> dict[str, list[str]]:
    """Each keyword of a fix with the words after it (up to the end: consumers take what they need)."""
    return {w: words[i + 1 :] for i, w in enumerate(words) if not _is_number(w)}


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_deck(text: str, path: str | Path | None = None) -> Deck:
    """The deck ``text`` (read from ``path``, whose folder includes are relative to; None: stdin)."""
    file = None if path is None else Path(path)
    reader = _Reader("<stdin>" if file is None else str(file))
    for where, words in reader.lines(file, text):
        reader.command(where, words)
    return reader.finish()


__all__ = ["Deck", "DeckWall", "PairLaw", "ParticleClass", "Where", "read_deck"]
