"""The commands both engines share, the lists of what is ignored and refused, and the finished deck."""

from __future__ import annotations

import math
import re
from pathlib import Path

from ..errors import BadInputFile
from .preprocess import Preprocessor
from .records import Deck, ParticleClass, Where
from .regions import cut_short, read_region
from .state import EngineState

# Commands that do not change materials, sizes, the contact model or the step.
IGNORED = {
    "atom_modify", "boundary", "newton", "communicate", "comm_modify", "comm_style", "neighbor",
    "neigh_modify", "thermo", "thermo_style", "thermo_modify", "thermo_log", "dump", "dump_modify", "undump",
    "compute", "compute_modify", "run", "region", "processors", "restart", "write_restart", "write_data",
    "write_dump", "write_coeff", "unfix", "change_box", "balance", "echo", "log", "print", "delete_atoms",
    "dimension", "lattice", "uncompute", "shell", "clear", "reset_timestep",
    "modify_timestep", "orient", "label", "jump", "next", "info", "partition", "suffix", "package",
    "special_bonds", "displace_atoms", "run_style", "min_style", "minimize", "molecule", "fix_modify",
    "delete_bonds", "mass", "timer", "write_mesh", "reset_atom_ids", "kspace_style", "kspace_modify",
    "group2ndx", "plugin", "python", "quit", "neigh_settings", "create_bonds", "replicate",
}  # fmt: skip
# … of which these are read all the same (a region's shape, the lattice, the skin, the dimension)
READ_IGNORED = {"region", "lattice", "neighbor", "dimension"}
# Fix styles that do not either (integration, output, checks, forcing other than gravity, heat, CFD hooks).
IGNORED_FIXES = {
    "nve/sphere", "nve", "nve/asphere", "nve/limit", "nvt", "nvt/sphere", "nph/sphere", "langevin", "viscous",
    "ave/time", "ave/atom", "ave/spatial", "ave/chunk", "ave/histo", "ave/euler", "ave/correlate", "print",
    "balance", "enforce2d", "store/state", "momentum", "deform", "setforce", "addforce",
    "aveforce", "spring", "efield", "heat/gran", "heat/gran/conduction", "heat/gran/radiation",
    "property/atom", "property/atom/tracer", "property/atom/regiontracer/time", "scalartransport/equation",
    "couple/cfd", "couple/cfd/force", "couple/cfd/force/implicit", "couple/cfd/convection",
    "couple/cfd/parcels", "couple/cfd/dissolve", "massflow/mesh", "massflow/mesh/sieve", "wear/ms",
    "wear/finnie", "deform/check", "recenter", "dt/reset", "temp/rescale", "ttm", "external", "halt",
    "contactproperty/atom", "contactproperty/atom/wall", "sph/density/continuity",
    "nve/sphere/omp", "buoyancy", "drag", "lineforce", "planeforce", "orient", "wall/reflect", "bond/break",
    "bond/create", "remove", "continuum/weighted", "property/atom/lammps", "pair/tracker", "ave/grid",
}  # fmt: skip
# Physics dtcalc cannot judge: refused, saying why.
REFUSED_FIXES = {
    "rigid": "rigid bodies (molecules of spheres) are not single spheres",
    "rigid/small": "rigid bodies (molecules of spheres) are not single spheres",
    "rigid/nve": "rigid bodies are not single spheres", "rigid/nve/small": "rigid bodies are not single spheres",
    "rigid/nvt": "rigid bodies are not single spheres", "rigid/nvt/small": "rigid bodies are not single spheres",
    "multisphere": "multisphere clumps are not single spheres",
    "multisphere/advanced": "multisphere clumps are not single spheres",
    "particletemplate/multisphere": "multisphere clumps are not single spheres",
    "particletemplate/multiplespheres": "clumps of spheres are not single spheres",
    "particletemplate/superquadric": "superquadric particles are not spheres",
    "particletemplate/convexhull": "convex-hull particles are not spheres",
    "grow": "particle sizes change during the run",
    "bond/gran": "bonded particles are not free spheres",
}  # fmt: skip
REFUSED_ATOM_STYLES = {"ellipsoid", "body", "sph", "superquadric", "line", "tri", "convexhull", "bond/gran",
                       "sph/var", "peri", "concentric"}  # fmt: skip

UNIT_STYLES = ("si", "cgs", "lj")
# the lattices whose spacing is one length (lattice.cpp): their basis atoms and dimension, for lj units' density
LATTICE_BASIS = {"sc": (1, 3), "bcc": (2, 3), "fcc": (4, 3), "diamond": (8, 3), "sq": (1, 2), "sq2": (2, 2)}
# cgs to SI factors
CGS = {"length": 1e-2, "density": 1e3, "pressure": 0.1, "velocity": 1e-2, "acceleration": 1e-2, "stiffness": 1e-3,
       "mass/time": 1e-3, "1/time": 1.0, "time": 1.0, "1/(time*length)": 1e2, "surface energy": 1e-3,
       "energy density": 0.1, "mass": 1e-3, "areal density": 10.0}  # fmt: skip
UNIT_NAMES = {"si": {"time": "s", "length": "m", "velocity": "m/s", "acceleration": "m/s²"},
              "cgs": {"time": "s", "length": "m", "velocity": "m/s", "acceleration": "m/s²"},
              "lj": {"time": "τ", "length": "σ", "velocity": "σ/τ", "acceleration": "σ/τ²"}}  # fmt: skip


def is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def keywords(words: list[str]) -> dict[str, list[str]]:
    """Each keyword of a fix with the words after it (up to the end: consumers count what they take)."""
    out: dict[str, list[str]] = {}
    for i, w in enumerate(words):
        if not is_number(w) and w not in out:
            out[w] = words[i + 1 :]
    return out


class DeckReader(EngineState):
    """The reader's state and the commands both engines share; the engines' own commands are mixed in
    (:mod:`.liggghts`, :mod:`.lammps`)."""

    def __init__(
        self, name: str, variables: dict[str, str] | None = None, strict: bool = False, liggghts: bool = False
    ):
        self.name = name
        self.pre = Preprocessor(variables, quotes_protect=liggghts)
        self.strict = strict
        self.units = None
        self.engine = None
        self.dimension = 3
        self.timestep = self.timestep_where = None
        self.props: dict[str, tuple[str, list[float], Where]] = {}
        self.pair_style = None
        self.granular_coeffs: dict[tuple[int, int], tuple[str, dict, Where]] = {}
        self.coeff_rules: list = []  # (types I, types J, law, ContactDescription) of each granular pair_coeff
        self.contacts: dict = {}
        self.templates: dict[str, tuple[int, float, float, str, Where]] = {}
        self.classes: list[ParticleClass] = []
        self.walls: list = []
        self.liggghts_wall_laws: dict[int, tuple[dict, Where]] = {}  # index in walls → (its fix's law keys, line)
        self.meshes: dict[str, tuple[int, Where]] = {}
        self.read_data_lines: set = set()
        self.mesh_points: dict = {}  # mesh fix ID → its placed vertices (N×3, SI) or why they are not known
        self.diameters: dict[int, tuple[float, Where]] = {}
        self.densities: dict[int, tuple] = {}  # type → (density, where) or (mass | areal density, where, keyword)
        self.set_velocities: dict[tuple[str, str], list] = {}  # (set style, ID) → [vx, vy, vz, where]
        self.created_types: set[int] = set()
        self.gravity = None
        self.gravity_axis = 2
        self.gravity_down = True  # gravity towards lower coordinates along its axis
        self.insertion_regions: list[tuple[str, Where]] = []  # the regions particles are inserted in
        self.planes: list[tuple[int, float, str]] = []  # (axis, position, label) of each plane wall
        self.speeds: list[tuple[float, str, str]] = []  # (speed, where it came from, "particle"|"wall")
        self.regions: dict[str, tuple[list[float], Where]] = {}
        self.region_shapes: dict = {}  # name → dtcalc.decks.regions.Region, for region walls
        self.region_history: dict = {}  # name → [(Region, its motion's rates when it was defined)]
        self.region_walls: list = []  # (region name, where) of each fix wall/gran/region
        self.regions_in_box_units = liggghts  # a region's default units: LIGGGHTS' box, LAMMPS' lattice
        self.lattice = None  # the last lattice command: (its spacing, or None where it differs by axis; words, where)
        self.box = None
        self.notes: list[str] = []
        self.warnings: list[str] = []
        self.ignored: dict[str, None] = {}
        self.not_judged: dict[str, None] = {}
        self.groups: dict[str, set[int] | None] = {"all": None}
        self.fixed_types: set[int] = set()
        self.ntypes = 999  # until create_box says how many atom types there are
        self.atom_style = "atomic"
        self.restart = None
        self.skin = None
        self.timestep_check = None  # fix check/timestep/gran: (Rayleigh fraction, Hertz fraction, where)
        self.hard_particles = False
        self.soft_particles = False
        self.inserting = False  # an insertion fix: the atom count changes during runs
        self.coarse_graining = None  # LIGGGHTS-PFM coarsegraining: (factor, where)

    # -- errors and values

    def fail(self, where: Where, message: str):
        raise BadInputFile(where.file, where.line, message)

    def need(self, where: Where, args: list[str], n: int, usage: str):
        """Count the arguments before reading them: fewer than ``n`` is refused with ``usage``."""
        if len(args) < n:
            self.fail(where, f"{usage} expected, found {len(args)} argument{'s' if len(args) != 1 else ''}")

    def number(self, text: str, where: Where, what: str) -> float:
        try:
            value = float(text)
        except (ValueError, TypeError):
            self.fail(where, f"{what}: {text!r} is not a number")
        if not math.isfinite(value):
            self.fail(where, f"{what}: {text!r} is not a finite number")
        return value

    def positive(self, text: str, where: Where, what: str) -> float:
        value = self.number(text, where, what)
        if value <= 0:
            self.fail(where, f"{what}: {text} must be > 0")
        return value

    def integer(self, text: str, where: Where, what: str) -> int:
        value = self.number(text, where, what)
        if value != int(value) or abs(value) > 1e9:
            self.fail(where, f"{what}: {text!r} is not an integer")
        return int(value)

    def si(self, value: float, kind: str) -> float:
        """A value in the deck's units, in SI (cgs converted; si and lj as they are)."""
        return value * CGS[kind] if self.units == "cgs" else value

    def unit(self, kind: str) -> str:
        return UNIT_NAMES[self.units or "lj"][kind]

    def ignore(self, what: str):
        self.ignored.setdefault(what, None)

    def unknown(self, where: Where, what: str):
        message = f"{where}: {what}: not known to dtcalc; judged as if it did not change the contact or the step"
        if self.strict:
            self.fail(where, f"{what}: not known to dtcalc (--strict refuses what it does not know)")
        self.warnings.append(message)

    # -- commands

    def command(self, where: Where, words: list[str]):
        name, args = words[0], words[1:]
        deferred, self.pre.deferred = self.pre.deferred, None
        if deferred is not None:
            return self.deferred_command(where, name, args, deferred)
        try:
            if name == "run":
                self.after_run(args)
            elif name == "reset_timestep" and args and is_number(args[0]):
                self.pre.thermo["step"] = float(args[0])
            if name == "variable":
                note = self.pre.define(where, args)
                if note:
                    self.notes.append(note)
                return None
            handler = getattr(self, "c_" + name.replace("/", "_"), None)
            if handler is not None:
                return handler(where, args)
            if name in IGNORED:
                if name == "region":
                    self.region(where, args)
                elif name == "lattice":
                    self.read_lattice(where, args)
                elif name == "neighbor":
                    self.neighbor(where, args)
                elif name == "dimension" and args:
                    self.dimension = self.integer(args[0], where, "dimension")
                self.ignore(name)
                return None
            self.unknown(where, name)
        except BadInputFile:
            raise
        except (IndexError, KeyError, ValueError, TypeError, OverflowError) as exc:  # a safety net, never a traceback
            self.fail(where, f"{name}: its arguments are short or malformed ({type(exc).__name__}: {exc})")
        return None

    def deferred_command(self, where: Where, name: str, args: list[str], deferred):
        """A line whose substitution needs a value known only during a run (``deferred``): a variable defined by
        it stands for that value; a command whose arguments dtcalc does not read is ignored, as it would be;
        any other is refused, naming the chain of variables to the value."""
        if name == "variable" and args:
            self.pre.defer(args[0], deferred, where)
            return None
        style = args[2] if name == "fix" and len(args) >= 3 else None
        if name == "run":  # the run's length is not known: step and time after it neither
            self.pre.thermo.pop("step", None)
            self.pre.thermo.pop("time", None)
        unread = (name in IGNORED and name not in READ_IGNORED) or name in ("if", "label", "jump", "next")
        unread = unread or (style is not None and (style in IGNORED_FIXES or style.startswith(("ave/", "print"))))
        if unread:
            self.ignore(name if style is None else f"fix {style}")
            return None
        self.fail(where, f"{name}: {deferred.message}; dtcalc reads this command and needs that value")

    def deck_units(self, value: float, kind: str) -> float:
        """An SI value back in the deck's units (cgs; si and lj as they are)."""
        return value / CGS[kind] if self.units == "cgs" else value

    def c_units(self, where, args):
        self.need(where, args, 1, "units STYLE")
        style = args[0]
        if style not in UNIT_STYLES:
            self.fail(where, f"units {style}: dtcalc reads si, cgs and lj units only")
        if self.units is not None and self.units != style and (self.timestep or self.classes or self.props):
            self.fail(where, f"units {style}: the units change after values were given in {self.units}")
        self.units = style

    def c_atom_style(self, where, args):
        self.need(where, args, 1, "atom_style STYLE")
        styles = args[1:] if args[0] == "hybrid" else args[:1]
        for style in styles:
            if style in REFUSED_ATOM_STYLES or style.startswith("sph/"):
                self.fail(where, f"atom_style {style}: particles that are not spheres, which dtcalc cannot judge")
        self.atom_style = args[0] if args[0] != "hybrid" else "hybrid"
        self.ignore("atom_style")

    def c_hard_particles(self, where, args):
        self.need(where, args, 1, "hard_particles yes|no")
        self.hard_particles = args[0] == "yes"

    def c_soft_particles(self, where, args):
        self.need(where, args, 1, "soft_particles yes|no")
        self.soft_particles = args[0] == "yes"

    def c_timestep(self, where, args):
        self.need(where, args, 1, "timestep DT")
        value = self.number(args[0], where, "timestep")
        if value <= 0:
            self.fail(where, f"timestep {args[0]}: it must be > 0")
        self.timestep, self.timestep_where = self.si(value, "time"), where
        self.pre.thermo["dt"] = value

    def neighbor(self, where, args):
        self.need(where, args, 2, "neighbor SKIN STYLE")
        self.skin = (self.si(self.number(args[0], where, "neighbor skin"), "length"), where)

    def read_lattice(self, where, args):
        """``lattice STYLE SCALE …``: the spacing that scales a region given in lattice units (lattice.cpp): the
        scale itself for ``none`` and, in si and cgs, for the cubic and square lattices; in lj units the scale is
        a reduced density, and the spacing (basis atoms / density)^(1/dimension). Lattices whose spacings differ
        by axis (hex, hcp, custom, ``orient``, unequal ``spacing``) are noted as such: a region in lattice
        units under one is refused (:meth:`region`)."""
        self.need(where, args, 2, "lattice STYLE SCALE")
        style, scale = args[0], self.positive(args[1], where, f"lattice {args[0]} scale")
        options = keywords(args[2:])
        if style == "none":
            spacing = scale
        elif style in LATTICE_BASIS and set(options) <= {"origin", "spacing"}:
            basis, dimension = LATTICE_BASIS[style]
            spacing = scale if self.units not in (None, "lj") else (basis / scale) ** (1.0 / dimension)
            factors = {self.number(w, where, f"lattice {style} spacing") for w in options.get("spacing", ["1"])[:3]}
            spacing = spacing * factors.pop() if len(factors) == 1 else None
        else:
            spacing = None
        self.lattice = (spacing, " ".join(args), where)

    def region_scale(self, args, where) -> float:
        """What the lengths of region ``args`` are multiplied by: the lattice's spacing where the region is in
        lattice units (``units lattice``, LAMMPS' default; LIGGGHTS' is box), else 1."""
        rest = args[2:]
        units = rest[rest.index("units") + 1] if "units" in rest[:-1] else None
        lattice_units = units == "lattice" or (units is None and not self.regions_in_box_units)
        if not lattice_units or self.lattice is None:
            return 1.0
        spacing, words, lattice_where = self.lattice
        if spacing is None:
            self.fail(where, f"region {args[0]}: its lengths are in lattice units, under `lattice {words}` "
                             f"({lattice_where}), whose spacing dtcalc does not read (it reads none and sc, bcc, fcc, "
                             "diamond, sq, sq2 with one spacing for every axis, not orient): give the region "
                             "`units box`")  # fmt: skip
        return spacing

    def region(self, where, args):
        short = cut_short(args)
        if short is not None:
            self.fail(where, short)
        scale = self.region_scale(args, where) if len(args) >= 2 and args[1] != "delete" else 1.0
        shape = read_region(args, where, scale)
        if shape is not None:
            self.region_shapes[args[0]] = shape
            self.region_history.setdefault(args[0], []).append((shape, self.motion_rates(shape)))
        elif args[1:2] == ["delete"]:
            self.region_shapes.pop(args[0], None)
        if len(args) >= 8 and args[1] == "block":
            bounds = []
            for word in args[2:8]:
                try:
                    bounds.append(float(word))
                except ValueError:  # INF, EDGE, v_name: not a bound dtcalc reads
                    return
            if all(math.isfinite(b) for b in bounds):
                self.regions[args[0]] = ([self.si(b * scale, "length") for b in bounds], where)

    def type_range(self, text: str, where: Where) -> range:
        if text == "*":
            return range(1, self.ntypes + 1)
        match = re.fullmatch(r"(\d*)\*(\d*)", text)
        if match:
            lo, hi = match.groups()
            return range(int(lo or 1), int(hi or self.ntypes) + 1)
        t = self.integer(text, where, "atom type")
        if t < 1:
            self.fail(where, f"atom type {text}: types count from 1")
        return range(t, t + 1)

    def c_fix(self, where, args):
        self.need(where, args, 3, "fix ID GROUP STYLE")
        fid, style, rest = args[0], args[2], args[3:]
        self.group_of_fix = args[1]
        self.inserting = self.inserting or style.startswith(("insert/", "pour", "deposit"))
        if style.startswith(("insert/", "pour", "deposit")) and "region" in rest[:-1]:
            self.insertion_regions.append((rest[rest.index("region") + 1], where))
        if style.startswith("wall/gran"):
            self.wall_planes(fid, rest)
        if style in REFUSED_FIXES:
            self.fail(where, f"fix {style}: {REFUSED_FIXES[style]}, which dtcalc cannot judge")
        handler = getattr(self, "f_" + style.replace("/", "_"), None)
        if handler is None and style.startswith("mesh/surface"):  # every variant (stress, servo, deform, …) is a mesh
            handler = self.f_mesh_surface
        if handler is not None:
            return handler(where, fid, rest)
        if style in IGNORED_FIXES or style.startswith(("ave/", "couple/cfd", "heat/", "wear/")):
            self.ignore(f"fix {style}")
            return None
        if style.startswith("insert/"):
            return self.insertion(where, rest)
        self.unknown(where, f"fix {style}")
        return None

    def wall_planes(self, fid, rest):
        """The positions of a plane wall (LIGGGHTS ``primitive type T zplane Z``, LAMMPS ``zplane LO HI``), for
        the free fall to the first wall below the insertion region."""
        for axis, name in enumerate(("xplane", "yplane", "zplane")):
            if name in rest:
                for word in rest[rest.index(name) + 1 : rest.index(name) + 3]:
                    if is_number(word):
                        self.planes.append((axis, self.si(float(word), "length"), f"{fid}({name})"))

    def f_check_timestep_gran(self, where, fid, rest):
        """fix ID group check/timestep/gran nevery fraction_rayleigh fraction_hertz: the deck's own limits."""
        self.need(where, rest, 3, "fix check/timestep/gran NEVERY FRACTION_RAYLEIGH FRACTION_HERTZ")
        rayleigh = self.number(rest[1], where, "check/timestep/gran Rayleigh fraction")
        hertz = self.number(rest[2], where, "check/timestep/gran Hertz fraction")
        self.timestep_check = (rayleigh, hertz, where)

    def f_adapt(self, where, fid, rest):
        self.need(where, rest, 2, "fix adapt N ATTRIBUTE …")
        for i, word in enumerate(rest[1:], 1):
            if word == "atom" and rest[i + 1 : i + 2] in (["diameter"], ["diameter/disc"]):
                self.fail(where, "fix adapt … atom diameter: particle sizes change during the run, which dtcalc "
                          "cannot judge")  # fmt: skip
            if word == "pair":
                self.fail(where, "fix adapt … pair: the contact law changes during the run, which dtcalc cannot judge")
        self.ignore("fix adapt")

    def c_create_box(self, where, args):
        self.need(where, args, 2, "create_box N REGION")
        self.ntypes = self.integer(args[0], where, "create_box types")
        if not 1 <= self.ntypes <= 10_000:
            self.fail(where, f"create_box {args[0]}: a number of atom types from 1 to 10,000 expected")
        if args[1] in self.regions:
            self.box = self.regions[args[1]]
            self.box_thermo()
        self.pre.thermo["atoms"] = 0.0

    def c_group(self, where, args):
        self.need(where, args, 2, "group ID STYLE …")
        if len(args) >= 3 and args[1] == "type":
            types = set()
            for word in args[2:]:
                if word.startswith("<>"):
                    continue
                types.update(self.type_range(word, where))
            self.groups[args[0]] = types
        else:
            self.groups[args[0]] = None  # by region, id, …: which types it holds is not known here
        self.ignore("group")

    def f_freeze(self, where, fid, rest):
        group = self.group_of_fix
        types = self.groups.get(group)
        if types is None:
            self.fail(where, f"fix freeze on group {group}: fixed particles are read from a group of atom types only")
        self.fixed_types.update(types)

    def f_gravity(self, where, fid, rest):
        self.need(where, rest, 1, "fix gravity MAGNITUDE [vector X Y Z | spherical PHI THETA | chute ANGLE]")
        g = abs(self.si(self.number(rest[0], where, "gravity"), "acceleration"))
        direction = None
        if rest[1:2] == ["vector"]:
            self.need(where, rest, 5, "fix gravity G vector X Y Z")
            direction = [self.number(w, where, "gravity vector") for w in rest[2:5]]
        elif rest[1:2] == ["spherical"]:
            self.need(where, rest, 4, "fix gravity G spherical PHI THETA")
            phi, theta = (math.radians(self.number(w, where, "gravity angle")) for w in rest[2:4])
            direction = (
                [math.sin(theta), math.cos(theta), 0.0]
                if self.dimension == 2
                else [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)]
            )
        elif rest[1:2] == ["chute"]:
            direction = [0.0, 0.0, 1.0] if self.dimension == 3 else [0.0, 1.0, 0.0]
        elif self.dimension == 2:
            direction = [0.0, 1.0, 0.0]
        if direction is not None and any(abs(d) > 0 for d in direction):
            self.gravity_axis = max(range(3), key=lambda k: abs(direction[k]))
            # the direction's sign where the deck gives one (vector, spherical); chute: down (fix_gravity.cpp
            # points it at (sin θ, 0, −cos θ))
            self.gravity_down = direction[self.gravity_axis] < 0 if rest[1:2] in (["vector"], ["spherical"]) else True
        self.gravity = (g, where)

    def insertion(self, where, rest):
        keys = keywords(rest)
        if "vel" in keys:
            words = keys["vel"]
            self.need(where, words, 1, "vel constant|gaussian VX VY VZ")
            if words[0] == "constant":
                self.need(where, words, 4, "vel constant VX VY VZ")
                v = [self.si(self.number(w, where, "vel"), "velocity") for w in words[1:4]]
                self.speeds.append((math.sqrt(sum(x * x for x in v)), f"insertion speed ({where})", "particle"))
            elif words[0] == "gaussian":
                self.need(where, words, 7, "vel gaussian VX VY VZ SX SY SZ")
                v = [self.si(self.number(w, where, "vel"), "velocity") for w in words[1:7]]
                speed = math.sqrt(sum((abs(a) + 3 * abs(s)) ** 2 for a, s in zip(v[:3], v[3:], strict=True)))
                self.speeds.append((speed, f"insertion speed, mean + 3σ ({where})", "particle"))
            else:
                self.fail(where, f"insertion vel {words[0]}: vel constant or gaussian expected")
        self.ignore("fix insert/…")

    def c_create_atoms(self, where, args):
        self.need(where, args, 2, "create_atoms TYPE STYLE …")
        if args[0] == "0":  # a molecule template
            self.fail(where, "create_atoms 0 … mol: molecules of spheres are not single spheres")
        self.created_types.update(self.type_range(args[0], where))
        if args[1] == "single" and "atoms" in self.pre.thermo:
            self.pre.thermo["atoms"] += 1
        else:
            self.pre.thermo.pop("atoms", None)

    def c_set(self, where, args):
        """``set type|atom|group|region ID KEYWORD VALUE …``: diameter, density, density/disc (2-D: an areal
        density, LAMMPS' mass π r² ρ), mass (set.cpp: the mass itself, kept when the diameter changes), and
        vx, vy, vz (an atom's velocity: impact speeds)."""
        self.need(where, args, 4, "set STYLE ID KEYWORD VALUE")
        target, ident, rest = args[0], args[1], args[2:]
        if target not in ("type", "atom", "group", "region", "mol"):
            self.fail(where, f"set {target}: set type|atom|group|region expected")
        keys = dict(zip(rest[0::2], rest[1::2], strict=False))
        types = self.type_range(ident, where) if target == "type" else [0]
        sizes = (("diameter", self.diameters, "length"), ("density", self.densities, "density"),
                 ("density/disc", self.densities, "areal density"), ("mass", self.densities, "mass"))  # fmt: skip
        for key, store, kind in sizes:
            if key in keys:
                word = keys[key]
                if word.startswith("v_"):
                    self.pre.value(word[2:], where)  # refuses an atom variable, naming it
                value = self.si(self.positive(word, where, key), kind)
                if key == "diameter":
                    value /= 2
                for t in types:
                    store[t] = (value, where) if key in ("diameter", "density") else (value, where, key)
        velocity = {axis: keys[f"v{axis}"] for axis in "xyz" if f"v{axis}" in keys}
        if velocity:
            vector = self.set_velocities.setdefault((target, ident), [0.0, 0.0, 0.0, where, "set … vx vy vz"])
            for k, axis in enumerate("xyz"):
                if axis in velocity:
                    vector[k] = self.si(self.number(velocity[axis], where, f"set v{axis}"), "velocity")
            vector[3] = where

    def incompressible_note(self):
        """ν = 0.5 (an incompressible solid, LIGGGHTS' hydrogel tutorial): E* = E/(1 − ν²) and G = E/3 stay finite,
        and so does the Rayleigh time; said so."""
        nus = set(self.props.get("poissonsRatio", (None, []))[1])
        nus |= {c.normal_coefficients.get("poisson") for c in self.contacts.values()}
        if 0.5 in nus:
            self.notes.append(f"{self.name}: Poisson's ratio 0.5 (incompressible): each body's E/(1 − ν²) = 4E/3 "
                              "and G = E/3 stay finite, and so does the Rayleigh time, T_R = πR√(ρ/G)/(0.1631ν + "
                              "0.8766) = πR√(3ρ/E)/0.9582")  # fmt: skip

    def c_velocity(self, where, args):
        self.need(where, args, 2, "velocity GROUP STYLE …")
        if args[1] == "set":
            self.need(where, args, 5, "velocity GROUP set VX VY VZ")
            v = [0.0 if w == "NULL" else self.si(self.number(w, where, "velocity"), "velocity") for w in args[2:5]]
            self.set_velocities[("velocity", args[0])] = [*v, where, "velocity set"]
        elif args[1] == "create":
            self.notes.append(f"{where}: velocity … create: a thermal speed, not read; give --velocity if it is "
                              "faster than the deck's other speeds")  # fmt: skip
        self.ignore("velocity")

    def c_if(self, where, args):
        self.warnings.append(f"{where}: if: dtcalc does not follow the branches of an if; the commands inside "
                             "its quotes were not read")  # fmt: skip
        if self.strict:
            self.fail(where, "if: dtcalc does not follow the branches of an if (--strict refuses it)")

    def c_read_restart(self, where, args):
        self.need(where, args, 1, "read_restart FILE")
        self.restart = where
        self.notes.append(
            f"{where}: read_restart {args[0]}: a binary restart; its particles were not read (judged: the classes "
            "the deck defines elsewhere)"
        )

    def c_read_data(self, where, args):
        self.need(where, args, 1, "read_data FILE")
        self.read_data_lines.add(where)  # (LIGGGHTS-PFM: its diameters are not coarse grained)
        base = Path(self.name).parent if self.name != "<stdin>" else Path(".")
        path = base / args[0] if (base / args[0]).is_file() else Path(args[0])
        try:
            data = path.read_bytes()
        except OSError as exc:
            self.fail(where, f"read_data: cannot read {args[0]}: {exc.strerror or exc}")
        if b"\x00" in data[:4096]:
            self.fail(where, f"read_data {args[0]}: a binary file, not a data file")
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            self.fail(where, f"read_data {args[0]}: not a text file")
        from .datafile import read_data_file

        read_data_file(self, where, args[0], text)

    def add_class(self, atom_type, radius, density, where, note=""):
        lj = self.units in (None, "lj")  # no units command (yet): lj, the engines' default
        label = f"{atom_type}:{radius * (1.0 if lj else 1e3):.4g}{'σ' if lj else 'mm'}"
        if any(c.label == label for c in self.classes):
            return
        self.classes.append(ParticleClass(label, atom_type, radius, density, where, note))

    # -- the deck

    def finish(self) -> Deck:
        where = Where(self.name, 1)
        if self.units is None:
            self.units = "lj"
            self.notes.append(f"{self.name}: no units command: lj units, the engines' default; judged in the deck's "
                              "own units (times in τ, lengths in σ)")  # fmt: skip
        if self.timestep is None:
            self.fail(where, "no timestep command: the deck's step is not set")
        if self.pair_style is None:
            self.fail(where, "no pair_style: the contact model is not set")
        for t in sorted(self.created_types):  # LAMMPS sizes from create_atoms and set
            d = self.diameters.get(t) or self.diameters.get(0)
            if d is None:
                self.fail(where, f"type {t}: create_atoms without a set … diameter (LAMMPS' default diameter 1 "
                          "is not read as a particle size)")  # fmt: skip
            rho = self.density_of(t, d[0])
            if rho is None:
                self.fail(d[1], f"type {t}: its diameter is set here, but no set … density, density/disc or mass")
            self.add_class(t, d[0], rho[0], d[1])
        self.set_speed()
        if not self.classes:
            if self.restart is not None:
                self.fail(self.restart, "read_restart: the restart's particles are binary and not read, and the deck "
                          "defines no particles of its own to judge")  # fmt: skip
            self.fail(where, "no particles: no particletemplate/sphere, fix pour, read_data or create_atoms with set")
        self.coarse_grained()
        self.finish_engine()
        self.incompressible_note()
        self.region_wall_speeds()
        particles = [s for s in self.speeds if s[2] == "particle"]
        fastest = max(particles) if particles else None  # the older single insertion speed, (speed, source)
        height = self.fall_height()
        return Deck(
            self.name, self.pair_style.engine, self.units, self.timestep, self.timestep_where, tuple(self.classes),
            tuple(self.walls), self.pair_style, dict(self.granular_coeffs), self._per_type("youngsModulus"),
            self._per_type("poissonsRatio"), self._matrix("coefficientRestitution"),
            self._matrix("coefficientFriction"), self._scalar("characteristicVelocity"), self.gravity,
            None if fastest is None else fastest[:2], height, tuple(self.notes), frozenset(self.fixed_types),
            contacts=dict(self.contacts), ignored=tuple(self.ignored), warnings=tuple(self.warnings),
            not_judged=tuple(self.not_judged), speeds=tuple(self.speeds), skin=self.skin,
            hard_particles=self.hard_particles, timestep_check=self.timestep_check,
        )  # fmt: skip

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
        return self.props[name][1][0] if name in self.props and self.props[name][1] else None


__all__ = ["CGS", "IGNORED", "IGNORED_FIXES", "REFUSED_FIXES", "DeckReader", "is_number", "keywords"]
